#pragma once

// Graphics items of the map canvas, private to sp_map.

#include <QColor>
#include <QGraphicsItem>

namespace sp::map {

/// A layer's root: draws nothing, exists to switch its children on and off together.
class LayerItem : public QGraphicsItem {
public:
    [[nodiscard]] QRectF boundingRect() const override { return {}; }
    void paint(QPainter*, const QStyleOptionGraphicsItem*, QWidget*) override {}
};

/// A point marker of constant size on screen (it ignores the view's zoom), so that it stays
/// visible and clickable at any scale and any device pixel ratio.
class MarkerItem : public QGraphicsItem {
public:
    enum class Shape { Circle, Diamond, Square, CrossInRing, Triangle };

    MarkerItem(Shape shape, QColor colour, double radiusPx, QGraphicsItem* parent = nullptr);

    void setHighlighted(bool on);
    [[nodiscard]] QRectF boundingRect() const override;
    [[nodiscard]] QPainterPath shape() const override;
    void paint(QPainter* painter, const QStyleOptionGraphicsItem* option, QWidget* widget) override;

private:
    Shape shape_;
    QColor colour_;
    double r_;
    bool highlighted_ = false;
};

/// The data keys the map stores on its items.
enum DataKey { kKindKey = 0, kIndexKey = 1 };
enum ItemKind { kAnchorKind = 1, kGeneratedKind = 2, kFindingKind = 3 };

}  // namespace sp::map
