#pragma once

#include "common/error.h"

#include <Eigen/Core>

#include <span>
#include <vector>

namespace sp {

/// One cubic segment of a time-parameterized spline, eq. (7)-(8):
/// p(tau) = a + b tau + c tau^2 + d tau^3 for tau in [0, T], separately for x and y.
/// Coefficients are stored as (a, b, c, d); units m, m/s, m/s^2, m/s^3.
struct SplineSegment {
    double T = 0.0;          ///< segment duration, s
    Eigen::Vector4d x;       ///< a, b, c, d of x(tau)
    Eigen::Vector4d y;       ///< a, b, c, d of y(tau)
};

/// Everything about the spline at one time instant (local frame, SI units).
struct SplineSample {
    Eigen::Vector2d position;      ///< m
    Eigen::Vector2d velocity;      ///< m/s
    Eigen::Vector2d acceleration;  ///< m/s^2
    Eigen::Vector2d jerk;          ///< m/s^3
    double heading = 0.0;          ///< rad, atan2(vy, vx), counter-clockwise from +x; at rest the limiting direction
    double curvature = 0.0;        ///< 1/m, signed (left turn positive); 0 where the speed is 0
    double speed = 0.0;            ///< m/s
};

/// The clamped, time-parameterized cubic spline of eqs. (7)-(10) (READING-NOTES §1): x(t) and
/// y(t) through N+1 knots p_0..p_N with segment times T_0..T_{N-1}, C2 at the interior knots,
/// with given velocities at both ends.
class CubicSpline {
public:
    CubicSpline() = default;

    /// Fits the clamped spline. Solves the tridiagonal system of eqs. (9)-(10) for the interior
    /// knot velocities in O(N) (Thomas algorithm), then eqs. (7)-(8) for c_i and d_i.
    /// Needs at least 2 knots, `times.size() == knots.size() - 1`, every T_i finite and > 0, and
    /// finite knots. Errors name the offending knot or segment (0-based index in the message as
    /// "segment 3" / "knot 4").
    static Expected<CubicSpline> fitClamped(std::span<const Eigen::Vector2d> knots, std::span<const double> times,
                                            const Eigen::Vector2d& v0, const Eigen::Vector2d& vN);

    /// As fitClamped, but into this spline, reusing its storage: re-planning after an edit, or
    /// fitting many splines of similar size, then allocates nothing. All inputs are checked before
    /// anything changes; on error the spline is left as it was.
    [[nodiscard]] Expected<void> refitClamped(std::span<const Eigen::Vector2d> knots, std::span<const double> times,
                                              const Eigen::Vector2d& v0, const Eigen::Vector2d& vN);

    /// Builds a spline directly from segments (e.g. read back from a mission file). Fails if there
    /// are no segments, or if any T is not finite and positive or any coefficient is not finite
    /// (naming the segment). Continuity between the segments is the caller's business.
    static Expected<CubicSpline> fromSegments(std::vector<SplineSegment> segments);

    [[nodiscard]] const std::vector<SplineSegment>& segments() const { return segments_; }
    [[nodiscard]] std::size_t segmentCount() const { return segments_.size(); }
    /// Start time of each segment and the end time, size segmentCount() + 1; knotTimes()[0] == 0.
    [[nodiscard]] const std::vector<double>& knotTimes() const { return knotTimes_; }
    /// Total duration, s.
    [[nodiscard]] double duration() const { return knotTimes_.empty() ? 0.0 : knotTimes_.back(); }

    /// Index of the segment containing time t (s), with t clamped to [0, duration()]; the last
    /// segment owns t == duration(). O(log N).
    [[nodiscard]] std::size_t segmentAt(double t) const;

    /// Position at time t (s; clamped to [0, duration()]), m. The origin for an empty spline.
    [[nodiscard]] Eigen::Vector2d position(double t) const;
    /// Position, velocity, acceleration, jerk, heading and curvature at time t (clamped).
    /// At rest (speed at rounding level) the heading is the limiting direction of travel: that of
    /// the acceleration, or of the jerk where the acceleration is zero too; at t = duration() it
    /// is the limit from before the end (minus the acceleration: braking), elsewhere from after
    /// t. The curvature is 0 there. A default-constructed (empty) spline samples as all zeros.
    /// See docs/spline.md.
    [[nodiscard]] SplineSample sample(double t) const;

private:
    /// Time since the start of segment i at global time t (already clamped), in [0, T_i].
    [[nodiscard]] double localTime(std::size_t i, double t) const;

    std::vector<SplineSegment> segments_;
    std::vector<double> knotTimes_;
};

}  // namespace sp
