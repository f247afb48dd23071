#include "map_items.h"

#include "map_palette.h"

#include <QPainter>
#include <QPainterPath>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace sp::map {

PolylineItem::PolylineItem(const QPainterPath& path, const QPen& pen)
    : QGraphicsPathItem(path)
{
    // Bevelled joins: at two or three pixels they look the same as round ones, and rounding each
    // of the thousand joins of a track made its stroke several times dearer to paint.
    QPen p = pen;
    p.setJoinStyle(Qt::BevelJoin);
    setPen(p);
    const double pad = pen.widthF() / 2.0;
    bounds_ = path.controlPointRect().adjusted(-pad, -pad, pad, pad);
}

MarkerItem::MarkerItem(Shape shape, QColor colour, double radiusPx, QGraphicsItem* parent)
    : QGraphicsItem(parent)
    , shape_(shape)
    , colour_(colour)
    , r_(radiusPx)
{
    setFlag(ItemIgnoresTransformations);
}

void MarkerItem::setHighlighted(bool on)
{
    highlighted_ = on;
    update();
}

QRectF MarkerItem::boundingRect() const
{
    const double m = r_ + 4.0;
    return {-m, -m, 2 * m, 2 * m};
}

QPainterPath MarkerItem::shape() const
{
    QPainterPath p;
    p.addEllipse(QPointF(0, 0), r_ + 3.0, r_ + 3.0);
    return p;
}

void MarkerItem::paint(QPainter* painter, const QStyleOptionGraphicsItem*, QWidget*)
{
    painter->setRenderHint(QPainter::Antialiasing);
    QPen outline(Qt::white, highlighted_ ? 3.0 : 1.5);
    outline.setCosmetic(true);
    painter->setPen(outline);
    painter->setBrush(colour_);
    const double r = r_;
    switch (shape_) {
    case Shape::Circle:
        painter->drawEllipse(QPointF(0, 0), r, r);
        break;
    case Shape::Diamond:
        painter->drawPolygon(QPolygonF({{0, -r * 1.25}, {r * 1.25, 0}, {0, r * 1.25}, {-r * 1.25, 0}}));
        break;
    case Shape::Square:
        painter->drawRect(QRectF(-r * 0.85, -r * 0.85, r * 1.7, r * 1.7));
        break;
    case Shape::Triangle: {
        painter->drawPolygon(QPolygonF({{0, -r * 1.2}, {r * 1.1, r * 0.8}, {-r * 1.1, r * 0.8}}));
        QPen mark(Qt::white, 2.0);
        mark.setCosmetic(true);
        painter->setPen(mark);
        painter->drawLine(QPointF(0, -r * 0.5), QPointF(0, r * 0.15));
        painter->drawPoint(QPointF(0, r * 0.5));
        break;
    }
    case Shape::CrossInRing: {
        QPen ring(colour_, 2.5);
        ring.setCosmetic(true);
        painter->setPen(ring);
        painter->setBrush(QColor(255, 255, 255, 200));
        painter->drawEllipse(QPointF(0, 0), r, r);
        const double c = r * 0.6;
        painter->drawLine(QPointF(-c, -c), QPointF(c, c));
        painter->drawLine(QPointF(-c, c), QPointF(c, -c));
        break;
    }
    }
    if (highlighted_) {
        QPen halo(colour_, 2.0);
        halo.setCosmetic(true);
        painter->setPen(halo);
        painter->setBrush(Qt::NoBrush);
        painter->drawEllipse(QPointF(0, 0), r + 3.0, r + 3.0);
    }
}

RobotItem::RobotItem(QGraphicsItem* parent)
    : QGraphicsItem(parent)
{
}

void RobotItem::setGeometry(const Geometry& g)
{
    prepareGeometryChange();
    g_ = g;
}

void RobotItem::setState(double x, double y, double psi, double deltaF, double deltaR)
{
    setPos(x, y);
    // The scene's y points north and the view flips it, so a positive rotation turns the item
    // counter-clockwise on screen, as psi does.
    setRotation(psi * 180.0 / std::numbers::pi);
    deltaF_ = deltaF;
    deltaR_ = deltaR;
    update();
}

QRectF RobotItem::boundingRect() const
{
    const double half = 0.5 * std::max(g_.bodyLength, g_.wheelbase) + 0.5;
    const double side = 0.5 * g_.track + 0.5;
    const double mid = g_.lf - 0.5 * g_.wheelbase;
    return {mid - half, -side, 2 * half, 2 * side};
}

void RobotItem::paint(QPainter* painter, const QStyleOptionGraphicsItem*, QWidget*)
{
    painter->setRenderHint(QPainter::Antialiasing);
    const double mid = g_.lf - 0.5 * g_.wheelbase;  // the body is centred between the axles
    const double halfTrack = 0.5 * g_.track;
    QColor fill = mapcolors::simulated();
    fill.setAlpha(70);
    QPen outline(mapcolors::simulated().darker(160), 1.5);
    outline.setCosmetic(true);
    painter->setPen(outline);
    painter->setBrush(fill);
    painter->drawRect(QRectF(mid - 0.5 * g_.bodyLength, -halfTrack, g_.bodyLength, g_.track));

    // Wheels: 0.5 m tyres (about the size of a field robot's), turned by their axle's angle.
    const double tyreLength = 0.5;
    const double tyreWidth = std::max(g_.tyreWidth, 0.12);
    QPen wheelPen(Qt::black, 1.0);
    wheelPen.setCosmetic(true);
    const double axles[2] = {g_.lf, g_.lf - g_.wheelbase};
    const double angles[2] = {deltaF_, deltaR_};
    for (int a = 0; a < 2; ++a) {
        for (double side : {1.0, -1.0}) {
            painter->save();
            painter->translate(axles[a], side * halfTrack);
            painter->rotate(angles[a] * 180.0 / std::numbers::pi);
            painter->setPen(wheelPen);
            painter->setBrush(side > 0 ? mapcolors::leftWheel() : mapcolors::rightWheel());
            painter->drawRect(QRectF(-0.5 * tyreLength, -0.5 * tyreWidth, tyreLength, tyreWidth));
            painter->restore();
        }
    }

    // Heading: an arrow from the centre of gravity to the front of the body.
    const double nose = mid + 0.5 * g_.bodyLength;
    QPen arrow(mapcolors::simulated().darker(180), 2.0);
    arrow.setCosmetic(true);
    painter->setPen(arrow);
    painter->drawLine(QPointF(0, 0), QPointF(nose, 0));
    painter->setBrush(mapcolors::simulated().darker(180));
    const double head = std::min(0.35, 0.3 * halfTrack * 2);
    painter->drawPolygon(QPolygonF({QPointF(nose + head * 0.6, 0), QPointF(nose - head, 0.5 * head),
                                    QPointF(nose - head, -0.5 * head)}));
    painter->setBrush(Qt::white);
    painter->drawEllipse(QPointF(0, 0), 0.08, 0.08);
}

}  // namespace sp::map
