#include "control/force_inversion.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace sp {

namespace {

// Standstill speed of the kinematic inversion, m/s. Its tan(delta) divides by the wanted forward
// speed, floored here so that it stays bounded; and below it (measured and wanted speed alike)
// steering cannot change anything, so the wheels fade to holding their angle instead of chasing
// the pose noise at rest.
constexpr double kStandstillMps = 0.02;

ForceRange forceRange(const TyreModel& tyre, double geometry, double deltaMax)
{
    // F is strictly decreasing in alpha and alpha = g - delta: the most positive force comes with the
    // most negative slip, i.e. with delta = +delta_max. Slip beyond 90 deg is not a slip angle.
    const double alphaLow = std::max(geometry - deltaMax, -TyreModel::kDefaultMaxSlipRad);
    const double alphaHigh = std::min(geometry + deltaMax, TyreModel::kDefaultMaxSlipRad);
    return {tyre.force(alphaHigh), tyre.force(alphaLow)};
}

}  // namespace

AxleForces limitAxleForces(const AxleForces& demand, const ForceRange& front, const ForceRange& rear, double lf,
                           double lr, bool& saturated)
{
    saturated = false;
    if (front.contains(demand.front) && rear.contains(demand.rear))
        return demand;
    saturated = true;
    if (front.contains(0.0) && rear.contains(0.0)) {
        // Largest common factor that brings both inside; the ranges contain 0, so s in [0, 1].
        double s = 1.0;
        const auto fit = [&s](double f, const ForceRange& r) {
            if (f > r.max)
                s = std::min(s, r.max / f);
            else if (f < r.min)
                s = std::min(s, r.min / f);
        };
        fit(demand.front, front);
        fit(demand.rear, rear);
        return {s * demand.front, s * demand.rear};
    }
    AxleForces f{std::clamp(demand.front, front.min, front.max), std::clamp(demand.rear, rear.min, rear.max)};
    const double wanted = lf * demand.front - lr * demand.rear;
    if (wanted * (lf * f.front - lr * f.rear) < 0.0) {
        // The yaw moment is largest with the front force at one end and the rear at the other.
        f = wanted > 0.0 ? AxleForces{front.max, rear.min} : AxleForces{front.min, rear.max};
    }
    return f;
}

ForceInversion::ForceInversion(const VehicleParams& model, const ActuatorLimits& limits, double lowSpeedStartMps,
                               double lowSpeedEndMps)
    : p_(model)
    , lim_(limits)
    , tyreF_(model.cAlphaF, model.mu, model.normalLoadFront())
    , tyreR_(model.cAlphaR, model.mu, model.normalLoadRear())
    , lowStart_(lowSpeedStartMps)
    , lowEnd_(lowSpeedEndMps)
{
}

double ForceInversion::dynamicWeight(double vx) const
{
    const double x = std::clamp((vx - lowStart_) / (lowEnd_ - lowStart_), 0.0, 1.0);
    return x * x * (3.0 - 2.0 * x);
}

