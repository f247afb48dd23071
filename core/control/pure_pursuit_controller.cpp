#include "control/pure_pursuit_controller.h"

#include "control/reference.h"

#include <algorithm>
#include <cmath>

namespace sp {

PurePursuitController::PurePursuitController(const ControllerParams& params, const VehicleParams& model,
                                             const ActuatorLimits& limits, const CubicSpline& path)
    : gains_(params)
    , model_(model)
    , limits_(limits)
    , path_(path)
    , projection_(path)
    , rate_(limits.steerRateMaxRadPerS, params.controlPeriodS)
{
}

void PurePursuitController::reset()
{
    rate_.reset();
    hintValid_ = false;
}

ControlOutput PurePursuitController::update(const ControlInput& in)
{
    ControlOutput out;
    if (!(std::isfinite(in.t) && in.pose.allFinite() && in.nu.allFinite() && std::isfinite(in.deltaF) &&
          std::isfinite(in.deltaR))) {
        out.cmd = {rate_.lastFront(0.0), rate_.lastRear(0.0), 0.0};
        out.saturated = true;
        return out;
    }
    const Eigen::Vector2d q = in.pose.head<2>();
    const double psi = in.pose.z();
    if (!hintValid_) {
        hint_ = projection_.indexAtTime(in.t);  // the time-indexed point: never a neighbouring row
        hintValid_ = true;
    }
    const PathProjection::Projection proj = projection_.closest(q, hint_);
    hint_ = proj.index;

    // Look-ahead point L_d ahead of the closest point along the path; the circle through the centre,
    // tangent to the heading, through that point has curvature 2 y_b / |d|^2 (y_b: its lateral
    // offset in the body frame). In counter phase the centre moves along its heading and turns
    // on radius L / (2 tan delta).
    const double v = std::max(in.nu.x(), 0.0);
    const double Ld = std::max(gains_.lookAheadMinM, gains_.lookAheadTimeS * v);
    const Eigen::Vector2d d = projection_.pointAtArcLength(proj.s + Ld, proj.index) - q;
    const double c = std::cos(psi), s = std::sin(psi);
    const double yb = -s * d.x() + c * d.y();
    const double d2 = d.squaredNorm();
    const double kappa = d2 > 1e-12 ? 2.0 * yb / d2 : 0.0;
    const double deltaWanted = std::atan(0.5 * model_.wheelbase() * kappa);
    const double delta = std::clamp(deltaWanted, -limits_.steerMaxRad, limits_.steerMaxRad);

    const Reference ref = referenceAt(path_, in.t);
    const double axWanted =
        alongTrackAcceleration(ref.dp.head<2>(), ref.ddp.head<2>(), projection_.arcLengthAtTime(in.t), proj.s,
                               in.nu.x(), gains_.alongTrackGain, gains_.speedGain);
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
