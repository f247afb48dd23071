#include "control/stanley_controller.h"

#include "control/reference.h"

#include <algorithm>
#include <cmath>

namespace sp {

StanleyController::StanleyController(const ControllerParams& params, const VehicleParams& model,
                                     const ActuatorLimits& limits, const CubicSpline& path)
    : gains_(params)
    , model_(model)
    , limits_(limits)
    , path_(path)
    , projection_(path)
    , rate_(limits.steerRateMaxRadPerS, params.controlPeriodS)
{
}

void StanleyController::reset()
{
    rate_.reset();
    hintValid_ = false;
}

ControlOutput StanleyController::update(const ControlInput& in)
{
    ControlOutput out;
    if (!(std::isfinite(in.t) && in.pose.allFinite() && in.nu.allFinite() && std::isfinite(in.deltaF) &&
          std::isfinite(in.deltaR))) {
        out.cmd = {rate_.lastFront(0.0), rate_.lastRear(0.0), 0.0};
        out.saturated = true;
        return out;
    }
    const double psi = in.pose.z();
    const Eigen::Vector2d heading(std::cos(psi), std::sin(psi));
    const Eigen::Vector2d front = in.pose.head<2>() + model_.lf * heading;
    if (!hintValid_) {
        hint_ = projection_.indexAtTime(in.t);
        hintValid_ = true;
    }
    const PathProjection::Projection proj = projection_.closest(front, hint_);
    hint_ = proj.index;

    // In counter phase with l_f = l_r the front axle moves in the direction psi + delta_f, exactly
    // as a front-steered car's front wheels do, so the Stanley law applies unchanged at the front
    // axle: delta = psi_e - atan(k e / (v + v_soft)), e left of the path positive.
    const double pathHeading = std::atan2(proj.tangent.y(), proj.tangent.x());
    const double psiE = wrapAngle(pathHeading - psi);
    const double v = std::max(in.nu.x(), 0.0);
    const double deltaWanted = psiE - std::atan(gains_.stanleyGain * proj.lateral / (v + gains_.stanleySofteningMps));
    const double delta = std::clamp(deltaWanted, -limits_.steerMaxRad, limits_.steerMaxRad);

    // The speed loop runs on the centre: its arc length is the front axle's less l_f.
    const Reference ref = referenceAt(path_, in.t);
    const double axWanted =
        alongTrackAcceleration(ref.dp.head<2>(), ref.ddp.head<2>(), projection_.arcLengthAtTime(in.t),
                               proj.s - model_.lf, in.nu.x(), gains_.alongTrackGain, gains_.speedGain);
    out.cmd.ax = std::clamp(axWanted, -limits_.accelMaxMps2, limits_.accelMaxMps2);
    out.cmd.deltaF = delta;
    out.cmd.deltaR = -delta;
    const bool rateLimited = rate_.apply(out.cmd, in.t, in.deltaF, in.deltaR);
    out.e1 = in.pose - ref.p;
    out.e1.z() = wrapAngle(out.e1.z());
    out.saturated = delta != deltaWanted || out.cmd.ax != axWanted || rateLimited;
    return out;
}

}  // namespace sp
