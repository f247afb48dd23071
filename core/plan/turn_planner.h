#pragma once

#include "common/error.h"
#include "field/field_model.h"
#include "field/field_params.h"
#include "plan/path_planner.h"
#include "plan/turn_geometry.h"

#include <Eigen/Geometry>

#include <QString>

#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

namespace sp {

/// One leg of a headland turn: a curve driven in one direction (docs/uturn.md, "K-turns"). The
/// curve's heading is the direction of travel; on a reverse leg the body heads against it.
struct TurnLeg {
    PieceCurve curve;
    bool reverse = false;
};

/// How a turn sits in the field: the footprint against the field boundary, the wheels against the
/// beds (metres).
struct TurnFit {
    double boundaryMin = 0.0;  ///< smallest clearance of a footprint corner to the field boundary (< 0 outside)
    double depth = 0.0;        ///< furthest reach of the footprint beyond the row end, along the row
    int bedHit = -1;           ///< a bed (field index) a wheel comes within the bed margin of, or -1
};

/// A headland turn from the end of one row to the start of another.
struct TurnDesign {
    TurnType type = TurnType::U;
    double radiusM = 0.0;      ///< tightest radius of its bends
    bool turnsLeft = false;
    std::vector<TurnLeg> legs; ///< one leg for a U or omega; 3 or 5 for a K-turn (forward, reverse, ...)
    TurnFit fit;
    [[nodiscard]] double lengthM() const;
};

/// What a turn type would need to fit where it does not: the headland depth w_b beyond the row end
/// that would hold its footprint with the margin (metres), or why more depth would not help.
struct TurnShortfall {
    TurnType type = TurnType::U;
    int legs = 1;
    double headlandNeededM = 0.0;  ///< +infinity when no depth suffices (it crosses a bed)
    QString reason;                ///< set when depth is not the problem
};

/// Why no turn fits between two rows, for the planner's message and the report.
struct TurnFailure {
    int fromRow = 0, toRow = 0;
    double headlandM = 0.0;                 ///< w_b, m
    std::vector<TurnShortfall> shortfalls;  ///< one per turn type tried
    QString geometryError;                  ///< set when the rows cannot be joined at all (not antiparallel, ...)
    /// "a U-turn needs 3.95 m of headland, a three-point turn 3.32 m, ...".
    [[nodiscard]] QString describe() const;
};

struct TurnCacheData;
struct LocalDesign;

/// Turn designs remembered by their inputs (the two row ends, the beds and boundary edges near them,
/// in the turn's own frame, and the vehicle and turn parameters), so that a re-plan redesigns only
/// the turns whose neighbourhood changed, and congruent turns of a regular field are designed once.
/// Not thread-safe: one per planning thread. It grows with every distinct turn it sees; clear() it
/// when it is no longer the same field.
class TurnCache {
public:
    TurnCache();
    ~TurnCache();
    TurnCache(const TurnCache&) = delete;
    TurnCache& operator=(const TurnCache&) = delete;

    [[nodiscard]] std::size_t size() const;
    /// Designs computed since construction (cache misses), and lookups answered from the cache.
    [[nodiscard]] std::size_t misses() const;
    [[nodiscard]] std::size_t hits() const;
    void clear();

private:
    friend class TurnPlanner;
    std::unique_ptr<TurnCacheData> d_;
};

/// Designs the turns of the straight-rows style over one field (docs/uturn.md): for each pair of
/// row ends, the forward U or omega turn of the largest radius in [rMin, max(r_m, rMin)] that fits
/// the headland, where rMin = radiusSafetyFactor x the physical minimum radius; where none fits and
/// the vehicle may reverse, a three-point turn (K-turn) and then a five-point turn at rMin. "Fits":
/// every footprint corner keeps headlandMarginM from the field boundary, and no wheel comes within
/// bedMarginM of a bed except on the straight runs out of the row and into the next one (where the
/// robot straddles its bed as on the row).
class TurnPlanner {
public:
    /// `field`, `vehicle` and `params` must outlive the planner; `cache` may be null.
    TurnPlanner(const FieldModel& field, const VehicleFootprint& vehicle, const StraightRowsParams& params,
                const Timing& timing, TurnCache* cache);

    /// The turn from `from` (a row's end, heading along the row) to `to` (the next row's start,
    /// heading along it); rows are field indices, for messages. Fails with the shortfall of every
    /// turn type when nothing fits.
    [[nodiscard]] std::expected<TurnDesign, TurnFailure> design(const Pose2& from, const Pose2& to, int fromRow,
                                                                int toRow);
    /// estimatedDurationS() of the turn design() gives, or nullopt when nothing fits; cheaper than
    /// design() for the same answer (nothing is mapped back into the field's frame).
    [[nodiscard]] std::optional<double> duration(const Pose2& from, const Pose2& to);

    /// Time the design takes at the turn speed, resting at every cusp (s); the same speed law as the
    /// planner's, without the joins to the rows (for comparing turns).
    [[nodiscard]] double estimatedDurationS(const TurnDesign& design) const;

    [[nodiscard]] double minRadiusM() const { return rMin_; }
    /// The largest radius a turn is given, max(r_m, minRadiusM()), m.
    [[nodiscard]] double maxRadiusM() const { return rMax_; }
    [[nodiscard]] double safetyFactor() const { return params_.radiusSafetyFactor; }
    [[nodiscard]] double physicalMinRadiusM() const { return vehicle_.physicalMinRadius(); }
    /// The box (field frame) holding everything a turn between these two row ends can reach: the
    /// beds and boundary edges a design depends on.
    [[nodiscard]] Eigen::AlignedBox2d neighbourhood(const Pose2& from, const Pose2& to) const;
    /// A hash of everything besides the two row ends and their neighbourhood that a design
    /// depends on (vehicle, turn parameters, timing, w_b, r_m).
    [[nodiscard]] std::uint64_t fingerprint() const;
    [[nodiscard]] const FieldModel& field() const { return field_; }

    /// The field's headland depth w_b, m.
    [[nodiscard]] double headlandDepthM() const { return field_.params().wb; }

private:
    /// The design in the turn's own frame, from the cache or made and cached.
    const LocalDesign& lookUp(const Pose2& from, const Pose2& to);

    const FieldModel& field_;
    const VehicleFootprint& vehicle_;
    const StraightRowsParams& params_;
    Timing timing_;
    std::unique_ptr<TurnCache> owned_;  // when no cache was given
    TurnCache* cache_;
    double rMin_ = 0.0;
    double rMax_ = 0.0;
};

}  // namespace sp
