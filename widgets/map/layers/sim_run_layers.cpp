#include "sim_run_layers.h"

#include "map_items.h"
#include "map_palette.h"
#include "mission/mission.h"
#include "sim/sim_result.h"
#include "simulated_paths.h"

#include <QPainter>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace sp::map {

// --- simulated path --------------------------------------------------------------------------

SimPathLayer::SimPathLayer(QGraphicsScene* scene, double z)
    : MapLayer(scene, z)
{
}

void SimPathLayer::update(const MapContext& context, Changes changes)
{
    if (!(changes & Change::Run))
        return;
    const bool hasRun = context.run && !context.run->samples.empty() && context.runPaths;
    const bool hasGhost = context.ghost && !context.ghost->samples.empty() && context.ghostPaths;
    const auto run = hasRun ? context.runPaths->centre : nullptr;
    const auto ghost = hasGhost ? context.ghostPaths->centre : nullptr;
    if (ghost != ghost_) {
        delete ghostItem_;
        ghostItem_ = nullptr;
        ghost_ = ghost;
        if (ghost_) {
            ghostItem_ = new LodPolylineItem(ghost_, cosmeticPen(mapcolors::ghost(), 3.0), root());
            ghostItem_->setZValue(-1);
        }
    }
    if (run != run_) {
        delete runItem_;
        runItem_ = nullptr;
        run_ = run;
        if (run_) {
            runItem_ = new LodPolylineItem(run_, cosmeticPen(mapcolors::simulated(), 2.0), root());
            durationS_ = context.run->samples.back().t;
        }
    }
}

void SimPathLayer::drawLegendSymbol(QPainter* painter, const QPointF& s) const
{
    painter->setPen(QPen(mapcolors::ghost(), 3.0));
    painter->drawLine(s - QPointF(10, 4), s + QPointF(10, 4));
    painter->setPen(QPen(mapcolors::simulated(), 2.0));
    painter->drawLine(s - QPointF(10, -2), s + QPointF(10, -2));
}

QString SimPathLayer::toolTipAt(const QPointF& scenePos, double pixelsPerMetre) const
{
    if (pixelsPerMetre <= 0.0)
        return {};
    const int level = LodPolyline::levelFor(pixelsPerMetre);
    if (run_ && run_->isNear(scenePos, 4.0 / pixelsPerMetre, level))
        return tr("Simulated path of the centre of gravity: %1 s").arg(durationS_, 0, 'f', 1);
    if (ghost_ && ghost_->isNear(scenePos, 4.0 / pixelsPerMetre, level))
        return tr("Previous run: simulated path of the centre of gravity");
    return {};
}

// --- simulated wheel tracks ------------------------------------------------------------------

SimWheelTracksLayer::SimWheelTracksLayer(QGraphicsScene* scene, double z)
    : MapLayer(scene, z)
{
}

void SimWheelTracksLayer::update(const MapContext& context, Changes changes)
{
    if (!(changes & Change::Run))
        return;
    const bool hasRun = context.run && !context.run->samples.empty() && context.runPaths;
    const auto lines = hasRun ? context.runPaths->wheels : std::array<std::shared_ptr<const LodPolyline>, 4>{};
    if (lines == lines_)
        return;
    lines_ = lines;
    for (LodPolylineItem*& item : items_) {
        delete item;
        item = nullptr;
    }
    if (!lines_[0])
        return;
    for (std::size_t w = 0; w < 4; ++w)
        items_[w] = new LodPolylineItem(lines_[w], cosmeticPen(w % 2 == 0 ? mapcolors::leftWheel() : mapcolors::rightWheel(), 1.2), root());
}

void SimWheelTracksLayer::drawLegendSymbol(QPainter* painter, const QPointF& s) const
{
    painter->setPen(QPen(mapcolors::leftWheel(), 1.5));
    painter->drawLine(s - QPointF(10, 3), s + QPointF(10, 3));
    painter->setPen(QPen(mapcolors::rightWheel(), 1.5));
    painter->drawLine(s - QPointF(10, -3), s + QPointF(10, -3));
}

