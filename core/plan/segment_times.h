#pragma once

#include "common/error.h"

#include <Eigen/Core>

#include <span>
#include <vector>

namespace sp {

/// What a path segment is part of, for choosing its speed and for the checks.
enum class SegmentRole { Row, Turn };

/// T_i = |p_{i+1} - p_i| / v, with v = rowSpeed on Row segments and turnSpeed on Turn segments
/// (m/s). `roles.size()` must equal `knots.size() - 1`. Fails if a speed is not finite and
/// positive, or if two consecutive knots coincide (zero-length segment, named by index).
[[nodiscard]] Expected<std::vector<double>> segmentTimesFromSpeeds(std::span<const Eigen::Vector2d> knots,
                                                                   std::span<const SegmentRole> roles,
                                                                   double rowSpeedMps, double turnSpeedMps);

}  // namespace sp
