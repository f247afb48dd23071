#include "control/geometric_controller.h"

#include "control/reference.h"

#include <algorithm>
#include <cmath>

namespace sp {

GeometricController::GeometricController(const ControllerParams& params, const VehicleParams& model,
                                         const ActuatorLimits& limits, const CubicSpline& path)
    : gains_(params)
    , model_(model)
    , limits_(limits)
    , path_(path)
    , projection_(path)
    , rate_(limits.steerRateMaxRadPerS, params.controlPeriodS)
{
}

void GeometricController::reset()
{
    rate_.reset();
    hintValid_ = false;
}

ControlOutput GeometricController::update(const ControlInput& in)
{
    ControlOutput out;
    if (!(std::isfinite(in.t) && in.pose.allFinite() && in.nu.allFinite() && std::isfinite(in.deltaF) &&
          std::isfinite(in.deltaR))) {
        out.cmd = {rate_.lastFront(0.0), rate_.lastRear(0.0), 0.0};
        out.saturated = true;
        return out;
    }
    const Eigen::Vector2d q = trackedPoint(in);
    if (!hintValid_) {
        hint_ = projection_.indexAtTime(in.t);  // the time-indexed point: never a neighbouring row
        hintValid_ = true;
    }
    const PathProjection::Projection proj = projection_.closest(q, hint_);
    hint_ = proj.index;

    const Steering law = steer(in, proj);
    const double delta = std::clamp(law.deltaWanted, -limits_.steerMaxRad, limits_.steerMaxRad);

    const Reference ref = referenceAt(path_, in.t);
    const double axWanted =
        alongTrackAcceleration(ref.dp.head<2>(), ref.ddp.head<2>(), projection_.arcLengthAtTime(in.t),
                               law.centreArcLengthM, in.nu.x(), gains_.alongTrackGain, gains_.speedGain);
    out.cmd.ax = std::clamp(axWanted, -limits_.accelMaxMps2, limits_.accelMaxMps2);
    out.cmd.deltaF = delta;
    out.cmd.deltaR = -delta;
    const bool rateLimited = rate_.apply(out.cmd, in.t, in.deltaF, in.deltaR);
    out.e1 = in.pose - ref.p;
    out.e1.z() = wrapAngle(out.e1.z());
    out.saturated = delta != law.deltaWanted || out.cmd.ax != axWanted || rateLimited;
    return out;
}

}  // namespace sp