ForceInversion::Result ForceInversion::invert(const Eigen::Vector3d& bodyAccel, const Eigen::Vector3d& nu,
                                              const Eigen::Vector3d& nuKinematic, double holdDeltaF,
                                              double holdDeltaR, bool reverse) const
{
    Result res;
    const double dMax = lim_.steerMaxRad;
    res.cmd.ax = std::clamp(bodyAccel.x(), -lim_.accelMaxMps2, lim_.accelMaxMps2);
    res.saturated = res.cmd.ax != bodyAccel.x();

    // B u = b with B = [[1, 0, 0], [0, 1/m, 1/m], [0, l_f/I_z, -l_r/I_z]] (READING-NOTES §5):
    // Fyf + Fyr = m a_y and l_f Fyf - l_r Fyr = I_z r'.
    const double L = p_.wheelbase();
    const AxleForces demand{(p_.massKg * bodyAccel.y() * p_.lr + p_.izKgM2 * bodyAccel.z()) / L,
                            (p_.massKg * bodyAccel.y() * p_.lf - p_.izKgM2 * bodyAccel.z()) / L};
    res.forces = demand;

    const double w = dynamicWeight(nu.x());
    double dF = 0.0, dR = 0.0;
    if (w > 0.0) {
        const double gF = slipGeometryFront(nu, p_.lf);  // eqs. (18)-(19): alpha = g - delta
        const double gR = slipGeometryRear(nu, p_.lr);
        bool sat = false;
        res.forces = limitAxleForces(demand, forceRange(tyreF_, gF, dMax), forceRange(tyreR_, gR, dMax), p_.lf, p_.lr,
                                     sat);
        res.saturated = res.saturated || sat;
        const double aF = tyreF_.slipForForce(res.forces.front).alpha;
        const double aR = tyreR_.slipForForce(res.forces.rear).alpha;
        // The forces lie in the achievable ranges, so only rounding can push delta past the limit.
        dF = std::clamp(gF - aF, -dMax, dMax);
        dR = std::clamp(gR - aR, -dMax, dMax);
    }
    if (w < 1.0) {
        // No-slip inversion: v_y + l_f r = v_x tan(delta_f), v_y - l_r r = v_x tan(delta_r), for the
        // wanted velocity, with v_x floored at the standstill speed in the leg's direction of
        // travel so that the ratio stays bounded at rest (and keeps the sign the robot is about to
        // move with). The relations hold for either sign of v_x: on a reverse leg
        // (docs/controllers.md, "Reverse legs") the same formulas steer with v_x <= -standstill.
        // Both tangents are scaled together into the limit, which keeps the position of the
        // instantaneous centre's direction and the sign of the yaw rate.
        const double dir = reverse ? -1.0 : 1.0;
        const double vx = dir * std::max(dir * nuKinematic.x(), kStandstillMps);
        double tF = (nuKinematic.y() + p_.lf * nuKinematic.z()) / vx;
        double tR = (nuKinematic.y() - p_.lr * nuKinematic.z()) / vx;
        const double tMax = std::tan(dMax);
        const double biggest = std::max(std::abs(tF), std::abs(tR));
        if (biggest > tMax) {
            tF *= tMax / biggest;
            tR *= tMax / biggest;
            res.saturated = true;
        }
        const double moving =
            std::clamp(std::max(std::abs(nu.x()), std::abs(nuKinematic.x())) / kStandstillMps, 0.0, 1.0);
        const double kinF = moving * std::atan(tF) + (1.0 - moving) * holdDeltaF;
        const double kinR = moving * std::atan(tR) + (1.0 - moving) * holdDeltaR;
        dF = w * dF + (1.0 - w) * std::clamp(kinF, -dMax, dMax);
        dR = w * dR + (1.0 - w) * std::clamp(kinR, -dMax, dMax);
    }
    res.cmd.deltaF = dF;
    res.cmd.deltaR = dR;
    return res;
}

SteeringRateLimiter::SteeringRateLimiter(double rateMaxRadPerS, double nominalPeriodS)
    : rateMax_(rateMaxRadPerS)
    , period_(nominalPeriodS)
{
}

bool SteeringRateLimiter::apply(ActuatorCommand& cmd, double t, double currentDeltaF, double currentDeltaR)
{
    double dt = period_;
    if (!valid_) {
        lastF_ = currentDeltaF;
        lastR_ = currentDeltaR;
    } else if (t - lastT_ > 0.0 && t - lastT_ <= 1.0) {
        dt = t - lastT_;
    }
    const double maxStep = rateMax_ * dt;
    const double f = std::clamp(cmd.deltaF, lastF_ - maxStep, lastF_ + maxStep);
    const double r = std::clamp(cmd.deltaR, lastR_ - maxStep, lastR_ + maxStep);
    const bool changed = f != cmd.deltaF || r != cmd.deltaR;
    cmd.deltaF = lastF_ = f;
    cmd.deltaR = lastR_ = r;
    lastT_ = t;
    valid_ = true;
    return changed;
}

}  // namespace sp
