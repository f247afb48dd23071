#pragma once

// The field's three layers: the beds, the furrows between and beside them, and the field
// boundary around the headlands (core/field/field_model.h). Each is remade only when the plan
// brings a field that differs from the one drawn.

#include "field/field_model.h"
#include "map_layer.h"

#include <QPolygonF>


#include <vector>

namespace sp::map {

class LodPolylineItem;
class PolygonSetItem;

class BedsLayer final : public MapLayer {
    Q_DECLARE_TR_FUNCTIONS(sp::MapView)

public:
    BedsLayer(QGraphicsScene* scene, double z);

    [[nodiscard]] QString name() const override { return tr("Beds"); }
    void update(const MapContext& context, Changes changes) override;
    [[nodiscard]] int featureCount() const override { return static_cast<int>(beds_.size()); }
    void drawLegendSymbol(QPainter* painter, const QPointF& centre) const override;
    [[nodiscard]] QString toolTipAt(const QPointF& scenePos, double pixelsPerMetre) const override;

private:
    PolygonSetItem* item_;
    std::vector<Bed> beds_;
};

class FurrowsLayer final : public MapLayer {
    Q_DECLARE_TR_FUNCTIONS(sp::MapView)

public:
    FurrowsLayer(QGraphicsScene* scene, double z);

    [[nodiscard]] QString name() const override { return tr("Furrows"); }
    void update(const MapContext& context, Changes changes) override;
    [[nodiscard]] int featureCount() const override;
    void drawLegendSymbol(QPainter* painter, const QPointF& centre) const override;
    [[nodiscard]] QString toolTipAt(const QPointF& scenePos, double pixelsPerMetre) const override;

private:
    PolygonSetItem* item_;
    std::vector<Bed> beds_;  // the beds the furrows were made for
    double wp_ = 0.0;
};

class BoundaryLayer final : public MapLayer {
    Q_DECLARE_TR_FUNCTIONS(sp::MapView)

public:
    BoundaryLayer(QGraphicsScene* scene, double z);

    [[nodiscard]] QString name() const override { return tr("Headland boundary"); }
    void update(const MapContext& context, Changes changes) override;
    [[nodiscard]] int featureCount() const override { return boundary_.isEmpty() ? 0 : 1; }
    void drawLegendSymbol(QPainter* painter, const QPointF& centre) const override;
    [[nodiscard]] QString toolTipAt(const QPointF& scenePos, double pixelsPerMetre) const override;
    /// The boundary's rectangle (m), empty without a plan: what fitting the field shows.
    [[nodiscard]] QRectF bounds() const { return boundary_.boundingRect(); }

private:
    LodPolylineItem* item_ = nullptr;
    QPolygonF boundary_;
    double wb_ = 0.0;
};

}  // namespace sp::map
