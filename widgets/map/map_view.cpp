#include "map_view.h"

#include "commands.h"
#include "live_robot_item.h"
#include "map_items.h"
#include "map_palette.h"
#include "mission_document.h"
#include "sim/sim_result.h"

#include <QGestureEvent>
#include <QGraphicsPathItem>
#include <QGraphicsPolygonItem>
#include <QGraphicsScene>
#include <QGraphicsSimpleTextItem>
#include <QKeyEvent>
#include <QMouseEvent>
#include <QPainter>
#include <QPainterPath>
#include <QScrollBar>
#include <QWheelEvent>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace sp {

namespace {

using map::MarkerItem;

QPointF qp(const Eigen::Vector2d& v)
{
    return {v.x(), v.y()};
}

Eigen::Vector2d ev(const QPointF& p)
{
    return {p.x(), p.y()};
}

QPen cosmeticPen(const QColor& colour, double width, Qt::PenStyle style = Qt::SolidLine)
{
    QPen pen(colour, width, style, Qt::RoundCap, Qt::RoundJoin);
    pen.setCosmetic(true);
    return pen;
}

// The edge of a bed on one side (+1 left of start -> end, -1 right), offset sideways by `extra`.
std::pair<Eigen::Vector2d, Eigen::Vector2d> bedEdge(const Bed& bed, double side, double extra = 0.0)
{
    const Eigen::Vector2d dir = (bed.end - bed.start).normalized();
    const Eigen::Vector2d n(-dir.y(), dir.x());
    const Eigen::Vector2d off = n * side * (bed.width / 2 + extra);
    return {bed.start + off, bed.end + off};
}

QPolygonF quad(const std::pair<Eigen::Vector2d, Eigen::Vector2d>& a, const std::pair<Eigen::Vector2d, Eigen::Vector2d>& b)
{
    // Order b so that the polygon does not cross itself whatever the beds' driving directions.
    const bool flip = (b.first - a.second).norm() < (b.second - a.second).norm();
    const Eigen::Vector2d b1 = flip ? b.first : b.second;
    const Eigen::Vector2d b2 = flip ? b.second : b.first;
    return QPolygonF({qp(a.first), qp(a.second), qp(b1), qp(b2)});
}

/// A polyline through the points, skipping those closer than minStepM (m) to the last one kept:
/// a run has tens of thousands of samples, far more than the map's pixels resolve, and the map
/// repaints at every playback frame.
template <typename PointOf>
QPainterPath thinnedPath(std::size_t n, PointOf pointOf, double minStepM)
{
    QPainterPath path;
    if (n == 0)
        return path;
    QPointF last = pointOf(0);
    path.moveTo(last);
    for (std::size_t i = 1; i < n; ++i) {
        const QPointF p = pointOf(i);
        const QPointF d = p - last;
        if (d.x() * d.x() + d.y() * d.y() >= minStepM * minStepM || i + 1 == n) {
            path.lineTo(p);
            last = p;
        }
    }
    return path;
}

constexpr double kSimStepM = 0.03;

QString niceLength(double m)
{
    if (m >= 1000.0)
        return QObject::tr("%1 km").arg(m / 1000.0);
    if (m >= 1.0)
        return QObject::tr("%1 m").arg(m);
    return QObject::tr("%1 cm").arg(m * 100.0);
}

}  // namespace

MapView::MapView(MissionDocument* doc, QWidget* parent)
    : QGraphicsView(parent)
    , doc_(doc)
    , scene_(new QGraphicsScene(this))
{
    setScene(scene_);
    for (int i = 0; i < kLayerCount; ++i) {
        auto* layer = new map::LayerItem;
        layer->setZValue(i);
        if (static_cast<Layer>(i) == Layer::SimPath || static_cast<Layer>(i) == Layer::SimWheelTracks)
            layer->setZValue(static_cast<int>(Layer::Wheels) + 0.5);  // over the plan, under the markers

        scene_->addItem(layer);
        layers_[static_cast<std::size_t>(i)] = layer;
        visible_[static_cast<std::size_t>(i)] = true;
    }
    setRenderHint(QPainter::Antialiasing);
    setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    setVerticalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    setTransformationAnchor(QGraphicsView::AnchorUnderMouse);
    setViewportUpdateMode(QGraphicsView::FullViewportUpdate);  // the overlay is drawn in viewport coordinates
    setMouseTracking(true);
    setFocusPolicy(Qt::StrongFocus);
    viewport()->grabGesture(Qt::PinchGesture);
    grabGesture(Qt::PinchGesture);
    setTransform(QTransform::fromScale(20.0, -20.0));  // y up: north is up on screen
    setToolTip(QString());
    connect(doc_, &MissionDocument::changed, this, &MapView::rebuild);
    rebuild();
}

QString MapView::layerName(Layer layer)
{
    switch (layer) {
    case Layer::Beds: return tr("Beds");
    case Layer::Furrows: return tr("Furrows");
    case Layer::Boundary: return tr("Headland boundary");
    case Layer::Path: return tr("Planned path");
    case Layer::WheelTracks: return tr("Planned wheel tracks (±w/2)");
    case Layer::Wheels: return tr("Four wheels (±L/2, ±w/2)");
    case Layer::Generated: return tr("Generated points");
    case Layer::Anchors: return tr("Surveyed anchors");
    case Layer::Violations: return tr("Check errors / warnings");
    case Layer::SimPath: return tr("Simulated path (faded: previous run)");
    case Layer::SimWheelTracks: return tr("Simulated wheel tracks");
    case Layer::Robot: return tr("Robot");
    case Layer::LiveRobot: return tr("Robot (live)");
    }
    return {};
}

