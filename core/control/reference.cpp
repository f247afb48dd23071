#include "control/reference.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace sp {

double wrapAngle(double a)
{
    constexpr double kPi = std::numbers::pi;
    if (a > -kPi && a <= kPi)  // the usual case, a difference of two wrapped angles or near it
        return a;
    if (!std::isfinite(a))
        return a;
    a = std::remainder(a, 2.0 * kPi);  // [-pi, pi]
    return a <= -kPi ? a + 2.0 * kPi : a;
}

Reference referenceAt(const CubicSpline& spline, double t)
{
    Reference ref;
    const SplineSample s = spline.sample(t);
    ref.p = {s.position.x(), s.position.y(), s.heading};
    ref.dp = {s.velocity.x(), s.velocity.y(), 0.0};
    ref.ddp = {s.acceleration.x(), s.acceleration.y(), 0.0};
    ref.speed = s.speed;
    // Outside the path's time span the reference waits at its end point: at rest, whatever the
    // spline's end velocity and acceleration (a clamped spline ends braking at a finite rate).
    if (!(t >= 0.0 && t <= spline.duration())) {
        ref.dp.setZero();
        ref.ddp.setZero();
        ref.speed = 0.0;
        return ref;
    }
    // READING-NOTES §5: at rest the heading is the limiting direction (from the spline) and the
    // heading rates are set to zero; the analytic limit of psi' at a clamped end is finite but
    // the robot cannot yaw without moving anyway.
    constexpr double kRestSpeed = 1e-9;  // m/s
    if (s.speed <= kRestSpeed) {
        ref.dp.setZero();  // a rounding-level velocity is rest
        ref.speed = 0.0;
        return ref;
    }

    const Eigen::Vector2d& v = s.velocity;
    const Eigen::Vector2d& a = s.acceleration;
    const Eigen::Vector2d& j = s.jerk;
    // psi = atan2(y', x'):  psi' = (x' y'' - y' x'') / |v|^2 = N / D,
    // psi'' = (N' D - N D') / D^2 with N' = x' y''' - y' x''' (the x'' y'' terms cancel), D' = 2 v.a.
    const double N = v.x() * a.y() - v.y() * a.x();
    const double D = v.squaredNorm();
    const double dN = v.x() * j.y() - v.y() * j.x();
    const double dD = 2.0 * v.dot(a);
    ref.dp.z() = N / D;
    ref.ddp.z() = (dN * D - N * dD) / (D * D);
    ref.signedSpeed = ref.speed;
    ref.signedAccel = v.dot(a) / std::sqrt(D);  // d|v|/dt
    return ref;
}

PathReference::PathReference(const CubicSpline& spline, const std::vector<bool>& reverse)
    : spline_(&spline)
    , reverse_(spline.segmentCount(), false)
{
    const std::size_t n = spline.segmentCount();
    for (std::size_t i = 0; i < n && i < reverse.size(); ++i)
        reverse_[i] = reverse[i];
    const std::vector<double>& knots = spline.knotTimes();
    for (std::size_t i = 0; i < n;) {
        std::size_t j = i + 1;
        while (j < n && reverse_[j] == reverse_[i])
            ++j;
        legs_.push_back({i, j, knots[i], knots[j], reverse_[i]});
        i = j;
    }
}

bool PathReference::isReverse(std::size_t segment) const
{
    return segment < reverse_.size() && reverse_[segment];
}

std::size_t PathReference::legAt(double t) const
{
    if (legs_.size() <= 1 || !(t >= legs_[1].t0))  // NaN too
        return 0;
    // The last leg whose start is <= t.
    const auto it = std::upper_bound(legs_.begin() + 1, legs_.end(), t,
                                     [](double x, const PathLeg& leg) { return x < leg.t0; });
    return static_cast<std::size_t>(it - legs_.begin()) - 1;
}

Reference PathReference::at(double t) const
{
    Reference ref = referenceAt(*spline_, t);
    if (legs_.empty() || !legs_[legAt(t)].reverse)
        return ref;
    // Reverse leg: the body heads against the velocity. psi = atan2(y', x') + pi has the same
    // derivatives; the speed along the body heading is -|v| and its rate -d|v|/dt.
    constexpr double kPi = std::numbers::pi;
    ref.reverse = true;
    ref.p.z() = wrapAngle(ref.p.z() + kPi);
    ref.signedSpeed = -ref.speed;
    ref.signedAccel = -ref.signedAccel;
    return ref;
}

}  // namespace sp
