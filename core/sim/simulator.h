#pragma once

#include "common/error.h"
#include "control/controller.h"
#include "field/field_model.h"
#include "field/field_params.h"
#include "plan/path_planner.h"
#include "sim/sim_config.h"
#include "sim/sim_result.h"

#include <functional>
#include <span>

namespace sp {

/// Runs one closed-loop simulation of the robot tracking `path` (docs/simulator.md, "Loop").
///
/// The plant is VehicleModel with plantParams(config) (the mismatch applied), stepped by RK4 at
/// config.plantRateHz; the controller (makeController(kind, params, config.vehicle, ...), i.e. the
/// nominal model) runs every params.controlPeriodS, which must be a whole number of plant steps.
/// The robot starts at rest at the path's start, heading along the path's start direction,
/// config.initialOffsetM to its left, and the run lasts the path's duration plus
/// config.settleTimeS. At each controller update the sensors are read, the estimator advanced
/// (the controller never sees the true state unless config.estimator.kind is Exact), the
/// controller updated, and a SimSample recorded; the command is then held for the plant steps up
/// to the next update. The slope force acts throughout. All random streams come from
/// config.seed: the same inputs give the same result bit for bit.
///
/// Every buffer is allocated before the loop; the loop itself allocates nothing. After it the
/// series is annotated (cross-track error, lane margins, ...) from the path and the field.
///
/// `field` gives the beds and the boundary for the lane margins; `footprint` the wheel and body
/// geometry, which must agree with config.vehicle and config.limits (SimConfig::applyFootprint).
///
/// Fails (Error::Kind::Invalid, naming the field) on an invalid config, controller parameters or
/// footprint, a footprint that disagrees with config.vehicle (track, body length, wheelbase or
/// steering limit), a control period that is not a whole number of plant steps, a GNSS latency
/// plus fix period longer than the estimator's buffer holds at the control period, a path without
/// segments, or a path whose roles or segment rows do not match its spline and the field's rows.
/// A run in which the robot strays is a result, not an error.
///
/// `stop`, if given, is asked every few dozen controller updates whether the run is still wanted
/// (the desktop app drops a run that a newer gain change superseded); once it says true the run
/// ends there and fails (Error::Kind::Invalid, saying at what time it was stopped).
[[nodiscard]] Expected<SimResult> simulate(const PlannedPath& path, const FieldModel& field,
                                           const VehicleFootprint& footprint, const SimConfig& config,
                                           ControllerKind kind, const ControllerParams& params,
                                           const std::function<bool()>& stop = {});

/// Fills the derived columns of a series (crossTrack, closestT, alongTrack, headingError, bed,
/// laneLeft, laneRight) from ref and pose, as simulate() does; for tests and for series that come
/// from elsewhere. The wheels sit lfM (m) ahead of and footprint.wheelbase - lfM behind the
/// centre of gravity (the pose), footprint.track / 2 to either side. The closest-point search runs
/// through the samples in order, warm-started from the previous one. The path's roles and segment
/// rows must match its spline and index the field's beds; samples whose closest segment does not
/// are given bed = -1.
void annotateSeries(std::span<SimSample> samples, const PlannedPath& path, const FieldModel& field,
                    const VehicleFootprint& footprint, double lfM);

}  // namespace sp
