#pragma once

#include "common/error.h"
#include "geo/coordinates.h"
#include "link/mavlink_messages.h"
#include "mission/mission.h"
#include "plan/cubic_spline.h"

#include <vector>

namespace sp::mavlink {

/// How a planned path becomes MAVLink mission items (docs/robot-link.md, "Mission to items").
struct MissionItemsOptions {
    /// Largest distance the waypoint polyline may have from the spline, m.
    double chordToleranceM = 0.02;
    /// Most items (home included) the robot takes; 700 is ArduPilot's practical limit.
    int itemLimit = 700;
    /// A DO_CHANGE_SPEED is sent when a leg's speed differs from the last commanded one by more than
    /// this, m/s (the paper's speeds are 0.3 m/s in turns and 0.5 m/s on rows, so every entry to and
    /// exit from a turn changes speed).
    double speedStepMps = 0.05;
    /// Commanded speeds are never below this, m/s: the legs that start or end at rest would
    /// otherwise ask for almost 0, which a rover's speed controller treats as "stop".
    double minSpeedMps = 0.05;
};

/// Sample times of the spline and how close the polyline through them stays.
struct PathSampling {
    std::vector<double> times;   ///< s, from 0 to the spline's duration, increasing
    double toleranceM = 0.0;     ///< the tolerance the sampling was made for
    double maxDeviationM = 0.0;  ///< largest checked distance of the spline to its chords, m
};

/// Largest distance from the spline on [t0, t1] to the chord p(t0)p(t1), checked at points no
/// more than `stepM` of arc apart (so the true maximum is at most stepM / 2 above the result).
/// Returns early, with a value above `stopAboveM`, as soon as one point is further than that.
[[nodiscard]] double chordDeviation(const CubicSpline& spline, double t0, double t1, double stepM,
                                    double stopAboveM = 1e300);

/// An upper bound of the spline's speed, m/s, from its coefficients (|b| + 2|c|T + 3|d|T^2 per axis).
[[nodiscard]] double speedBound(const CubicSpline& spline);

/// The fewest samples, greedily: from each sample, the furthest next time whose chord keeps the
/// spline within the tolerance (exponential search, then bisection to 1 mm of arc). The check
/// runs on points toleranceM / 10 of arc apart against toleranceM * 0.95, which (distance to a
/// chord being 1-Lipschitz) bounds the true deviation by the tolerance. Greedy furthest steps are
/// the minimum number whenever every sub-arc of an admissible arc is admissible, which holds for
/// arcs that bend one way. An empty spline gives no samples.
///
/// `breaks` (s, increasing, inside (0, duration)) are times every sampling must contain: the
/// cusps where a reverse leg starts or ends, so that the robot changes direction on a waypoint.
/// Each piece between them is sampled on its own.
[[nodiscard]] PathSampling samplePath(const CubicSpline& spline, double toleranceM,
                                      const std::vector<double>& breaks = {});

/// The times where the direction of travel changes: the starts of the segments whose `reverse`
/// flag (per segment, PlannedPath::reverse; empty = all forward) differs from the previous one's.
[[nodiscard]] std::vector<double> directionChangeTimes(const CubicSpline& spline, const std::vector<bool>& reverse);

/// The items and what they are made of.
struct MissionItems {
    std::vector<MissionItemInt> items;  ///< seq 0 home, then waypoints and speed changes
    int waypoints = 0;                  ///< NAV_WAYPOINT items after home
    int speedChanges = 0;               ///< DO_CHANGE_SPEED items
    int directionChanges = 0;           ///< DO_SET_REVERSE items
    PathSampling sampling;
};

/// Items for `spline` (local frame `frame` of the plane CRS `epsg`):
/// - item 0: home, the spline's start, NAV_WAYPOINT in MAV_FRAME_GLOBAL_RELATIVE_ALT_INT at 0 m
///   (ArduPilot keeps item 0 for home);
/// - a NAV_WAYPOINT per sample of samplePath, same frame, lat/lon in degE7 (WGS-84 through PROJ),
///   altitude 0 m above home, hold 0 s, acceptance radius 0 (the robot's default);
/// - after a waypoint where the direction of travel changes (per `reverse`, one flag per spline
///   segment as PlannedPath::reverse; empty = all forward), a DO_SET_REVERSE (MAV_CMD 194,
///   MAV_FRAME_MISSION, param1 1 = reverse, 0 = forward, the other params 0): the cusps of a
///   K-turn are always waypoints (samplePath's breaks), and a path that starts backwards gets one
///   after its first waypoint. A path that ends backwards gets a DO_SET_REVERSE 0 after its last
///   waypoint, so the robot is left driving forwards;
/// - after a waypoint (and its DO_SET_REVERSE), a DO_CHANGE_SPEED (MAV_FRAME_MISSION, param1
///   SPEED_TYPE_GROUNDSPEED, param2 the next leg's mean speed, always positive: the direction is
///   DO_SET_REVERSE's, param3 -1 = throttle unchanged) for the first leg and whenever the speed
///   moves by more than options.speedStepMps.
/// All items: target ids 0 (filled in by the uploader), current 0, autocontinue 1, mission type 0.
/// Fails on invalid options, an empty spline, a CRS failure, or more items than
/// options.itemLimit; that error names the count, the tolerance and a tolerance that would fit.
[[nodiscard]] Expected<MissionItems> itemsFromSpline(const CubicSpline& spline, const LocalFrame& frame, int epsg,
                                                     const MissionItemsOptions& options = {},
                                                     const std::vector<bool>& reverse = {});

/// itemsFromSpline for the mission's path (with its reverse legs), frame and CRS.
[[nodiscard]] Expected<MissionItems> missionToItems(const Mission& mission, const MissionItemsOptions& options = {});

}  // namespace sp::mavlink
