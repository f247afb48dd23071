# The desktop app's Robot menu: the link to a robot (MAVLink 2 over a serial port), its connect and
# upload dialogs, and the glue that puts its state in the status bar and its position on the map.
add_library(sp_desktop_robot STATIC
    robot_connection.h robot_connection.cpp
    live_pose.h live_pose.cpp
    connect_dialog.h connect_dialog.cpp
    upload_dialog.h upload_dialog.cpp
    robot_menu.h robot_menu.cpp
)
target_include_directories(sp_desktop_robot PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(sp_desktop_robot
    PUBLIC sp_serial sp_link sp_document sp_map sp_mission Qt6::Widgets
    PRIVATE sp_desktop_files StripPilot::warnings)
