# app/: the programs. strippilot-cli is the headless front end; strippilot is the desktop app.
add_subdirectory(cli)
add_subdirectory(desktop/files)
add_subdirectory(desktop)
