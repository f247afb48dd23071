#pragma once

// The colours every StripPilot plot and map uses, one per meaning (STYLE.md, "The user
// interface"). They come from the Okabe-Ito palette (Okabe and Ito, "Color Universal Design",
// 2008), which stays distinguishable under the common forms of colour blindness. Colour never
// carries a meaning alone: limits are also dashed, violations also marked by a cross.

#include <QColor>

namespace sp::palette {

// Okabe-Ito.
inline constexpr QRgb kBlack = 0x000000;
inline constexpr QRgb kOrange = 0xE69F00;
inline constexpr QRgb kSkyBlue = 0x56B4E9;
inline constexpr QRgb kBluishGreen = 0x009E73;
inline constexpr QRgb kYellow = 0xF0E442;
inline constexpr QRgb kBlue = 0x0072B2;
inline constexpr QRgb kVermillion = 0xD55E00;
inline constexpr QRgb kReddishPurple = 0xCC79A7;

/// Crop beds: neutral gray, so that everything drawn over them stands out.
[[nodiscard]] inline QColor bed() { return QColor(0xB0, 0xB0, 0xB0); }
/// The field boundary (headland edge): a darker gray.
[[nodiscard]] inline QColor fieldBoundary() { return QColor(0x70, 0x70, 0x70); }
/// Headland (U-turn) phases shaded in time plots: a very light gray.
[[nodiscard]] inline QColor headlandShade() { return QColor(0xEE, 0xEE, 0xEE); }
/// The planned path and every reference (target) signal: black, drawn dashed.
[[nodiscard]] inline QColor planned() { return QColor::fromRgb(kBlack); }
/// The robot's actual path and every actual (measured) signal: blue.
[[nodiscard]] inline QColor actual() { return QColor::fromRgb(kBlue); }
/// The left wheel track and w_dl: orange, on the map as in every plot (widgets/map/map_palette.h).
[[nodiscard]] inline QColor leftWheel() { return QColor::fromRgb(kOrange); }
/// The right wheel track and w_dr: vermillion, on the map as in every plot.
[[nodiscard]] inline QColor rightWheel() { return QColor::fromRgb(kVermillion); }
/// Limits (bed edges +/- w_f/2, steering limits, boundary layer): red, drawn dashed.
[[nodiscard]] inline QColor limit() { return QColor(0xC0, 0x00, 0x00); }
/// Violations (a wheel on a bed): red, drawn as crosses.
[[nodiscard]] inline QColor violation() { return QColor(0xC0, 0x00, 0x00); }
/// Front and rear axle signals (steering angles).
[[nodiscard]] inline QColor frontAxle() { return QColor::fromRgb(kBluishGreen); }
[[nodiscard]] inline QColor rearAxle() { return QColor::fromRgb(kReddishPurple); }
/// The components of a vector signal such as S: x, y, heading.
[[nodiscard]] inline QColor componentX() { return QColor::fromRgb(kSkyBlue); }
[[nodiscard]] inline QColor componentY() { return QColor::fromRgb(kBluishGreen); }
[[nodiscard]] inline QColor componentHeading() { return QColor::fromRgb(kReddishPurple); }
/// The previous run, drawn behind the current one for comparison: the same colour, faded.
[[nodiscard]] inline QColor ghost(QColor c)
{
    c.setAlpha(70);
    return c;
}

}  // namespace sp::palette
