#pragma once

// Graphics items of the map canvas, private to sp_map.

#include "lod_polyline.h"

#include <QBrush>
#include <QColor>
#include <QGraphicsItem>
#include <QPainterPath>
#include <QPen>

#include <functional>
#include <memory>
#include <vector>

namespace sp::map {

/// A layer's root: draws nothing, exists to switch its children on and off together.
class LayerItem : public QGraphicsItem {
public:
    LayerItem() { setFlag(ItemHasNoContents); }
    [[nodiscard]] QRectF boundingRect() const override { return {}; }
    void paint(QPainter*, const QStyleOptionGraphicsItem*, QWidget*) override {}
};

/// The shapes of the map's point markers: colour never carries a meaning alone (map_palette.h).
enum class MarkerShape { Circle, Diamond, Square, CrossInRing, Triangle };

/// Draws a marker of radius `radiusPx` centred on the painter's origin, in pixels: the painter
/// must be unscaled there (the markers keep their size on screen at any zoom).
void paintMarker(QPainter* painter, MarkerShape shape, const QColor& colour, double radiusPx, bool highlighted = false);

/// A cosmetic pen (its width in pixels at any zoom) with round caps and joins.
[[nodiscard]] QPen cosmeticPen(const QColor& colour, double widthPx, Qt::PenStyle style = Qt::SolidLine);

/// The zoom a painter draws the scene at: pixels per metre.
[[nodiscard]] double pixelsPerMetre(const QPainter* painter);

/// Draws a shared LodPolyline with a cosmetic pen, at the level of detail of the zoom and only the
/// chunks on screen. Its bounding rectangle is the polyline's, padded for the pen at the zoom
/// the map fits a field in; it has no shape, since the map finds what is under the mouse itself.
class LodPolylineItem : public QGraphicsItem {
public:
    LodPolylineItem(std::shared_ptr<const LodPolyline> line, const QPen& pen, QGraphicsItem* parent = nullptr);

    [[nodiscard]] const LodPolyline& line() const { return *line_; }
    /// Drawn only from this zoom up (px/m): lines that would lie on top of others below it (the
    /// wheel traces a pixel or two beside the path) are left out. 0: at every zoom.
    void setVisibleFrom(double pixelsPerMetre) { minPixelsPerMetre_ = pixelsPerMetre; }
    /// Drawn a pixel wide below this zoom (px/m), so that lines a few pixels apart (a farm's rows
    /// seen whole) stay lines instead of one dark block. 0: always at the pen's width.
    void setThinBelow(double pixelsPerMetre) { thinBelowPixelsPerMetre_ = pixelsPerMetre; }
    [[nodiscard]] bool isDrawnAt(double pixelsPerMetre) const { return pixelsPerMetre >= minPixelsPerMetre_; }
    [[nodiscard]] QRectF boundingRect() const override { return bounds_; }
    [[nodiscard]] QPainterPath shape() const override { return {}; }
    void paint(QPainter* painter, const QStyleOptionGraphicsItem* option, QWidget* widget) override;

private:
    std::shared_ptr<const LodPolyline> line_;
    QPen pen_;
    QRectF bounds_;
    double minPixelsPerMetre_ = 0.0;
    double thinBelowPixelsPerMetre_ = 0.0;
};

/// Filled polygons of the local frame (the beds, the furrows) in one item: only those on screen
/// are drawn. No shape: the layer answers what is under the mouse.
class PolygonSetItem : public QGraphicsItem {
public:
    PolygonSetItem(const QBrush& brush, const QPen& pen, QGraphicsItem* parent = nullptr);

    void setPolygons(std::vector<QPolygonF> polygons);
    [[nodiscard]] const std::vector<QPolygonF>& polygons() const { return polygons_; }
    [[nodiscard]] QRectF boundingRect() const override { return bounds_; }
    [[nodiscard]] QPainterPath shape() const override { return {}; }
    void paint(QPainter* painter, const QStyleOptionGraphicsItem* option, QWidget* widget) override;

private:
    QBrush brush_;
    QPen pen_;
    std::vector<QPolygonF> polygons_;
    std::vector<QRectF> rects_;
    QRectF bounds_;
};

/// An item its layer paints (a layer renders itself, as QGIS's layer renderers do): for layers
/// that draw many small things at a size in pixels (markers, labels, clusters) and decide what
/// to draw from the zoom. The painter callback gets the exposed rectangle (m) and the zoom (px/m).
class LayerPaintItem : public QGraphicsItem {
public:
    using Painter = std::function<void(QPainter* painter, const QRectF& exposed, double pixelsPerMetre)>;

    explicit LayerPaintItem(Painter painter, QGraphicsItem* parent = nullptr);

    /// The features' rectangle (m); padded here for markers that reach beyond it.
    void setBounds(const QRectF& bounds);
    [[nodiscard]] QRectF boundingRect() const override { return bounds_; }
    [[nodiscard]] QPainterPath shape() const override { return {}; }
    void paint(QPainter* painter, const QStyleOptionGraphicsItem* option, QWidget* widget) override;

private:
    Painter painter_;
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

}  // namespace sp::map
