#pragma once

#include "map_layer.h"

#include <memory>

namespace sp::map {

class LodPolyline;
class LodPolylineItem;

/// The planned path: one polyline, drawn at the level of detail of the zoom (LodPolyline), made
/// again only when a plan brings a path that differs from the one drawn; two pixels wide, one
/// where the rows lie closer than kRowGapPx on screen.
class PathLayer final : public MapLayer {
    Q_DECLARE_TR_FUNCTIONS(sp::MapView)

public:
    static constexpr double kRowGapPx = 6.0;

    PathLayer(QGraphicsScene* scene, double z);

    [[nodiscard]] QString name() const override { return tr("Planned path"); }
    void update(const MapContext& context, Changes changes) override;
    [[nodiscard]] int featureCount() const override { return item_ ? 1 : 0; }
    void drawLegendSymbol(QPainter* painter, const QPointF& centre) const override;
    [[nodiscard]] QString toolTipAt(const QPointF& scenePos, double pixelsPerMetre) const override;
    /// The polyline drawn (kept as long as the plans draw the same path), or null.
    [[nodiscard]] const LodPolyline* line() const { return line_.get(); }

private:
    std::shared_ptr<const LodPolyline> line_;
    LodPolylineItem* item_ = nullptr;
    double durationS_ = 0.0;
};

}  // namespace sp::map
