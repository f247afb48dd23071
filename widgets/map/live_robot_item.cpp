#include "live_robot_item.h"

#include <QPainter>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace sp::map {

namespace {

constexpr double kMarkerRadiusPx = 8.0;
constexpr double kArrowPx = 24.0;
/// The trail is drawn in this many bands of falling opacity, oldest faintest.
constexpr int kFadeBands = 6;

}  // namespace

LiveRobotMarker::LiveRobotMarker(QGraphicsItem* parent) : QGraphicsItem(parent)
{
    setFlag(ItemIgnoresTransformations);
    setZValue(1);
}

void LiveRobotMarker::setHeading(std::optional<double> psi)
{
    hasHeading_ = psi.has_value();
    // The item ignores the view's y flip, so screen y points down: a counter-clockwise psi is a
    // negative (clockwise-positive) rotation here.
    if (psi)
        setRotation(-*psi * 180.0 / std::numbers::pi);
    update();
}

void LiveRobotMarker::setStale(bool stale)
{
    if (stale == stale_)
        return;
    stale_ = stale;
    update();
}

QRectF LiveRobotMarker::boundingRect() const
{
    const double m = kArrowPx + 6.0;
    return {-m, -m, 2 * m, 2 * m};
}

void LiveRobotMarker::paint(QPainter* painter, const QStyleOptionGraphicsItem*, QWidget*)
{
    painter->setRenderHint(QPainter::Antialiasing);
    const QColor c = stale_ ? QColor(0x70, 0x70, 0x70) : liveRobotColour();
    QPen outline(stale_ ? c : Qt::white, 2.0, stale_ ? Qt::DashLine : Qt::SolidLine);
    outline.setCosmetic(true);
    painter->setPen(outline);
    painter->setBrush(stale_ ? QBrush(QColor(255, 255, 255, 200)) : QBrush(c));
    painter->drawEllipse(QPointF(0, 0), kMarkerRadiusPx, kMarkerRadiusPx);
    if (!hasHeading_)
        return;
    // The arrow along +x of the item (the heading), from the rim to a head beyond it.
    QPen shaft(c.darker(130), 3.0, stale_ ? Qt::DashLine : Qt::SolidLine, Qt::RoundCap);
    shaft.setCosmetic(true);
    painter->setPen(shaft);
    painter->drawLine(QPointF(kMarkerRadiusPx, 0), QPointF(kArrowPx - 4.0, 0));
    painter->setPen(QPen(Qt::white, 1.0));
    painter->setBrush(c.darker(130));
    painter->drawPolygon(QPolygonF({QPointF(kArrowPx + 3.0, 0), QPointF(kArrowPx - 6.0, 5.5), QPointF(kArrowPx - 6.0, -5.5)}));
}

LiveRobotItem::LiveRobotItem(QGraphicsItem* parent) : QGraphicsItem(parent), marker_(new LiveRobotMarker(this))
{
    marker_->setVisible(false);
}

void LiveRobotItem::addFix(const QPointF& local, std::optional<double> psi)
{
    marker_->setPos(local);
    marker_->setHeading(psi);
    marker_->setStale(false);
    marker_->setVisible(true);
    psi_ = psi;
    if (!trail_.empty()) {
        const QPointF d = local - trail_.back();
        if (d.x() * d.x() + d.y() * d.y() < minStepM_ * minStepM_)
            return;
    }
    trail_.push_back(local);
    while (static_cast<int>(trail_.size()) > maxPoints_)
        trail_.pop_front();
    updateBounds();
}

void LiveRobotItem::clearTrail()
{
    trail_.clear();
    psi_.reset();
    marker_->setVisible(false);
    updateBounds();
}

void LiveRobotItem::setMaxPoints(int n)
{
    maxPoints_ = std::max(2, n);
    while (static_cast<int>(trail_.size()) > maxPoints_)
        trail_.pop_front();
    updateBounds();
}

void LiveRobotItem::updateBounds()
{
    prepareGeometryChange();
    if (trail_.empty()) {
        bounds_ = {};
        return;
    }
    double x0 = trail_.front().x(), x1 = x0, y0 = trail_.front().y(), y1 = y0;
    for (const QPointF& p : trail_) {
        x0 = std::min(x0, p.x());
        x1 = std::max(x1, p.x());
        y0 = std::min(y0, p.y());
        y1 = std::max(y1, p.y());
    }
    // A margin for the pen: it is cosmetic (pixels), so any small scene margin covers it once
    // the view repaints the whole viewport, as the map does.
    bounds_ = QRectF(QPointF(x0, y0), QPointF(x1, y1)).adjusted(-0.1, -0.1, 0.1, 0.1);
}

QRectF LiveRobotItem::boundingRect() const
{
    return bounds_;
}

void LiveRobotItem::paint(QPainter* painter, const QStyleOptionGraphicsItem*, QWidget*)
{
    const int n = static_cast<int>(trail_.size());
    if (n < 2)
        return;
    painter->setRenderHint(QPainter::Antialiasing);
    painter->setBrush(Qt::NoBrush);
    // Bands of the trail, oldest first, each a polyline sharing its first point with the last
    // band's end so that the line has no gaps.
    const int perBand = std::max(1, (n - 1 + kFadeBands - 1) / kFadeBands);
    for (int start = 0, band = 0; start < n - 1; start += perBand, ++band) {
        const int end = std::min(n - 1, start + perBand);
        const double age = 1.0 - static_cast<double>(end) / (n - 1);  // 0 newest .. 1 oldest
        QColor c = liveRobotColour();
        c.setAlphaF(static_cast<float>(0.95 - 0.8 * age));
        QPen pen(c, 2.5, Qt::SolidLine, Qt::RoundCap, Qt::RoundJoin);
        pen.setCosmetic(true);
        painter->setPen(pen);
        QPolygonF line;
        for (int i = start; i <= end; ++i)
            line << trail_[static_cast<std::size_t>(i)];
        painter->drawPolyline(line);
    }
}

}  // namespace sp::map
