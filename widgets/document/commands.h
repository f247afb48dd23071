#pragma once

// Every edit of a MissionDocument, as a thin facade of free functions (Subsurface's
// commands/command.h style): each pushes one QUndoCommand onto the document's undo stack; the
// document takes the new state at once and re-plans it off the GUI thread. Widgets call these and nothing else to change a mission.
//
// Each function checks its input first and returns an Error (nothing pushed) for an edit that can
// never be valid: an index out of range, a non-physical parameter, an unknown CRS. An edit that is
// valid but cannot be planned (Table III without solution, an odd number of anchors) is pushed,
// and the document shows the planning error until the next edit or an undo.

#include "common/error.h"
#include "field/field_params.h"
#include "geo/anchor.h"
#include "geo/coordinates.h"
#include "plan/path_planner.h"
#include "sim/tuning.h"

#include <QString>

namespace sp {
class MissionDocument;
}

namespace sp::commands {

/// Moves anchor `index` (0-based) to `position` (WGS-84, degrees; height in metres). Consecutive
/// moves of the same anchor with the same `gesture` merge into one undo step: the map passes a
/// new gesture number for every drag, so that one drag is one undo step and two drags are two.
Expected<void> moveAnchor(MissionDocument& doc, int index, const Geodetic& position, int gesture = 0);
/// Inserts `anchor` before `index` (0-based; -1 or the anchor count appends). An empty name gets
/// a fresh one ("a5").
Expected<void> addAnchor(MissionDocument& doc, int index, Anchor anchor);
Expected<void> deleteAnchor(MissionDocument& doc, int index);
/// Fails on an empty name or one another anchor already has.
Expected<void> renameAnchor(MissionDocument& doc, int index, const QString& name);
/// Table II parameters; validated (sp::validate) before anything changes.
Expected<void> setFieldParams(MissionDocument& doc, const FieldParams& params);
/// Table I footprint; validated (sp::validate) before anything changes.
Expected<void> setVehicleFootprint(MissionDocument& doc, const VehicleFootprint& vehicle);
/// Segment time (s) or row/turn speeds (m/s); each must be finite and positive.
Expected<void> setTiming(MissionDocument& doc, const Timing& timing);
/// The path style: the paper's global spline, or straight rows with feasible turns (docs/uturn.md).
Expected<void> setPathStyle(MissionDocument& doc, PathStyle style);
/// The order the rows are driven in (auto, serpentine, skip:K, as surveyed). Skip needs K >= 1.
Expected<void> setRowOrder(MissionDocument& doc, const RowOrder& order);
/// How the anchors pair into rows: by their geometry, or consecutive pairs in driving order.
Expected<void> setAnchorOrder(MissionDocument& doc, AnchorOrder order);
/// Changes the mission CRS to EPSG:`epsg`. The local origin moves with it (the old origin's
/// position in the new CRS, rounded to 1 m), so the field stays where it was on the map.
Expected<void> setCrs(MissionDocument& doc, int epsg);

/// The controller, its gains, the vehicle model and the disturbances the mission is simulated with
/// (validate(Tuning) first; an unchanged tuning pushes nothing). No re-plan. `what` names the change
/// for the undo stack ("C1" gives "Change C1"); consecutive changes with the same non-empty `what`
/// merge into one undo step, so that a slider's drag is one step.
Expected<void> setTuning(MissionDocument& doc, const Tuning& tuning, const QString& what = {});

/// A fresh anchor name not used in the document: "a<n>".
[[nodiscard]] QString freshAnchorName(const MissionDocument& doc);

}  // namespace sp::commands