void MapView::setLayerVisible(Layer layer, bool visible)
{
    const auto i = static_cast<std::size_t>(layer);
    visible_[i] = visible;
    layers_[i]->setVisible(visible);
    viewport()->update();
}

bool MapView::isLayerVisible(Layer layer) const
{
    return visible_[static_cast<std::size_t>(layer)];
}

void MapView::setAddMode(bool on)
{
    addMode_ = on;
    viewport()->setCursor(on ? Qt::CrossCursor : Qt::ArrowCursor);
}

int MapView::itemCount(Layer layer) const
{
    return static_cast<int>(layers_[static_cast<std::size_t>(layer)]->childItems().size());
}

void MapView::clearLayer(Layer layer)
{
    const auto children = layers_[static_cast<std::size_t>(layer)]->childItems();
    for (QGraphicsItem* item : children)
        delete item;
}

void MapView::addToLayer(Layer layer, QGraphicsItem* item)
{
    item->setParentItem(layers_[static_cast<std::size_t>(layer)]);
}

void MapView::rebuild()
{
    for (int i = 0; i < kLayerCount; ++i) {
        const auto layer = static_cast<Layer>(i);
        if (layer != Layer::SimPath && layer != Layer::SimWheelTracks && layer != Layer::Robot && layer != Layer::LiveRobot)
            clearLayer(layer);
    }
    const Mission* mission = doc_->mission();
    QRectF bounds;

    if (mission) {
        const FieldModel& field = mission->field;
        const auto& beds = field.beds();
        for (const Bed& bed : beds) {
            auto* item = new QGraphicsPolygonItem(quad(bedEdge(bed, 1.0), bedEdge(bed, -1.0)));
            item->setBrush(mapcolors::bed());
            item->setPen(cosmeticPen(mapcolors::bed().darker(120), 1.0));
            item->setToolTip(tr("Bed %1: %2 m long, %3 m wide")
                                 .arg(&bed - beds.data() + 1)
                                 .arg(bed.length(), 0, 'f', 2)
                                 .arg(bed.width, 0, 'f', 2));
            addToLayer(Layer::Beds, item);
        }
        const double wp = field.params().wp;
        auto addFurrow = [&](const QPolygonF& poly) {
            auto* item = new QGraphicsPolygonItem(poly);
            item->setBrush(mapcolors::furrow());
            item->setPen(Qt::NoPen);
            item->setToolTip(tr("Furrow, %1 m wide").arg(wp, 0, 'f', 3));
            addToLayer(Layer::Furrows, item);
        };
        for (std::size_t i = 0; i < beds.size(); ++i) {
            const Bed& bed = beds[i];
            if (i + 1 < beds.size()) {
                const Bed& next = beds[i + 1];
                const double side = bed.lateralOffset(next.start) >= 0 ? 1.0 : -1.0;
                const double nextSide = next.lateralOffset(bed.start) >= 0 ? 1.0 : -1.0;
                addFurrow(quad(bedEdge(bed, side), bedEdge(next, nextSide)));
            }
            // One furrow beyond each outermost bed, as the field boundary has it.
            const bool first = i == 0, last = i + 1 == beds.size();
            if (first || last) {
                double sides[2] = {1.0, -1.0};
                for (double s : sides) {
                    bool outer = beds.size() == 1;
                    if (!outer && first)
                        outer = (bed.lateralOffset(beds[1].start) >= 0) != (s > 0);
                    if (!outer && last && beds.size() > 1)
                        outer = outer || (bed.lateralOffset(beds[i - 1].start) >= 0) != (s > 0);
                    if (outer)
                        addFurrow(quad(bedEdge(bed, s), bedEdge(bed, s, wp)));
                }
            }
        }

        QPolygonF boundary;
        for (const auto& v : field.boundary())
            boundary << qp(v);
        auto* boundaryItem = new QGraphicsPolygonItem(boundary);
        boundaryItem->setPen(cosmeticPen(mapcolors::boundary(), 1.5, Qt::DashLine));
        boundaryItem->setBrush(Qt::NoBrush);
        boundaryItem->setToolTip(tr("Field boundary: headland %1 m beyond the bed ends").arg(field.params().wb, 0, 'f', 2));
        addToLayer(Layer::Boundary, boundaryItem);
        bounds = boundary.boundingRect();

        // Path and wheel tracks sampled from the spline; wheel tracks at +/- w/2 along the normal.
        const CubicSpline& spline = mission->path.spline;
        const double halfTrack = mission->settings.vehicle.track / 2.0;
        const double halfBase = mission->settings.vehicle.wheelbase / 2.0;
        QPainterPath path, left, right;
        std::array<QPainterPath, 4> wheels;  // front-left, front-right, rear-left, rear-right
        const auto& times = spline.knotTimes();
        bool firstPoint = true;
        for (std::size_t s = 0; s + 1 < times.size(); ++s) {
            constexpr int kSamples = 48;
            for (int k = (s == 0 ? 0 : 1); k <= kSamples; ++k) {
                const double t = times[s] + (times[s + 1] - times[s]) * k / kSamples;
                const SplineSample sm = spline.sample(t);
                const Eigen::Vector2d n(-std::sin(sm.heading), std::cos(sm.heading));
                const QPointF p = qp(sm.position), l = qp(sm.position + n * halfTrack), r = qp(sm.position - n * halfTrack);
                const Eigen::Vector2d ahead(std::cos(sm.heading), std::sin(sm.heading));
                const std::array<QPointF, 4> w = {qp(sm.position + ahead * halfBase + n * halfTrack),
                                                  qp(sm.position + ahead * halfBase - n * halfTrack),
                                                  qp(sm.position - ahead * halfBase + n * halfTrack),
                                                  qp(sm.position - ahead * halfBase - n * halfTrack)};
                for (std::size_t k2 = 0; k2 < 4; ++k2) {
                    if (firstPoint)
                        wheels[k2].moveTo(w[k2]);
                    else
                        wheels[k2].lineTo(w[k2]);
                }
                if (firstPoint) {
                    path.moveTo(p);
                    left.moveTo(l);
                    right.moveTo(r);
                    firstPoint = false;
                } else {
                    path.lineTo(p);
                    left.lineTo(l);
                    right.lineTo(r);
                }
            }
        }
        auto* pathItem = new QGraphicsPathItem(path);
        pathItem->setPen(cosmeticPen(mapcolors::path(), 2.0));
        pathItem->setToolTip(tr("Planned path: %1 s").arg(spline.duration(), 0, 'f', 1));
        addToLayer(Layer::Path, pathItem);
        for (const QPainterPath* track : {&left, &right}) {
            auto* item = new QGraphicsPathItem(*track);
            item->setPen(cosmeticPen(track == &left ? mapcolors::leftWheel() : mapcolors::rightWheel(), 1.5, Qt::DashLine));
            item->setToolTip(track == &left ? tr("Planned left wheel track (%1 m left of the path)").arg(halfTrack, 0, 'f', 3)
                                            : tr("Planned right wheel track (%1 m right of the path)").arg(halfTrack, 0, 'f', 3));
            addToLayer(Layer::WheelTracks, item);
        }
        const QString wheelNames[4] = {tr("front-left"), tr("front-right"), tr("rear-left"), tr("rear-right")};
        for (std::size_t k = 0; k < 4; ++k) {
            auto* item = new QGraphicsPathItem(wheels[k]);
            QColor c = k % 2 == 0 ? mapcolors::leftWheel() : mapcolors::rightWheel();
            c.setAlpha(150);
            item->setPen(cosmeticPen(c, 1.0, Qt::DotLine));
            item->setToolTip(tr("Trace of the %1 wheel: %2 m along the body and %3 m sideways from the path")
                                 .arg(wheelNames[k])
                                 .arg(halfBase, 0, 'f', 3)
                                 .arg(halfTrack, 0, 'f', 3));
            addToLayer(Layer::Wheels, item);
        }

        // The paper's style has a handful of generated points (p2, p4-p6, p8), each worth a label.
        // The straight-rows style puts a spline knot every 0.1 m along its turns: those are drawn
        // as small unlabelled markers (their tooltips stay), or the labels would bury the turn.
        const bool denseKnots = mission->settings.pathStyle == PathStyle::StraightRows;
        for (const PathPoint& pt : mission->path.points) {
            if (pt.origin == PointOrigin::Anchor)
                continue;
            const bool uturn = pt.origin == PointOrigin::UTurn;
            auto* m = new MarkerItem(uturn ? MarkerItem::Shape::Diamond : MarkerItem::Shape::Square, mapcolors::generated(),
                                     denseKnots ? 2.5 : 5.0);
            m->setPos(qp(pt.position));
            m->setData(map::kKindKey, map::kGeneratedKind);
            m->setToolTip(tr("%1: generated %2 point of row %3\nlocal x %4 m, y %5 m")
                              .arg(pt.label, uturn ? tr("U-turn") : tr("mid-row"))
                              .arg(pt.row + 1)
                              .arg(pt.position.x(), 0, 'f', 3)
                              .arg(pt.position.y(), 0, 'f', 3));
            if (!denseKnots) {
                auto* label = new QGraphicsSimpleTextItem(pt.label, m);
                label->setBrush(mapcolors::generated().darker(170));
                label->setPos(11, -2);  // clear of a finding marker drawn on the same knot
            }
            addToLayer(Layer::Generated, m);
        }

        for (const PathFinding& f : mission->report.findings) {
            const bool error = f.severity == PathFinding::Severity::Error;
            auto* m = new MarkerItem(error ? MarkerItem::Shape::CrossInRing : MarkerItem::Shape::Triangle, mapcolors::violation(), 8.0);
            m->setPos(qp(f.position));
            m->setData(map::kKindKey, map::kFindingKind);
            const Projected p = doc_->localToProjected(f.position);
            m->setToolTip(tr("%1: %2\nat t = %3 s, local x %4 m, y %5 m (E %6 m, N %7 m)")
                              .arg(error ? tr("Error") : tr("Warning"), f.message)
                              .arg(f.tS, 0, 'f', 2)
                              .arg(f.position.x(), 0, 'f', 2)
                              .arg(f.position.y(), 0, 'f', 2)
                              .arg(p.easting, 0, 'f', 2)
                              .arg(p.northing, 0, 'f', 2));
            addToLayer(Layer::Violations, m);
        }
    }

    const auto& anchors = doc_->anchors().anchors;
    for (std::size_t i = 0; i < anchors.size(); ++i) {
        Eigen::Vector2d local;
        if (mission && mission->projected.size() == anchors.size()) {
            local = mission->frame().toLocal(mission->projected[i]);
        } else if (auto l = doc_->geodeticToLocal(anchors[i].position)) {
            local = *l;
        } else {
            continue;
        }
        auto* m = new MarkerItem(MarkerItem::Shape::Circle, mapcolors::anchor(), 6.5);
        m->setPos(qp(local));
        m->setData(map::kKindKey, map::kAnchorKind);
        m->setData(map::kIndexKey, static_cast<int>(i));
        m->setHighlighted(static_cast<int>(i) == selected_);
        m->setCursor(Qt::OpenHandCursor);
        m->setToolTip(tr("Surveyed anchor %1 (%2)\nlat %3°, lon %4°\ndrag to move, Delete to remove")
                          .arg(anchors[i].name, toString(anchors[i].fix))
                          .arg(anchors[i].position.latDeg, 0, 'f', 9)
                          .arg(anchors[i].position.lonDeg, 0, 'f', 9));
        auto* label = new QGraphicsSimpleTextItem(anchors[i].name, m);
        QFont f = label->font();
        f.setBold(true);
        label->setFont(f);
        label->setBrush(mapcolors::anchor().darker(130));
        label->setPos(8, -20);
        addToLayer(Layer::Anchors, m);
        bounds = bounds.isNull() ? QRectF(qp(local), QSizeF(0.01, 0.01)) : bounds.united(QRectF(qp(local), QSizeF(0.01, 0.01)));
    }
    if (selected_ >= static_cast<int>(anchors.size()))
        selected_ = -1;

    const bool firstField = fieldRect_.isNull() && !bounds.isNull();
    if (!bounds.isNull())
        fieldRect_ = bounds;
    if (firstField)
        fitToField();
    viewport()->update();
}

