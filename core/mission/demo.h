#pragma once

#include "common/error.h"
#include "geo/anchor.h"
#include "mission/mission.h"

namespace sp {

/// Name under which the embedded demo anchors appear in messages.
inline constexpr const char* kDemoAnchorsName = "pingtung-demo-anchors.csv";

/// The embedded demo field: the four row end points surveyed with GNSS-RTK at the paper's
/// experiment site (National Pingtung University of Science and Technology), from resources/demo.
[[nodiscard]] Expected<AnchorSet> demoAnchors();

/// The demo's settings: EPSG:3826 with the origin at the experiment site (E 209516.828,
/// N 2505192.376), so that local coordinates are the paper's; Table I/II parameters; T = 40 s.
[[nodiscard]] Expected<MissionSettings> demoSettings();

/// demoAnchors() planned with demoSettings().
[[nodiscard]] Expected<Mission> demoMission();

}  // namespace sp
