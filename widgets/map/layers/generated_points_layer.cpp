#include "generated_points_layer.h"

#include "label_placer.h"
#include "map_items.h"
#include "map_palette.h"
#include "mission/mission.h"

#include <QPainter>

#include <algorithm>
#include <cmath>

namespace sp::map {

namespace {

// Labels need more room than markers: a label is shown only where the knots lie this far apart.
constexpr double kLabelSpacingPx = 30.0;

}  // namespace

GeneratedPointsLayer::GeneratedPointsLayer(QGraphicsScene* scene, double z)
    : MapLayer(scene, z)
    , item_(new LayerPaintItem([this](QPainter* p, const QRectF& exposed, double ppm) { paint(p, exposed, ppm); }, root()))
{
}

void GeneratedPointsLayer::update(const MapContext& context, Changes changes)
{
    if (!(changes & Change::Plan))
        return;
    std::vector<Point> points;
    if (context.mission)
        for (std::size_t k = 0; k < context.mission->path.points.size(); ++k)
            if (const PathPoint& pt = context.mission->path.points[k]; pt.origin != PointOrigin::Anchor)
                points.push_back({QPointF(pt.position.x(), pt.position.y()), pt.origin == PointOrigin::UTurn, pt.row, k});
    const bool same = points.size() == points_.size()
                      && std::equal(points.begin(), points.end(), points_.begin(), [](const Point& a, const Point& b) {
                             return a.position == b.position && a.uturn == b.uturn && a.row == b.row && a.index == b.index;
                         });
    if (same)
        return;
    points_ = std::move(points);
    // The typical distance between consecutive knots decides whether the layer draws them at a
    // zoom: the median, so that the long gaps between turns do not count.
    std::vector<double> gaps;
    gaps.reserve(points_.size());
    QRectF bounds;
    for (std::size_t i = 0; i < points_.size(); ++i) {
        if (i > 0)
            gaps.push_back(std::hypot(points_[i].position.x() - points_[i - 1].position.x(),
                                      points_[i].position.y() - points_[i - 1].position.y()));
        bounds = bounds.united(QRectF(points_[i].position, QSizeF(1e-3, 1e-3)));
    }
    if (gaps.empty()) {
        medianSpacingM_ = 1e9;  // a single point is never crowded
    } else {
        std::nth_element(gaps.begin(), gaps.begin() + static_cast<std::ptrdiff_t>(gaps.size() / 2), gaps.end());
        medianSpacingM_ = gaps[gaps.size() / 2];
    }
    item_->setBounds(bounds);
    item_->update();
}

bool GeneratedPointsLayer::markersShownAt(double pixelsPerMetre) const
{
    return !points_.empty() && medianSpacingM_ * pixelsPerMetre >= kMinSpacingPx;
}

double GeneratedPointsLayer::radiusAt(double pixelsPerMetre) const
{
    return medianSpacingM_ * pixelsPerMetre >= kLabelSpacingPx ? 5.0 : 2.5;
}

void GeneratedPointsLayer::paint(QPainter* painter, const QRectF& exposed, double ppm)
{
    markersDrawn_ = labelsDrawn_ = 0;
    if (!markersShownAt(ppm))
        return;
    const double r = radiusAt(ppm);
    const bool labels = labelsShown_ && medianSpacingM_ * ppm >= kLabelSpacingPx;
    const QRectF area = exposed.adjusted(-20.0 / ppm, -20.0 / ppm, 20.0 / ppm, 20.0 / ppm);
    const QTransform toScreen = painter->worldTransform();
    painter->save();
    painter->resetTransform();
    LabelPlacer placer;
    QFontMetricsF fm(painter->font());
    QPointF lastDrawn(1e18, 1e18);
    for (const Point& pt : points_) {
        if (!area.contains(pt.position))
            continue;
        const QPointF d = toScreen.map(pt.position);
        if (std::hypot(d.x() - lastDrawn.x(), d.y() - lastDrawn.y()) < kMinSpacingPx)
            continue;
        lastDrawn = d;
        painter->save();
        painter->translate(d);
        paintMarker(painter, pt.uturn ? MarkerShape::Diamond : MarkerShape::Square, mapcolors::generated(), r);
        painter->restore();
        ++markersDrawn_;
        if (labels) {
            const QString label = pointLabel(pt.index);
            // Right of the marker, clear of a finding drawn on the same knot.
            const QRectF box(d + QPointF(11, -2), fm.size(0, label));
            if (placer.place(box)) {
                painter->setPen(mapcolors::generated().darker(170));
                painter->drawText(box.bottomLeft() - QPointF(0, fm.descent()), label);
                ++labelsDrawn_;
            }
        }
    }
    painter->restore();
}

void GeneratedPointsLayer::drawLegendSymbol(QPainter* painter, const QPointF& s) const
{
    painter->save();
    painter->translate(s - QPointF(5, 0));
    paintMarker(painter, MarkerShape::Diamond, mapcolors::generated(), 5.0);
    painter->restore();
    painter->save();
    painter->translate(s + QPointF(7, 0));
    paintMarker(painter, MarkerShape::Square, mapcolors::generated(), 5.0);
    painter->restore();
}

QString GeneratedPointsLayer::toolTipAt(const QPointF& scenePos, double pixelsPerMetre) const
{
    if (!markersShownAt(pixelsPerMetre))
        return {};
    const double reach = (radiusAt(pixelsPerMetre) + 3.0) / pixelsPerMetre;
    const Point* best = nullptr;
    double bestD = reach;
    for (const Point& pt : points_) {
        const double d = std::hypot(pt.position.x() - scenePos.x(), pt.position.y() - scenePos.y());
        if (d <= bestD) {
            bestD = d;
            best = &pt;
        }
    }
    if (!best)
        return {};
    return tr("%1: generated %2 point of row %3\nlocal x %4 m, y %5 m")
        .arg(pointLabel(best->index), best->uturn ? tr("U-turn") : tr("mid-row"))
        .arg(best->row + 1)
        .arg(best->position.x(), 0, 'f', 3)
        .arg(best->position.y(), 0, 'f', 3);
}

}  // namespace sp::map
