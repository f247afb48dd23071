#pragma once

#include "map_layer.h"

#include <QPointF>

#include <optional>

namespace sp::map {

class LiveRobotItem;

/// The real robot where its telemetry puts it, with a fading trail (live_robot_item.h). Fed by
/// addFix(), not by the document: it changes on every fix and nothing else.
class LiveRobotLayer final : public MapLayer {
    Q_DECLARE_TR_FUNCTIONS(sp::MapView)

public:
    LiveRobotLayer(QGraphicsScene* scene, double z);

    [[nodiscard]] QString name() const override { return tr("Robot (live)"); }
    void update(const MapContext&, Changes) override {}
    [[nodiscard]] int featureCount() const override { return item_ ? 1 : 0; }
    void drawLegendSymbol(QPainter* painter, const QPointF& centre) const override;
    [[nodiscard]] QString toolTipAt(const QPointF& scenePos, double pixelsPerMetre) const override;

    /// The robot reported itself at `local` (m) heading `psi` (rad from +x, counter-clockwise).
    void addFix(const QPointF& local, std::optional<double> psi);
    void setStale(bool stale);
    void clear();
    [[nodiscard]] std::optional<QPointF> position() const;
    [[nodiscard]] int trailPoints() const;

private:
    LiveRobotItem* item_ = nullptr;
};

}  // namespace sp::map
