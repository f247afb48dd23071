#include "control/stanley_controller.h"

#include "control/reference.h"

#include <algorithm>
#include <cmath>

namespace sp {

Eigen::Vector2d StanleyController::trackedPoint(const ControlInput& in) const
{
    const double psi = in.pose.z();
    return in.pose.head<2>() + model_.lf * Eigen::Vector2d(std::cos(psi), std::sin(psi));
}

GeometricController::Steering StanleyController::steer(const ControlInput& in,
                                                       const PathProjection::Projection& proj) const
{
    // In counter phase with l_f = l_r the front axle moves in the direction psi + delta_f, exactly
    // as a front-steered car's front wheels do, so the Stanley law applies unchanged at the front
    // axle: delta = psi_e - atan(k e / (v + v_soft)), e left of the path positive.
    const double pathHeading = std::atan2(proj.tangent.y(), proj.tangent.x());
    const double psiE = wrapAngle(pathHeading - in.pose.z());
    const double v = std::max(in.nu.x(), 0.0);
    const double delta = psiE - std::atan(gains_.stanleyGain * proj.lateral / (v + gains_.stanleySofteningMps));
    // The speed loop runs on the centre: its arc length is the front axle's less l_f.
    return {delta, proj.s - model_.lf};
}

}  // namespace sp
