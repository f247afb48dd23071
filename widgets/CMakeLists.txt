# widgets/: Qt Widgets code on top of core. It draws and shows; it holds no planning or simulation
# logic.

# --- the desktop app's document, map canvas and docks ---------------------------------------------
add_subdirectory(document)
add_subdirectory(map)
add_subdirectory(docks)
