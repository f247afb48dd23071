# sp_simview: the simulation view of the desktop app: tuning, playback, the robot on the map,
# interactive plots and metrics. It simulates through sp_sim off the GUI thread (QThreadPool).
add_library(sp_simview STATIC
    sim_settings.h sim_settings.cpp
    sim_runner.h sim_runner.cpp
    sim_plot_widget.h sim_plot_widget.cpp
    tuning_panel.h tuning_panel.cpp
    metrics_table.h metrics_table.cpp
    simulation_view.h simulation_view.cpp
)
target_include_directories(sp_simview PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(sp_simview
    PUBLIC sp_map sp_document sp_sim Qt6::Widgets
    PRIVATE sp_plots QCustomPlotQt6::QCustomPlotQt6 StripPilot::warnings)
