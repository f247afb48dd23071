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

Reference PathReference::at(double t, std::size_t& segmentHint) const
{
    const CubicSpline& spline = *spline_;
    const std::size_t n = spline.segmentCount();
    if (n == 0 || !(t >= 0.0 && t <= spline.duration()))
        return at(t);  // empty, outside the path's time span, NaN
    const std::vector<double>& knots = spline.knotTimes();
    std::size_t i = segmentHint;
    // The segment CubicSpline::segmentAt picks: the last one whose start is <= t.
    if (!(i < n && (i == 0 || knots[i] <= t) && (i + 1 == n || t < knots[i + 1])))
        i = spline.segmentAt(t);
    segmentHint = i;
    const SplineSegment& g = spline.segments()[i];
    // As CubicSpline::sample and referenceAt, operation for operation.
    const double tau = t >= knots[i + 1] ? g.T : std::max(0.0, t - knots[i]);
    const Eigen::Vector2d b(g.x[1], g.y[1]);
    const Eigen::Vector2d c(g.x[2], g.y[2]);
    const Eigen::Vector2d d(g.x[3], g.y[3]);
    const Eigen::Vector2d v = b + tau * (2.0 * c + 3.0 * tau * d);
    const double speed = v.norm();
    const double speedScale = b.norm() + tau * (2.0 * c.norm() + 3.0 * tau * d.norm());
    // At rest, or near enough for the spline's own rounding test to matter, the exact path
    // decides (the limiting direction): far above both of its thresholds (1e-9 m/s and 64 eps of
    // the speed scale) the two paths agree.
    if (speed <= 1e-6 || speed <= 1e-12 * speedScale)
        return at(t);
    Reference ref;
    const Eigen::Vector2d p = Eigen::Vector2d(g.x[0], g.y[0]) + tau * (b + tau * (c + tau * d));
    const Eigen::Vector2d a = 2.0 * c + 6.0 * tau * d;
    const Eigen::Vector2d j = 6.0 * d;
    ref.p = {p.x(), p.y(), std::atan2(v.y(), v.x())};
    ref.dp = {v.x(), v.y(), 0.0};
    ref.ddp = {a.x(), a.y(), 0.0};
    ref.speed = speed;
    const double N = v.x() * a.y() - v.y() * a.x();
    const double D = v.squaredNorm();
    const double dN = v.x() * j.y() - v.y() * j.x();
    const double dD = 2.0 * v.dot(a);
    ref.dp.z() = N / D;
    ref.ddp.z() = (dN * D - N * dD) / (D * D);
    ref.signedSpeed = ref.speed;
    ref.signedAccel = v.dot(a) / std::sqrt(D);
    if (reverse_[i]) {
        ref.reverse = true;
        ref.p.z() = wrapAngle(ref.p.z() + std::numbers::pi);
        ref.signedSpeed = -ref.speed;
        ref.signedAccel = -ref.signedAccel;
    }
    return ref;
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
