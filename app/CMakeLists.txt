# app/: the programs. strippilot-cli is the headless front end; the desktop app comes later.
add_subdirectory(cli)
add_subdirectory(desktop)
