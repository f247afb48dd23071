#include "map_items.h"

#include "map_palette.h"

#include <QPainter>
#include <QPainterPath>
#include <QStyleOptionGraphicsItem>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace sp::map {

QPen cosmeticPen(const QColor& colour, double widthPx, Qt::PenStyle style)
{
    QPen pen(colour, widthPx, style, Qt::RoundCap, Qt::RoundJoin);
    pen.setCosmetic(true);
    return pen;
}

double pixelsPerMetre(const QPainter* painter)
{
    const QTransform& t = painter->worldTransform();
    return std::sqrt(std::abs(t.m11() * t.m22() - t.m12() * t.m21()));
}

LodPolylineItem::LodPolylineItem(std::shared_ptr<const LodPolyline> line, const QPen& pen, QGraphicsItem* parent)
    : QGraphicsItem(parent)
    , line_(std::move(line))
    , pen_(pen)
{
    // Square caps: the raster engine draws segments with flat or square caps itself, without
    // stroking them (LodPolyline::draw), and square caps close the joints between segments.
    pen_.setCapStyle(Qt::SquareCap);
    setFlag(ItemUsesExtendedStyleOption);  // exposedRect: the chunks off screen are skipped
    // The pen is cosmetic (pixels): half a metre covers a few pixels down to a few px/m, and the
    // map repaints its whole viewport when a layer changes.
    bounds_ = line_->isEmpty() ? QRectF() : line_->bounds().adjusted(-0.5, -0.5, 0.5, 0.5);
}

void LodPolylineItem::paint(QPainter* painter, const QStyleOptionGraphicsItem* option, QWidget*)
{
    const double ppm = pixelsPerMetre(painter);
    if (ppm <= 0.0 || !isDrawnAt(ppm))
        return;
    if (ppm < thinBelowPixelsPerMetre_ && pen_.widthF() > 1.0) {
        QPen thin = pen_;
        thin.setWidthF(1.0);
        painter->setPen(thin);
    } else {
        painter->setPen(pen_);
    }
    painter->setBrush(Qt::NoBrush);
    const double pad = (pen_.widthF() + 2.0) / ppm;
    line_->draw(painter, option->exposedRect.adjusted(-pad, -pad, pad, pad), LodPolyline::levelFor(ppm));
}

PolygonSetItem::PolygonSetItem(const QBrush& brush, const QPen& pen, QGraphicsItem* parent)
    : QGraphicsItem(parent)
    , brush_(brush)
    , pen_(pen)
{
    setFlag(ItemUsesExtendedStyleOption);
}

void PolygonSetItem::setPolygons(std::vector<QPolygonF> polygons)
{
    prepareGeometryChange();
    polygons_ = std::move(polygons);
    rects_.clear();
    bounds_ = {};
    for (const QPolygonF& p : polygons_) {
        rects_.push_back(p.boundingRect());
        bounds_ = bounds_.united(rects_.back());
    }
    if (!bounds_.isNull())
        bounds_.adjust(-0.5, -0.5, 0.5, 0.5);  // the outline's pixels, down to a few px/m
}

void PolygonSetItem::paint(QPainter* painter, const QStyleOptionGraphicsItem* option, QWidget*)
{
    // Filled without antialiasing: the fills of a farm's beds and furrows cost twice as much
    // with it, and their edges are drawn over by the beds' outline (antialiased, a pixel).
    painter->setRenderHint(QPainter::Antialiasing, false);
    painter->setPen(Qt::NoPen);
    painter->setBrush(brush_);
    const double ppm = pixelsPerMetre(painter);
    const double pad = ppm > 0.0 ? 2.0 / ppm : 0.0;
    const QRectF exposed = option->exposedRect.adjusted(-pad, -pad, pad, pad);
    std::vector<std::size_t> shown;
    for (std::size_t i = 0; i < polygons_.size(); ++i)
        if (rects_[i].adjusted(-1e-3, -1e-3, 1e-3, 1e-3).intersects(exposed))
            shown.push_back(i);
    for (std::size_t i : shown)
        painter->drawPolygon(polygons_[i]);
    if (pen_.style() == Qt::NoPen)
        return;
    painter->setRenderHint(QPainter::Antialiasing, true);
    painter->setPen(pen_);
    painter->setBrush(Qt::NoBrush);
    for (std::size_t i : shown)
        painter->drawPolygon(polygons_[i]);
}

LayerPaintItem::LayerPaintItem(Painter painter, QGraphicsItem* parent)
    : QGraphicsItem(parent)
    , painter_(std::move(painter))
{
    setFlag(ItemUsesExtendedStyleOption);
}

void LayerPaintItem::setBounds(const QRectF& bounds)
{
    prepareGeometryChange();
    // Markers and labels are pixels wide: two metres cover them down to about 10 px/m, and at
    // lower zooms the whole field is on screen anyway.
    bounds_ = bounds.isNull() ? QRectF() : bounds.adjusted(-2.0, -2.0, 2.0, 2.0);
}

void LayerPaintItem::paint(QPainter* painter, const QStyleOptionGraphicsItem* option, QWidget*)
{
    const double ppm = pixelsPerMetre(painter);
    if (ppm > 0.0)
        painter_(painter, option->exposedRect, ppm);
}

void paintMarker(QPainter* painter, MarkerShape shape, const QColor& colour, double r, bool highlighted)
{
    painter->setRenderHint(QPainter::Antialiasing);
    QPen outline(Qt::white, highlighted ? 3.0 : 1.5);
    outline.setCosmetic(true);
    painter->setPen(outline);
    painter->setBrush(colour);
    switch (shape) {
    case MarkerShape::Circle:
        painter->drawEllipse(QPointF(0, 0), r, r);
        break;
    case MarkerShape::Diamond:
        painter->drawPolygon(QPolygonF({{0, -r * 1.25}, {r * 1.25, 0}, {0, r * 1.25}, {-r * 1.25, 0}}));
        break;
    case MarkerShape::Square:
        painter->drawRect(QRectF(-r * 0.85, -r * 0.85, r * 1.7, r * 1.7));
        break;
    case MarkerShape::Triangle: {
        painter->drawPolygon(QPolygonF({{0, -r * 1.2}, {r * 1.1, r * 0.8}, {-r * 1.1, r * 0.8}}));
        QPen mark(Qt::white, 2.0);
        mark.setCosmetic(true);
        painter->setPen(mark);
        painter->drawLine(QPointF(0, -r * 0.5), QPointF(0, r * 0.15));
        painter->drawPoint(QPointF(0, r * 0.5));
        break;
    }
    case MarkerShape::CrossInRing: {
        QPen ring(colour, 2.5);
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
    if (highlighted) {
        QPen halo(colour, 2.0);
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
