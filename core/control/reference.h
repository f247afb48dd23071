#pragma once

#include "plan/cubic_spline.h"

#include <Eigen/Core>

namespace sp {

/// The reference pose p_ref = [X_ref, Y_ref, psi_ref] (m, m, rad; local frame) and its first two
/// time derivatives (m/s, rad/s; m/s^2, rad/s^2) at one instant (READING-NOTES §5).
struct Reference {
    Eigen::Vector3d p = Eigen::Vector3d::Zero();    ///< X_ref, Y_ref, psi_ref (wrapped to (-pi, pi])
    Eigen::Vector3d dp = Eigen::Vector3d::Zero();   ///< X_ref', Y_ref', psi_ref'
    Eigen::Vector3d ddp = Eigen::Vector3d::Zero();  ///< X_ref'', Y_ref'', psi_ref''
    double speed = 0.0;                             ///< |(X_ref', Y_ref')|, m/s
};

/// The reference at time t (s) from the time-parameterized spline. Outside [0, duration] (and for
/// a NaN t) it waits at the nearer end point with dp = ddp = 0, whatever the spline's end velocity.
/// psi_ref = atan2(y', x'); psi_ref' = (x' y'' - y' x'') / |v|^2 and psi_ref'' its exact time
/// derivative, both from the cubic's analytic derivatives. At rest (|v| < 1e-9 m/s or below the
/// spline's rounding level, i.e. both ends of a clamped path) psi_ref is the limiting direction of
/// travel (CubicSpline::sample) and psi_ref' = psi_ref'' = 0. An empty spline gives all zeros.
[[nodiscard]] Reference referenceAt(const CubicSpline& spline, double t);

/// Angle wrapped to (-pi, pi], rad.
[[nodiscard]] double wrapAngle(double a);

}  // namespace sp
