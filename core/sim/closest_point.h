#pragma once

#include "control/reference.h"
#include "plan/cubic_spline.h"

#include <Eigen/Core>

namespace sp {

/// The closest point of a path to a point, found by a local search on the spline.
struct ClosestPoint {
    double t = 0.0;                                   ///< path time of the closest point, s, in [0, duration]
    Eigen::Vector2d point = Eigen::Vector2d::Zero();  ///< the closest point, m (local frame)
    /// Signed distance to the path, m: |q - point|, positive when q lies to the left of the body
    /// heading the reference has at the closest point (at the path's ends, and at a cusp, of the
    /// limiting direction). Forwards that is the left of the path's direction of travel; on a
    /// reverse leg the body's left, the right of the direction of travel, so that the sign does not
    /// flip at a cusp. Where the closest point is a cusp (a leg's end inside the path), the leg is
    /// continued along its end tangent: the value is the signed lateral offset from that line.
    double crossTrack = 0.0;
    double heading = 0.0;                             ///< reference body heading at the closest point, rad
    std::size_t leg = 0;                              ///< the leg searched (PathReference::legs)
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
///
/// A path with reverse legs folds back on itself at each cusp; there the search stays on one leg
/// and treats its ends as path ends, so that it never jumps between the forward and the reverse
/// leg (docs/simulator.md, "Reverse legs").
class ClosestPointSearch {
public:
    /// `spline` must outlive the projector. An empty spline projects everything to the origin.
    explicit ClosestPointSearch(const CubicSpline& spline);
    /// The same for a path with legs; its spline must outlive the projector.
    explicit ClosestPointSearch(const PathReference& path);

    /// Closest point to q (m, local frame), warm-started from the previous call's t (0 at first),
    /// on the leg of that t.
    ClosestPoint project(const Eigen::Vector2d& q);
    /// Closest point to q, searching from tGuess (s, clamped to the path) on its leg, and
    /// remembering it.
    ClosestPoint project(const Eigen::Vector2d& q, double tGuess);
    /// Closest point to q on leg `leg` (clamped to the legs), warm-started from the previous
    /// answer clamped into that leg: the simulator passes the leg of the time-indexed reference,
    /// so after a cusp the search continues from the cusp on the new leg.
    ClosestPoint projectOnLeg(const Eigen::Vector2d& q, std::size_t leg);

    /// Forgets the warm start (the next project(q) starts at t = 0).
    void reset() { tPrev_ = 0.0; }

private:
    ClosestPoint search(const Eigen::Vector2d& q, double tGuess, std::size_t leg);

    PathReference path_;
    double tPrev_ = 0.0;
    std::size_t segHint_ = 0;  // spline segment of the last evaluation
};

}  // namespace sp
