#pragma once

#include "field/field_model.h"
#include "field/field_params.h"
#include "plan/path_planner.h"

#include <Eigen/Core>
#include <QString>

#include <memory>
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
        /// an anchor surveyed without an RTK fixed solution (warning; buildMission adds it: the
        /// anchor may lie decimetres off, more than a wheel's clearance beside its bed)
        AnchorNotFixed,
        /// a row or turn driven faster than the vehicle's maxRowSpeedMps / maxTurnSpeedMps (error)
        SpeedAboveLimit,
        /// a turn driven on average slower than a tenth of the row it leaves (warning): the
        /// timing makes the robot crawl through the headland (one time for every segment)
        TurnTooSlow,
    };
    Severity severity = Severity::Warning;
    Kind kind = Kind::RowDeviation;
    QString message;           ///< user-facing sentence with units, e.g. "Row 2 bulges 10.3 cm off its centre line at t = 7.4 s"
    double tS = 0.0;           ///< time on the path where it is worst, s
    Eigen::Vector2d position;  ///< local frame, m
    /// 0-based field row it concerns, for grouping a report by row: the row whose centre line
    /// bulges (RowDeviation), whose bed a wheel's longest stretch starts on (WheelOnBed), or the
    /// segment's row where it is worst, that is the row being driven or the row a turn leaves
    /// (RadiusBelowPhysical, RadiusBelowRm, OutsideHeadland). -1 only if none applies.
    int row = -1;
};

/// Per-row straightness.
struct RowDeviation {
    int row = 0;            ///< 0-based
    double maxM = 0.0;      ///< max |lateral distance| of the path from the row's straight line, m
    double tS = 0.0;        ///< where, s
};

/// A wheel track and its margins to the beds: either the path offset by +/- w/2 along its normal
/// (the paper's w_dl, w_dr), or the trace of one wheel, +/- L/2 ahead of or behind the centre with
/// the body along the path tangent.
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
    WheelTrackReport left, right;    ///< the path offset by +/- w/2 (the paper's lane margins w_dl, w_dr)
    WheelTrackReport frontLeft, frontRight, rearLeft, rearRight;  ///< the four wheels, at +/- L/2 and +/- w/2
    double minLaneMarginM = 0.0;     ///< min over left, right and the four wheels, m
    double wheelOnBedM = 0.0;        ///< sum of the four wheels' onBedM (wheel-metres over beds)
    bool headlandOk = true;          ///< footprint inside the field boundary on every turn
    double headlandWorstM = 0.0;     ///< smallest clearance of a footprint corner to the boundary on a turn (m, < 0 outside)
    double rowSpeedMaxMps = 0.0;     ///< fastest speed on any row segment, m/s (sampled, docs/field-and-checks.md)
    double turnSpeedMaxMps = 0.0;    ///< fastest speed in any turn, m/s
    /// Slowest turn's mean speed over the mean speed of the row it leaves (1 with no turns).
    double slowestTurnSpeedRatio = 1.0;
    std::vector<PathFinding> findings;

    [[nodiscard]] bool hasErrors() const;
};

/// Tolerances of the checks (docs/field-and-checks.md).
struct PathCheckOptions {
    /// A Row segment further than this from its row's straight centre line is reported (warning), m.
    double rowDeviationToleranceM = 0.02;
    /// Arc length left out of the radius check on either side of every instant where the path is
    /// at rest (its clamped ends, the cusps between forward and reverse legs, any stop), m. Leaving
    /// rest the curvature of a cubic diverges like 1/t (radius ~ sqrt(arc length)), a mathematical
    /// artefact the robot never drives.
    double restEndExclusionM = 0.01;
    /// Sampling, where the checks sample: at most this arc length between grid samples, m, ...
    double sampleSpacingM = 0.01;
    /// ... and at least this many samples per segment.
    int minSamplesPerSegment = 64;
};

struct PathCheckCacheData;

