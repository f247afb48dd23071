#include "control/pure_pursuit_controller.h"

#include <algorithm>
#include <cmath>

namespace sp {

Eigen::Vector2d PurePursuitController::trackedPoint(const ControlInput& in) const
{
    return in.pose.head<2>();
}

GeometricController::Steering PurePursuitController::steer(const ControlInput& in,
                                                           const PathProjection::Projection& proj) const
{
    // Look-ahead point L_d ahead of the closest point along the path; the circle through the centre,
    // tangent to the heading, through that point has curvature 2 y_b / |d|^2 (y_b: its lateral
    // offset in the body frame). In counter phase the centre moves along its heading and turns
    // on radius L / (2 tan delta).
    const double psi = in.pose.z();
    const double v = std::max(in.nu.x(), 0.0);
    const double Ld = std::max(gains_.lookAheadMinM, gains_.lookAheadTimeS * v);
    const Eigen::Vector2d d = projection_.pointAtArcLength(proj.s + Ld, proj.index) - in.pose.head<2>();
    const double c = std::cos(psi), s = std::sin(psi);
    const double yb = -s * d.x() + c * d.y();
    const double d2 = d.squaredNorm();
    const double kappa = d2 > 1e-12 ? 2.0 * yb / d2 : 0.0;
    return {std::atan(0.5 * model_.wheelbase() * kappa), proj.s};
}

}  // namespace sp
