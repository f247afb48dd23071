#include "control/bsmc_controller.h"

#include <algorithm>
#include <cmath>

namespace sp {

namespace {

bool finiteInput(const ControlInput& in)
{
    return std::isfinite(in.t) && in.pose.allFinite() && in.nu.allFinite() && std::isfinite(in.deltaF) &&
           std::isfinite(in.deltaR);
}

ControlOutput holdSteering(const SteeringRateLimiter& rate)
{
    ControlOutput out;
    out.cmd.deltaF = rate.lastFront(0.0);
    out.cmd.deltaR = rate.lastRear(0.0);
    out.cmd.ax = 0.0;
    out.saturated = true;
    return out;
}

}  // namespace

BsmcTerms bsmcLaw(const Reference& ref, const Eigen::Vector3d& pose, const Eigen::Vector3d& nu,
                  const ControllerParams& gains, bool feedback)
{
    const double C1 = feedback ? gains.C1 : 0.0;
    const double k = feedback ? gains.k : 0.0;
    const double h = feedback ? gains.h : 0.0;
    const double rho = feedback ? gains.rhoBar : 0.0;

    const double psi = pose.z();
    const double c = std::cos(psi), s = std::sin(psi);
    const double vx = nu.x(), vy = nu.y(), r = nu.z();
    // R(psi) = [[c, -s, 0], [s, c, 0], [0, 0, 1]], applied by hand: Eigen's 3x3 products cost more
    // than the law itself.
    const auto R = [c, s](const Eigen::Vector3d& v) {
        return Eigen::Vector3d(c * v.x() - s * v.y(), s * v.x() + c * v.y(), v.z());
    };
    const auto Rt = [c, s](const Eigen::Vector3d& v) {
        return Eigen::Vector3d(c * v.x() + s * v.y(), -s * v.x() + c * v.y(), v.z());
    };

    BsmcTerms T;
    T.e1 = pose - ref.p;
    T.e1.z() = wrapAngle(T.e1.z());          // READING-NOTES §5
    T.e1dot = R(nu) - ref.dp;                // p' = R(psi) nu
    const Eigen::Vector3d e2 = T.e1dot + C1 * T.e1;  // eq. (21), alpha = C1 e1
    T.S = k * T.e1 + e2;                     // eq. (25)

    // R' nu and R f with f = [r v_y, -r v_x, 0]. Under the model of READING-NOTES §4 they cancel
    // exactly (p'' = R B u); they are kept to follow the law term by term.
    const Eigen::Vector3d dRnu(r * (-s * vx - c * vy), r * (c * vx - s * vy), 0.0);
    const Eigen::Vector3d f(r * vy, -r * vx, 0.0);
    Eigen::Vector3d satS = Eigen::Vector3d::Zero();
    if (rho > 0.0)
        satS = (T.S / gains.phi).cwiseMax(-1.0).cwiseMin(1.0);  // boundary layer instead of sign(S)

    // eq. (28) corrected (READING-NOTES §5): S' = -h S - rho_bar sat(S / Phi).
    const Eigen::Vector3d rhs = ref.ddp - dRnu - R(f) - (k + C1) * T.e1dot - h * T.S - rho * satS;
    T.bodyAccel = Rt(rhs);
    // On S = 0, e1' = -(k + C1) e1: the body velocity that realizes it, for the low-speed range.
    T.nuKinematic = Rt(ref.dp - (k + C1) * T.e1);
    return T;
}

BsmcController::BsmcController(const ControllerParams& params, const VehicleParams& model,
                               const ActuatorLimits& limits, const PathReference& path)
    : gains_(params)
    , inversion_(model, limits, params.lowSpeedStartMps, params.lowSpeedEndMps)
    , rate_(limits.steerRateMaxRadPerS, params.controlPeriodS)
    , path_(path)
{
}

void BsmcController::reset() { rate_.reset(); }

ControlOutput BsmcController::update(const ControlInput& in)
{
    if (!finiteInput(in))
        return holdSteering(rate_);
    const Reference ref = path_.at(in.t, segment_);
    const BsmcTerms T = bsmcLaw(ref, in.pose, in.nu, gains_);
    ForceInversion::Result inv =
        inversion_.invert(T.bodyAccel, in.nu, T.nuKinematic, rate_.lastFront(in.deltaF), rate_.lastRear(in.deltaR),
                          ref.reverse);
    const bool rateLimited = rate_.apply(inv.cmd, in.t, in.deltaF, in.deltaR);

    ControlOutput out;
    out.cmd = inv.cmd;
    out.e1 = T.e1;
    out.S = T.S;
    out.saturated = inv.saturated || rateLimited;
    return out;
}

FeedForwardController::FeedForwardController(const ControllerParams& params, const VehicleParams& model,
                                             const ActuatorLimits& limits, const PathReference& path)
    : gains_(params)
    , inversion_(model, limits, params.lowSpeedStartMps, params.lowSpeedEndMps)
    , rate_(limits.steerRateMaxRadPerS, params.controlPeriodS)
    , path_(path)
{
}

void FeedForwardController::reset() { rate_.reset(); }

ControlOutput FeedForwardController::update(const ControlInput& in)
{
    if (!finiteInput(in))
        return holdSteering(rate_);
    const Reference ref = path_.at(in.t, segment_);
    // The nominal state of the reference: body aligned with the velocity (psi_ref = atan2(y', x'),
    // or that + pi on a reverse leg, so v_y = 0), v_x = +-|p_ref'|, r = psi_ref'.
    const double c = std::cos(ref.p.z()), s = std::sin(ref.p.z());
    const Eigen::Vector3d nuRef(c * ref.dp.x() + s * ref.dp.y(), -s * ref.dp.x() + c * ref.dp.y(), ref.dp.z());
    const BsmcTerms T = bsmcLaw(ref, ref.p, nuRef, gains_, false);
    ForceInversion::Result inv =
        inversion_.invert(T.bodyAccel, nuRef, nuRef, rate_.lastFront(in.deltaF), rate_.lastRear(in.deltaR),
                          ref.reverse);
    const bool rateLimited = rate_.apply(inv.cmd, in.t, in.deltaF, in.deltaR);

    ControlOutput out;
    out.cmd = inv.cmd;
    out.e1 = in.pose - ref.p;
    out.e1.z() = wrapAngle(out.e1.z());
    out.saturated = inv.saturated || rateLimited;
    return out;
}

}  // namespace sp
