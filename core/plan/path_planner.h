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

struct PlanCache;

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
    QString name;              ///< anchor name for anchors, otherwise empty
};

/// The paper-style label of the knot at `index` (0-based) of a path's points: "p1".."p9" for the
/// first turn, then continuing. Made when shown, not stored: a 300-row field has 35 000 knots.
[[nodiscard]] QString pointLabel(std::size_t index);

/// How segment times are chosen: one time for every segment (the paper: 40 s), or from speeds.
struct Timing {
    std::optional<double> segmentTimeS;  ///< if set, T_i = segmentTimeS for every segment
    double rowSpeedMps = 0.5;            ///< used when segmentTimeS is not set
    double turnSpeedMps = 0.3;           ///< used when segmentTimeS is not set

    friend bool operator==(const Timing&, const Timing&) = default;
};

/// How the planner lays the path out (docs/uturn.md).
enum class PathStyle {
    /// The paper's: one global clamped spline through the row ends, the row mid-points and the
    /// Table III U-turn points (rows bulge, the turn is tighter than r_m; READING-NOTES §1).
    PaperSpline,
    /// Every row exactly on its straight centre line; curvature-continuous U or omega turns in the
    /// headland with the largest radius in [1.15 x the physical minimum, r_m] that fits.
    StraightRows,
};

/// "paper-spline", "straight-rows".
[[nodiscard]] QString toString(PathStyle s);
/// The style named by `name` ("paper-spline" or "straight-rows", exact), or nullopt.
[[nodiscard]] std::optional<PathStyle> pathStyleFromString(const QString& name);
/// "paper-spline, straight-rows": the accepted names, for messages and help texts.
[[nodiscard]] QString pathStyleNames();

/// The straight-rows style's turn design (docs/uturn.md, "Straight-rows turn"). Metres.
struct StraightRowsParams {
    /// The tightest turn radius is never below this factor times the vehicle's physical minimum
    /// radius L / (2 tan delta_max): room for the controller to correct at full lock.
    double radiusSafetyFactor = 1.15;
    /// Length of each clothoid taking the curvature from 0 to 1/r (and back).
    double clothoidM = 1.0;
    /// Clearance the footprint keeps from the field boundary during a turn.
    double headlandMarginM = 0.10;
    /// Clearance the footprint keeps from every bed while it bends (the bed widened by this).
    double bedMarginM = 0.10;
    /// Peak tangential acceleration of a speed change when the timing is by speeds, m/s^2.
    double speedChangeAccelMps2 = 0.1;
    /// Largest arc length between the turn's spline knots.
    double turnKnotSpacingM = 0.1;
    /// Length of each clothoid of a K-turn's bends, m: shorter than clothoidM, since a K-turn's
    /// bends turn less and its legs start and end at rest (docs/uturn.md, "K-turns").
    double kTurnClothoidM = 0.2;

    friend bool operator==(const StraightRowsParams&, const StraightRowsParams&) = default;
};


/// Which order the rows are driven in (docs/row-order.md). Every row is driven once, the
/// direction alternating from row to row, so that each turn joins a row's end to the next row's
/// start at the same headland.
struct RowOrder {
    enum class Kind {
        Survey,      ///< the rows as given, each from its start to its end (anchors in driving order)
        Serpentine,  ///< across the field, each next row in turn (boustrophedon)
        Skip,        ///< skip:K, turning into row i + K + 1 and coming back later for the rows skipped
        Auto,        ///< the order of least total time whose every turn fits the headland
    };
    Kind kind = Kind::Auto;
    int skip = 1;  ///< K of Skip, >= 1

    friend bool operator==(const RowOrder&, const RowOrder&) = default;
};

/// "survey", "serpentine", "skip:K", "auto".
[[nodiscard]] QString toString(const RowOrder& o);
/// The order named by `name` (as toString; "skip" alone is skip:1), or nullopt.
[[nodiscard]] std::optional<RowOrder> rowOrderFromString(const QString& name);
/// "survey, serpentine, skip:K, auto": the accepted names, for messages and help texts.
[[nodiscard]] QString rowOrderNames();

/// Everything planPath needs besides rows, field and timing.
struct PlanOptions {
    PathStyle style = PathStyle::StraightRows;
    VehicleFootprint vehicle;       ///< StraightRows: footprint, steering limit and reversing for the turns
    StraightRowsParams straightRows;
    RowOrder rowOrder;              ///< Survey keeps the rows' order and directions as given

