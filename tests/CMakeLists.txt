find_package(GTest REQUIRED)
include(GoogleTest)

set(STRIPPILOT_TEST_DATA_DIR ${CMAKE_CURRENT_SOURCE_DIR}/data)

# One test binary per core library; test data found by a compile definition.
function(strippilot_add_test_binary name)
    cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
    add_executable(${name} ${ARG_SOURCES})
    target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gmock GTest::gtest_main
        StripPilot::warnings)
    target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})  # support/ (generated farm fields)
    target_compile_definitions(${name} PRIVATE
        STRIPPILOT_TEST_DATA_DIR="${STRIPPILOT_TEST_DATA_DIR}"
        STRIPPILOT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
    gtest_discover_tests(${name}
        PROPERTIES ENVIRONMENT "QT_QPA_PLATFORM=offscreen"
        DISCOVERY_TIMEOUT 60)
endfunction()

strippilot_add_test_binary(geo_tests
    SOURCES geo/crs_test.cpp geo/anchor_import_test.cpp
    LIBS sp_geo GDAL::GDAL)  # GDAL only to check that /vsimem/ is left empty

strippilot_add_test_binary(field_tests
    SOURCES field/field_params_test.cpp field/row_test.cpp field/row_pairing_test.cpp field/field_model_test.cpp
    LIBS sp_field)

strippilot_add_test_binary(plan_tests
    SOURCES plan/cubic_spline_test.cpp plan/uturn_test.cpp plan/path_planner_test.cpp plan/path_check_test.cpp
            plan/straight_rows_test.cpp plan/route_planner_test.cpp
    LIBS sp_plan)

strippilot_add_test_binary(mission_tests
    SOURCES mission/mission_test.cpp mission/mission_file_test.cpp
    LIBS sp_mission)

strippilot_add_test_binary(vehicle_tests
    SOURCES vehicle/vehicle_params_test.cpp vehicle/tyre_model_test.cpp vehicle/vehicle_model_test.cpp
    LIBS sp_vehicle)

strippilot_add_test_binary(control_tests
    SOURCES control/reference_test.cpp control/controller_test.cpp control/bsmc_test.cpp
        control/saturation_test.cpp control/geometric_controllers_test.cpp
    LIBS sp_control)

strippilot_add_test_binary(sim_tests
    SOURCES sim/sim_config_test.cpp sim/pose_estimator_test.cpp sim/closest_point_test.cpp
        sim/sim_metrics_test.cpp sim/simulator_test.cpp sim/claims_test.cpp
    LIBS sp_sim sp_mission)

strippilot_add_test_binary(cli_tests
    SOURCES cli/cli_run.h cli/cli_test.cpp cli/simulate_test.cpp
    LIBS Qt6::Core Qt6::Gui)  # Gui only for QImage, to read back the plots
add_dependencies(cli_tests strippilot-cli)
target_compile_definitions(cli_tests PRIVATE STRIPPILOT_CLI="$<TARGET_FILE:strippilot-cli>")

if(STRIPPILOT_BUILD_BENCHMARKS)
    add_subdirectory(benchmarks)
endif()

# Desktop widgets (document, map, docks) under the offscreen platform; its own main makes the
# QApplication.
strippilot_add_test_binary(desktop_tests
    SOURCES desktop/desktop_test_main.cpp desktop/plan_wait.h desktop/mission_document_test.cpp desktop/map_view_test.cpp
        desktop/map_layers_test.cpp desktop/plan_docks_test.cpp
        desktop/main_window_test.cpp desktop/simulation_view_test.cpp desktop/robot_menu_test.cpp
        desktop/help_and_image_test.cpp
    LIBS sp_desktop_window sp_desktop_robot sp_document sp_map sp_docks sp_simview Qt6::Widgets Qt6::Test)
add_dependencies(desktop_tests strippilot strippilot-cli)
# The Robot menu tests run the emulator (strippilot-cli robot-sim) over socat pty pairs.
target_compile_definitions(desktop_tests PRIVATE STRIPPILOT_DESKTOP="$<TARGET_FILE:strippilot>"
    STRIPPILOT_CLI="$<TARGET_FILE:strippilot-cli>")

# Translations: the embedded .qm files, the .ts files' completeness and wording, the language menu.
strippilot_add_test_binary(i18n_tests
    SOURCES i18n/i18n_test_main.cpp i18n/i18n_test.cpp
    LIBS sp_desktop_window sp_translations sp_mission Qt6::Widgets)

# What the desktop app writes besides the mission file: trajectory CSV, export dialog, autosave.
strippilot_add_test_binary(files_tests
    SOURCES files/files_test_main.cpp files/trajectory_csv_test.cpp files/export_dialog_test.cpp
        files/autosave_test.cpp files/path_style_test.cpp files/restart_session_test.cpp
    LIBS sp_desktop_files sp_docks Qt6::Widgets Qt6::Test)

# MAVLink link core; the same tests again with the link sources built under AddressSanitizer and
# UBSan (a separate executable compiling those sources itself, so nothing else needs ASan).
set(STRIPPILOT_LINK_TEST_SOURCES
    link/mavlink_frame_test.cpp link/mavlink_messages_test.cpp link/mavlink_parser_test.cpp
    link/mission_items_test.cpp link/link_harness.h link/mission_transfer_test.cpp
    link/mavlink_ftp_test.cpp)
strippilot_add_test_binary(link_tests
    SOURCES ${STRIPPILOT_LINK_TEST_SOURCES}
    LIBS sp_link)
include(${CMAKE_CURRENT_SOURCE_DIR}/link/asan.cmake)

# The link over real serial ports: socat pty pairs, strippilot-cli robot-sim on one end, uploads on
# the other (demo, 600 items, MISSION_START telemetry, the fault matrix). Its own main makes the
# QCoreApplication.
strippilot_add_test_binary(serial_tests
    SOURCES serial/serial_test_main.cpp serial/serial_harness.h serial/serial_link_test.cpp
        serial/fault_matrix_test.cpp
    LIBS sp_serial sp_link sp_mission)
add_dependencies(serial_tests strippilot-cli)
target_compile_definitions(serial_tests PRIVATE STRIPPILOT_CLI="$<TARGET_FILE:strippilot-cli>")

# The independent peer: node-mavlink (from npm, installed by a ctest fixture) on the robot side of
# a pty and as a second decoder of every message.
add_subdirectory(peer)
