#include "live_robot_layer.h"

#include "live_robot_item.h"

#include <QPainter>

#include <cmath>

namespace sp::map {

LiveRobotLayer::LiveRobotLayer(QGraphicsScene* scene, double z)
    : MapLayer(scene, z)
{
}

void LiveRobotLayer::addFix(const QPointF& local, std::optional<double> psi)
{
    if (!item_)
        item_ = new LiveRobotItem(root());
    item_->addFix(local, psi);
}

void LiveRobotLayer::setStale(bool stale)
{
    if (item_)
        item_->setStale(stale);
}

void LiveRobotLayer::clear()
{
    delete item_;
    item_ = nullptr;
}

std::optional<QPointF> LiveRobotLayer::position() const
{
    return item_ ? std::optional<QPointF>(item_->position()) : std::nullopt;
}

int LiveRobotLayer::trailPoints() const
{
    return item_ ? item_->trailPoints() : 0;
}

void LiveRobotLayer::drawLegendSymbol(QPainter* painter, const QPointF& s) const
{
    QColor trail = liveRobotColour();
    trail.setAlpha(140);
    painter->setPen(QPen(trail, 2.5));
    painter->drawLine(s - QPointF(12, 0), s);
    LiveRobotMarker m;
    m.setHeading(0.0);
    painter->save();
    painter->translate(s + QPointF(2, 0));
    painter->scale(0.6, 0.6);
    m.paint(painter, nullptr, nullptr);
    painter->restore();
}

QString LiveRobotLayer::toolTipAt(const QPointF& scenePos, double pixelsPerMetre) const
{
    if (!item_ || pixelsPerMetre <= 0.0)
        return {};
    const QPointF d = item_->position() - scenePos;
    if (std::hypot(d.x(), d.y()) * pixelsPerMetre > 12.0)
        return {};
    return tr("The robot where its telemetry (GLOBAL_POSITION_INT) puts it, with its heading; "
              "the trail fades over the last %n position(s), at least %1 m apart.",
              nullptr, LiveRobotItem::kDefaultMaxPoints)
        .arg(LiveRobotItem::kDefaultMinStepM, 0, 'f', 2);
}

}  // namespace sp::map
