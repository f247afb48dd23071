#pragma once

#include "map_layer.h"

#include <QPointF>
#include <QString>

#include <vector>

namespace sp::map {

class LayerPaintItem;

/// The path's generated knots (the paper's row mid-points and Table III points; the straight-rows
/// style's turn knots, 0.1 m apart), by zoom level: markers only where the knots lie at least
/// kMinSpacingPx apart on screen (the layer's median spacing decides whether any are drawn, and
/// a marker closer than that to the last one drawn is left out), labels only where they do not
/// overlap (LabelPlacer). So the paper's few points are labelled at the field's zoom, and a
/// farm's tens of thousands of turn knots appear only when zoomed in on a turn.
class GeneratedPointsLayer final : public MapLayer {
    Q_DECLARE_TR_FUNCTIONS(sp::MapView)

public:
    static constexpr double kMinSpacingPx = 10.0;

    GeneratedPointsLayer(QGraphicsScene* scene, double z);

    [[nodiscard]] QString name() const override { return tr("Generated points"); }
    void update(const MapContext& context, Changes changes) override;
    [[nodiscard]] int featureCount() const override { return static_cast<int>(points_.size()); }
    void drawLegendSymbol(QPainter* painter, const QPointF& centre) const override;
    /// Names drawn beside the markers (View > Layers > Labels); the markers stay.
    void setLabelsShown(bool shown) { labelsShown_ = shown; }
    [[nodiscard]] QString toolTipAt(const QPointF& scenePos, double pixelsPerMetre) const override;

    /// Markers and labels drawn in the last paint, for tests and the benchmarks.
    [[nodiscard]] int markersDrawn() const { return markersDrawn_; }
    [[nodiscard]] int labelsDrawn() const { return labelsDrawn_; }
    /// Whether the markers are drawn at all at `pixelsPerMetre`.
    [[nodiscard]] bool markersShownAt(double pixelsPerMetre) const;

private:
    bool labelsShown_ = true;
    struct Point {
        QPointF position;  // m
        bool uturn = false;
        int row = 0;
        std::size_t index = 0;  // in the path's points: its label is pointLabel(index)
    };
    void paint(QPainter* painter, const QRectF& exposed, double pixelsPerMetre);
    [[nodiscard]] double radiusAt(double pixelsPerMetre) const;

    LayerPaintItem* item_;
    std::vector<Point> points_;
    double medianSpacingM_ = 0.0;
    int markersDrawn_ = 0;
    int labelsDrawn_ = 0;
};

}  // namespace sp::map
