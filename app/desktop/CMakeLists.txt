# strippilot: the desktop mission planner (plan and simulation views). The main window is a small library so that
# tests/desktop can drive it; the executable is main.cpp alone.
add_subdirectory(robot)
add_library(sp_desktop_window STATIC
    main_window.h main_window.cpp
    language.h language.cpp
    app_icons.h app_icons.cpp
    help.h help.cpp
)
target_include_directories(sp_desktop_window PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
# The commit for About and "Report a problem": the checkout's, "unknown" outside git (a source tarball).
execute_process(COMMAND git rev-parse --short=12 HEAD WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
                OUTPUT_VARIABLE STRIPPILOT_COMMIT OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET RESULT_VARIABLE git_result)
if(NOT git_result EQUAL 0 OR STRIPPILOT_COMMIT STREQUAL "")
    set(STRIPPILOT_COMMIT "unknown")
endif()
set_source_files_properties(help.cpp PROPERTIES COMPILE_DEFINITIONS
    "STRIPPILOT_VERSION=\"${PROJECT_VERSION}\";STRIPPILOT_COMMIT=\"${STRIPPILOT_COMMIT}\"")
# The manual: docs/ as Markdown with the app's screenshots, shown by Help > Manual (help.h).
file(GLOB STRIPPILOT_MANUAL_PAGES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/docs/*.md)
file(GLOB STRIPPILOT_MANUAL_IMAGES CONFIGURE_DEPENDS
    ${PROJECT_SOURCE_DIR}/docs/images/farm-8-rows-*.png ${PROJECT_SOURCE_DIR}/docs/images/plan-view*.png
    ${PROJECT_SOURCE_DIR}/docs/images/simulation-view*.png)
qt_add_resources(sp_desktop_window manual_resources
    PREFIX /manual
    BASE ${PROJECT_SOURCE_DIR}/docs
    FILES ${STRIPPILOT_MANUAL_PAGES} ${STRIPPILOT_MANUAL_IMAGES})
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