std::vector<MapView::Layer> MapView::legendLayers() const
{
    std::vector<Layer> shown;
    for (int i = 0; i < kLayerCount; ++i)
        if (visible_[static_cast<std::size_t>(i)] && itemCount(static_cast<Layer>(i)) > 0)
            shown.push_back(static_cast<Layer>(i));
    return shown;
}

QSizeF MapView::legendBoxSize(const QFontMetrics& fm, const std::vector<Layer>& shown)
{
    if (shown.empty())
        return {};
    int textW = 0;
    for (Layer l : shown)
        textW = std::max(textW, fm.horizontalAdvance(layerName(l)));
    const int rowH = std::max(fm.height(), 18) + 4;
    return {static_cast<double>(textW + 56), static_cast<double>(rowH * static_cast<int>(shown.size()) + 12)};
}

void MapView::refitIfLegendChanged()
{
    if (!userAdjusted_ && static_cast<int>(legendLayers().size()) != fittedLegendRows_)
        fitToField();
}

void MapView::fitToField()
{
    if (fieldRect_.isNull())
        return;
    const double margin = std::max({fieldRect_.width(), fieldRect_.height(), 1.0});
    scene_->setSceneRect(fieldRect_.adjusted(-20 * margin, -20 * margin, 20 * margin, 20 * margin));
    const QRectF r = fieldRect_.adjusted(-0.5, -0.5, 0.5, 0.5);
    const QSizeF vp = viewport()->size();
    // The field goes where neither the legend (bottom right) nor the scale bar and north arrow
    // (drawForeground) cover it: left of the legend, or above it, whichever shows it larger.
    const std::vector<Layer> shown = legendLayers();
    fittedLegendRows_ = static_cast<int>(shown.size());
    const QSizeF legend = legendBoxSize(QFontMetrics(viewport()->font()), shown);
    const double gap = 8.0;
    const double legendW = legend.isEmpty() ? 0.0 : legend.width() + 14.0 + gap;   // box 14 px from the edge
    const double legendH = legend.isEmpty() ? 0.0 : legend.height() + 12.0 + gap;  // box 12 px from the bottom
    const double decorW = 80.0;   // the north arrow, top right
    const double decorH = 104.0;  // the north arrow (and the scale bar when it goes to the top)
    const double barH = 64.0;     // the scale bar, bottom left
    // Beside the legend: the scale bar goes to the top when the legend leaves it no room below
    // (drawForeground), so reserve it there.
    const bool barOnTop = vp.width() - legend.width() - 14.0 < 20.0 + 150.0 + 30.0 + QFontMetrics(viewport()->font()).horizontalAdvance(QStringLiteral("0000 m"));
    const QRectF beside(gap, barOnTop ? decorH : gap, vp.width() - std::max(legendW, decorW) - gap,
                        vp.height() - (barOnTop ? decorH : gap) - (barOnTop ? gap : barH));
    const QRectF above(gap, decorH, vp.width() - 2.0 * gap, vp.height() - decorH - std::max(legendH, barH));
    auto scaleFor = [&r](const QRectF& box) {
        return box.width() < 1.0 || box.height() < 1.0 ? 0.0 : std::min(box.width() / r.width(), box.height() / r.height());
    };
    const bool useAbove = scaleFor(above) > scaleFor(beside);
    const QRectF box = useAbove ? above : beside;
    double s = scaleFor(box);
    if (s <= 0.0)  // a tiny view: the whole viewport, under whatever covers it
        s = std::min(std::max(1.0, vp.width()) / r.width(), std::max(1.0, vp.height()) / r.height());
    s = std::max(1e-6, s);
    setTransform(QTransform::fromScale(s, -s));
    // The field's centre on the box's centre (the view flips y).
    const QPointF shift = QPointF(vp.width() / 2.0, vp.height() / 2.0) - box.center();
    centerOn(r.center() + QPointF(shift.x() / s, -shift.y() / s));
    userAdjusted_ = false;
}

