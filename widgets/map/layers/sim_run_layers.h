#pragma once

// A simulated run on the map (the simulation view): the centre of gravity's path with the
// previous run faded under it, the four wheels' tracks, and the robot to scale at the playback
// time. They change only when a new run is shown (Change::Run); the robot moves on setTime().

#include "map_layer.h"

#include <QPointF>

#include <array>
#include <memory>
#include <optional>

namespace sp::map {

class LodPolyline;
class LodPolylineItem;
class RobotItem;

class SimPathLayer final : public MapLayer {
    Q_DECLARE_TR_FUNCTIONS(sp::MapView)

public:
    SimPathLayer(QGraphicsScene* scene, double z);

    [[nodiscard]] QString name() const override { return tr("Simulated path (faded: previous run)"); }
    void update(const MapContext& context, Changes changes) override;
    [[nodiscard]] int featureCount() const override { return (runItem_ ? 1 : 0) + (ghostItem_ ? 1 : 0); }
    void drawLegendSymbol(QPainter* painter, const QPointF& centre) const override;
    [[nodiscard]] QString toolTipAt(const QPointF& scenePos, double pixelsPerMetre) const override;

private:
    std::shared_ptr<const LodPolyline> run_, ghost_;
    LodPolylineItem* runItem_ = nullptr;
    LodPolylineItem* ghostItem_ = nullptr;
    double durationS_ = 0.0;
};

class SimWheelTracksLayer final : public MapLayer {
    Q_DECLARE_TR_FUNCTIONS(sp::MapView)

public:
    SimWheelTracksLayer(QGraphicsScene* scene, double z);

    [[nodiscard]] QString name() const override { return tr("Simulated wheel tracks"); }
    void update(const MapContext& context, Changes changes) override;
    [[nodiscard]] int featureCount() const override { return items_[0] ? 4 : 0; }
    void drawLegendSymbol(QPainter* painter, const QPointF& centre) const override;
    [[nodiscard]] QString toolTipAt(const QPointF& scenePos, double pixelsPerMetre) const override;

private:
    std::array<std::shared_ptr<const LodPolyline>, 4> lines_;
    std::array<LodPolylineItem*, 4> items_{};
};

class RobotLayer final : public MapLayer {
    Q_DECLARE_TR_FUNCTIONS(sp::MapView)

public:
    RobotLayer(QGraphicsScene* scene, double z);

    [[nodiscard]] QString name() const override { return tr("Robot"); }
    void update(const MapContext& context, Changes changes) override;
    [[nodiscard]] int featureCount() const override { return robot_ ? 1 : 0; }
    void drawLegendSymbol(QPainter* painter, const QPointF& centre) const override;
    [[nodiscard]] QString toolTipAt(const QPointF& scenePos, double pixelsPerMetre) const override;

    /// Puts the robot where the run has it at time tS (s, clamped to the run), interpolating
    /// between samples.
    void setTime(double tS);
    /// X, Y (m, local frame) and heading (rad); nullopt without a run.
    [[nodiscard]] std::optional<std::array<double, 3>> pose() const;

private:
    std::shared_ptr<const SimResult> run_;
    RobotItem* robot_ = nullptr;
    double tS_ = 0.0;
};

}  // namespace sp::map
