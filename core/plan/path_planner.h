#pragma once

#include "common/error.h"
#include "field/field_params.h"
#include "field/row.h"
#include "plan/cubic_spline.h"
#include "plan/segment_times.h"

#include <Eigen/Core>
#include <QString>
#include <QStringList>

#include <optional>
#include <vector>

namespace sp {

/// Where a path knot came from.
enum class PointOrigin {
    Anchor,       ///< a surveyed row end point (p1, p3, p7, p9)
    RowMidpoint,  ///< the mid-point the planner adds on a row (p2, p8)
    UTurn,        ///< a Table III U-turn point (p4, p5, p6)
};

/// "anchor", "row-midpoint", "uturn".
[[nodiscard]] QString toString(PointOrigin o);

/// A knot of the planned path, local frame.
struct PathPoint {
    Eigen::Vector2d position;  ///< m
    PointOrigin origin = PointOrigin::Anchor;
    int row = 0;               ///< row (0-based) it belongs to; for U-turn points the row being left
    QString label;             ///< paper-style label: "p1".."p9" for the first turn, then continuing
    QString name;              ///< anchor name for anchors, otherwise empty
};

/// How segment times are chosen: one time for every segment (the paper: 40 s), or from speeds.
struct Timing {
    std::optional<double> segmentTimeS;  ///< if set, T_i = segmentTimeS for every segment
    double rowSpeedMps = 0.5;            ///< used when segmentTimeS is not set
    double turnSpeedMps = 0.3;           ///< used when segmentTimeS is not set

    friend bool operator==(const Timing&, const Timing&) = default;
};

/// A planned path: knots with provenance, the role of each segment, segment times and the spline.
struct PlannedPath {
    std::vector<PathPoint> points;       ///< N+1 knots
    std::vector<SegmentRole> roles;      ///< N segment roles
    std::vector<int> segmentRow;         ///< N: the row a Row segment lies on, or the row a Turn leaves
    std::vector<double> segmentTimes;    ///< N, s
    CubicSpline spline;                  ///< clamped, v0 = vN = 0 (starts and ends at rest)
    QStringList warnings;                ///< planning remarks, e.g. surveyed spacing != w_f + w_p
};

/// Plans the paper's path through rows in driving order: for each row its start, its mid-point
/// and its end; between consecutive rows the Table III U-turn points p4, p5, p6 (READING-NOTES §2).
/// The spline starts and ends at rest. Fails (naming the rows) when Table III has no solution,
/// when there are no rows, or when the timing is invalid. Warns when a next row's start lies more
/// than 5 cm off the U-turn circle (surveyed row spacing differs from w_f + w_p).
[[nodiscard]] Expected<PlannedPath> planPath(const std::vector<Row>& rows, const FieldParams& field,
                                             const Timing& timing);

/// Builds a PlannedPath from explicit knots (e.g. the paper's nine points of Tables IV/V) with
/// given roles and segment times, spline clamped with the given end velocities.
[[nodiscard]] Expected<PlannedPath> pathFromKnots(std::vector<PathPoint> points, std::vector<SegmentRole> roles,
                                                  std::vector<int> segmentRow, std::vector<double> segmentTimes,
                                                  const Eigen::Vector2d& v0 = Eigen::Vector2d::Zero(),
                                                  const Eigen::Vector2d& vN = Eigen::Vector2d::Zero());

}  // namespace sp