void MapView::centreOn(const QPointF& local)
{
    centerOn(local);
}

void MapView::setSimulatedRun(std::shared_ptr<const SimResult> run, std::shared_ptr<const SimResult> ghost)
{
    setSimulatedRun(std::move(run), std::move(ghost), nullptr, nullptr);
}

void MapView::setSimulatedRun(std::shared_ptr<const SimResult> run, std::shared_ptr<const SimResult> ghost,
                              std::shared_ptr<const SimulatedPaths> runPaths, std::shared_ptr<const SimulatedPaths> ghostPaths)
{
    // The previous run's geometry is usually the ghost's now: kept, not made again.
    auto pathsOf = [this](const std::shared_ptr<const SimResult>& r, std::shared_ptr<const SimulatedPaths> given) {
        if (!r || given)
            return r ? given : nullptr;
        if (r == run_ && runPaths_)
            return runPaths_;
        if (r == ghost_ && ghostPaths_)
            return ghostPaths_;
        return prepareSimulatedPaths(*r);
    };
    auto rp = pathsOf(run, std::move(runPaths));
    auto gp = pathsOf(ghost, std::move(ghostPaths));
    run_ = std::move(run);
    ghost_ = std::move(ghost);
    runPaths_ = std::move(rp);
    ghostPaths_ = std::move(gp);
    rebuildSimulation();
}

