# strippilot: the desktop mission planner (plan view).
qt_add_executable(strippilot
    main.cpp
    main_window.h main_window.cpp
)
set_target_properties(strippilot PROPERTIES MACOSX_BUNDLE OFF WIN32_EXECUTABLE ON)
target_link_libraries(strippilot PRIVATE sp_map sp_docks sp_document Qt6::Widgets StripPilot::warnings)
target_compile_definitions(strippilot PRIVATE STRIPPILOT_VERSION="${PROJECT_VERSION}")
install(TARGETS strippilot RUNTIME DESTINATION bin)