QString SimWheelTracksLayer::toolTipAt(const QPointF& scenePos, double pixelsPerMetre) const
{
    if (!items_[0] || pixelsPerMetre <= 0.0)
        return {};
    const QString names[4] = {tr("front-left"), tr("front-right"), tr("rear-left"), tr("rear-right")};
    const int level = LodPolyline::levelFor(pixelsPerMetre);
    for (std::size_t w = 0; w < 4; ++w)
        if (lines_[w]->isNear(scenePos, 3.0 / pixelsPerMetre, level))
            return tr("Simulated track of the %1 wheel").arg(names[w]);
    return {};
}

// --- the robot -------------------------------------------------------------------------------

RobotLayer::RobotLayer(QGraphicsScene* scene, double z)
    : MapLayer(scene, z)
{
}

void RobotLayer::update(const MapContext& context, Changes changes)
{
    if (!(changes & Change::Run))
        return;
    const auto run = context.run && !context.run->samples.empty() ? context.run : nullptr;
    if (run == run_)
        return;
    run_ = run;
    delete robot_;
    robot_ = nullptr;
    if (!run_)
        return;
    const VehicleParams& v = run_->config.vehicle;
    robot_ = new RobotItem(root());
    RobotItem::Geometry geo;
    geo.lf = v.lf;
    geo.wheelbase = v.wheelbase();
    geo.track = v.track;
    geo.bodyLength = v.bodyLength;
    if (context.mission)
        geo.tyreWidth = context.mission->settings.vehicle.tyreWidth;
    robot_->setGeometry(geo);
    setTime(tS_);
}

void RobotLayer::setTime(double tS)
{
    tS_ = tS;
    if (!robot_)
        return;
    const auto& smp = run_->samples;
    const double t = std::clamp(tS, smp.front().t, smp.back().t);
    // Samples come at a constant period: find the pair around t directly, then interpolate.
    const double period = smp.size() > 1 ? (smp.back().t - smp.front().t) / static_cast<double>(smp.size() - 1) : 1.0;
    std::size_t i = period > 0 ? static_cast<std::size_t>(std::floor((t - smp.front().t) / period)) : 0;
    i = std::min(i, smp.size() - 1);
    const std::size_t j = std::min(i + 1, smp.size() - 1);
    const double span = smp[j].t - smp[i].t;
    const double a = span > 0 ? std::clamp((t - smp[i].t) / span, 0.0, 1.0) : 0.0;
    auto lerp = [a](double x, double y) { return x + a * (y - x); };
    // psi is continuous along the run (SimSample), so it interpolates without wrapping.
    robot_->setState(lerp(smp[i].pose.x(), smp[j].pose.x()), lerp(smp[i].pose.y(), smp[j].pose.y()),
                     lerp(smp[i].pose.z(), smp[j].pose.z()), lerp(smp[i].deltaF, smp[j].deltaF),
                     lerp(smp[i].deltaR, smp[j].deltaR));
}

std::optional<std::array<double, 3>> RobotLayer::pose() const
{
    if (!robot_)
        return std::nullopt;
    return std::array<double, 3>{robot_->pos().x(), robot_->pos().y(), robot_->rotation() * std::numbers::pi / 180.0};
}

void RobotLayer::drawLegendSymbol(QPainter* painter, const QPointF& s) const
{
    QColor fill = mapcolors::simulated();
    fill.setAlpha(90);
    painter->setPen(QPen(mapcolors::simulated().darker(150), 1.0));
    painter->setBrush(fill);
    painter->drawRect(QRectF(s.x() - 11, s.y() - 5, 22, 10));
}

QString RobotLayer::toolTipAt(const QPointF& scenePos, double) const
{
    if (!robot_ || !robot_->contains(robot_->mapFromScene(scenePos)))
        return {};
    const VehicleParams& v = run_->config.vehicle;
    return tr("The robot, to scale (body %1 m x %2 m), at the playback time").arg(v.bodyLength, 0, 'f', 2).arg(v.track, 0, 'f', 2);
}

}  // namespace sp::map
