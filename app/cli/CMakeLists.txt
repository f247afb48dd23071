qt_add_executable(strippilot-cli
    main.cpp
    cli_common.h cli_common.cpp
    stop_on_signal.h stop_on_signal.cpp
    cmd_import.cpp
    cmd_uturn.cpp
    cmd_spline.cpp
    cmd_plan.cpp
    application.cpp
    sim_options.h sim_options.cpp
    cmd_simulate.cpp
    cmd_compare.cpp
    cmd_upload.cpp
    cmd_robot_sim.cpp
)
set_target_properties(strippilot-cli PROPERTIES MACOSX_BUNDLE OFF WIN32_EXECUTABLE OFF)
target_link_libraries(strippilot-cli PRIVATE StripPilot::core sp_serial sp_plots Qt6::Core Qt6::Widgets StripPilot::warnings)
target_compile_definitions(strippilot-cli PRIVATE STRIPPILOT_VERSION="${PROJECT_VERSION}")
install(TARGETS strippilot-cli RUNTIME DESTINATION bin)
