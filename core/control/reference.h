#pragma once

#include "plan/cubic_spline.h"

#include <Eigen/Core>

#include <cstddef>
#include <span>
#include <vector>

namespace sp {

/// The reference pose p_ref = [X_ref, Y_ref, psi_ref] (m, m, rad; local frame) and its first two
/// time derivatives (m/s, rad/s; m/s^2, rad/s^2) at one instant (READING-NOTES §5). psi_ref is the
/// body heading the robot should have: along the spline's velocity when driving forwards, against
/// it on a reverse leg (docs/controllers.md, "Reverse legs").
struct Reference {
    Eigen::Vector3d p = Eigen::Vector3d::Zero();    ///< X_ref, Y_ref, psi_ref (wrapped to (-pi, pi])
    Eigen::Vector3d dp = Eigen::Vector3d::Zero();   ///< X_ref', Y_ref', psi_ref'
    Eigen::Vector3d ddp = Eigen::Vector3d::Zero();  ///< X_ref'', Y_ref'', psi_ref''
    double speed = 0.0;                             ///< |(X_ref', Y_ref')|, m/s
    /// The robot drives backwards here: psi_ref = atan2(y', x') + pi and signedSpeed < 0.
    bool reverse = false;
    /// Speed along the body heading psi_ref, m/s: +speed forwards, -speed on a reverse leg (the
    /// v_x the reference asks for).
    double signedSpeed = 0.0;
    /// d(signedSpeed)/dt, m/s^2: +-(v . a) / |v|; 0 at rest and outside the path's time span.
    double signedAccel = 0.0;
};

/// The reference at time t (s) from the time-parameterized spline, every segment driven forwards.
/// Outside [0, duration] (and for a NaN t) it waits at the nearer end point with dp = ddp = 0,
/// whatever the spline's end velocity. psi_ref = atan2(y', x'); psi_ref' = (x' y'' - y' x'') / |v|^2
/// and psi_ref'' its exact time derivative, both from the cubic's analytic derivatives. At rest
/// (|v| < 1e-9 m/s or below the spline's rounding level, i.e. both ends of a clamped path) psi_ref
/// is the limiting direction of travel (CubicSpline::sample) and psi_ref' = psi_ref'' = 0. An
/// empty spline gives all zeros.
[[nodiscard]] Reference referenceAt(const CubicSpline& spline, double t);

/// A leg of a path: a maximal run of consecutive segments driven in one direction. Legs meet at
/// cusps, where the spline is at rest and the direction changes.
struct PathLeg {
    std::size_t firstSegment = 0;  ///< index of its first spline segment
    std::size_t endSegment = 0;    ///< one past its last segment
    double t0 = 0.0;               ///< path time of its start, s
    double t1 = 0.0;               ///< path time of its end, s
    bool reverse = false;          ///< driven backwards
};

/// The reference of a path whose segments may be driven backwards (PlannedPath::reverse): the
/// spline stays a position-over-time curve, and on a reverse segment the body heads against its
/// velocity (docs/controllers.md, "Reverse legs"). Every controller and the simulator take their
/// reference from here. Copies keep a pointer to the spline, which must outlive them.
class PathReference {
public:
    /// `reverse`: per spline segment, true where it is driven backwards; empty (or shorter than the
    /// spline: the rest forwards) for a path driven forwards throughout.
    explicit PathReference(const CubicSpline& spline, const std::vector<bool>& reverse = {});

    [[nodiscard]] const CubicSpline& spline() const { return *spline_; }
    /// The legs in order, covering [0, duration]; one forward leg for a path without reverse
    /// segments (none for an empty spline).
    [[nodiscard]] std::span<const PathLeg> legs() const { return legs_; }
    [[nodiscard]] bool hasReverse() const { return legs_.size() > 1 || (!legs_.empty() && legs_[0].reverse); }
    /// True if spline segment i is driven backwards.
    [[nodiscard]] bool isReverse(std::size_t segment) const;
    /// Index of the leg holding path time t (clamped to [0, duration]; a cusp belongs to the leg
    /// that starts there, the path's end to the last leg). 0 for an empty spline. O(log legs).
    [[nodiscard]] std::size_t legAt(double t) const;

    /// referenceAt(spline, t), with the body heading turned by pi, signedSpeed negative and
    /// signedAccel mirrored where the segment at t is a reverse one. The heading rates are those of
    /// the spline (a constant pi does not change them). At a cusp (at rest) psi_ref is the limiting
    /// direction of the leg starting there, plus pi if it is a reverse leg: for a cusp whose two
    /// legs meet with opposite tangents (the spline's acceleration does not jump there), the body
    /// heading is continuous through it.
    [[nodiscard]] Reference at(double t) const;
    /// The same, with the spline segment found from `segmentHint` (the caller's, updated here)
    /// instead of a binary search whenever t lies in the hinted segment, as it does for the next
    /// update of a loop: the per-step cost then does not grow with the path. Bit for bit equal to
    /// at(t). Any hint value is valid.
    [[nodiscard]] Reference at(double t, std::size_t& segmentHint) const;

private:
    const CubicSpline* spline_;
    std::vector<bool> reverse_;  // per segment, size segmentCount() (all false without reverse)
    std::vector<PathLeg> legs_;
};

/// Angle wrapped to (-pi, pi], rad.
[[nodiscard]] double wrapAngle(double a);

}  // namespace sp
