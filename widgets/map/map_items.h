#pragma once

// Graphics items of the map canvas, private to sp_map.

#include <QColor>
#include <QGraphicsItem>
#include <QGraphicsPathItem>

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

/// A long polyline drawn with a cosmetic pen (a simulated path or wheel track). Its bounding
/// rectangle is the path's control-point rectangle padded by the pen width, as
/// QGraphicsPathItem's own, but without stroking the whole path to find it: that stroke cost
/// milliseconds per track each time a new run was shown. The shape (for tooltips) is still the
/// stroked path, made when the mouse is over the item.
class PolylineItem : public QGraphicsPathItem {
public:
    PolylineItem(const QPainterPath& path, const QPen& pen);

    [[nodiscard]] QRectF boundingRect() const override { return bounds_; }

private:
    QRectF bounds_;
};

/// The robot drawn to scale in the local frame (metres): the body (l x w), the four wheels turned
/// by their steering angles, and the heading. Item coordinates: x forward, y left, origin at the
/// centre of gravity; the item's position and rotation give the pose.
class RobotItem : public QGraphicsItem {
public:
    struct Geometry {
        double lf = 0.8;          ///< centre of gravity to front axle, m
        double wheelbase = 1.6;   ///< L, m
        double track = 1.06;      ///< w, m
        double bodyLength = 2.4;  ///< l, m
        double tyreWidth = 0.0;   ///< m; drawn at least 0.12 m wide so that the wheels show
    };

    explicit RobotItem(QGraphicsItem* parent = nullptr);

    void setGeometry(const Geometry& g);
    /// Pose X, Y (m, local frame), psi (rad counter-clockwise from +X), steering angles (rad, left positive).
    void setState(double x, double y, double psi, double deltaF, double deltaR);
    [[nodiscard]] double deltaF() const { return deltaF_; }
    [[nodiscard]] double deltaR() const { return deltaR_; }

    [[nodiscard]] QRectF boundingRect() const override;
    void paint(QPainter* painter, const QStyleOptionGraphicsItem* option, QWidget* widget) override;

private:
    Geometry g_;
    double deltaF_ = 0.0;
    double deltaR_ = 0.0;
};

/// The data keys the map stores on its items.
enum DataKey { kKindKey = 0, kIndexKey = 1 };
enum ItemKind { kAnchorKind = 1, kGeneratedKind = 2, kFindingKind = 3 };

}  // namespace sp::map
