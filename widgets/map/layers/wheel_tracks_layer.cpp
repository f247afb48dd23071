#include "wheel_tracks_layer.h"

#include "map_items.h"
#include "map_palette.h"
#include "plan_geometry.h"

#include <QPainter>

#include <algorithm>

namespace sp::map {

namespace {

QColor wheelColour(std::size_t k)
{
    QColor c = k % 2 == 0 ? mapcolors::leftWheel() : mapcolors::rightWheel();
    c.setAlpha(150);
    return c;
}

}  // namespace

WheelTracksLayer::WheelTracksLayer(QGraphicsScene* scene, double z)
    : MapLayer(scene, z)
{
}

void WheelTracksLayer::update(const MapContext& context, Changes changes)
{
    if (!(changes & Change::Plan))
        return;
    const std::array<std::shared_ptr<const LodPolyline>, 2> lines =
        context.geometry ? std::array{context.geometry->left, context.geometry->right} : std::array<std::shared_ptr<const LodPolyline>, 2>{};
    if (lines == lines_)
        return;
    lines_ = lines;
    for (std::size_t k = 0; k < 2; ++k) {
        delete items_[k];
        items_[k] = nullptr;
    }
    if (!lines_[0])
        return;
    halfTrackM_ = context.geometry->halfTrackM;
    items_[0] = new LodPolylineItem(lines_[0], cosmeticPen(mapcolors::leftWheel(), 1.5, Qt::DashLine), root());
    items_[1] = new LodPolylineItem(lines_[1], cosmeticPen(mapcolors::rightWheel(), 1.5, Qt::DashLine), root());
    for (LodPolylineItem* item : items_)
        item->setVisibleFrom(kMinGapPx / std::max(2.0 * halfTrackM_, 1e-3));
}

void WheelTracksLayer::drawLegendSymbol(QPainter* painter, const QPointF& s) const
{
    // Left above right, as they lie when driving north.
    painter->setPen(QPen(mapcolors::leftWheel(), 1.5, Qt::DashLine));
    painter->drawLine(s - QPointF(10, 3), s + QPointF(10, -3));
    painter->setPen(QPen(mapcolors::rightWheel(), 1.5, Qt::DashLine));
    painter->drawLine(s - QPointF(10, -3), s + QPointF(10, 3));
}

QString WheelTracksLayer::toolTipAt(const QPointF& scenePos, double pixelsPerMetre) const
{
    if (!items_[0] || pixelsPerMetre <= 0.0 || !items_[0]->isDrawnAt(pixelsPerMetre))
        return {};
    const int level = LodPolyline::levelFor(pixelsPerMetre);
    if (lines_[0]->isNear(scenePos, 4.0 / pixelsPerMetre, level))
        return tr("Planned left wheel track (%1 m left of the path)").arg(halfTrackM_, 0, 'f', 3);
    if (lines_[1]->isNear(scenePos, 4.0 / pixelsPerMetre, level))
        return tr("Planned right wheel track (%1 m right of the path)").arg(halfTrackM_, 0, 'f', 3);
    return {};
}

WheelsLayer::WheelsLayer(QGraphicsScene* scene, double z)
    : MapLayer(scene, z)
{
}

void WheelsLayer::update(const MapContext& context, Changes changes)
{
    if (!(changes & Change::Plan))
        return;
    const std::array<std::shared_ptr<const LodPolyline>, 4> lines =
        context.geometry ? context.geometry->wheels : std::array<std::shared_ptr<const LodPolyline>, 4>{};
    if (lines == lines_)
        return;
    lines_ = lines;
    for (LodPolylineItem*& item : items_) {
        delete item;
        item = nullptr;
    }
    if (!lines_[0])
        return;
    halfTrackM_ = context.geometry->halfTrackM;
    halfBaseM_ = context.geometry->halfBaseM;
    for (std::size_t k = 0; k < 4; ++k) {
        items_[k] = new LodPolylineItem(lines_[k], cosmeticPen(wheelColour(k), 1.0, Qt::DotLine), root());
        items_[k]->setVisibleFrom(kMinGapPx / std::max(2.0 * halfTrackM_, 1e-3));
    }
}

void WheelsLayer::drawLegendSymbol(QPainter* painter, const QPointF& s) const
{
    painter->setPen(QPen(wheelColour(0), 1.0, Qt::DotLine));
    painter->drawLine(s - QPointF(10, 3), s + QPointF(10, -3));
    painter->setPen(QPen(wheelColour(1), 1.0, Qt::DotLine));
    painter->drawLine(s - QPointF(10, -3), s + QPointF(10, 3));
}

QString WheelsLayer::toolTipAt(const QPointF& scenePos, double pixelsPerMetre) const
{
    if (!items_[0] || pixelsPerMetre <= 0.0 || !items_[0]->isDrawnAt(pixelsPerMetre))
        return {};
    const QString names[4] = {tr("front-left"), tr("front-right"), tr("rear-left"), tr("rear-right")};
    const int level = LodPolyline::levelFor(pixelsPerMetre);
    for (std::size_t k = 0; k < 4; ++k)
        if (lines_[k]->isNear(scenePos, 3.0 / pixelsPerMetre, level))
            return tr("Trace of the %1 wheel: %2 m along the body and %3 m sideways from the path")
                .arg(names[k])
                .arg(halfBaseM_, 0, 'f', 3)
                .arg(halfTrackM_, 0, 'f', 3);
    return {};
}

}  // namespace sp::map
