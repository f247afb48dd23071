#pragma once

// The map's colours, one per meaning, from the Okabe-Ito palette (colour-blind safe), with the
// same values as the plots' palette (widgets/plot_palette.h): the left wheel track is orange and
// the right one vermillion on the map and in every plot. Colour never carries a meaning alone:
// anchors are circles, generated points diamonds or squares, violations red crosses in a ring,
// planned tracks dashed, simulated ones solid.

#include <QColor>

namespace sp::mapcolors {

[[nodiscard]] inline QColor bed() { return QColor(0xB0, 0xB0, 0xB0); }
[[nodiscard]] inline QColor furrow() { return QColor(0xE8, 0xE2, 0xD6); }
[[nodiscard]] inline QColor boundary() { return QColor(0x70, 0x70, 0x70); }
[[nodiscard]] inline QColor path() { return QColor(0x00, 0x00, 0x00); }
[[nodiscard]] inline QColor leftWheel() { return QColor(0xE6, 0x9F, 0x00); }   // orange
[[nodiscard]] inline QColor rightWheel() { return QColor(0xD5, 0x5E, 0x00); }  // vermillion
[[nodiscard]] inline QColor anchor() { return QColor(0x00, 0x72, 0xB2); }      // blue
[[nodiscard]] inline QColor generated() { return QColor(0xCC, 0x79, 0xA7); }   // reddish purple
[[nodiscard]] inline QColor violation() { return QColor(0xC0, 0x00, 0x00); }
[[nodiscard]] inline QColor background() { return QColor(0xF7, 0xF5, 0xEF); }
/// The simulated (actual) path and the robot: blue, as the plots' actual signals.
[[nodiscard]] inline QColor simulated() { return QColor(0x00, 0x72, 0xB2); }
/// The previous run drawn for comparison: the simulated colour, faded.
[[nodiscard]] inline QColor ghost() { return QColor(0x00, 0x72, 0xB2, 80); }

}  // namespace sp::mapcolors
