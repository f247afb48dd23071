#pragma once

#include "geo/coordinates.h"

#include <QGraphicsView>
#include <QPainterPath>
#include <QPointF>
#include <QString>

#include <array>
#include <memory>
#include <optional>
#include <vector>

class QFontMetrics;
class QGraphicsItem;
class QGraphicsPathItem;

namespace sp {

class MissionDocument;
struct SimResult;
namespace map {
class RobotItem;
class LiveRobotItem;
}

/// Where the cursor is, in every frame the user may think in.
struct CursorPosition {
    QPointF local;                     ///< local frame, m
    Projected projected;               ///< mission CRS, m
    std::optional<Geodetic> geodetic;  ///< WGS-84, degrees; empty if the inverse failed
};

/// What the map draws of one simulated run (local frame, m): the centre of gravity's path and the
/// tracks of the front-left, front-right, rear-left and rear-right wheels, each thinned to steps
/// of at least 3 cm (a few pixels apart at any zoom that shows the whole field). Made by
/// MapView::prepareSimulatedPaths(), on any thread.
struct SimulatedPaths {
    QPainterPath centre;
    std::array<QPainterPath, 4> wheels;
};

/// The plan map: the field, the anchors, the planned path and its check findings, in the local
/// frame (metres, x east, y north: the view is flipped so that north is up). In the simulation
/// view it also draws a simulated run (its path, its wheel tracks, the previous run faded) and
/// the robot at the playback time.
///
/// Reads the document; every edit (drag, add, delete) goes through sp::commands. Markers and
/// lines keep their size on screen (cosmetic pens, markers that ignore the view transform), so
/// the map is correct on high-DPI screens at any zoom.
class MapView : public QGraphicsView {
    Q_OBJECT

public:
    /// WheelTracks are the path offset by +/- w/2 (the paper's lane margins); Wheels are the
    /// traces of the four wheels at +/- L/2 along the body, which the checks also follow.
    /// SimPath, SimWheelTracks and Robot come from setSimulatedRun() and are empty without one.
    /// LiveRobot is the real robot from its telemetry (setLiveRobotFix), empty until it reports.
    enum class Layer {
        Beds, Furrows, Boundary, Path, WheelTracks, Wheels, Generated, Anchors, Violations,
        SimPath, SimWheelTracks, Robot, LiveRobot
    };
    static constexpr int kLayerCount = 13;

    explicit MapView(MissionDocument* doc, QWidget* parent = nullptr);

    void setLayerVisible(Layer layer, bool visible);
    [[nodiscard]] bool isLayerVisible(Layer layer) const;
    [[nodiscard]] static QString layerName(Layer layer);

    /// In add mode a click on the map adds an anchor there (otherwise Ctrl+click does).
    void setAddMode(bool on);
    [[nodiscard]] bool addMode() const { return addMode_; }

    /// Selected anchor (0-based) or -1.
    [[nodiscard]] int selectedAnchor() const { return selected_; }
    void selectAnchor(int index);

    /// Number of items drawn on a layer (anchors, generated points, findings), for tests and status.
    [[nodiscard]] int itemCount(Layer layer) const;
    /// Screen position (viewport pixels) of anchor `index`, for tests and tools.
    [[nodiscard]] QPoint anchorViewportPos(int index) const;

    /// Drags anchor `index` to local position `local` (m) as a mouse drag would; moves within one
    /// drag (between beginDrag calls) are one undo step.
    void dragAnchorTo(int index, const QPointF& local);
    /// Starts a new drag gesture: the next dragAnchorTo is a new undo step.
    void beginDrag() { ++gesture_; }

    /// Zooms so that the field (or, with no field, the anchors) fills the view.
    void fitToField();
    /// Centres the view on a local position (m), e.g. a finding from the report.
    void centreOn(const QPointF& local);

