#pragma once

#include "control/controller.h"
#include "sim/sim_config.h"

#include <Eigen/Core>

#include <span>
#include <vector>

namespace sp {

/// One row of the time series, at one controller update (docs/simulator.md, "Time series").
/// Local frame: X, Y in m, psi in rad counter-clockwise from +X. Every psi in the series is
/// continuous (unwrapped along the run, starting in (-pi, pi]), so headings compare by
/// subtraction; the error columns are wrapped to (-pi, pi].
struct SimSample {
    double t = 0.0;  ///< time since the start of the run (= path time), s

    /// X_ref, Y_ref, psi_ref at t (time-indexed reference; psi_ref the body heading, against the
    /// spline's velocity on a reverse leg: PathReference)
    Eigen::Vector3d ref = Eigen::Vector3d::Zero();
    Eigen::Vector3d pose = Eigen::Vector3d::Zero();      ///< true X, Y, psi of the plant
    Eigen::Vector3d estimate = Eigen::Vector3d::Zero();  ///< the pose the controller was given
    Eigen::Vector3d nu = Eigen::Vector3d::Zero();        ///< true v_x, v_y (m/s, body), r (rad/s)

    Eigen::Vector3d e1 = Eigen::Vector3d::Zero();  ///< the controller's e1 = estimate - ref (m, m, rad), eq. (20)
    Eigen::Vector3d S = Eigen::Vector3d::Zero();   ///< the controller's sliding variable, eq. (25); 0 for non-SMC

    double deltaFCmd = 0.0;  ///< commanded front steering angle, rad (left positive)
    double deltaRCmd = 0.0;  ///< commanded rear steering angle, rad
    double axCmd = 0.0;      ///< commanded longitudinal acceleration, m/s^2
    double deltaF = 0.0;     ///< actual front steering angle, rad
    double deltaR = 0.0;     ///< actual rear steering angle, rad
    bool saturated = false;  ///< the controller reported a limit cutting its demand
    bool reverse = false;    ///< the reference drives backwards at t (a reverse leg)

    double Fyf = 0.0;     ///< front lateral tyre force, N (VehicleModel::outputs, incl. the low-speed blend)
    double Fyr = 0.0;     ///< rear lateral tyre force, N
    double alphaF = 0.0;  ///< front slip angle, rad
    double alphaR = 0.0;  ///< rear slip angle, rad

    /// Signed distance of the true position to the path at its closest point, m, positive to the
    /// left of the reference's body heading there (ClosestPointSearch, on the leg of the
    /// time-indexed reference; not the time-indexed reference point).
    double crossTrack = 0.0;
    double closestT = 0.0;      ///< path time of that closest point, s
    /// (true position - ref position) along the reference's direction of travel at t, m:
    /// positive = ahead of the reference (on a reverse leg: further back along the body).
    double alongTrack = 0.0;
    double headingError = 0.0;  ///< wrap(psi - psi_ref), rad, against the body heading, time-indexed like e1

    /// Index into FieldModel::beds() of the bed being worked (the row of the Row segment the
    /// closest point lies on), or -1 on a Turn segment (headland).
    int bed = -1;
    /// Lane margins w_dl, w_dr (READING-NOTES §3, Fig. 8): the signed lateral offsets (m, positive
    /// to the left of the bed's start -> end) of the left and right wheel tracks from the worked
    /// bed's centre line. Each side's value is that of its front or rear wheel contact point,
    /// whichever is nearer the centre line (the binding one), of those beside the bed (between its
    /// ends). NaN where bed == -1 or neither wheel of the side is beside the bed.
    double laneLeft = 0.0;
    double laneRight = 0.0;
};

/// A finished run: the time series at the controller rate, what it was run with, and its cost.
struct SimResult {
    std::vector<SimSample> samples;  ///< t = 0, period, 2 period, ... up to path duration + settle time
    SimConfig config;                ///< as given (validated)
    ControllerKind controller = ControllerKind::Bsmc;
    ControllerParams controllerParams;
    VehicleParams plant;             ///< the plant's parameters (config.vehicle with the mismatch)
    double pathDurationS = 0.0;      ///< duration of the path's spline, s
    double controlPeriodS = 0.0;     ///< time between samples, s
    double wallTimeS = 0.0;          ///< wall-clock time simulate() took, loop and annotation, s
    double loopWallTimeS = 0.0;      ///< of which the closed loop (controller, estimator, plant), s
    double annotateWallTimeS = 0.0;  ///< of which annotateSeries(), s
};

/// A named column of the time series, for CSV writers and plots: name (snake_case, with its unit
/// as suffix, e.g. "cross_track_m"), and a function giving its value in a sample.
struct SeriesColumn {
    const char* name;
    double (*value)(const SimSample&);
};

/// Every scalar of SimSample as a column, in a stable order starting with "t_s", followed by the
/// estimation error (estimate - pose) and V2 = 1/2 e1'e1 + 1/2 S'S of eq. (26)
/// (docs/simulator.md lists them). Booleans give 0 or 1, the bed index as a double.
[[nodiscard]] std::span<const SeriesColumn> seriesColumns();

}  // namespace sp