std::shared_ptr<const SimulatedPaths> MapView::prepareSimulatedPaths(const SimResult& run)
{
    auto out = std::make_shared<SimulatedPaths>();
    const auto& smp = run.samples;
    if (smp.empty())
        return out;
    out->centre = thinnedPath(smp.size(), [&](std::size_t i) { return QPointF(smp[i].pose.x(), smp[i].pose.y()); }, kSimStepM);
    // The wheels' contact points sit lf ahead of and L - lf behind the centre of gravity, w/2 to
    // either side, as simulate() annotates the lane margins.
    std::vector<double> c(smp.size()), sn(smp.size());
    for (std::size_t i = 0; i < smp.size(); ++i) {
        c[i] = std::cos(smp[i].pose.z());
        sn[i] = std::sin(smp[i].pose.z());
    }
    const VehicleParams& v = run.config.vehicle;
    const double offsets[2] = {v.lf, -v.lr};
    for (int axle = 0; axle < 2; ++axle) {
        for (int side = 0; side < 2; ++side) {
            const double lateral = side == 0 ? 0.5 * v.track : -0.5 * v.track;
            const double ahead = offsets[axle];
            out->wheels[static_cast<std::size_t>(2 * axle + side)] = thinnedPath(
                smp.size(),
                [&](std::size_t i) {
                    return QPointF(smp[i].pose.x() + c[i] * ahead - sn[i] * lateral, smp[i].pose.y() + sn[i] * ahead + c[i] * lateral);
                },
                kSimStepM);
        }
    }
    return out;
}

void MapView::rebuildSimulation()
{
    clearLayer(Layer::SimPath);
    clearLayer(Layer::SimWheelTracks);
    clearLayer(Layer::Robot);
    robot_ = nullptr;
    if (ghost_ && !ghost_->samples.empty() && ghostPaths_) {
        auto* item = new map::PolylineItem(ghostPaths_->centre, cosmeticPen(mapcolors::ghost(), 3.0));
        item->setZValue(-1);
        item->setToolTip(tr("Previous run: simulated path of the centre of gravity"));
        addToLayer(Layer::SimPath, item);
    }
    if (run_ && !run_->samples.empty() && runPaths_) {
        const auto& smp = run_->samples;
        auto* item = new map::PolylineItem(runPaths_->centre, cosmeticPen(mapcolors::simulated(), 2.0));
        item->setToolTip(tr("Simulated path of the centre of gravity: %1 s").arg(smp.back().t, 0, 'f', 1));
        addToLayer(Layer::SimPath, item);

        const VehicleParams& v = run_->config.vehicle;
        const QString names[4] = {tr("front-left"), tr("front-right"), tr("rear-left"), tr("rear-right")};
        for (std::size_t w = 0; w < 4; ++w) {
            auto* track = new map::PolylineItem(runPaths_->wheels[w], cosmeticPen(w % 2 == 0 ? mapcolors::leftWheel() : mapcolors::rightWheel(), 1.2));
            track->setToolTip(tr("Simulated track of the %1 wheel").arg(names[w]));
            addToLayer(Layer::SimWheelTracks, track);
        }

        robot_ = new map::RobotItem;
        map::RobotItem::Geometry geo;
        geo.lf = v.lf;
        geo.wheelbase = v.wheelbase();
        geo.track = v.track;
        geo.bodyLength = v.bodyLength;
        if (const Mission* m = doc_->mission())
            geo.tyreWidth = m->settings.vehicle.tyreWidth;
        robot_->setGeometry(geo);
        robot_->setToolTip(tr("The robot, to scale (body %1 m x %2 m), at the playback time")
                               .arg(v.bodyLength, 0, 'f', 2)
                               .arg(v.track, 0, 'f', 2));
        addToLayer(Layer::Robot, robot_);
        setRobotTime(robotT_);
    }
    refitIfLegendChanged();
    viewport()->update();
}

void MapView::setRobotTime(double tS)
{
    robotT_ = tS;
    if (!robot_ || !run_ || run_->samples.empty())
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
    if (follow_)
        centerOn(robot_->pos());
    viewport()->update();
}

std::optional<std::array<double, 3>> MapView::robotPose() const
{
    if (!robot_)
        return std::nullopt;
    return std::array<double, 3>{robot_->pos().x(), robot_->pos().y(), robot_->rotation() * std::numbers::pi / 180.0};
}

void MapView::setFollowRobot(bool on)
{
    follow_ = on;
    if (on && robot_) {
        userAdjusted_ = true;  // a resize keeps following instead of fitting the field
        centerOn(robot_->pos());
    }
}

void MapView::setLiveRobotFix(const QPointF& local, std::optional<double> psi)
{
    if (!live_) {
        live_ = new map::LiveRobotItem;
        live_->setToolTip(tr("The robot where its telemetry (GLOBAL_POSITION_INT) puts it, with its heading; "
                             "the trail fades over the last %n position(s), at least %1 m apart.",
                             nullptr, map::LiveRobotItem::kDefaultMaxPoints)
                              .arg(map::LiveRobotItem::kDefaultMinStepM, 0, 'f', 2));
        addToLayer(Layer::LiveRobot, live_);
    }
    live_->addFix(local, psi);
    viewport()->update();
}

void MapView::setLiveRobotStale(bool stale)
{
    if (live_)
        live_->setStale(stale);
}

