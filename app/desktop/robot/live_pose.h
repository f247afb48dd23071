#pragma once

#include "common/error.h"

#include <QPointF>

#include <optional>

namespace sp {

class MissionDocument;
struct RobotFix;

/// Where the map draws the robot: the mission's local frame.
struct LivePose {
    QPointF local;              ///< m, x east and y north of the mission origin (grid, mission CRS)
    std::optional<double> psi;  ///< rad, counter-clockwise from the local +x axis; empty if unknown
};

/// A GLOBAL_POSITION_INT fix projected into the mission CRS of `doc` (through PROJ) and then into
/// its local frame. The heading is turned from true north to grid north by projecting a point 1 m
/// ahead as well, so that the meridian convergence of the CRS (up to a degree or two at the edge
/// of a TM or UTM zone) does not tilt the arrow. Fails when the document has no CRS or PROJ fails.
[[nodiscard]] Expected<LivePose> livePose(const MissionDocument& doc, const RobotFix& fix);

}  // namespace sp
