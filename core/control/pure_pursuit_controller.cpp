#include "control/pure_pursuit_controller.h"

#include <algorithm>
#include <cmath>

namespace sp {

Eigen::Vector2d PurePursuitController::trackedPoint(const ControlInput& in, bool /*reverse*/) const
{
    return in.pose.head<2>();
}

GeometricController::Steering PurePursuitController::steer(const ControlInput& in,
                                                           const PathProjection::Projection& proj,
                                                           bool /*reverse*/) const
{
    // Look-ahead point L_d ahead of the closest point along the path; the circle through the centre,
    // tangent to the heading, through that point has curvature 2 y_b / |d|^2 (y_b: its lateral
    // offset in the body frame). In counter phase the centre moves along its heading and turns
    // on radius L / (2 tan delta).
    //
    // Reversing (docs/controllers.md, "Reverse legs"): the look-ahead point lies L_d further along
    // the leg, i.e. behind the body, and never across the cusp that ends the leg
    // (PathProjection::pointAtArcLength continues along the leg's end tangent instead). The circle
    // tangent to the heading line through the centre and that point is the same whichever way the
    // robot moves along it, and the counter-phase kinematics r = 2 v_x tan(delta) / L hold for
    // v_x < 0 too, so delta = atan(L kappa / 2) with the same body-frame kappa: for the symmetric
    // robot (l_f = l_r) the rear-axle reverse variant of pure pursuit reduces to this.
    const double psi = in.pose.z();
    const double v = std::abs(in.nu.x());
    const double Ld = std::max(gains_.lookAheadMinM, gains_.lookAheadTimeS * v);
    const Eigen::Vector2d d = projection_.pointAtArcLength(proj.s + Ld, proj.index) - in.pose.head<2>();
    const double c = std::cos(psi), s = std::sin(psi);
    const double yb = -s * d.x() + c * d.y();
    const double d2 = d.squaredNorm();
    const double kappa = d2 > 1e-12 ? 2.0 * yb / d2 : 0.0;
    return {std::atan(0.5 * model_.wheelbase() * kappa), proj.s};
}

}  // namespace sp
