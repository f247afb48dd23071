#include "control/stanley_controller.h"

#include "control/reference.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace sp {

Eigen::Vector2d StanleyController::trackedPoint(const ControlInput& in, bool reverse) const
{
    // The leading axle: the front one forwards, the rear one backwards.
    const double psi = in.pose.z();
    const Eigen::Vector2d u(std::cos(psi), std::sin(psi));
    return in.pose.head<2>() + (reverse ? -model_.lr : model_.lf) * u;
}

GeometricController::Steering StanleyController::steer(const ControlInput& in, const PathProjection::Projection& proj,
                                                       bool reverse) const
{
    // In counter phase with l_f = l_r the front axle moves in the direction psi + delta_f, exactly
    // as a front-steered car's front wheels do, so the Stanley law applies unchanged at the front
    // axle: delta = psi_e - atan(k e / (v + v_soft)), e left of the path positive.
    //
    // Reversing (docs/controllers.md, "Reverse legs"): the rear axle leads. Its wheels move in the
    // direction (psi + pi) + delta_r, so the same law holds at the rear axle with the reversed
    // heading psi + pi against the leg's direction of travel, and it sets delta_r; the front
    // follows in counter phase, delta_f = -delta_r.
    const double pathHeading = std::atan2(proj.tangent.y(), proj.tangent.x());
    const double travel = reverse ? in.pose.z() + std::numbers::pi : in.pose.z();
    const double psiE = wrapAngle(pathHeading - travel);
    const double v = std::abs(in.nu.x());
    const double lead = psiE - std::atan(gains_.stanleyGain * proj.lateral / (v + gains_.stanleySofteningMps));
    // The speed loop runs on the centre: the leading axle is l_f (l_r) ahead of it along the path.
    if (reverse)
        return {-lead, proj.s - model_.lr};
    return {lead, proj.s - model_.lf};
}

}  // namespace sp
