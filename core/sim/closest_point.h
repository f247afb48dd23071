#pragma once

#include "plan/cubic_spline.h"

#include <Eigen/Core>

namespace sp {

/// The closest point of a path to a point, found by a local search on the spline.
struct ClosestPoint {
    double t = 0.0;                                   ///< path time of the closest point, s, in [0, duration]
    Eigen::Vector2d point = Eigen::Vector2d::Zero();  ///< the closest point, m (local frame)
    /// Signed distance to the path, m: |q - point|, positive when q lies to the left of the path's
    /// direction of travel at the closest point (at the path's ends, of the limiting direction).
    double crossTrack = 0.0;
    double heading = 0.0;                             ///< path heading at the closest point, rad
};

/// Projects points onto a time-parameterized spline (docs/simulator.md, "Cross-track error").
///
/// The closest point minimises |q - p(t)| over t. The search is local: it starts at the previous
/// answer (or at the given guess), walks downhill in steps that double until the derivative of
/// the squared distance changes sign, and then solves (p(t) - q) . p'(t) = 0 in that bracket by
/// safeguarded Newton iteration (bisection where Newton would leave it) to 1e-10 s, so the result
/// is exact to rounding. A search that reaches the path's start or end stops there. Being local,
/// it follows the branch of the path the point has been closest to, which is what tracking a
/// U-turn needs (a global search could jump across the bulb). Never allocates.
class ClosestPointSearch {
public:
    /// `spline` must outlive the projector. An empty spline projects everything to the origin.
    explicit ClosestPointSearch(const CubicSpline& spline);

    /// Closest point to q (m, local frame), warm-started from the previous call's t (0 at first).
    ClosestPoint project(const Eigen::Vector2d& q);
    /// Closest point to q, searching from tGuess (s, clamped to the path), and remembering it.
    ClosestPoint project(const Eigen::Vector2d& q, double tGuess);

    /// Forgets the warm start (the next project(q) starts at t = 0).
    void reset() { tPrev_ = 0.0; }

private:
    const CubicSpline& spline_;
    double tPrev_ = 0.0;
};

}  // namespace sp
