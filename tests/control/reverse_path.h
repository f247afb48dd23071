#pragma once

// A hand-made path with a reverse leg, as the planner's K-turns have (PlannedPath::reverse):
// forward 4 m along a left-hand arc, reverse 3 m along a right-hand arc (as seen in the direction
// of travel), forward again 4 m, at rest at both cusps. Each leg after the first leaves its cusp
// in the direction of the previous leg's braking (its end acceleration), so the spline's
// acceleration keeps its direction through the cusp and the body heading is continuous there.
// Used by tests/control and tests/sim.

#include "plan/cubic_spline.h"

#include <Eigen/Core>

#include <cmath>
#include <numbers>
#include <vector>

namespace sp::test {

struct ReversePath {
    CubicSpline spline;
    std::vector<bool> reverse;       ///< per segment
    std::vector<double> cuspTimes;   ///< path time of each cusp, s
};

namespace reverse_detail {

inline Eigen::Vector2d rotate(const Eigen::Vector2d& v, double a)
{
    return {std::cos(a) * v.x() - std::sin(a) * v.y(), std::sin(a) * v.x() + std::cos(a) * v.y()};
}

/// Points every `step` m along an arc of `lengthM` starting at `from` with unit tangent `dir`,
/// curving left (turn > 0) or right with radius `radiusM`; `from` itself not included.
inline std::vector<Eigen::Vector2d> arc(const Eigen::Vector2d& from, const Eigen::Vector2d& dir, double radiusM,
                                        double lengthM, double step, double turn)
{
    const Eigen::Vector2d normal = rotate(dir, turn * std::numbers::pi / 2.0);  // towards the centre
    const Eigen::Vector2d centre = from + radiusM * normal;
    std::vector<Eigen::Vector2d> out;
    const int n = static_cast<int>(std::round(lengthM / step));
    for (int i = 1; i <= n; ++i)
        out.push_back(centre + rotate(from - centre, turn * i * step / radiusM));
    return out;
}

/// Appends a leg from rest at `from`: a straight first piece of `leadM` along `dir` reached with
/// speed `speed` (its start acceleration along dir), then the clamped spline through `knots` to
/// rest. Segment times from the chord lengths at `speed`.
inline void appendLeg(std::vector<SplineSegment>& segs, const Eigen::Vector2d& from, const Eigen::Vector2d& dir,
                      double leadM, const std::vector<Eigen::Vector2d>& knots, double speed, bool first)
{
    std::vector<Eigen::Vector2d> pts;
    std::vector<double> times;
    Eigen::Vector2d v0 = Eigen::Vector2d::Zero();
    if (first) {
        pts.push_back(from);
    } else {
        // Hermite from (from, 0) to (P1, V1) with V1 along dir: c = (3 (P1 - from) / T - V1) / T is
        // along dir and positive when |V1| < 3 leadM / T.
        const Eigen::Vector2d p1 = from + leadM * dir;
        const double T = 2.0 * leadM / speed;
        const Eigen::Vector2d v1 = speed * dir;
        SplineSegment g;
        g.T = T;
        const Eigen::Vector2d c = (3.0 * (p1 - from) / T - v1) / T;
        const Eigen::Vector2d d = (2.0 * (from - p1) / T + v1) / (T * T);
        g.x << from.x(), 0.0, c.x(), d.x();
        g.y << from.y(), 0.0, c.y(), d.y();
        segs.push_back(g);
        pts.push_back(p1);
        v0 = v1;
    }
    for (const Eigen::Vector2d& k : knots) {
        times.push_back((k - pts.back()).norm() / speed);
        pts.push_back(k);
    }
    const CubicSpline leg = *CubicSpline::fitClamped(pts, times, v0, Eigen::Vector2d::Zero());
    segs.insert(segs.end(), leg.segments().begin(), leg.segments().end());
}

/// End position and end acceleration of the last segment.
inline void endOf(const std::vector<SplineSegment>& segs, Eigen::Vector2d& p, Eigen::Vector2d& a)
{
    const SplineSegment& g = segs.back();
    const double T = g.T;
    p = {g.x[0] + T * (g.x[1] + T * (g.x[2] + T * g.x[3])), g.y[0] + T * (g.y[1] + T * (g.y[2] + T * g.y[3]))};
    a = {2.0 * g.x[2] + 6.0 * T * g.x[3], 2.0 * g.y[2] + 6.0 * T * g.y[3]};
}

}  // namespace reverse_detail

/// The forward-reverse-forward path at `speed` (m/s), starting at `start` heading `heading0` (rad).
inline ReversePath reversePath(double speed = 0.3, const Eigen::Vector2d& start = Eigen::Vector2d::Zero(),
                               double heading0 = 0.0)
{
    using namespace reverse_detail;
    ReversePath out;
    std::vector<SplineSegment> segs;
    const Eigen::Vector2d dir0(std::cos(heading0), std::sin(heading0));
    // Forward 4 m along a left arc of radius 6 m.
    appendLeg(segs, start, dir0, 0.0, arc(start, dir0, 6.0, 4.0, 0.5, +1.0), speed, true);
    const std::size_t n1 = segs.size();
    Eigen::Vector2d c1, a1;
    endOf(segs, c1, a1);
    // Reverse 3 m: leave along the braking direction, then a right arc (seen along the travel) of
    // radius 4 m.
    const Eigen::Vector2d d2 = a1.normalized();
    const Eigen::Vector2d p2 = c1 + 0.5 * d2;
    appendLeg(segs, c1, d2, 0.5, arc(p2, d2, 4.0, 2.5, 0.5, -1.0), speed, false);
    const std::size_t n2 = segs.size();
    Eigen::Vector2d c2, a2;
    endOf(segs, c2, a2);
    // Forward again 4 m along a left arc of radius 6 m.
    const Eigen::Vector2d d3 = a2.normalized();
    const Eigen::Vector2d p3 = c2 + 0.5 * d3;
    appendLeg(segs, c2, d3, 0.5, arc(p3, d3, 6.0, 3.5, 0.5, +1.0), speed, false);
    out.spline = *CubicSpline::fromSegments(segs);
    out.reverse.assign(segs.size(), false);
    for (std::size_t i = n1; i < n2; ++i)
        out.reverse[i] = true;
    out.cuspTimes = {out.spline.knotTimes()[n1], out.spline.knotTimes()[n2]};
    return out;
}

}  // namespace sp::test