/// The measures of the pieces of the paths checked before, for checkPath. Keep one per document
/// (or per checking thread: it is not thread-safe) and pass it to every check of that field.
class PathCheckCache {
public:
    PathCheckCache();
    ~PathCheckCache();
    PathCheckCache(const PathCheckCache&) = delete;
    PathCheckCache& operator=(const PathCheckCache&) = delete;

    /// Pieces kept at most (a 300-row field has about 900; an entry holds its key, the piece's
    /// segments, about 10 kB for a turn); beyond it the cache forgets them all.
    static constexpr std::size_t kMaxPieces = 3000;

    [[nodiscard]] std::size_t size() const;
    /// Pieces measured since construction (misses), and those answered from the cache.
    [[nodiscard]] std::size_t misses() const;
    [[nodiscard]] std::size_t hits() const;
    void clear();

private:
    friend PathReport checkPath(const PlannedPath&, const FieldModel&, const VehicleFootprint&, const PathCheckOptions&,
                                PathCheckCache*);
    std::unique_ptr<PathCheckCacheData> d_;
};

/// Runs every check on a planned path over its field (docs/field-and-checks.md): row deviation
/// from the cubic's exact extrema; the minimum radius from the exact extrema of each segment's
/// curvature (roots of the derivative of kappa^2); lane margins and lengths over beds in closed form
/// on Row segments that run parallel to their bed (every Row segment of the straight-rows style),
/// by dense sampling refined with Brent's method on other Row segments; lengths over beds on the
/// rest of the path only near the beds (FieldModel::bedsNear), sampled only where a bound on the
/// wheel's speed cannot rule a bed out, with crossings of bed edges located by bisection to 1e-10 s
/// and the arc length of the offset curve integrated by Gauss-Legendre quadrature in between; the
/// headland clearance by branch and bound over the turns with certified bounds (first order and
/// capsule), sampled where those cannot exclude a new minimum and refined with Brent's method.
/// Values are exact to rounding, their times to about 1e-6 s. The work is linear in the path and,
/// through the field's spatial indexes, logarithmic in the field.
///
/// On segments driven backwards (PlannedPath::isReverse) the body heads against the spline's
/// velocity: a wheel or corner l_x ahead and l_y left of the centre is at p - l_x u - l_y n. The
/// radius check leaves out restEndExclusionM of arc around every instant at rest: the clamped
/// ends, the cusps where the direction of driving changes, any stop inside a segment.
///
/// Preconditions (broken ones throw std::invalid_argument, since they are programming errors, not
/// input errors): the path's roles and segmentRow have one entry per spline segment, its reverse
/// flags none or one per segment, and every segmentRow indexes field.rows(). Field and vehicle are
/// expected to be validated.
///
/// Values with nothing to measure are +infinity: minRadiusM on a straight path, the wheel margins
/// of a path without Row segments, headlandWorstM of a path without Turn segments.
///
/// The checks run piece by piece (a row, a turn, a leg of a K-turn) and their measures are merged
/// (docs/field-and-checks.md, "Checking by pieces"); `cache`, if given, keeps each piece's measures
/// by everything they depend on, exactly (its segments, the beds and boundary edges it can reach,
/// the vehicle and the options), so that a re-check after an edit measures only the pieces that
/// changed. The report is the same with or without it.
/// The speed checks alone (checkPath runs them): adds SpeedAboveLimit and TurnTooSlow findings
/// and sets report.rowSpeedMaxMps, turnSpeedMaxMps and slowestTurnSpeedRatio. A row or a turn is a
/// maximal run of consecutive segments with one role and one row; its speed is sampled at 17
/// points per segment, its mean speed is the length of its knots' polygon over its duration (the
/// speed its timing asks for: a spline that loops through a crawling turn still crawls).
void checkSpeeds(const PlannedPath& path, const VehicleFootprint& vehicle, PathReport& report);

[[nodiscard]] PathReport checkPath(const PlannedPath& path, const FieldModel& field, const VehicleFootprint& vehicle,
                                   const PathCheckOptions& options = {}, PathCheckCache* cache = nullptr);

}  // namespace sp
