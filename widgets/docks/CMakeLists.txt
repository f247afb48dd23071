# sp_docks: the docks around the map (anchor table, parameters, check report).
add_library(sp_docks STATIC
    anchor_table_dock.h anchor_table_dock.cpp
    parameter_dock.h parameter_dock.cpp
    check_report_dock.h check_report_dock.cpp
)
target_include_directories(sp_docks PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(sp_docks
    PUBLIC sp_document Qt6::Widgets
    PRIVATE StripPilot::warnings)
