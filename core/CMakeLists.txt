# core/: the planning core, one static library per pipeline stage. Links Qt Core at most;
# PROJ and GDAL are private to sp_geo and never appear in a public header.
# Dependencies point one way: geo, field <- plan <- mission, and vehicle <- control <- sim <- mission
# (a mission file keeps the controller and simulation it is tuned with, sim/tuning.h).

set(STRIPPILOT_CORE_INCLUDE ${CMAKE_CURRENT_SOURCE_DIR})

# --- geo: WGS-84 <-> plane CRS (PROJ), anchor import (GDAL/OGR) -------------------------------
add_library(sp_geo STATIC
    common/error.h
    geo/coordinates.h
    geo/anchor.h geo/anchor.cpp
    geo/crs.h geo/crs.cpp
    geo/anchor_import.h geo/anchor_import.cpp
)
target_include_directories(sp_geo PUBLIC ${STRIPPILOT_CORE_INCLUDE})
target_link_libraries(sp_geo
    PUBLIC Qt6::Core Eigen3::Eigen
    PRIVATE PROJ::proj GDAL::GDAL StripPilot::warnings)

# --- field: Table II field model, beds, headland, rows ------------------------------------------
add_library(sp_field STATIC
    field/field_params.h field/field_params.cpp
    field/row.h field/row.cpp
    field/row_pairing.h field/row_pairing.cpp
    field/field_model.h field/field_model.cpp
)
target_include_directories(sp_field PUBLIC ${STRIPPILOT_CORE_INCLUDE})
target_link_libraries(sp_field
    PUBLIC Qt6::Core Eigen3::Eigen
    PRIVATE Boost::headers StripPilot::warnings)

# --- plan: Table III U-turns, clamped cubic spline, path checks ----------------------------------
add_library(sp_plan STATIC
    plan/cubic_spline.h plan/cubic_spline.cpp
    plan/segment_times.h plan/segment_times.cpp
    plan/uturn.h plan/uturn.cpp
    plan/path_planner.h plan/path_planner.cpp
    plan/path_check.h plan/path_check.cpp
    plan/plan_text.h plan/turn_geometry.h plan/turn_geometry.cpp plan/straight_rows.h plan/straight_rows.cpp
    plan/plan_cache.h plan/exact_key.h plan/speed_law.h plan/speed_law.cpp plan/turn_planner.h plan/turn_planner.cpp plan/route_planner.h plan/route_planner.cpp
)
target_include_directories(sp_plan PUBLIC ${STRIPPILOT_CORE_INCLUDE})
target_link_libraries(sp_plan
    PUBLIC sp_field Qt6::Core Eigen3::Eigen
    PRIVATE StripPilot::warnings)

# --- mission: the whole pipeline, the mission file, the embedded demo ----------------------------
add_library(sp_mission STATIC
    mission/mission.h mission/mission.cpp
    mission/mission_file.h mission/mission_file.cpp
    mission/demo.h mission/demo.cpp
)
target_include_directories(sp_mission PUBLIC ${STRIPPILOT_CORE_INCLUDE})
target_link_libraries(sp_mission
    PUBLIC sp_geo sp_plan sp_sim Qt6::Core
    PRIVATE StripPilot::warnings)
qt_add_resources(sp_mission demo_resources
    PREFIX /demo
    BASE ${PROJECT_SOURCE_DIR}/resources/demo
    FILES
        ${PROJECT_SOURCE_DIR}/resources/demo/pingtung-demo-anchors.csv
        ${PROJECT_SOURCE_DIR}/resources/demo/pingtung-demo-settings.json
)

# --- vehicle: planar 4WS dynamics, brush tyre, actuators (READING-NOTES §4) --------------------
add_library(sp_vehicle STATIC
    vehicle/vehicle_params.h vehicle/vehicle_params.cpp
    vehicle/tyre_model.h vehicle/tyre_model.cpp
    vehicle/vehicle_model.h vehicle/vehicle_model.cpp
)
target_include_directories(sp_vehicle PUBLIC ${STRIPPILOT_CORE_INCLUDE})
target_link_libraries(sp_vehicle
    PUBLIC Qt6::Core Eigen3::Eigen
    PRIVATE StripPilot::warnings)

# --- control: BSMC, feed-forward, pure pursuit, Stanley behind one interface (READING-NOTES §5) ---
add_library(sp_control STATIC
    control/reference.h control/reference.cpp
    control/controller.h control/controller.cpp
    control/force_inversion.h control/force_inversion.cpp
    control/bsmc_controller.h control/bsmc_controller.cpp
    control/path_projection.h control/path_projection.cpp
    control/geometric_controller.h control/geometric_controller.cpp
    control/pure_pursuit_controller.h control/pure_pursuit_controller.cpp
    control/stanley_controller.h control/stanley_controller.cpp
)
target_include_directories(sp_control PUBLIC ${STRIPPILOT_CORE_INCLUDE})
target_link_libraries(sp_control
    PUBLIC sp_vehicle sp_plan Qt6::Core Eigen3::Eigen
    PRIVATE StripPilot::warnings)

# --- sim: sensors, disturbances, pose estimator, closed-loop simulator, metrics (READING-NOTES §5-§6) ---
add_library(sp_sim STATIC
    sim/sim_config.h sim/sim_config.cpp
    sim/gaussian_noise.h
    sim/pose_estimator.h sim/pose_estimator.cpp
    sim/closest_point.h sim/closest_point.cpp
    sim/sim_result.h sim/sim_result.cpp
    sim/simulator.h sim/simulator.cpp
    sim/sim_metrics.h sim/sim_metrics.cpp
    sim/tuning.h sim/tuning.cpp
)
target_include_directories(sp_sim PUBLIC ${STRIPPILOT_CORE_INCLUDE})
target_link_libraries(sp_sim
    PUBLIC sp_control sp_field sp_plan sp_vehicle Qt6::Core Eigen3::Eigen
    PRIVATE StripPilot::warnings)

# --- link: MAVLink 2 framing, messages, parser, mission and FTP protocols (docs/robot-link.md) ----
add_library(sp_link STATIC
    link/mavlink_frame.h link/mavlink_frame.cpp
    link/mavlink_messages.h link/mavlink_messages.cpp
    link/mavlink_parser.h link/mavlink_parser.cpp
    link/mission_items.h link/mission_items.cpp
    link/mission_transfer.h link/mission_transfer.cpp
    link/mission_server.h link/mission_server.cpp
    link/mavlink_ftp.h link/mavlink_ftp.cpp
)
target_include_directories(sp_link PUBLIC ${STRIPPILOT_CORE_INCLUDE})
target_link_libraries(sp_link
    PUBLIC sp_mission Qt6::Core Eigen3::Eigen
    PRIVATE StripPilot::warnings)

# --- serial: the MAVLink link over a QSerialPort, upload sessions (docs/robot-link.md) --------------
add_library(sp_serial STATIC
    serial/mavlink_link.h serial/mavlink_link.cpp
    serial/upload_session.h serial/upload_session.cpp
)
target_include_directories(sp_serial PUBLIC ${STRIPPILOT_CORE_INCLUDE})
target_link_libraries(sp_serial
    PUBLIC sp_link Qt6::Core Qt6::SerialPort
    PRIVATE StripPilot::warnings)

add_library(strippilot_core INTERFACE)
target_link_libraries(strippilot_core INTERFACE sp_geo sp_field sp_plan sp_mission sp_vehicle sp_control sp_sim sp_link)
add_library(StripPilot::core ALIAS strippilot_core)
