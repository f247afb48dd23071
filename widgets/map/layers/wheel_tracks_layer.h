#pragma once

// The planned wheel tracks: the paper's lane-margin tracks at +/- w/2 along the path's normal,
// and the traces of the four wheels at +/- L/2 along the body, which the checks also follow.

#include "map_layer.h"

#include <array>
#include <memory>

namespace sp::map {

class LodPolyline;
class LodPolylineItem;

/// The tracks at +/- w/2, drawn from the zoom at which they lie kMinGapPx apart (below it they
/// would cover the path).
class WheelTracksLayer final : public MapLayer {
    Q_DECLARE_TR_FUNCTIONS(sp::MapView)

public:
    static constexpr double kMinGapPx = 4.0;

    WheelTracksLayer(QGraphicsScene* scene, double z);

    [[nodiscard]] QString name() const override { return tr("Planned wheel tracks (±w/2)"); }
    void update(const MapContext& context, Changes changes) override;
    [[nodiscard]] int featureCount() const override { return items_[0] ? 2 : 0; }
    void drawLegendSymbol(QPainter* painter, const QPointF& centre) const override;
    [[nodiscard]] QString toolTipAt(const QPointF& scenePos, double pixelsPerMetre) const override;

private:
    std::array<std::shared_ptr<const LodPolyline>, 2> lines_;  // left, right
    std::array<LodPolylineItem*, 2> items_{};
    double halfTrackM_ = 0.0;
};

/// The four wheels' traces, drawn from the zoom at which the left and right ones lie kMinGapPx
/// apart.
class WheelsLayer final : public MapLayer {
    Q_DECLARE_TR_FUNCTIONS(sp::MapView)

public:
    static constexpr double kMinGapPx = 8.0;

    WheelsLayer(QGraphicsScene* scene, double z);

    [[nodiscard]] QString name() const override { return tr("Four wheels (±L/2, ±w/2)"); }
    void update(const MapContext& context, Changes changes) override;
    [[nodiscard]] int featureCount() const override { return items_[0] ? 4 : 0; }
    void drawLegendSymbol(QPainter* painter, const QPointF& centre) const override;
    [[nodiscard]] QString toolTipAt(const QPointF& scenePos, double pixelsPerMetre) const override;

private:
    std::array<std::shared_ptr<const LodPolyline>, 4> lines_;  // front-left, front-right, rear-left, rear-right
    std::array<LodPolylineItem*, 4> items_{};
    double halfTrackM_ = 0.0, halfBaseM_ = 0.0;
};

}  // namespace sp::map