void MapView::clearLiveRobot()
{
    clearLayer(Layer::LiveRobot);
    live_ = nullptr;
    viewport()->update();
}

std::optional<QPointF> MapView::liveRobotPosition() const
{
    return live_ ? std::optional<QPointF>(live_->position()) : std::nullopt;
}

int MapView::liveTrailPoints() const
{
    return live_ ? live_->trailPoints() : 0;
}

double MapView::pixelsPerMetre() const
{
    return std::abs(transform().m11());
}

void MapView::zoomBy(double factor)
{
    const double ppm = pixelsPerMetre() * factor;
    if (ppm < 1e-3 || ppm > 1e5)
        return;
    scale(factor, factor);
    userAdjusted_ = true;
    viewport()->update();
}

void MapView::selectAnchor(int index)
{
    if (index == selected_)
        return;
    selected_ = index;
    for (QGraphicsItem* item : layers_[static_cast<std::size_t>(Layer::Anchors)]->childItems())
        static_cast<MarkerItem*>(item)->setHighlighted(item->data(map::kIndexKey).toInt() == index);
    emit anchorSelected(index);
}

QPoint MapView::anchorViewportPos(int index) const
{
    for (QGraphicsItem* item : layers_[static_cast<std::size_t>(Layer::Anchors)]->childItems()) {
        if (item->data(map::kIndexKey).toInt() == index)
            return mapFromScene(item->pos());
    }
    return {-1, -1};
}

int MapView::anchorAt(const QPoint& viewportPos) const
{
    if (!isLayerVisible(Layer::Anchors))
        return -1;
    const auto hits = items(viewportPos);
    for (QGraphicsItem* item : hits) {
        for (QGraphicsItem* it = item; it; it = it->parentItem()) {
            if (it->data(map::kKindKey).toInt() == map::kAnchorKind)
                return it->data(map::kIndexKey).toInt();
        }
    }
    return -1;
}

void MapView::dragAnchorTo(int index, const QPointF& local)
{
    if (index < 0 || index >= static_cast<int>(doc_->anchors().anchors.size()))
        return;
    const double h = doc_->anchors().anchors[static_cast<std::size_t>(index)].position.heightM;
    auto g = doc_->localToGeodetic(ev(local), h);
    if (!g) {
        emit message(g.error().toString());
        return;
    }
    if (auto ok = commands::moveAnchor(*doc_, index, *g, gesture_); !ok)
        emit message(ok.error().toString());
}

void MapView::addAnchorAt(const QPointF& scenePos)
{
    auto g = doc_->localToGeodetic(ev(scenePos));
    if (!g) {
        emit message(g.error().toString());
        return;
    }
    Anchor a;
    a.position = *g;
    a.fix = FixQuality::Unknown;
    if (auto ok = commands::addAnchor(*doc_, -1, a); !ok) {
        emit message(ok.error().toString());
        return;
    }
    selectAnchor(static_cast<int>(doc_->anchors().anchors.size()) - 1);
    emit message(tr("Added anchor %1 at local x %2 m, y %3 m.")
                     .arg(doc_->anchors().anchors.back().name)
                     .arg(scenePos.x(), 0, 'f', 2)
                     .arg(scenePos.y(), 0, 'f', 2));
}

bool MapView::event(QEvent* event)
{
    return pinch(event) || QGraphicsView::event(event);
}

bool MapView::viewportEvent(QEvent* event)
{
    return pinch(event) || QGraphicsView::viewportEvent(event);
}

bool MapView::pinch(QEvent* event)
{
    if (event->type() == QEvent::Gesture) {
        auto* ge = static_cast<QGestureEvent*>(event);
        if (auto* pinch = static_cast<QPinchGesture*>(ge->gesture(Qt::PinchGesture))) {
            if (pinch->changeFlags() & QPinchGesture::ScaleFactorChanged)
                zoomBy(pinch->scaleFactor());
            ge->accept(pinch);
            return true;
        }
    }
    return false;
}

void MapView::wheelEvent(QWheelEvent* event)
{
    const double steps = event->angleDelta().y() / 120.0;
    if (steps != 0.0)
        zoomBy(std::pow(1.25, steps));
    event->accept();
}

void MapView::mousePressEvent(QMouseEvent* event)
{
    if (event->button() != Qt::LeftButton) {
        QGraphicsView::mousePressEvent(event);
        return;
    }
    const QPoint pos = event->position().toPoint();
    const int hit = anchorAt(pos);
    if (hit >= 0) {
        selectAnchor(hit);
        dragging_ = hit;
        beginDrag();
        viewport()->setCursor(Qt::ClosedHandCursor);
    } else if (addMode_ || (event->modifiers() & Qt::ControlModifier)) {
        addAnchorAt(mapToScene(pos));
    } else {
        selectAnchor(-1);
        panning_ = true;
        panStart_ = pos;
        viewport()->setCursor(Qt::ClosedHandCursor);
    }
    event->accept();
}

void MapView::mouseMoveEvent(QMouseEvent* event)
{
    const QPoint pos = event->position().toPoint();
    const QPointF local = mapToScene(pos);
    CursorPosition c;
    c.local = local;
    c.projected = doc_->localToProjected(ev(local));
    if (auto g = doc_->localToGeodetic(ev(local)))
        c.geodetic = *g;
    emit cursorMoved(c);

    if (dragging_ >= 0) {
        dragAnchorTo(dragging_, local);
    } else if (panning_) {
        const QPoint d = pos - panStart_;
        panStart_ = pos;
        horizontalScrollBar()->setValue(horizontalScrollBar()->value() - d.x());
        verticalScrollBar()->setValue(verticalScrollBar()->value() - d.y());
        userAdjusted_ = true;
    }
    QGraphicsView::mouseMoveEvent(event);
}

