# Programs that make the figures of docs/ (not installed). docs/generate-turn-figures.sh runs them.
add_executable(turn_figures turn_figures.cpp)
target_link_libraries(turn_figures PRIVATE sp_plan Qt6::Core StripPilot::warnings)