    friend bool operator==(const PlanOptions&, const PlanOptions&) = default;
};

/// The shape of a headland turn (docs/uturn.md).
enum class TurnType {
    U,      ///< straight - quarter bend - (across) - quarter bend - straight
    Omega,  ///< bulb: bend away - big bend - bend away, for rows closer than two radii
    KTurn,  ///< three-point turn: forward bend, reverse bend, forward bend (needs VehicleFootprint::canReverse)
};

/// "u", "omega", "k-turn".
[[nodiscard]] QString toString(TurnType t);

/// One planned headland turn of the straight-rows style.
struct TurnSummary {
    int fromRow = 0;               ///< 0-based row being left (index into the field's rows)
    int toRow = 1;                 ///< 0-based row entered
    TurnType type = TurnType::U;
    double radiusM = 0.0;          ///< tightest radius of its bends, m (r_m, or the largest that fits)
    bool turnsLeft = false;        ///< the next row lies left of the direction of travel
    double depthM = 0.0;           ///< furthest reach of the footprint beyond the row end along the row, m
    double boundaryClearanceM = 0.0;  ///< smallest clearance of the footprint to the field boundary, m
    double lengthM = 0.0;          ///< path length of the turn (all legs), m
    double durationS = 0.0;        ///< time the turn takes, s
};

/// One row of the route: which field row, and which way it is driven.
struct RouteStep {
    int row = 0;           ///< 0-based index into the field's rows
    bool forward = true;   ///< driven from Row::start to Row::end; false: from end to start
};

/// A planned path: knots with provenance, the role of each segment, segment times and the spline.
struct PlannedPath {
    std::vector<PathPoint> points;       ///< N+1 knots
    std::vector<SegmentRole> roles;      ///< N segment roles
    std::vector<int> segmentRow;         ///< N: the row a Row segment lies on, or the row a Turn leaves
    std::vector<double> segmentTimes;    ///< N, s
    /// N, or empty when every segment is driven forwards: true where the robot drives backwards
    /// (a K-turn's reverse leg), its body heading against the spline's velocity. The spline is at
    /// rest where the direction changes (a cusp), so the body heading is continuous there.
    std::vector<bool> reverse;
    CubicSpline spline;                  ///< clamped, v0 = vN = 0 (starts and ends at rest)
    QStringList warnings;                ///< planning remarks, e.g. surveyed spacing != w_f + w_p
    std::vector<TurnSummary> turns;      ///< StraightRows: one per turn; empty for PaperSpline
    std::vector<RouteStep> route;        ///< the rows in driving order (every row once)
    RowOrder order;                      ///< the order the route follows (Auto resolved to what it chose)

    /// True if segment i is driven backwards.
    [[nodiscard]] bool isReverse(std::size_t i) const { return i < reverse.size() && reverse[i]; }
};

/// Plans the paper's path through rows in driving order: for each row its start, its mid-point
/// and its end; between consecutive rows the Table III U-turn points p4, p5, p6 (READING-NOTES §2).
/// The spline starts and ends at rest. Fails (naming the rows) when Table III has no solution,
/// when there are no rows, or when the timing is invalid. Warns when a next row's start lies more
/// than 5 cm off the U-turn circle (surveyed row spacing differs from w_f + w_p).
[[nodiscard]] Expected<PlannedPath> planPath(const std::vector<Row>& rows, const FieldParams& field,
                                             const Timing& timing);

/// Plans in the style options.style: PaperSpline is exactly planPath(rows, field, timing);
/// StraightRows is planStraightRows (plan/straight_rows.h), which fails, naming the rows, the
/// radius and the headland depth, when no allowed turn fits the headland.
[[nodiscard]] Expected<PlannedPath> planPath(const std::vector<Row>& rows, const FieldParams& field,
                                             const Timing& timing, const PlanOptions& options,
                                             PlanCache* cache = nullptr);

/// Builds a PlannedPath from explicit knots (e.g. the paper's nine points of Tables IV/V) with
/// given roles and segment times, spline clamped with the given end velocities.
[[nodiscard]] Expected<PlannedPath> pathFromKnots(std::vector<PathPoint> points, std::vector<SegmentRole> roles,
                                                  std::vector<int> segmentRow, std::vector<double> segmentTimes,
                                                  const Eigen::Vector2d& v0 = Eigen::Vector2d::Zero(),
                                                  const Eigen::Vector2d& vN = Eigen::Vector2d::Zero());

}  // namespace sp
