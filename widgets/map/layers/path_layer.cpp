#include "path_layer.h"

#include "map_items.h"
#include "map_palette.h"
#include "mission/mission.h"
#include "plan_geometry.h"

#include <QPainter>

#include <algorithm>

namespace sp::map {

PathLayer::PathLayer(QGraphicsScene* scene, double z)
    : MapLayer(scene, z)
{
}

void PathLayer::update(const MapContext& context, Changes changes)
{
    if (!(changes & Change::Plan))
        return;
    const auto line = context.geometry ? context.geometry->path : nullptr;
    if (line == line_)
        return;  // the same geometry (MapView keeps it when a new plan draws the same)
    line_ = line;
    delete item_;
    item_ = nullptr;
    if (!line_ || line_->isEmpty())
        return;
    durationS_ = context.geometry->durationS;
    item_ = new LodPolylineItem(line_, cosmeticPen(mapcolors::path(), 2.0), root());
    // A pixel wide where neighbouring rows lie closer than kRowGapPx on screen.
    const double spacingM = context.mission->settings.field.wf + context.mission->settings.field.wp;
    item_->setThinBelow(kRowGapPx / std::max(spacingM, 1e-3));
}

void PathLayer::drawLegendSymbol(QPainter* painter, const QPointF& s) const
{
    painter->setPen(QPen(mapcolors::path(), 2.0));
    painter->drawLine(s - QPointF(10, 0), s + QPointF(10, 0));
}

QString PathLayer::toolTipAt(const QPointF& scenePos, double pixelsPerMetre) const
{
    if (!item_ || pixelsPerMetre <= 0.0)
        return {};
    if (!line_->isNear(scenePos, 4.0 / pixelsPerMetre, LodPolyline::levelFor(pixelsPerMetre)))
        return {};
    return tr("Planned path: %1 s").arg(durationS_, 0, 'f', 1);
}

}  // namespace sp::map