    /// Draws `run` (its centre-of-gravity path on SimPath, its four wheels' tracks on
    /// SimWheelTracks, the robot on Robot) and `ghost`, the previous run, faded on SimPath.
    /// Either may be null; both null clears the simulation layers. The runs are kept (shared).
    void setSimulatedRun(std::shared_ptr<const SimResult> run, std::shared_ptr<const SimResult> ghost = {});
    /// The same with the runs' geometry made beforehand (prepareSimulatedPaths(), e.g. on the
    /// simulation's worker thread), so that showing a run only swaps it in. A null one is made here.
    void setSimulatedRun(std::shared_ptr<const SimResult> run, std::shared_ptr<const SimResult> ghost,
                         std::shared_ptr<const SimulatedPaths> runPaths, std::shared_ptr<const SimulatedPaths> ghostPaths);
    /// The geometry setSimulatedRun() draws for `run`. Touches no widget: safe on any thread.
    [[nodiscard]] static std::shared_ptr<const SimulatedPaths> prepareSimulatedPaths(const SimResult& run);
    /// Puts the robot where the run has it at time tS (s, clamped to the run), interpolating
    /// between samples; with follow on, the view keeps it centred.
    void setRobotTime(double tS);
    [[nodiscard]] double robotTime() const { return robotT_; }
    /// The robot's drawn pose: X, Y (m, local frame) and heading (rad); nullopt without a run.
    [[nodiscard]] std::optional<std::array<double, 3>> robotPose() const;
    void setFollowRobot(bool on);
    [[nodiscard]] bool followRobot() const { return follow_; }

    /// The real robot reported itself at `local` (m, local frame) heading `psi` (rad from +x,
    /// counter-clockwise; empty if unknown): moves the live marker and extends its fading trail.
    void setLiveRobotFix(const QPointF& local, std::optional<double> psi);
    /// Draws the live marker hollow while its telemetry has stopped (heartbeat or port lost).
    void setLiveRobotStale(bool stale);
    /// Removes the live marker and its trail (a new connection).
    void clearLiveRobot();
    /// The live marker's position (m, local frame), nullopt before the first fix.
    [[nodiscard]] std::optional<QPointF> liveRobotPosition() const;
    /// Points in the live trail.
    [[nodiscard]] int liveTrailPoints() const;

signals:
    void cursorMoved(const sp::CursorPosition& position);
    void anchorSelected(int index);
    /// A message for the status bar: the reason an edit was refused.
    void message(const QString& text);

protected:
    bool event(QEvent* event) override;
    bool viewportEvent(QEvent* event) override;
    void drawForeground(QPainter* painter, const QRectF& rect) override;
    void drawBackground(QPainter* painter, const QRectF& rect) override;
    void wheelEvent(QWheelEvent* event) override;
    void mousePressEvent(QMouseEvent* event) override;
    void mouseMoveEvent(QMouseEvent* event) override;
    void mouseReleaseEvent(QMouseEvent* event) override;
    void keyPressEvent(QKeyEvent* event) override;
    void resizeEvent(QResizeEvent* event) override;

private:
    void rebuild();
    void rebuildSimulation();
    /// The layers the legend lists: visible and not empty.
    [[nodiscard]] std::vector<Layer> legendLayers() const;
    /// The legend box's size in pixels (drawForeground draws it bottom right).
    [[nodiscard]] static QSizeF legendBoxSize(const QFontMetrics& fm, const std::vector<Layer>& shown);
    /// Fits the field again if the legend grew or shrank since the last fit and the user has not
    /// moved the view: when a simulated run first appears (its three rows). Not after an edit of
    /// the plan, where the map must stay under the user's mouse.
    void refitIfLegendChanged();
    void clearLayer(Layer layer);
    void addToLayer(Layer layer, QGraphicsItem* item);
    [[nodiscard]] int anchorAt(const QPoint& viewportPos) const;
    void addAnchorAt(const QPointF& scenePos);
    [[nodiscard]] double pixelsPerMetre() const;
    void zoomBy(double factor);
    bool pinch(QEvent* event);

    MissionDocument* doc_;
    QGraphicsScene* scene_;
    std::array<QGraphicsItem*, kLayerCount> layers_{};
    std::array<bool, kLayerCount> visible_{};
    QRectF fieldRect_;
    bool userAdjusted_ = false;  // zoomed or panned by the user: a resize keeps their view
    int fittedLegendRows_ = -1;  // the legend's rows at the last fitToField()
    bool addMode_ = false;
    int selected_ = -1;
    int dragging_ = -1;
    int gesture_ = 0;  // numbers the drags, one undo step each
    bool panning_ = false;
    QPoint panStart_;
    std::shared_ptr<const SimResult> run_;
    std::shared_ptr<const SimResult> ghost_;
    std::shared_ptr<const SimulatedPaths> runPaths_, ghostPaths_;
    map::RobotItem* robot_ = nullptr;  // owned by the Robot layer
    double robotT_ = 0.0;
    bool follow_ = false;
    map::LiveRobotItem* live_ = nullptr;  // owned by the LiveRobot layer, made at the first fix
};

}  // namespace sp
