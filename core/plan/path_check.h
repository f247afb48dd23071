#pragma once

#include "field/field_model.h"
#include "field/field_params.h"
#include "plan/path_planner.h"

#include <Eigen/Core>
#include <QString>

#include <vector>

namespace sp {

/// One problem the checks found, with where it is, for the report and for the map.
struct PathFinding {
    enum class Severity { Warning, Error };
    enum class Kind {
        RowDeviation,      ///< path leaves a row's straight centre line by more than the wheel clearance
        RadiusBelowPhysical,  ///< tighter than the vehicle can turn (error)
        RadiusBelowRm,     ///< tighter than the planning radius r_m (warning)
        WheelOnBed,        ///< a wheel track runs over a bed
        OutsideHeadland,   ///< the footprint leaves the field/headland during a turn
    };
    Severity severity = Severity::Warning;
    Kind kind = Kind::RowDeviation;
    QString message;           ///< user-facing sentence with units, e.g. "Row 2 bulges 10.3 cm off its centre line at t = 7.4 s"
    double tS = 0.0;           ///< time on the path where it is worst, s
    Eigen::Vector2d position;  ///< local frame, m
};

/// Per-row straightness.
struct RowDeviation {
    int row = 0;            ///< 0-based
    double maxM = 0.0;      ///< max |lateral distance| of the path from the row's straight line, m
    double tS = 0.0;        ///< where, s
};

/// A wheel track (the path offset by +/- w/2 along its normal) and its margins to the beds.
struct WheelTrackReport {
    double minMarginM = 0.0;   ///< min over the rows of |w_d| - (w_f/2 + tyre/2), m; < 0 means on the bed
    double minMarginTS = 0.0;  ///< where, s
    double onBedM = 0.0;       ///< length of this wheel track lying over any bed, m
};

/// The path-check report (issue 2, "Path checks").
struct PathReport {
    std::vector<RowDeviation> rows;
    double rowDeviationMaxM = 0.0;
    double minRadiusM = 0.0;         ///< min radius of curvature over the path, m (rest ends excluded, see docs)
    double minRadiusTS = 0.0;        ///< where, s
    double vehicleMinRadiusM = 0.0;  ///< physical minimum from the steering limit, m
    double rmM = 0.0;                ///< planning radius r_m, m
    WheelTrackReport left, right;
    double minLaneMarginM = 0.0;     ///< min(left.minMarginM, right.minMarginM)
    double wheelOnBedM = 0.0;        ///< left.onBedM + right.onBedM
    bool headlandOk = true;          ///< footprint inside the field boundary on every turn
    double headlandWorstM = 0.0;     ///< smallest clearance of a footprint corner to the boundary on a turn (m, < 0 outside)
    std::vector<PathFinding> findings;

    [[nodiscard]] bool hasErrors() const;
};

/// Runs every check on a planned path over its field, exactly up to root-finding tolerance
/// (1e-9 s): row deviation from the cubic's exact extrema, minimum radius by dense sampling
/// refined with Brent's method, wheel-track crossings of bed edges located by bisection.
[[nodiscard]] PathReport checkPath(const PlannedPath& path, const FieldModel& field, const VehicleFootprint& vehicle);

}  // namespace sp
