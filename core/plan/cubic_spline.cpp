#include "plan/cubic_spline.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <QCoreApplication>

namespace sp {

namespace {

QString num(double v)
{
    return QString::number(v, 'g', 6);
}

/// Rounding-level threshold: a quantity whose magnitude is below this multiple of the machine
/// epsilon times the size of the terms it was summed from is indistinguishable from zero.
constexpr double kRoundingFactor = 64.0 * std::numeric_limits<double>::epsilon();

}  // namespace

Expected<CubicSpline> CubicSpline::fitClamped(std::span<const Eigen::Vector2d> knots, std::span<const double> times,
                                              const Eigen::Vector2d& v0, const Eigen::Vector2d& vN)
{
    CubicSpline s;
    if (auto ok = s.refitClamped(knots, times, v0, vN); !ok)
        return std::unexpected(ok.error());
    return s;
}

Expected<void> CubicSpline::refitClamped(std::span<const Eigen::Vector2d> knots, std::span<const double> times,
                                         const Eigen::Vector2d& v0, const Eigen::Vector2d& vN)
{
    if (knots.size() < 2)
        return fail(Error::Kind::Invalid,
                    QCoreApplication::translate("sp::Planner", "A spline needs at least 2 knots, but %1 were given.")
                        .arg(knots.size()));
    if (times.size() != knots.size() - 1)
        return fail(Error::Kind::Invalid,
                    QCoreApplication::translate("sp::Planner",
                                                "A spline through %1 knots needs %2 segment times, but %3 were given.")
                        .arg(knots.size())
                        .arg(knots.size() - 1)
                        .arg(times.size()));
    for (std::size_t k = 0; k < knots.size(); ++k) {
        if (!knots[k].allFinite())
            return fail(
                Error::Kind::Invalid,
                QCoreApplication::translate("sp::Planner", "Knot %1 is not a finite position (x = %2 m, y = %3 m).")
                    .arg(k)
                    .arg(num(knots[k].x()), num(knots[k].y())),
                {}, -1, QCoreApplication::translate("sp::Planner", "knot %1").arg(k));
    }
    for (std::size_t i = 0; i < times.size(); ++i) {
        if (!std::isfinite(times[i]) || times[i] <= 0.0)
            return fail(Error::Kind::Invalid,
                        QCoreApplication::translate(
                            "sp::Planner", "Segment %1 has time T = %2 s; a segment time must be finite and positive.")
                            .arg(i)
                            .arg(num(times[i])),
                        {}, -1, QCoreApplication::translate("sp::Planner", "segment %1").arg(i));
    }
    if (!v0.allFinite())
        return fail(Error::Kind::Invalid,
                    QCoreApplication::translate("sp::Planner", "The start velocity (%1 m/s, %2 m/s) is not finite.")
                        .arg(num(v0.x()), num(v0.y())),
                    {}, -1, QCoreApplication::translate("sp::Planner", "knot 0"));
    if (!vN.allFinite())
        return fail(Error::Kind::Invalid,
                    QCoreApplication::translate("sp::Planner", "The end velocity (%1 m/s, %2 m/s) is not finite.")
                        .arg(num(vN.x()), num(vN.y())),
                    {}, -1, QCoreApplication::translate("sp::Planner", "knot %1").arg(knots.size() - 1));

    const std::size_t n = times.size();  // segments; knots p_0..p_n, velocities v_0..v_n
    // Two allocations and two passes for the whole fit. The segments double as the solver's
    // scratch space: the forward sweep leaves the Thomas d'_k in b and c'_k in c.x of segment
    // k + 1, and the backward sweep reads them and writes the final coefficients over them in
    // the same visit. At 10^6 knots the fit is memory-bound, so passes are what costs.
    // reserve + emplace rather than resize: resize would first write every element, one more
    // pass over ~80 bytes per segment.
    // The inputs are valid, so from here on the fit cannot fail: overwriting this spline is safe.
    // clear() keeps the capacity, so a refit of a spline of similar size allocates nothing.
    std::vector<SplineSegment>& seg = segments_;
    std::vector<double>& knotTimes = knotTimes_;
    seg.clear();
    knotTimes.clear();
    seg.reserve(n);
    knotTimes.reserve(n + 1);
    seg.emplace_back();  // segment 0 needs no scratch: v_0 is given
    knotTimes.push_back(0.0);

    // Forward sweep. eqs. (9)-(10), READING-NOTES §1: A v = c for the interior velocities
    // v_1..v_{n-1}; row k (unknown v_{k+1}) is
    //   T_{k+1} v_k + 2 (T_k + T_{k+1}) v_{k+1} + T_k v_{k+2}
    //     = 3 / (T_k T_{k+1}) [T_k^2 (p_{k+2} - p_{k+1}) + T_{k+1}^2 (p_{k+1} - p_k)],
    // with the known v_0 and v_n moved to the right-hand side. Thomas algorithm, x and y
    // together. No pivoting is needed: every row is strictly diagonally dominant
    // (2 (T_k + T_{k+1}) > T_k + T_{k+1}), so 0 <= c'_k < 1/2 and every pivot exceeds
    // 2 T_k + 1.5 T_{k+1} > 0; back substitution damps errors by c'_k < 1/2 (docs/spline.md).
    double cPrime = 0.0;
    Eigen::Vector2d dPrime = Eigen::Vector2d::Zero();
    for (std::size_t k = 0; k + 1 < n; ++k) {
        const double Tk = times[k];
        const double Tk1 = times[k + 1];
        knotTimes.push_back(knotTimes.back() + Tk);
        Eigen::Vector2d rhs =
            (3.0 / (Tk * Tk1)) * (Tk * Tk * (knots[k + 2] - knots[k + 1]) + Tk1 * Tk1 * (knots[k + 1] - knots[k]));
        double sub = Tk1;
        const double diag = 2.0 * (Tk + Tk1);
        double sup = Tk;
        if (k == 0) {
            rhs -= sub * v0;
            sub = 0.0;
        }
        if (k + 2 == n) {
            rhs -= sup * vN;
            sup = 0.0;
        }
        const double invPivot = 1.0 / (diag - sub * cPrime);
        cPrime = sup * invPivot;
        dPrime = (rhs - sub * dPrime) * invPivot;
        SplineSegment& scratch = seg.emplace_back();  // segment k + 1
        scratch.x[1] = dPrime.x();
        scratch.y[1] = dPrime.y();
        scratch.x[2] = cPrime;
    }
    knotTimes.push_back(knotTimes.back() + times[n - 1]);

    // Backward sweep: back substitution v_i = d'_{i-1} - c'_{i-1} v_{i+1} (c'_{n-2} = 0, so
    // v_{n-1} = d'_{n-2}), and with v_i and v_{i+1} known, eqs. (7)-(8) for segment i: with
    // a_i = p_i, b_i = v_i and Delta = p_{i+1} - p_i, matching position and velocity at tau = T_i
    // gives c_i = (3 Delta / T - 2 v_i - v_{i+1}) / T and d_i = (-2 Delta / T + v_i + v_{i+1}) / T^2.
    Eigen::Vector2d vNext = vN;
    for (std::size_t i = n; i-- > 0;) {
        SplineSegment& g = seg[i];
        const Eigen::Vector2d vi = i == 0 ? v0 : Eigen::Vector2d(Eigen::Vector2d(g.x[1], g.y[1]) - g.x[2] * vNext);
        const double T = times[i];
        const double invT = 1.0 / T;
        const Eigen::Vector2d slope = (knots[i + 1] - knots[i]) * invT;
        const Eigen::Vector2d c = (3.0 * slope - 2.0 * vi - vNext) * invT;
        const Eigen::Vector2d d = (-2.0 * slope + vi + vNext) * (invT * invT);
        g.T = T;
        g.x = Eigen::Vector4d(knots[i].x(), vi.x(), c.x(), d.x());
        g.y = Eigen::Vector4d(knots[i].y(), vi.y(), c.y(), d.y());
        vNext = vi;
    }
    return {};
}

Expected<CubicSpline> CubicSpline::fromSegments(std::vector<SplineSegment> segments)
{
    if (segments.empty())
        return fail(
            Error::Kind::Invalid,
            QCoreApplication::translate("sp::Planner", "A spline needs at least one segment, but none were given."));
    CubicSpline s;
    s.knotTimes_.resize(segments.size() + 1);
    s.knotTimes_[0] = 0.0;
    for (std::size_t i = 0; i < segments.size(); ++i) {
        const SplineSegment& g = segments[i];
        if (!std::isfinite(g.T) || g.T <= 0.0)
            return fail(Error::Kind::Invalid,
                        QCoreApplication::translate(
                            "sp::Planner", "Segment %1 has time T = %2 s; a segment time must be finite and positive.")
                            .arg(i)
                            .arg(num(g.T)),
                        {}, -1, QCoreApplication::translate("sp::Planner", "segment %1").arg(i));
        if (!g.x.allFinite() || !g.y.allFinite())
            return fail(
                Error::Kind::Invalid,
                QCoreApplication::translate("sp::Planner", "Segment %1 has a coefficient that is not a finite number.")
                    .arg(i),
                {}, -1, QCoreApplication::translate("sp::Planner", "segment %1").arg(i));
        s.knotTimes_[i + 1] = s.knotTimes_[i] + g.T;
    }
    s.segments_ = std::move(segments);
    return s;
}

double CubicSpline::localTime(std::size_t i, double t) const
{
    // knotTimes_[i + 1] - knotTimes_[i] differs from T_i by the rounding of the running sum
    // (~1e-16 of the duration). At the end of a segment use T_i itself, so that the end of the
    // path is evaluated exactly there: the end velocity of a short last segment would otherwise
    // pick up an error of |acceleration| times that rounding.
    if (t >= knotTimes_[i + 1])
        return segments_[i].T;
    return std::max(0.0, t - knotTimes_[i]);
}

std::size_t CubicSpline::segmentAt(double t) const
{
    if (segments_.size() <= 1)
        return 0;
    // Search the interior knot times only: t before knotTimes_[1] is segment 0, and the last
    // segment owns everything from its start on, including t == duration().
    const auto first = knotTimes_.begin() + 1;
    const auto last = knotTimes_.end() - 1;
    return static_cast<std::size_t>(std::upper_bound(first, last, t) - first);
}

Eigen::Vector2d CubicSpline::position(double t) const
{
    if (segments_.empty())
        return Eigen::Vector2d::Zero();
    const std::size_t i = segmentAt(t);
    const SplineSegment& g = segments_[i];
    const double tau = localTime(i, std::clamp(t, 0.0, duration()));
    return {g.x[0] + tau * (g.x[1] + tau * (g.x[2] + tau * g.x[3])),
            g.y[0] + tau * (g.y[1] + tau * (g.y[2] + tau * g.y[3]))};
}

SplineSample CubicSpline::sample(double t) const
{
    SplineSample s;
    s.position.setZero();
    s.velocity.setZero();
    s.acceleration.setZero();
    s.jerk.setZero();
    if (segments_.empty())
        return s;

    const std::size_t i = segmentAt(t);
    const SplineSegment& g = segments_[i];
    const double tc = std::clamp(t, 0.0, duration());
    const double tau = localTime(i, tc);
    const Eigen::Vector2d b(g.x[1], g.y[1]);
    const Eigen::Vector2d c(g.x[2], g.y[2]);
    const Eigen::Vector2d d(g.x[3], g.y[3]);

    s.position = Eigen::Vector2d(g.x[0], g.y[0]) + tau * (b + tau * (c + tau * d));
    s.velocity = b + tau * (2.0 * c + 3.0 * tau * d);
    s.acceleration = 2.0 * c + 6.0 * tau * d;
    s.jerk = 6.0 * d;
    s.speed = s.velocity.norm();

    // At rest (both ends of a clamped path) atan2(vy, vx) is undefined. Near the rest instant t0,
    // v(t0 + s) ~ f^(n)(t0) s^(n-1) / (n-1)! for the first non-zero derivative f^(n) (n = 2:
    // acceleration, n = 3: jerk), so the heading tends to that derivative's direction - reversed
    // for the acceleration when approached from the left (s < 0). The left limit is the one that
    // matters at the very end of the path; everywhere else the spline is heading into the future.
    const double speedScale = b.norm() + tau * (2.0 * c.norm() + 3.0 * tau * d.norm());
    const bool atRest = s.speed <= kRoundingFactor * speedScale;
    if (!atRest) {
        s.heading = std::atan2(s.velocity.y(), s.velocity.x());
        const double cross = s.velocity.x() * s.acceleration.y() - s.velocity.y() * s.acceleration.x();
        s.curvature = cross / (s.speed * s.speed * s.speed);  // signed, left turn positive
        return s;
    }
    s.speed = 0.0;
    s.curvature = 0.0;
    const bool fromLeft = i + 1 == segments_.size() && tc >= duration();
    const double accScale = 2.0 * c.norm() + 6.0 * tau * d.norm();
    Eigen::Vector2d direction = Eigen::Vector2d::Zero();
    if (s.acceleration.norm() > kRoundingFactor * accScale)
        direction = fromLeft ? Eigen::Vector2d(-s.acceleration) : s.acceleration;
    else
        direction = s.jerk;  // s^2 / 2 > 0 on either side
    s.heading = direction.isZero(0.0) ? 0.0 : std::atan2(direction.y(), direction.x());
    return s;
}

}  // namespace sp