void MapView::mouseReleaseEvent(QMouseEvent* event)
{
    if (event->button() == Qt::LeftButton) {
        dragging_ = -1;
        panning_ = false;
        viewport()->setCursor(addMode_ ? Qt::CrossCursor : Qt::ArrowCursor);
    }
    event->accept();
}

void MapView::keyPressEvent(QKeyEvent* event)
{
    switch (event->key()) {
    case Qt::Key_Delete:
    case Qt::Key_Backspace:
        if (selected_ >= 0) {
            const int index = selected_;
            selectAnchor(-1);
            if (auto ok = commands::deleteAnchor(*doc_, index); !ok)
                emit message(ok.error().toString());
        }
        return;
    case Qt::Key_Plus:
    case Qt::Key_Equal:
        zoomBy(1.25);
        return;
    case Qt::Key_Minus:
        zoomBy(0.8);
        return;
    case Qt::Key_Escape:
        selectAnchor(-1);
        setAddMode(false);
        return;
    default:
        break;
    }
    if (event->key() == Qt::Key_Left || event->key() == Qt::Key_Right || event->key() == Qt::Key_Up || event->key() == Qt::Key_Down)
        userAdjusted_ = true;
    QGraphicsView::keyPressEvent(event);  // arrow keys pan through the scroll bars
}

void MapView::resizeEvent(QResizeEvent* event)
{
    QGraphicsView::resizeEvent(event);
    if (!userAdjusted_)
        fitToField();
}

void MapView::drawBackground(QPainter* painter, const QRectF& rect)
{
    painter->fillRect(rect, mapcolors::background());
}

