#include "live_pose.h"

#include "mission_document.h"
#include "robot_connection.h"

#include <cmath>
#include <numbers>

namespace sp {

namespace {

constexpr double kEarthRadiusM = 6378137.0;  // WGS-84 semi-major axis: for a 1 m step, exact enough
constexpr double kDegPerRad = 180.0 / std::numbers::pi;

}  // namespace

Expected<LivePose> livePose(const MissionDocument& doc, const RobotFix& fix)
{
    const Geodetic at{fix.position.latDeg, fix.position.lonDeg, 0.0};
    auto here = doc.geodeticToLocal(at);
    if (!here)
        return std::unexpected(here.error());
    LivePose pose;
    pose.local = QPointF(here->x(), here->y());
    if (fix.headingRad) {
        const double h = *fix.headingRad;
        const double dLat = std::cos(h) / kEarthRadiusM * kDegPerRad;
        const double dLon = std::sin(h) / (kEarthRadiusM * std::cos(at.latDeg / kDegPerRad)) * kDegPerRad;
        auto ahead = doc.geodeticToLocal(Geodetic{at.latDeg + dLat, at.lonDeg + dLon, 0.0});
        if (!ahead)
            return std::unexpected(ahead.error());
        pose.psi = std::atan2(ahead->y() - here->y(), ahead->x() - here->x());
    }
    return pose;
}

}  // namespace sp
