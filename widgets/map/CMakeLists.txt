# sp_map: the map canvas (QGraphicsView in the local frame): the plan, and a simulated run with the
# robot. The view owns the transform, the layers and the tools; each layer (layers/) draws itself
# and remakes only what changed; the mouse goes to small tools (tools/).
add_library(sp_map STATIC
    map_palette.h
    lod_polyline.h lod_polyline.cpp
    label_placer.h label_placer.cpp
    map_items.h map_items.cpp
    live_robot_item.h live_robot_item.cpp
    plan_geometry.h plan_geometry.cpp
    simulated_paths.h simulated_paths.cpp
    map_layer.h map_layer.cpp
    map_legend.h map_legend.cpp
    map_decorations.h map_decorations.cpp
    layers/field_layers.h layers/field_layers.cpp
    layers/path_layer.h layers/path_layer.cpp
    layers/wheel_tracks_layer.h layers/wheel_tracks_layer.cpp
    layers/generated_points_layer.h layers/generated_points_layer.cpp
    layers/anchors_layer.h layers/anchors_layer.cpp
    layers/findings_layer.h layers/findings_layer.cpp
    layers/sim_run_layers.h layers/sim_run_layers.cpp
    layers/live_robot_layer.h layers/live_robot_layer.cpp
    tools/map_tool.h
    tools/drag_anchor_tool.h tools/drag_anchor_tool.cpp
    tools/add_anchor_tool.h tools/add_anchor_tool.cpp
    tools/pan_tool.h tools/pan_tool.cpp
    map_view.h map_view.cpp
)
target_include_directories(sp_map PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(sp_map
    PUBLIC sp_document sp_sim Qt6::Widgets
    PRIVATE StripPilot::warnings)
