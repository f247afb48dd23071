# widgets/: Qt Widgets code on top of core. It draws and shows; it holds no planning or simulation
# logic. QCustomPlot is private: no public header here includes qcustomplot.h.

# --- plots: the figures of a simulation run, written as PNG (strippilot-cli simulate --plots) ----
add_library(sp_plots STATIC
    plot_palette.h
    sim_plots.h sim_plots.cpp
)
target_include_directories(sp_plots PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(sp_plots
    PUBLIC sp_sim sp_plan sp_field Qt6::Gui
    PRIVATE Qt6::Widgets QCustomPlotQt6::QCustomPlotQt6 StripPilot::warnings)

# --- the desktop app's document, map canvas, docks and simulation view -----------------------------
add_subdirectory(document)
add_subdirectory(map)
add_subdirectory(docks)
add_subdirectory(simview)
