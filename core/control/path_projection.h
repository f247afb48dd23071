#pragma once

#include "control/reference.h"
#include "plan/cubic_spline.h"

#include <Eigen/Core>

#include <cstddef>
#include <span>
#include <vector>

namespace sp {

/// A dense polyline of a time-parameterized spline for closest-point queries (local frame, m),
/// used by the geometric controllers: the cross-track error is to the closest point of the path,
/// not to the time-indexed one. Built once (allocates); queries allocate nothing.
///
/// A path with reverse legs (PathReference::legs) folds back on itself at each cusp. Every query
/// stays on one leg, the leg of its hint, and treats that leg's ends as path ends (continued along
/// the leg's end tangents), so that a search near a cusp never jumps to the other leg.
class PathProjection {
public:
    /// Samples each spline segment uniformly in time, at most `spacingM` (m) apart along the path;
    /// one leg.
    explicit PathProjection(const CubicSpline& spline, double spacingM = 0.02);
    /// The same, with the legs of `path` (whose spline is sampled).
    explicit PathProjection(const PathReference& path, double spacingM = 0.02);

    struct Projection {
        std::size_t index = 0;  ///< polyline segment [index, index + 1] holding the closest point
        double t = 0.0;         ///< spline time of the closest point, s (clamped to the path)
        double s = 0.0;         ///< arc length of the closest point, m; continues past both ends
                                ///< along the end tangents (negative before the start)
        Eigen::Vector2d point = Eigen::Vector2d::Zero();    ///< closest point, m (on the end
                                                            ///< tangent lines past the ends)
        Eigen::Vector2d tangent = Eigen::Vector2d::UnitX(); ///< unit direction of travel there
        double lateral = 0.0;   ///< signed offset of the query point, m, left of the path positive
    };

    /// Closest point to q on the leg of polyline index `hint`, searched around the hint (0.3 m
    /// back, 0.6 m ahead, then further while the distance keeps falling at the edge of the
    /// window). Past the leg's ends the path is continued along the leg's end tangents.
    [[nodiscard]] Projection closest(const Eigen::Vector2d& q, std::size_t hint) const;
    /// Polyline index at spline time t (s), for a first hint: on the leg holding t (a cusp's time
    /// gives the first index of the leg starting there). O(log N).
    [[nodiscard]] std::size_t indexAtTime(double t) const;
    /// Arc length travelled by the reference up to time t (s), m. O(log N).
    [[nodiscard]] double arcLengthAtTime(double t) const;
    /// The point at arc length s (m) along the leg of polyline index `hint`, searched from `hint`;
    /// beyond the leg's end it continues along its end tangent, before its start along its start
    /// tangent (a look-ahead never crosses a cusp).
    [[nodiscard]] Eigen::Vector2d pointAtArcLength(double s, std::size_t hint) const;
    /// The leg (index into PathReference::legs()) of polyline segment `index`.
    [[nodiscard]] std::size_t legOfIndex(std::size_t index) const;

    [[nodiscard]] double length() const { return s_.empty() ? 0.0 : s_.back(); }
    [[nodiscard]] std::size_t size() const { return p_.size(); }

private:
    // A leg's polyline segments [first, last] and the unit tangents at its ends.
    struct Leg {
        std::size_t first = 0, last = 0;
        Eigen::Vector2d startTangent = Eigen::Vector2d::UnitX();
        Eigen::Vector2d endTangent = Eigen::Vector2d::UnitX();
    };
    void build(const CubicSpline& spline, std::span<const PathLeg> legs, double spacingM);
    [[nodiscard]] const Leg& legOf(std::size_t index) const { return legs_[legOfIndex(index)]; }

    std::vector<double> t_;
    std::vector<double> s_;
    std::vector<Eigen::Vector2d> p_;
    std::vector<Leg> legs_;  // at least one
};

/// The along-track speed loop of the geometric controllers, on the time-parameterized reference:
/// v_cmd = max(0, v_ref(t) + alongTrackGain (s_ref(t) - s)), a_x = a_ref + speedGain (v_cmd - v_x),
/// with a_ref = d|v_ref|/dt (m/s^2; 0 at rest). Not limited here.
[[nodiscard]] double alongTrackAcceleration(const Eigen::Vector2d& refVelocity, const Eigen::Vector2d& refAccel,
                                            double sRef, double s, double vx, double alongTrackGain, double speedGain);

}  // namespace sp
