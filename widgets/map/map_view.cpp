#include "map_view.h"

#include "commands.h"
#include "label_placer.h"
#include "layers/anchors_layer.h"
#include "layers/field_layers.h"
#include "layers/findings_layer.h"
#include "layers/generated_points_layer.h"
#include "layers/live_robot_layer.h"
#include "layers/path_layer.h"
#include "layers/sim_run_layers.h"
#include "layers/wheel_tracks_layer.h"
#include "map_decorations.h"
#include "map_legend.h"
#include "map_palette.h"
#include "mission_document.h"
#include "plan_geometry.h"
#include "sim/sim_result.h"
#include "tools/add_anchor_tool.h"
#include "tools/drag_anchor_tool.h"
#include "tools/pan_tool.h"

#include <QGestureEvent>
#include <QGraphicsItem>
#include <QGraphicsScene>
#include <QHelpEvent>
#include <QGuiApplication>
#include <QKeyEvent>
#include <QLabel>
#include <QLineF>
#include <QLocale>
#include <QMouseEvent>
#include <QPainter>
#include <QPolygonF>
#include <QScrollBar>
#include <QTimer>
#include <QUndoStack>
#include <QToolTip>
#include <QWheelEvent>

#include <algorithm>
#include <cmath>

namespace sp {

namespace {

using map::Change;

// The plan's own layers: faded while the plan they show is of an earlier state.
constexpr std::array kPlanLayers = {MapView::Layer::Path, MapView::Layer::WheelTracks, MapView::Layer::Wheels,
                                    MapView::Layer::Generated, MapView::Layer::Violations};
// A plan in flight for less than this is not worth a fade (each move of a drag starts one).
constexpr int kFadeDelayMs = 300;

}  // namespace

MapView::MapView(MissionDocument* doc, QWidget* parent)
    : QGraphicsView(parent)
    , doc_(doc)
    , scene_(new QGraphicsScene(this))
    , dragTool_(std::make_unique<map::DragAnchorTool>(static_cast<map::MapToolHost&>(*this)))
    , addTool_(std::make_unique<map::AddAnchorTool>(static_cast<map::MapToolHost&>(*this)))
    , panTool_(std::make_unique<map::PanTool>(static_cast<map::MapToolHost&>(*this)))
    , fadeTimer_(new QTimer(this))
    , errorBar_(new QLabel(this))
{
    // The error bar sits in the viewport's top margin (updateErrorBar): it pushes the map down
    // instead of covering the anchors at the top of the field.
    errorBar_->setObjectName(QStringLiteral("mapErrorBar"));
    errorBar_->setWordWrap(true);
    errorBar_->setTextFormat(Qt::PlainText);
    errorBar_->setMargin(8);
    errorBar_->setAutoFillBackground(true);
    {
        QPalette pal = errorBar_->palette();
        pal.setColor(QPalette::Window, QColor(255, 240, 240));
        pal.setColor(QPalette::WindowText, mapcolors::violation().darker(130));
        errorBar_->setPalette(pal);
    }
    errorBar_->hide();
    // A few large items per layer: an index costs more than it saves.
    scene_->setItemIndexMethod(QGraphicsScene::NoIndex);
    setScene(scene_);
    auto z = [](Layer l) { return static_cast<double>(l); };
    // The simulated run lies over the plan and under the markers.
    const double simZ = z(Layer::Wheels) + 0.5;
    layers_[static_cast<std::size_t>(Layer::Beds)] = std::make_unique<map::BedsLayer>(scene_, z(Layer::Beds));
    layers_[static_cast<std::size_t>(Layer::Furrows)] = std::make_unique<map::FurrowsLayer>(scene_, z(Layer::Furrows));
    layers_[static_cast<std::size_t>(Layer::Boundary)] = std::make_unique<map::BoundaryLayer>(scene_, z(Layer::Boundary));
    layers_[static_cast<std::size_t>(Layer::Path)] = std::make_unique<map::PathLayer>(scene_, z(Layer::Path));
    layers_[static_cast<std::size_t>(Layer::WheelTracks)] = std::make_unique<map::WheelTracksLayer>(scene_, z(Layer::WheelTracks));
    layers_[static_cast<std::size_t>(Layer::Wheels)] = std::make_unique<map::WheelsLayer>(scene_, z(Layer::Wheels));
    layers_[static_cast<std::size_t>(Layer::Generated)] = std::make_unique<map::GeneratedPointsLayer>(scene_, z(Layer::Generated));
    layers_[static_cast<std::size_t>(Layer::Anchors)] = std::make_unique<map::AnchorsLayer>(scene_, z(Layer::Anchors));
    layers_[static_cast<std::size_t>(Layer::Violations)] = std::make_unique<map::FindingsLayer>(scene_, z(Layer::Violations));
    layers_[static_cast<std::size_t>(Layer::SimPath)] = std::make_unique<map::SimPathLayer>(scene_, simZ);
    layers_[static_cast<std::size_t>(Layer::SimWheelTracks)] = std::make_unique<map::SimWheelTracksLayer>(scene_, simZ);
    layers_[static_cast<std::size_t>(Layer::Robot)] = std::make_unique<map::RobotLayer>(scene_, z(Layer::Robot));
    layers_[static_cast<std::size_t>(Layer::LiveRobot)] = std::make_unique<map::LiveRobotLayer>(scene_, z(Layer::LiveRobot));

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

    fadeTimer_->setSingleShot(true);
    fadeTimer_->setInterval(kFadeDelayMs);
    connect(fadeTimer_, &QTimer::timeout, this, [this] { setFaded(showsLastGood_ || !doc_->planIsCurrent()); });
    connect(doc_, &MissionDocument::stateChanged, this, &MapView::stateChanged);
    // The path and wheel tracks are sampled and simplified with the plan, on the planning worker.
    doc_->setPlanDecorator([](const Mission& m) -> std::shared_ptr<const PlanDecoration> { return map::PlanGeometry::sample(m); });
    connect(doc_, &MissionDocument::planChanged, this, &MapView::planChanged);
    // A new document is shown whole once its plan is in, however the one before was zoomed.
    connect(doc_, &MissionDocument::replaced, this, &MapView::fitToField);
    connect(doc_, &MissionDocument::planningChanged, this, [this](bool planning) {
        if (planning)
            fadeTimer_->start();
    });
    // An undo or redo moves the stack's index without changing its count (a new edit changes the
    // count, or merges and changes neither): once its plan is in, a changed extent is fitted.
    undoCount_ = doc_->undoStack()->count();
    connect(doc_->undoStack(), &QUndoStack::indexChanged, this, [this] {
        const int count = doc_->undoStack()->count();
        if (count == undoCount_)
            undoPending_ = true;
        undoCount_ = count;
    });
    context_.doc = doc_;
    context_.selectedAnchor = selected_;
    planChanged();
    stateChanged();
}

MapView::~MapView() = default;

QString MapView::layerName(Layer layer) const
{
    return layerAt(layer)->name();
}

void MapView::setLayerVisible(Layer layer, bool visible)
{
    layerAt(layer)->setVisible(visible);
    viewport()->update();
}

bool MapView::isLayerVisible(Layer layer) const
{
    return layerAt(layer)->isVisible();
}

int MapView::featureCount(Layer layer) const
{
    return layerAt(layer)->featureCount();
}

const map::MapLayer& MapView::layer(Layer layer) const
{
    return *layerAt(layer);
}

map::AnchorsLayer& MapView::anchorsLayer() const
{
    return static_cast<map::AnchorsLayer&>(*layerAt(Layer::Anchors));
}

void MapView::setAddMode(bool on)
{
    addMode_ = on;
    viewport()->setCursor(on ? Qt::CrossCursor : Qt::ArrowCursor);
}

void MapView::stateChanged()
{
    updateLayers(Change::Anchors);
}

void MapView::planChanged()
{
    context_.mission = doc_->sharedMission();
    std::shared_ptr<const PlanDecoration> decoration = doc_->planDecoration();
    // A plan that fails keeps the field on the map: the last one that worked, faded, with what
    // failed marked (drawFailure), rather than an empty canvas under an error.
    showsLastGood_ = !context_.mission && doc_->planError() && doc_->lastGoodMission();
    if (showsLastGood_) {
        context_.mission = doc_->lastGoodMission();
        decoration = doc_->lastGoodDecoration();
    }
    // Made on the worker with the plan; sampled here only for a plan that came another way.
    std::shared_ptr<const map::PlanGeometry> geometry = std::dynamic_pointer_cast<const map::PlanGeometry>(decoration);
    if (!geometry && context_.mission)
        geometry = map::PlanGeometry::sample(*context_.mission);
    // A plan that draws the same as the last one (a change of the tyre width, say) keeps the
    // layers' items: they see the same geometry and do nothing.
    if (geometry && context_.geometry && *geometry == *context_.geometry)
        geometry = context_.geometry;
    context_.geometry = std::move(geometry);
    fadeTimer_->stop();
    setFaded(showsLastGood_);
    const QRectF extentBefore = fieldRect_;
    updateLayers(Change::Plan);
    updateErrorBar();
    if (undoPending_ && doc_->planIsCurrent()) {
        undoPending_ = false;
        // The field grew or shrank by more than a few centimetres: show it whole again.
        const auto moved = [](double a, double b) { return std::abs(a - b) > 0.05; };
        if (!extentBefore.isNull() && !fieldRect_.isNull()
            && (moved(extentBefore.left(), fieldRect_.left()) || moved(extentBefore.right(), fieldRect_.right())
                || moved(extentBefore.top(), fieldRect_.top()) || moved(extentBefore.bottom(), fieldRect_.bottom())))
            fitToField();
    }
    if (fitWhenPlanned_ && doc_->planIsCurrent()) {
        fitWhenPlanned_ = false;
        if (!userAdjusted_)
            fitToField();
    }
}

void MapView::setFaded(bool faded)
{
    if (faded == faded_)
        return;
    faded_ = faded;
    for (Layer l : kPlanLayers)
        layerAt(l)->setFaded(faded);
    viewport()->update();
}

void MapView::updateLayers(map::Changes changes)
{
    context_.selectedAnchor = selected_;
    for (const auto& layer : layers_)
        layer->update(context_, changes);
    if (selected_ >= static_cast<int>(doc_->anchors().anchors.size()))
        selected_ = -1;

    QRectF bounds = static_cast<const map::BoundaryLayer&>(*layerAt(Layer::Boundary)).bounds();
    const QRectF anchors = anchorsLayer().bounds();
    if (!anchors.isNull())
        bounds = bounds.isNull() ? anchors : bounds.united(anchors);
    const bool firstField = fieldRect_.isNull() && !bounds.isNull();
    if (!bounds.isNull())
        fieldRect_ = bounds;
    if (firstField)
        fitToField();  // again once the plan brings the headland around the anchors
    viewport()->update();
}

void MapView::setLabelsVisible(bool visible)
{
    labelsVisible_ = visible;
    anchorsLayer().setLabelsShown(visible);
    static_cast<map::GeneratedPointsLayer&>(*layerAt(Layer::Generated)).setLabelsShown(visible);
    viewport()->update();
}

void MapView::setLegendVisible(bool visible)
{
    legendVisible_ = visible;
    refitIfLegendChanged();
    viewport()->update();
}

void MapView::setLegendCollapsed(bool collapsed)
{
    legendCollapsed_ = collapsed;
    refitIfLegendChanged();
    viewport()->update();
}

QRectF MapView::legendBox() const
{
    const map::MapLegend legend(legendLayers(), viewport()->font(), legendCollapsed_);
    return legend.isEmpty() ? QRectF() : legend.box(viewport()->rect());
}

std::vector<const map::MapLayer*> MapView::legendLayers() const
{
    std::vector<const map::MapLayer*> shown;
    if (!legendVisible_)
        return shown;
    for (const auto& l : layers_)
        if (l->isVisible() && l->featureCount() > 0)
            shown.push_back(l.get());
    return shown;
}

void MapView::refitIfLegendChanged()
{
    if (!userAdjusted_ && map::MapLegend(legendLayers(), viewport()->font(), legendCollapsed_).rows() != fittedLegendRows_)
        fitToField();
}

void MapView::fitToField()
{
    if (!doc_->planIsCurrent())
        fitWhenPlanned_ = true;
    if (fieldRect_.isNull())
        return;
    const double margin = std::max({fieldRect_.width(), fieldRect_.height(), 1.0});
    scene_->setSceneRect(fieldRect_.adjusted(-20 * margin, -20 * margin, 20 * margin, 20 * margin));
    const QRectF r = fieldRect_.adjusted(-0.5, -0.5, 0.5, 0.5);
    const QSizeF vp = viewport()->size();
    // The field goes where neither the legend (bottom right) nor the scale bar and north arrow
    // (drawForeground) cover it: left of the legend, or above it, whichever shows it larger.
    const map::MapLegend legendBox(legendLayers(), viewport()->font(), legendCollapsed_);
    fittedLegendRows_ = legendBox.rows();
    const QSizeF legend = legendBox.size();
    const double gap = 8.0;
    const double legendW = legend.isEmpty() ? 0.0 : legend.width() + 14.0 + gap;   // box 14 px from the edge
    const double legendH = legend.isEmpty() ? 0.0 : legend.height() + 12.0 + gap;  // box 12 px from the bottom
    const double decorW = map::decorations::kNorthArrowWidthPx;
    const double decorH = map::decorations::kTopBandPx;
    const double barH = map::decorations::kScaleBarBandPx;
    // Beside the legend: the scale bar goes to the top when the legend leaves it no room below
    // (drawForeground), so reserve it there.
    const bool barOnTop = map::decorations::scaleBarOnTop(QFontMetrics(viewport()->font()), vp.width() - legend.width() - 14.0);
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

void MapView::zoomTo(const QPointF& local, double spanM)
{
    const double side = std::max(1, std::min(viewport()->width(), viewport()->height()));
    const double wanted = side / std::max(spanM, 1e-3);
    if (pixelsPerMetre() < wanted)
        setTransform(QTransform::fromScale(wanted, -wanted));
    centerOn(local);
    userAdjusted_ = true;  // a resize keeps what the user asked to see
    viewport()->update();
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
        if (r == context_.run && context_.runPaths)
            return context_.runPaths;
        if (r == context_.ghost && context_.ghostPaths)
            return context_.ghostPaths;
        return prepareSimulatedPaths(*r);
    };
    auto rp = pathsOf(run, std::move(runPaths));
    auto gp = pathsOf(ghost, std::move(ghostPaths));
    context_.run = std::move(run);
    context_.ghost = std::move(ghost);
    context_.runPaths = std::move(rp);
    context_.ghostPaths = std::move(gp);
    updateLayers(Change::Run);
    setRobotTime(robotT_);
    refitIfLegendChanged();
}

std::shared_ptr<const SimulatedPaths> MapView::prepareSimulatedPaths(const SimResult& run)
{
    return SimulatedPaths::make(run);
}

void MapView::setRobotTime(double tS)
{
    robotT_ = tS;
    auto& robot = static_cast<map::RobotLayer&>(*layerAt(Layer::Robot));
    robot.setTime(tS);
    if (follow_)
        if (auto pose = robot.pose())
            centerOn(QPointF((*pose)[0], (*pose)[1]));
    viewport()->update();
}

std::optional<std::array<double, 3>> MapView::robotPose() const
{
    return static_cast<const map::RobotLayer&>(*layerAt(Layer::Robot)).pose();
}

void MapView::setFollowRobot(bool on)
{
    follow_ = on;
    if (on)
        if (auto pose = robotPose()) {
            userAdjusted_ = true;  // a resize keeps following instead of fitting the field
            centerOn(QPointF((*pose)[0], (*pose)[1]));
        }
}

void MapView::setLiveRobotFix(const QPointF& local, std::optional<double> psi)
{
    static_cast<map::LiveRobotLayer&>(*layerAt(Layer::LiveRobot)).addFix(local, psi);
    viewport()->update();
}

void MapView::setLiveRobotStale(bool stale)
{
    static_cast<map::LiveRobotLayer&>(*layerAt(Layer::LiveRobot)).setStale(stale);
}

void MapView::clearLiveRobot()
{
    static_cast<map::LiveRobotLayer&>(*layerAt(Layer::LiveRobot)).clear();
    viewport()->update();
}

std::optional<QPointF> MapView::liveRobotPosition() const
{
    return static_cast<const map::LiveRobotLayer&>(*layerAt(Layer::LiveRobot)).position();
}

int MapView::liveTrailPoints() const
{
    return static_cast<const map::LiveRobotLayer&>(*layerAt(Layer::LiveRobot)).trailPoints();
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

void MapView::panBy(const QPoint& delta)
{
    horizontalScrollBar()->setValue(horizontalScrollBar()->value() - delta.x());
    verticalScrollBar()->setValue(verticalScrollBar()->value() - delta.y());
    userAdjusted_ = true;
}

void MapView::selectAnchor(int index)
{
    if (index == selected_)
        return;
    selected_ = index;
    context_.selectedAnchor = index;
    anchorsLayer().update(context_, Change::Selection);
    viewport()->update();
    emit anchorSelected(index);
}

QPoint MapView::anchorViewportPos(int index) const
{
    const auto p = anchorsLayer().position(index);
    return p ? mapFromScene(*p) : QPoint(-1, -1);
}

int MapView::anchorAt(const QPoint& viewportPos) const
{
    return anchorsLayer().anchorAt(mapToScene(viewportPos), pixelsPerMetre());
}

void MapView::dragAnchorTo(int index, const QPointF& local)
{
    dragTool_->moveAnchor(index, local);
}

void MapView::beginDrag()
{
    dragTool_->beginGesture();
}

bool MapView::event(QEvent* event)
{
    return pinch(event) || QGraphicsView::event(event);
}

bool MapView::viewportEvent(QEvent* event)
{
    if (event->type() == QEvent::ToolTip) {
        showToolTip(static_cast<QHelpEvent*>(event));
        return true;
    }
    return pinch(event) || QGraphicsView::viewportEvent(event);
}

void MapView::showToolTip(QHelpEvent* event)
{
    if (legendBox().contains(event->pos())) {
        QToolTip::showText(event->globalPos(), legendCollapsed_ ? tr("Click to open the legend") : tr("Click to collapse the legend"),
                           viewport());
        return;
    }
    // What is under the mouse, asked of the layers from the top down (QGIS's identify tool).
    const QPointF at = mapToScene(event->pos());
    const double ppm = pixelsPerMetre();
    std::vector<const map::MapLayer*> order;
    for (const auto& l : layers_)
        order.push_back(l.get());
    std::stable_sort(order.begin(), order.end(),
                     [](const map::MapLayer* a, const map::MapLayer* b) { return a->root()->zValue() > b->root()->zValue(); });
    for (const map::MapLayer* l : order) {
        if (!l->isVisible())
            continue;
        const QString tip = l->toolTipAt(at, ppm);
        if (!tip.isEmpty()) {
            QToolTip::showText(event->globalPos(), tip, viewport());
            return;
        }
    }
    QToolTip::hideText();
    event->ignore();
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
    activeTool_ = nullptr;
    // In measure mode a click adds a point to the measured line, and nothing else happens.
    if (measureMode_) {
        measurePoints_.push_back(mapToScene(event->position().toPoint()));
        emit message(measureText());
        viewport()->update();
        event->accept();
        return;
    }
    // A click on the legend opens or collapses it, and goes to no tool.
    if (legendBox().contains(event->position())) {
        setLegendCollapsed(!legendCollapsed_);
        event->accept();
        return;
    }
    for (map::MapTool* tool : {static_cast<map::MapTool*>(dragTool_.get()), static_cast<map::MapTool*>(addTool_.get()),
                               static_cast<map::MapTool*>(panTool_.get())}) {
        if (tool->press(*event)) {
            activeTool_ = tool;
            break;
        }
    }
    event->accept();
}

void MapView::mouseMoveEvent(QMouseEvent* event)
{
    const QPoint pos = event->position().toPoint();
    const QPointF local = mapToScene(pos);
    CursorPosition c;
    c.local = local;
    c.projected = doc_->localToProjected({local.x(), local.y()});
    if (auto g = doc_->localToGeodetic({local.x(), local.y()}))
        c.geodetic = *g;
    emit cursorMoved(c);

    if (activeTool_)
        activeTool_->move(*event);
    else if (!addMode_)
        viewport()->setCursor(anchorAt(pos) >= 0 ? Qt::OpenHandCursor : Qt::ArrowCursor);
    QGraphicsView::mouseMoveEvent(event);
}

void MapView::mouseReleaseEvent(QMouseEvent* event)
{
    if (event->button() == Qt::LeftButton) {
        if (activeTool_)
            activeTool_->release(*event);
        activeTool_ = nullptr;
        viewport()->setCursor(addMode_ ? Qt::CrossCursor : Qt::ArrowCursor);
    }
    event->accept();
    if (refitAfterGesture_ && event->buttons() == Qt::NoButton) {
        refitAfterGesture_ = false;
        if (!userAdjusted_)
            fitToField();
    }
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
        if (measureMode_) {
            measurePoints_.clear();  // a new measurement; the mode stays until switched off
            viewport()->update();
        }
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
    updateErrorBar();  // its height follows the width
    if (!userAdjusted_)
        fitToField();
}

void MapView::updateErrorBar()
{
    const QString text = doc_->planError()
                             ? (showsLastGood_ ? tr("Not planned: %1 The last plan that worked is shown faded; the "
                                                    "failing part is marked in red. Undo (Ctrl+Z) or fix the edit.")
                                               : tr("Not planned: %1"))
                                   .arg(doc_->planErrorText())
                             : QString();
    const int before = viewportMargins().top();
    int height = 0;
    if (!text.isEmpty()) {
        errorBar_->setText(text);
        const int fw = frameWidth();
        const int w = std::max(1, width() - 2 * fw);
        height = errorBar_->heightForWidth(w);
        errorBar_->setGeometry(fw, fw, w, height);
        errorBar_->show();
    } else {
        errorBar_->hide();
    }
    if (height == before)
        return;
    setViewportMargins(0, height, 0, 0);
    if (userAdjusted_)
        return;
    // The field goes into what the bar leaves, but not under a drag in progress: after it.
    if (QGuiApplication::mouseButtons() != Qt::NoButton)
        refitAfterGesture_ = true;
    else
        fitToField();
}

void MapView::setMeasureMode(bool on)
{
    measureMode_ = on;
    measurePoints_.clear();
    viewport()->setCursor(on || addMode_ ? Qt::CrossCursor : Qt::ArrowCursor);
    viewport()->update();
}

double MapView::measuredLengthM() const
{
    double length = 0.0;
    for (std::size_t i = 1; i < measurePoints_.size(); ++i)
        length += QLineF(measurePoints_[i - 1], measurePoints_[i]).length();
    return length;
}

double MapView::measuredAreaM2() const
{
    if (measurePoints_.size() < 3)
        return 0.0;
    double twice = 0.0;  // the shoelace formula over the closed polygon
    for (std::size_t i = 0; i < measurePoints_.size(); ++i) {
        const QPointF& a = measurePoints_[i];
        const QPointF& b = measurePoints_[(i + 1) % measurePoints_.size()];
        twice += a.x() * b.y() - b.x() * a.y();
    }
    return std::abs(twice) / 2.0;
}

QString MapView::measureText() const
{
    if (measurePoints_.empty())
        return {};
    const QString length = tr("%1 m").arg(QLocale().toString(measuredLengthM(), 'f', 2));
    if (measurePoints_.size() < 3)
        return length;
    return tr("%1, area %2 m²").arg(length, QLocale().toString(measuredAreaM2(), 'f', 1));
}

void MapView::drawMeasure(QPainter* painter) const
{
    if (!measureMode_ || measurePoints_.empty())
        return;
    QPolygonF line;
    for (const QPointF& p : measurePoints_)
        line << QPointF(mapFromScene(p));
    painter->save();
    if (line.size() >= 3) {
        painter->setPen(Qt::NoPen);
        painter->setBrush(QColor(250, 200, 40, 50));
        painter->drawPolygon(line);
    }
    painter->setPen(QPen(QColor(200, 120, 0), 2, Qt::DashLine));
    painter->setBrush(Qt::NoBrush);
    painter->drawPolyline(line);
    painter->setBrush(QColor(200, 120, 0));
    for (const QPointF& p : line)
        painter->drawEllipse(p, 3.5, 3.5);
    const QString text = measureText();
    const QFontMetricsF fm(painter->font());
    const QRectF box(line.back() + QPointF(10, -fm.height() - 8), QSizeF(fm.horizontalAdvance(text) + 12, fm.height() + 6));
    painter->setPen(QPen(QColor(200, 120, 0), 1));
    painter->setBrush(QColor(255, 255, 255, 235));
    painter->drawRoundedRect(box, 3, 3);
    painter->setPen(Qt::black);
    painter->drawText(box, Qt::AlignCenter, text);
    painter->restore();
}

void MapView::drawRowOrder(QPainter* painter) const
{
    rowNumbersDrawn_ = 0;
    if (!labelsVisible_ || !context_.mission || !isLayerVisible(Layer::Path))
        return;
    const Mission& m = *context_.mission;
    const std::vector<Row>& rows = m.field.rows();
    const QFontMetricsF fm(painter->font());
    const QRectF inside = QRectF(viewport()->rect()).adjusted(4, 4, -4, -4);
    map::LabelPlacer placer;
    const QRectF legend = legendBox();
    if (!legend.isEmpty())
        placer.place(legend);
    painter->save();
    for (std::size_t k = 0; k < m.path.route.size(); ++k) {
        const int r = m.path.route[k].row;
        if (r < 0 || r >= static_cast<int>(rows.size()))
            continue;
        const Row& row = rows[static_cast<std::size_t>(r)];
        const QPointF a = mapFromScene(QPointF(row.start.x(), row.start.y()));
        const QPointF b = mapFromScene(QPointF(row.end.x(), row.end.y()));
        if (QLineF(a, b).length() < 60.0)
            continue;  // a row a few pixels long has no room for its number
        const QString text = QString::number(k + 1);
        const QSizeF size(std::max(fm.height(), fm.horizontalAdvance(text) + 8.0), fm.height());
        const QPointF mid = (a + b) / 2.0;
        const QRectF badge(mid - QPointF(size.width() / 2.0, size.height() / 2.0), size);
        if (!inside.contains(badge) || !placer.place(badge))
            continue;
        painter->setPen(QPen(QColor(60, 60, 60), 1));
        painter->setBrush(QColor(255, 255, 255, 230));
        painter->drawRoundedRect(badge, size.height() / 2.0, size.height() / 2.0);
        painter->setPen(Qt::black);
        painter->drawText(badge, Qt::AlignCenter, text);
        ++rowNumbersDrawn_;
    }
    painter->restore();
}

void MapView::drawFailure(QPainter* painter) const
{
    const auto& err = doc_->planError();
    if (!err || !showsLastGood_ || !context_.mission)
        return;
    const QColor red = mapcolors::violation();
    const auto toViewport = [this](const Eigen::Vector2d& p) { return QPointF(mapFromScene(QPointF(p.x(), p.y()))); };
    const std::vector<Row>& rows = context_.mission->field.rows();
    std::vector<const Row*> marked;
    for (int r : err->rows)
        if (r >= 0 && r < static_cast<int>(rows.size()))
            marked.push_back(&rows[static_cast<std::size_t>(r)]);
    QColor halo = red;
    halo.setAlpha(110);
    painter->setBrush(Qt::NoBrush);
    for (const Row* row : marked) {
        painter->setPen(QPen(halo, 10, Qt::SolidLine, Qt::RoundCap));
        painter->drawLine(toViewport(row->start), toViewport(row->end));
    }
    if (marked.size() == 2) {
        // The turn between them: across the headland between their nearest ends.
        const Row& a = *marked[0];
        const Row& b = *marked[1];
        std::pair<Eigen::Vector2d, Eigen::Vector2d> best{a.end, b.start};
        for (const Eigen::Vector2d& p : {a.start, a.end})
            for (const Eigen::Vector2d& q : {b.start, b.end})
                if ((p - q).norm() < (best.first - best.second).norm())
                    best = {p, q};
        painter->setPen(QPen(red, 3, Qt::DashLine, Qt::RoundCap));
        painter->drawLine(toViewport(best.first), toViewport(best.second));
    }
    // An anchor the error names ("r8s has no end"), where it is now.
    if (!err->feature.isEmpty()) {
        const auto& anchors = doc_->anchors().anchors;
        for (std::size_t i = 0; i < anchors.size(); ++i) {
            if (anchors[i].name != err->feature)
                continue;
            const QPoint at = anchorViewportPos(static_cast<int>(i));
            if (at.x() < 0)
                break;
            painter->setPen(QPen(red, 3));
            painter->drawEllipse(QPointF(at), 14.0, 14.0);
            break;
        }
    }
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
    const map::MapLegend legend(legendLayers(), painter->font(), legendCollapsed_);
    const QRect vp = viewport()->rect();
    map::decorations::drawScaleBar(painter, vp, pixelsPerMetre(), legend.isEmpty() ? vp.width() : legend.box(vp).left());
    map::decorations::drawNorthArrow(painter, vp);
    legend.paint(painter, vp);
    drawRowOrder(painter);
    drawFailure(painter);
    drawMeasure(painter);
    painter->restore();
}

MissionDocument& MapView::toolDocument() const
{
    return *doc_;
}

QPointF MapView::toLocal(const QPoint& viewportPos) const
{
    return mapToScene(viewportPos);
}

void MapView::setToolCursor(const QCursor& cursor)
{
    viewport()->setCursor(cursor);
}

void MapView::toolMessage(const QString& text)
{
    emit message(text);
}

}  // namespace sp
