# sp_map: the map canvas (QGraphicsView in the local frame): the plan, and a simulated run with the robot.
add_library(sp_map STATIC
    map_palette.h
    map_items.h map_items.cpp
    live_robot_item.h live_robot_item.cpp
    map_view.h map_view.cpp
)
target_include_directories(sp_map PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(sp_map
    PUBLIC sp_document sp_sim Qt6::Widgets
    PRIVATE StripPilot::warnings)
