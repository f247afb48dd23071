#pragma once

#include <QLineF>
#include <QPolygonF>
#include <QRectF>

#include <array>
#include <vector>

class QPainter;

namespace sp::map {

/// A long polyline of the local frame (m) kept at several levels of detail and in chunks, so
/// that drawing it costs what the screen shows, not what the path holds: a 300-row field's path
/// has tens of thousands of points, and a simulated run of it a million.
///
/// Level 0 is the polyline as given; level k is it simplified by Douglas-Peucker to within
/// toleranceM(k) (no point of the polyline is further than that from the level's line), so that a
/// straight row's samples collapse to its ends and a turn keeps a point or so per pixel. Every
/// chunk keeps its first and last point, and consecutive chunks share their ends, so the line has
/// no gaps at any level. Made on any thread; read-only afterwards, and then safe to share between
/// threads.
class LodPolyline {
public:
    static constexpr int kLevels = 10;
    /// The largest error a level may have on screen, pixels: a pixel, under the width of the
    /// antialiased pens the map draws its lines with.
    static constexpr double kMaxErrorPx = 1.0;
    /// Points of the full polyline per chunk; a chunk off screen is skipped whole.
    static constexpr int kChunkPoints = 1024;

    LodPolyline() = default;
    explicit LodPolyline(const QPolygonF& points);

    /// The largest distance of a dropped point from level `level`'s line, m.
    [[nodiscard]] static double toleranceM(int level);
    /// The coarsest level whose tolerance is at most kMaxErrorPx at `pixelsPerMetre` (px/m).
    [[nodiscard]] static int levelFor(double pixelsPerMetre);

    [[nodiscard]] bool isEmpty() const { return chunks_.empty(); }
    /// The control-point rectangle of the whole polyline, m (empty if it has no points).
    [[nodiscard]] QRectF bounds() const { return bounds_; }
    /// Points drawn at `level` (shared chunk ends counted once per chunk).
    [[nodiscard]] int pointCount(int level = 0) const;
    /// The full polyline again (level 0, chunks joined).
    [[nodiscard]] QPolygonF points() const;
    /// Draws, with the painter's pen, the chunks whose bounds meet `exposed` (m), at `level`, as
    /// separate segments (QPainter::drawLines): with a cosmetic pen of flat or square caps the
    /// raster engine rasterizes those directly, several times faster than stroking a polyline
    /// wider than a pixel (QStroker); square caps close the joints.
    void draw(QPainter* painter, const QRectF& exposed, int level) const;

    /// True if a segment of level `level` passes within `distanceM` (m) of `p`.
    [[nodiscard]] bool isNear(const QPointF& p, double distanceM, int level) const;

    /// Same points at level 0.
    friend bool operator==(const LodPolyline& a, const LodPolyline& b);

private:
    struct Chunk {
        QRectF bounds;  // padded so that a straight horizontal or vertical chunk is not empty
        std::array<QPolygonF, kLevels> levels;
        std::array<std::vector<QLineF>, kLevels> segments;  // the same, as segments for drawLines
    };
    std::vector<Chunk> chunks_;
    QRectF bounds_;
};

}  // namespace sp::map