void MapView::drawForeground(QPainter* painter, const QRectF&)
{
    painter->save();
    painter->resetTransform();
    painter->setRenderHint(QPainter::Antialiasing);
    const QRect vp = viewport()->rect();
    QFont font = painter->font();
    const QFontMetrics fm(font);
    const int lineH = fm.height();

    // Legend: one line per visible layer that has something to show, with the symbol the map uses.
    std::vector<Layer> shown;
    for (int i = 0; i < kLayerCount; ++i)
        if (visible_[static_cast<std::size_t>(i)] && itemCount(static_cast<Layer>(i)) > 0)
            shown.push_back(static_cast<Layer>(i));
    int legendTextW = 0;
    for (Layer l : shown)
        legendTextW = std::max(legendTextW, fm.horizontalAdvance(layerName(l)));
    const double legendLeft = shown.empty() ? vp.width() : vp.width() - legendTextW - 70;

    // Scale bar: 1, 2 or 5 times a power of ten, close to 150 px. Bottom left, or top left when
    // the legend would cover it (a narrow map, as in the simulation view).
    const double ppm = pixelsPerMetre();
    if (ppm > 0) {
        const double target = 150.0 / ppm;
        const double p10 = std::pow(10.0, std::floor(std::log10(target)));
        double len = p10;
        for (double k : {1.0, 2.0, 5.0, 10.0})
            if (k * p10 <= target)
                len = k * p10;
        const double px = len * ppm;
        const bool onTop = legendLeft < 20 + px + 30 + fm.horizontalAdvance(QStringLiteral("0000 m"));
        const QPointF o(20, onTop ? lineH + 34 : vp.height() - 24);
        painter->setPen(Qt::NoPen);
        painter->setBrush(QColor(255, 255, 255, 210));
        painter->drawRoundedRect(QRectF(o.x() - 10, o.y() - lineH - 14, px + 20 + fm.horizontalAdvance(QStringLiteral("0000 m")), lineH + 26), 4, 4);
        painter->setPen(QPen(Qt::black, 2));
        painter->drawLine(o, o + QPointF(px, 0));
        painter->drawLine(o, o + QPointF(0, -8));
        painter->drawLine(o + QPointF(px, 0), o + QPointF(px, -8));
        painter->drawLine(o + QPointF(px / 2, 0), o + QPointF(px / 2, -5));
        painter->drawText(QPointF(o.x(), o.y() - 10), QStringLiteral("0"));
        painter->drawText(QPointF(o.x() + px - fm.horizontalAdvance(niceLength(len)) / 2.0, o.y() - 10), niceLength(len));
    }

    // North arrow (grid north of the mission CRS: the view is aligned with easting/northing).
    {
        const QPointF c(vp.width() - 40, 60);
        painter->setPen(Qt::NoPen);
        painter->setBrush(QColor(255, 255, 255, 210));
        painter->drawEllipse(c, 28, 28);
        painter->setBrush(Qt::black);
        painter->drawPolygon(QPolygonF({c + QPointF(0, -22), c + QPointF(9, 12), c + QPointF(0, 5), c + QPointF(-9, 12)}));
        painter->setPen(Qt::black);
        QFont bold = font;
        bold.setBold(true);
        painter->setFont(bold);
        const QString n = tr("N");
        painter->drawText(QPointF(c.x() - QFontMetrics(bold).horizontalAdvance(n) / 2.0, c.y() + 26 + lineH), n);
        painter->setFont(font);
    }

    if (!shown.empty()) {
        const int w = legendTextW;
        const int rowH = std::max(lineH, 18) + 4;
        const QRectF box(vp.width() - w - 70, vp.height() - rowH * static_cast<int>(shown.size()) - 24, w + 56,
                         rowH * static_cast<int>(shown.size()) + 12);
        painter->setPen(QPen(QColor(0, 0, 0, 60)));
        painter->setBrush(QColor(255, 255, 255, 225));
        painter->drawRoundedRect(box, 4, 4);
        double y = box.top() + 6 + rowH / 2.0;
        for (Layer l : shown) {
            const QPointF s(box.left() + 20, y);
            switch (l) {
            case Layer::Beds:
                painter->setPen(Qt::NoPen);
                painter->setBrush(mapcolors::bed());
                painter->drawRect(QRectF(s.x() - 10, s.y() - 6, 20, 12));
                break;
            case Layer::Furrows:
                painter->setPen(Qt::NoPen);
                painter->setBrush(mapcolors::furrow().darker(105));
                painter->drawRect(QRectF(s.x() - 10, s.y() - 6, 20, 12));
                break;
            case Layer::Boundary:
                painter->setPen(QPen(mapcolors::boundary(), 1.5, Qt::DashLine));
                painter->drawLine(s - QPointF(10, 0), s + QPointF(10, 0));
                break;
            case Layer::Path:
                painter->setPen(QPen(mapcolors::path(), 2.0));
                painter->drawLine(s - QPointF(10, 0), s + QPointF(10, 0));
                break;
            case Layer::WheelTracks:
                // Left above right, as they lie when driving north.
                painter->setPen(QPen(mapcolors::leftWheel(), 1.5, Qt::DashLine));
                painter->drawLine(s - QPointF(10, 3), s + QPointF(10, -3));
                painter->setPen(QPen(mapcolors::rightWheel(), 1.5, Qt::DashLine));
                painter->drawLine(s - QPointF(10, -3), s + QPointF(10, 3));
                break;
            case Layer::Wheels: {
                QColor l = mapcolors::leftWheel(), r = mapcolors::rightWheel();
                l.setAlpha(150);
                r.setAlpha(150);
                painter->setPen(QPen(l, 1.0, Qt::DotLine));
                painter->drawLine(s - QPointF(10, 3), s + QPointF(10, -3));
                painter->setPen(QPen(r, 1.0, Qt::DotLine));
                painter->drawLine(s - QPointF(10, -3), s + QPointF(10, 3));
                break;
            }
            case Layer::SimPath:
                painter->setPen(QPen(mapcolors::ghost(), 3.0));
                painter->drawLine(s - QPointF(10, 4), s + QPointF(10, 4));
                painter->setPen(QPen(mapcolors::simulated(), 2.0));
                painter->drawLine(s - QPointF(10, -2), s + QPointF(10, -2));
                break;
            case Layer::SimWheelTracks:
                painter->setPen(QPen(mapcolors::leftWheel(), 1.5));
                painter->drawLine(s - QPointF(10, 3), s + QPointF(10, 3));
                painter->setPen(QPen(mapcolors::rightWheel(), 1.5));
                painter->drawLine(s - QPointF(10, -3), s + QPointF(10, -3));
                break;
            case Layer::Robot: {
                QColor fill = mapcolors::simulated();
                fill.setAlpha(90);
                painter->setPen(QPen(mapcolors::simulated().darker(150), 1.0));
                painter->setBrush(fill);
                painter->drawRect(QRectF(s.x() - 11, s.y() - 5, 22, 10));
                break;
            }
            case Layer::LiveRobot: {
                QColor trail = map::liveRobotColour();
                trail.setAlpha(140);
                painter->setPen(QPen(trail, 2.5));
                painter->drawLine(s - QPointF(12, 0), s);
                map::LiveRobotMarker m;
                m.setHeading(0.0);
                painter->save();
                painter->translate(s + QPointF(2, 0));
                painter->scale(0.6, 0.6);
                m.paint(painter, nullptr, nullptr);
                painter->restore();
                break;
            }
            case Layer::Generated: {
                MarkerItem m(MarkerItem::Shape::Diamond, mapcolors::generated(), 5.0);
                painter->save();
                painter->translate(s - QPointF(5, 0));
                m.paint(painter, nullptr, nullptr);
                painter->restore();
                MarkerItem q(MarkerItem::Shape::Square, mapcolors::generated(), 5.0);
                painter->save();
                painter->translate(s + QPointF(7, 0));
                q.paint(painter, nullptr, nullptr);
                painter->restore();
                break;
            }
            case Layer::Anchors: {
                MarkerItem m(MarkerItem::Shape::Circle, mapcolors::anchor(), 6.0);
                painter->save();
                painter->translate(s);
                m.paint(painter, nullptr, nullptr);
                painter->restore();
                break;
            }
            case Layer::Violations: {
                MarkerItem m(MarkerItem::Shape::CrossInRing, mapcolors::violation(), 6.0);
                painter->save();
                painter->translate(s - QPointF(6, 0));
                m.paint(painter, nullptr, nullptr);
                painter->restore();
                MarkerItem w(MarkerItem::Shape::Triangle, mapcolors::violation(), 6.0);
                painter->save();
                painter->translate(s + QPointF(9, 0));
                w.paint(painter, nullptr, nullptr);
                painter->restore();
                break;
            }
            }
            painter->setPen(Qt::black);
            painter->drawText(QPointF(box.left() + 40, y + fm.ascent() / 2.0 - 1), layerName(l));
            y += rowH;
        }
    }

    // A failed plan is said on the map itself, where the user is looking.
    if (const auto& err = doc_->planError()) {
        const QString text = tr("Not planned: %1").arg(err->toString());
        const QRect r = fm.boundingRect(QRect(0, 0, vp.width() - 200, 200), Qt::TextWordWrap, text);
        const QRectF box(20, 16, r.width() + 24, r.height() + 16);
        painter->setPen(QPen(mapcolors::violation(), 2));
        painter->setBrush(QColor(255, 240, 240, 235));
        painter->drawRoundedRect(box, 4, 4);
        painter->setPen(mapcolors::violation().darker(130));
        painter->drawText(box.adjusted(12, 8, -12, -8), Qt::TextWordWrap, text);
    }
    painter->restore();
}

}  // namespace sp
