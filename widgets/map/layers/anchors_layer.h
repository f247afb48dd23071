#pragma once

#include "geo/anchor.h"
#include "geo/coordinates.h"
#include "map_layer.h"

#include <QPointF>
#include <QRectF>

#include <optional>
#include <vector>

namespace sp::map {

class LayerPaintItem;

/// The surveyed anchors, from the document's current state (not the plan's), so that a dragged
/// anchor moves at once while its plan is made. One item draws them all. Markers always, shrunk
/// where the anchors crowd on screen (their radius at most 0.45 of the median nearest-neighbour
/// spacing); names only where they fit without overlapping (LabelPlacer, the selected anchor's
/// first). An update re-projects only the anchors that changed, and all of them when the frame
/// (CRS, origin) did.
class AnchorsLayer final : public MapLayer {
    Q_DECLARE_TR_FUNCTIONS(sp::MapView)

public:
    static constexpr double kRadiusPx = 6.5;
    static constexpr double kMinRadiusPx = 2.0;

    AnchorsLayer(QGraphicsScene* scene, double z);

    [[nodiscard]] QString name() const override { return tr("Surveyed anchors"); }
    void update(const MapContext& context, Changes changes) override;
    [[nodiscard]] int featureCount() const override;
    void drawLegendSymbol(QPainter* painter, const QPointF& centre) const override;
    /// Names drawn beside the markers (View > Layers > Labels); the markers stay.
    void setLabelsShown(bool shown) { labelsShown_ = shown; }
    [[nodiscard]] QString toolTipAt(const QPointF& scenePos, double pixelsPerMetre) const override;

    /// The anchor (0-based) whose marker is under `scenePos` at `pixelsPerMetre`, or -1.
    [[nodiscard]] int anchorAt(const QPointF& scenePos, double pixelsPerMetre) const;
    /// Local position (m) of anchor `index`, if it could be projected.
    [[nodiscard]] std::optional<QPointF> position(int index) const;
    /// The anchors' rectangle (m), empty if none.
    [[nodiscard]] QRectF bounds() const { return bounds_; }
    /// Anchors re-projected by the last update (for tests: a drag re-projects one).
    [[nodiscard]] int lastReprojected() const { return lastReprojected_; }
    /// Names drawn in the last paint.
    [[nodiscard]] int labelsDrawn() const { return labelsDrawn_; }
    [[nodiscard]] double radiusAt(double pixelsPerMetre) const;

private:
    bool labelsShown_ = true;
    void paint(QPainter* painter, const QRectF& exposed, double pixelsPerMetre);
    void measureSpacing();

    LayerPaintItem* item_;
    std::vector<Anchor> anchors_;
    std::vector<std::optional<QPointF>> local_;
    std::optional<int> epsg_;
    std::optional<Projected> origin_;
    int selected_ = -1;
    double medianSpacingM_ = 1e9;
    QRectF bounds_;
    int lastReprojected_ = 0;
    int labelsDrawn_ = 0;
};

}  // namespace sp::map
