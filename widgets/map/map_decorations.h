#pragma once

// What the map draws over its layers in viewport pixels, as QGIS's map decorations
// (QgsDecorationScaleBar, QgsDecorationNorthArrow): the scale bar, the north arrow and the
// planning error, with the room each takes, so that fitting the field keeps it clear of them.

#include <QRect>
#include <QString>

class QFontMetrics;
class QPainter;

namespace sp::map {

namespace decorations {

/// The north arrow's corner, top right: its width and the height it and a scale bar on top take.
inline constexpr double kNorthArrowWidthPx = 80.0;
inline constexpr double kTopBandPx = 104.0;
/// The scale bar's band at the bottom left.
inline constexpr double kScaleBarBandPx = 64.0;

/// The scale bar goes to the top left when a box left edged at `obstacleLeft` (pixels: the
/// legend) leaves it no room at the bottom, as in the narrow map of the simulation view.
[[nodiscard]] bool scaleBarOnTop(const QFontMetrics& fm, double obstacleLeft);
/// 1, 2 or 5 times a power of ten metres, close to 150 px at `pixelsPerMetre`.
void drawScaleBar(QPainter* painter, const QRect& viewport, double pixelsPerMetre, double obstacleLeft);
/// Grid north of the mission CRS (the view is aligned with easting and northing).
void drawNorthArrow(QPainter* painter, const QRect& viewport);

}  // namespace decorations

}  // namespace sp::map
