# Performance targets live here, never as timed assertions in the test suite.
# ctest runs each once with a tiny minimum time, only to prove they still run.
find_package(benchmark REQUIRED)

function(strippilot_add_benchmark name)
    cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
    add_executable(${name} ${ARG_SOURCES})
    target_link_libraries(${name} PRIVATE ${ARG_LIBS} benchmark::benchmark StripPilot::warnings)
    add_test(NAME ${name}_smoke COMMAND ${name} --benchmark_min_time=0.001)
    set_tests_properties(${name}_smoke PROPERTIES LABELS benchmark)
endfunction()

strippilot_add_benchmark(spline_bench SOURCES spline_bench.cpp LIBS sp_plan)
strippilot_add_benchmark(geo_bench SOURCES geo_bench.cpp LIBS sp_geo)
strippilot_add_benchmark(control_bench SOURCES control_bench.cpp LIBS sp_control)
strippilot_add_benchmark(sim_bench SOURCES sim_bench.cpp LIBS sp_sim sp_mission)
strippilot_add_benchmark(mission_bench SOURCES mission_bench.cpp LIBS sp_mission)
strippilot_add_benchmark(gui_bench SOURCES gui_bench.cpp LIBS sp_desktop_window sp_simview sp_document Qt6::Widgets)
strippilot_add_benchmark(plan_bench SOURCES plan_bench.cpp LIBS sp_plan)
