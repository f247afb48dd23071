#include "map_items.h"

#include <QPainter>
#include <QPainterPath>

namespace sp::map {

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

}  // namespace sp::map
