#include "map_legend.h"

#include <QCoreApplication>
#include <QPolygonF>

#include "map_layer.h"

#include <QFontMetrics>
#include <QPainter>

#include <algorithm>

namespace sp::map {

MapLegend::MapLegend(std::vector<const MapLayer*> shown, const QFont& font, bool collapsed)
    : shown_(std::move(shown))
    , font_(font)
    , collapsed_(collapsed)
{
    const QFontMetrics fm(font_);
    if (collapsed_) {
        textWidth_ = fm.horizontalAdvance(title());
        return;
    }
    for (const MapLayer* l : shown_)
        textWidth_ = std::max(textWidth_, fm.horizontalAdvance(l->name()));
}

QString MapLegend::title() const
{
    return QCoreApplication::translate("sp::MapView", "Legend (%1)").arg(shown_.size());
}

int MapLegend::rowHeight() const
{
    return std::max(QFontMetrics(font_).height(), 18) + 4;
}

QSizeF MapLegend::size() const
{
    if (shown_.empty())
        return {};
    return {static_cast<double>(textWidth_ + 56), static_cast<double>(rowHeight() * rows() + 12)};
}

QRectF MapLegend::box(const QRect& viewport) const
{
    const QSizeF s = size();
    return {viewport.width() - s.width() - 14.0, viewport.height() - s.height() - 12.0, s.width(), s.height()};
}

void MapLegend::paint(QPainter* painter, const QRect& viewport) const
{
    if (shown_.empty())
        return;
    const QFontMetrics fm(font_);
    const QRectF b = box(viewport);
    const int rowH = rowHeight();
    painter->save();
    painter->setFont(font_);
    painter->setPen(QPen(QColor(0, 0, 0, 60)));
    painter->setBrush(QColor(255, 255, 255, 225));
    painter->drawRoundedRect(b, 4, 4);
    double y = b.top() + 6 + rowH / 2.0;
    if (collapsed_) {
        // A triangle pointing right (closed), then the title.
        painter->setPen(Qt::NoPen);
        painter->setBrush(QColor(60, 60, 60));
        painter->drawPolygon(QPolygonF({QPointF(b.left() + 15, y - 5), QPointF(b.left() + 24, y), QPointF(b.left() + 15, y + 5)}));
        painter->setPen(Qt::black);
        painter->drawText(QPointF(b.left() + 40, y + fm.ascent() / 2.0 - 1), title());
        painter->restore();
        return;
    }
    for (const MapLayer* l : shown_) {
        painter->save();
        painter->setBrush(Qt::NoBrush);
        l->drawLegendSymbol(painter, QPointF(b.left() + 20, y));
        painter->restore();
        painter->setPen(Qt::black);
        painter->drawText(QPointF(b.left() + 40, y + fm.ascent() / 2.0 - 1), l->name());
        y += rowH;
    }
    painter->restore();
}

}  // namespace sp::map
