#include "sim/sim_result.h"

#include <array>

namespace sp {

namespace {

// Captureless lambdas convert to the plain function pointers of SeriesColumn.
const std::array<SeriesColumn, 41> kColumns = {{
    {"t_s", [](const SimSample& s) { return s.t; }},
    {"x_ref_m", [](const SimSample& s) { return s.ref.x(); }},
    {"y_ref_m", [](const SimSample& s) { return s.ref.y(); }},
    {"psi_ref_rad", [](const SimSample& s) { return s.ref.z(); }},
    {"x_m", [](const SimSample& s) { return s.pose.x(); }},
    {"y_m", [](const SimSample& s) { return s.pose.y(); }},
    {"psi_rad", [](const SimSample& s) { return s.pose.z(); }},
    {"x_est_m", [](const SimSample& s) { return s.estimate.x(); }},
    {"y_est_m", [](const SimSample& s) { return s.estimate.y(); }},
    {"psi_est_rad", [](const SimSample& s) { return s.estimate.z(); }},
    {"vx_mps", [](const SimSample& s) { return s.nu.x(); }},
    {"vy_mps", [](const SimSample& s) { return s.nu.y(); }},
    {"r_rad_per_s", [](const SimSample& s) { return s.nu.z(); }},
    {"e1_x_m", [](const SimSample& s) { return s.e1.x(); }},
    {"e1_y_m", [](const SimSample& s) { return s.e1.y(); }},
    {"e1_psi_rad", [](const SimSample& s) { return s.e1.z(); }},
    {"s_x_mps", [](const SimSample& s) { return s.S.x(); }},
    {"s_y_mps", [](const SimSample& s) { return s.S.y(); }},
    {"s_psi_rad_per_s", [](const SimSample& s) { return s.S.z(); }},
    {"delta_f_cmd_rad", [](const SimSample& s) { return s.deltaFCmd; }},
    {"delta_r_cmd_rad", [](const SimSample& s) { return s.deltaRCmd; }},
    {"delta_f_rad", [](const SimSample& s) { return s.deltaF; }},
    {"delta_r_rad", [](const SimSample& s) { return s.deltaR; }},
    {"ax_cmd_mps2", [](const SimSample& s) { return s.axCmd; }},
    {"saturated", [](const SimSample& s) { return s.saturated ? 1.0 : 0.0; }},
    {"reverse", [](const SimSample& s) { return s.reverse ? 1.0 : 0.0; }},
    {"fyf_n", [](const SimSample& s) { return s.Fyf; }},
    {"fyr_n", [](const SimSample& s) { return s.Fyr; }},
    {"alpha_f_rad", [](const SimSample& s) { return s.alphaF; }},
    {"alpha_r_rad", [](const SimSample& s) { return s.alphaR; }},
    {"cross_track_m", [](const SimSample& s) { return s.crossTrack; }},
    {"closest_t_s", [](const SimSample& s) { return s.closestT; }},
    {"along_track_m", [](const SimSample& s) { return s.alongTrack; }},
    {"heading_error_rad", [](const SimSample& s) { return s.headingError; }},
    {"bed", [](const SimSample& s) { return static_cast<double>(s.bed); }},
    {"lane_left_m", [](const SimSample& s) { return s.laneLeft; }},
    {"lane_right_m", [](const SimSample& s) { return s.laneRight; }},
    {"est_error_x_m", [](const SimSample& s) { return s.estimate.x() - s.pose.x(); }},
    {"est_error_y_m", [](const SimSample& s) { return s.estimate.y() - s.pose.y(); }},
    {"est_error_psi_rad", [](const SimSample& s) { return s.estimate.z() - s.pose.z(); }},
    {"v2", [](const SimSample& s) { return 0.5 * s.e1.squaredNorm() + 0.5 * s.S.squaredNorm(); }},
}};

}  // namespace

std::span<const SeriesColumn> seriesColumns() { return kColumns; }

}  // namespace sp
