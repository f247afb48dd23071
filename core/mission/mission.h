#pragma once

#include "common/error.h"
#include "field/field_model.h"
#include "field/field_params.h"
#include "field/row_pairing.h"
#include "geo/anchor.h"
#include "geo/coordinates.h"
#include "plan/path_check.h"
#include "plan/path_planner.h"
#include "sim/tuning.h"

#include <QString>
#include <QStringList>

#include <optional>
#include <vector>

namespace sp {

struct PlanCache;

/// What a mission is planned with, besides its anchors (defaults: docs/mission-format.md). Unset optionals are resolved by
/// buildMission and are always set in Mission::settings.
struct MissionSettings {
    std::optional<int> epsg;          ///< plane CRS; default: defaultEpsgFor(anchors)
    std::optional<Projected> origin;  ///< local frame origin (CRS metres); default: anchors' centroid rounded to 1 m
    FieldParams field;                ///< Table II
    VehicleFootprint vehicle;         ///< Table I (footprint part)
    Timing timing;                    ///< segment times or speeds
    /// Straight rows with turns that fit the headland (the default for every imported field), or
    /// the paper's global spline (the embedded demo's, which reproduces the paper).
    PathStyle pathStyle = PathStyle::StraightRows;
    AnchorOrder anchorOrder = AnchorOrder::Geometry;  ///< how anchors pair into rows
    RowOrder rowOrder;                                ///< the route through the rows (Auto by default)

    friend bool operator==(const MissionSettings&, const MissionSettings&) = default;
};

/// A planned mission: anchors projected into the mission CRS, the field, the path and its checks.
struct Mission {
    AnchorSet anchors;                 ///< as imported (WGS-84)
    std::vector<Projected> projected;  ///< anchors in the mission CRS, same order
    MissionSettings settings;          ///< with epsg and origin resolved
    QString crsName;                   ///< e.g. "TWD97 / TM2 zone 121"
    /// Which anchors make which row (settings.anchorOrder): the field's rows in field order, the
    /// anchors' indices, and the lines "row 3: r3s -> r3e" for display (docs/row-pairing.md).
    RowPairing pairing;
    FieldModel field;
    PlannedPath path;
    PathReport report;
    /// The controller and simulation the mission is tuned with (not used by planning: buildMission
    /// leaves the default; a mission file's sections set it, docs/mission-format.md).
    Tuning tuning;

    [[nodiscard]] LocalFrame frame() const { return LocalFrame{*settings.origin}; }
    /// Import, planning and check warnings together, for display.
    [[nodiscard]] QStringList allWarnings() const;
};

/// The whole planning pipeline: project the anchors (PROJ), pair them into rows
/// (pairRows(..., settings.anchorOrder): consecutive pairs in driving order, or from their
/// geometry and names in any survey order), build the field model, plan the path in
/// settings.pathStyle (the paper's mid-points and Table III U-turn points, or straight rows with
/// curvature-continuous turns) through the rows in settings.rowOrder, fit the spline, run the
/// checks. Fails on invalid parameters, an unknown CRS, anchors that do not pair into rows (the
/// error names them), or a turn without solution; a path that fails its checks is not a failure
/// here (see Mission::report). `cache`, when given, keeps the turn designs, the route search's
/// turn times, the turn legs' layouts and the checks' measures of each piece between plans of the
/// same field, so that a re-plan after an edit designs, lays out and checks again only what
/// changed (core/plan/plan_cache.h; one cache per planning thread).
[[nodiscard]] Expected<Mission> buildMission(AnchorSet anchors, const MissionSettings& settings,
                                             PlanCache* cache = nullptr);

/// The settings a mission file of format version 1 was planned with where it does not say:
/// the paper's spline, anchors in driving order, rows driven as surveyed (what version 1 meant).
[[nodiscard]] MissionSettings legacyMissionSettings();

}  // namespace sp
