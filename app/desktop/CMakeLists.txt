# strippilot: the desktop mission planner (plan and simulation views). The main window is a small library so that
# tests/desktop can drive it; the executable is main.cpp alone.
add_subdirectory(robot)
add_library(sp_desktop_window STATIC
    main_window.h main_window.cpp
    language.h language.cpp
)
target_include_directories(sp_desktop_window PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(sp_desktop_window
    PUBLIC sp_map sp_docks sp_document sp_simview sp_desktop_files sp_desktop_robot Qt6::Widgets
    PRIVATE StripPilot::warnings)

qt_add_executable(strippilot
    main.cpp
)
set_target_properties(strippilot PROPERTIES MACOSX_BUNDLE OFF WIN32_EXECUTABLE ON)
target_link_libraries(strippilot PRIVATE sp_desktop_window Qt6::Widgets StripPilot::warnings)
target_compile_definitions(strippilot PRIVATE STRIPPILOT_VERSION="${PROJECT_VERSION}")
install(TARGETS strippilot RUNTIME DESTINATION bin)
