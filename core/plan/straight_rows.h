#pragma once

#include "common/error.h"
#include "field/field_params.h"
#include "field/row.h"
#include "plan/path_planner.h"
#include "plan/plan_cache.h"

#include <vector>

namespace sp {

/// The straight-rows path (docs/uturn.md, "Straight-rows turn"): every row driven exactly along
/// its straight centre line, in the route `order` chooses (plan/route_planner.h: the rows as given
/// from start to end, serpentine, skip:K, or the quickest order whose turns all fit); between rows
/// a curvature-continuous U or omega turn (clothoid - arc - clothoid bends) in the headland, whose
/// tightest radius is r_m if the footprint then stays inside the field boundary and the wheels off
/// every bed (with the margins of `params`), otherwise the largest radius that does, but never below
/// params.radiusSafetyFactor x vehicle.physicalMinRadius(); where no forward turn fits and the
/// vehicle may reverse, a three- or five-point K-turn (plan/turn_planner.h), its reverse legs marked
/// in PlannedPath::reverse. `cache`, if given, carries the turn designs and the route search's
/// turn times from the plans before (of the same field) to this one and on to the next.
///
/// Timing: by speeds, rows at timing.rowSpeedMps and turns at timing.turnSpeedMps, with smooth
/// (C1 speed) changes of peak acceleration params.speedChangeAccelMps2; with a segment time T,
/// every row takes 2 T and every turn 4 T (the paper's segments), at rest at both ends.
/// It is one clamped, time-parameterised CubicSpline; roles Row / Turn, segmentRow as planPath.
///
/// Fails (naming the rows) on no rows, rows of zero length, invalid field, vehicle or timing,
/// a next row not roughly antiparallel, or when no allowed turn fits: then the sentence gives, for
/// each turn type, the headland depth it would need and the depth w_b available.
[[nodiscard]] Expected<PlannedPath> planStraightRows(const std::vector<Row>& rows, const FieldParams& field,
                                                     const Timing& timing, const VehicleFootprint& vehicle,
                                                     const StraightRowsParams& params = {},
                                                     const RowOrder& order = RowOrder{RowOrder::Kind::Survey, 1},
                                                     PlanCache* cache = nullptr);

}  // namespace sp
