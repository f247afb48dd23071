# What the desktop app writes besides the mission file: the robot's trajectory CSV, the export
# dialog that guards it with the path checks, the autosave/recovery of the open document, and
# carrying it over a restart (a language change), each after the plan of the current edits is in.
add_library(sp_desktop_files STATIC
    trajectory_csv.h trajectory_csv.cpp
    export_dialog.h export_dialog.cpp
    autosave.h autosave.cpp
    recovery_prompt.h recovery_prompt.cpp
    restart_session.h restart_session.cpp
    plan_wait.h plan_wait.cpp
)
target_include_directories(sp_desktop_files PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(sp_desktop_files
    PUBLIC sp_document sp_mission sp_geo Qt6::Widgets
    PRIVATE StripPilot::warnings)
