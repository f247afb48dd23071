#include "control/geometric_controller.h"

#include "control/reference.h"

#include <algorithm>
#include <cmath>

namespace sp {

GeometricController::GeometricController(const ControllerParams& params, const VehicleParams& model,
                                         const ActuatorLimits& limits, const PathReference& path)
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
    const Reference ref = path_.at(in.t, segment_);
    const std::size_t leg = path_.legAt(in.t);
    if (!hintValid_ || leg != leg_) {
        // The time-indexed point: never a neighbouring row, and on a new leg (past a cusp) the
        // search starts at that leg's start.
        hint_ = projection_.indexAtTime(in.t);
        leg_ = leg;
        hintValid_ = true;
    }
    const bool reverse = ref.reverse;
    const Eigen::Vector2d q = trackedPoint(in, reverse);
    const PathProjection::Projection proj = projection_.closest(q, hint_);
    hint_ = proj.index;

    const Steering law = steer(in, proj, reverse);
    const double delta = std::clamp(law.deltaWanted, -limits_.steerMaxRad, limits_.steerMaxRad);

    // The speed loop runs along the path (arc length grows in the direction of travel); on a
    // reverse leg the body's v_x and a_x are its negatives.
    const double dir = reverse ? -1.0 : 1.0;
    const double axWanted =
        dir * alongTrackAcceleration(ref.dp.head<2>(), ref.ddp.head<2>(), projection_.arcLengthAtTime(in.t),
                                     law.centreArcLengthM, dir * in.nu.x(), gains_.alongTrackGain, gains_.speedGain);
    out.cmd.ax = std::clamp(axWanted, -limits_.accelMaxMps2, limits_.accelMaxMps2);
    out.cmd.deltaF = delta;
    out.cmd.deltaR = -delta;
    const bool rateLimited = rate_.apply(out.cmd, in.t, in.deltaF, in.deltaR);
    out.e1 = in.pose - ref.p;  // against the body heading psi_ref
    out.e1.z() = wrapAngle(out.e1.z());
    out.saturated = delta != law.deltaWanted || out.cmd.ax != axWanted || rateLimited;
    return out;
}

}  // namespace sp
