#pragma once

#include "common/error.h"
#include "field/field_params.h"
#include "field/row.h"
#include "plan/path_planner.h"

#include <vector>

namespace sp {

/// The straight-rows path (docs/uturn.md, "Straight-rows turn"): every row driven exactly along
/// its straight centre line from its surveyed start to its surveyed end; between rows a
/// curvature-continuous U or omega turn (clothoid - arc - clothoid bends) in the headland, whose
/// tightest radius is r_m if the footprint then stays inside the field boundary and off every bed
/// (with the margins of `params`), otherwise the largest radius that does, but never below
/// params.radiusSafetyFactor x vehicle.physicalMinRadius().
///
/// Timing: by speeds, rows at timing.rowSpeedMps and turns at timing.turnSpeedMps, with smooth
/// (C1 speed) changes of peak acceleration params.speedChangeAccelMps2; with a segment time T,
/// every row takes 2 T and every turn 4 T (the paper's segments), at rest at both ends.
/// It is one clamped, time-parameterised CubicSpline; roles Row / Turn, segmentRow as planPath.
///
/// Fails (naming the rows) on no rows, rows of zero length, invalid field, vehicle or timing,
/// a next row not roughly antiparallel, or when no allowed radius fits: then the sentence gives
/// the smallest allowed radius, the headland depth it needs and the depth w_b available.
[[nodiscard]] Expected<PlannedPath> planStraightRows(const std::vector<Row>& rows, const FieldParams& field,
                                                     const Timing& timing, const VehicleFootprint& vehicle,
                                                     const StraightRowsParams& params = {});

}  // namespace sp
