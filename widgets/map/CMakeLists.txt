# sp_map: the plan map canvas (QGraphicsView in the local frame).
add_library(sp_map STATIC
    map_palette.h
    map_items.h map_items.cpp
    map_view.h map_view.cpp
)
target_include_directories(sp_map PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(sp_map
    PUBLIC sp_document Qt6::Widgets
    PRIVATE StripPilot::warnings)
