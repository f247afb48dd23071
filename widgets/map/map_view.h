#pragma once

#include "geo/coordinates.h"
#include "map_layer.h"
#include "simulated_paths.h"
#include "tools/map_tool.h"

#include <QGraphicsView>
#include <QPointF>
#include <QString>

#include <array>
#include <memory>
#include <optional>

class QTimer;

class QLabel;

namespace sp {

class MissionDocument;
struct SimResult;

namespace map {
class AddAnchorTool;
class AnchorsLayer;
class BoundaryLayer;
class DragAnchorTool;
class LiveRobotLayer;
class PanTool;
class RobotLayer;
}  // namespace map

/// Where the cursor is, in every frame the user may think in.
struct CursorPosition {
    QPointF local;                     ///< local frame, m
    Projected projected;               ///< mission CRS, m
    std::optional<Geodetic> geodetic;  ///< WGS-84, degrees; empty if the inverse failed
};

/// The plan map: the field, the anchors, the planned path and its check findings, in the local
/// frame (metres, x east, y north: the view is flipped so that north is up). In the simulation
/// view it also draws a simulated run (its path, its wheel tracks, the previous run faded) and
/// the robot at the playback time.
///
/// The view owns the transform, the list of layers and the interaction, as QGIS's map canvas
/// does (STYLE.md, "A map of layers"): each layer (widgets/map/layers/) draws itself and is told
/// what changed (the anchors, a plan, the selection, a run), and remakes only that; the mouse
/// goes to small tools (widgets/map/tools/: drag an anchor, add one, pan), which see the view as
/// a MapToolHost; the legend and the decorations (scale bar, north arrow, error) are their own. The anchors follow the document's state at once; the plan's layers follow each plan
/// delivered, and are faded while the plan shown is of an earlier state.
///
/// Reads the document; every edit (drag, add, delete) goes through sp::commands. Markers and
/// lines keep their size on screen (cosmetic pens, markers drawn in pixels), and what is drawn
/// depends on the zoom (labels and small markers only where they do not pile up), so the map is
/// correct on high-DPI screens at any zoom and quick on a farm of 300 rows.
class MapView : public QGraphicsView, private map::MapToolHost {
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
    ~MapView() override;

    [[nodiscard]] MissionDocument* document() const { return doc_; }

    void setLayerVisible(Layer layer, bool visible);
    [[nodiscard]] bool isLayerVisible(Layer layer) const;
    [[nodiscard]] QString layerName(Layer layer) const;
    /// Features drawn on a layer (beds, polylines, points, anchors, findings), for tests and status.
    [[nodiscard]] int featureCount(Layer layer) const;
    /// The layer itself (widgets/map/layers/), for tests and benchmarks that look at what it drew.
    [[nodiscard]] const map::MapLayer& layer(Layer layer) const;
    /// The plan drawn is of an earlier state of the document, and its layers are faded.
    [[nodiscard]] bool planFaded() const { return faded_; }
    /// The current edits cannot be planned, and the last plan that worked is drawn (faded) in
    /// place of the field, with the failing row, turn or anchor marked.
    [[nodiscard]] bool showsLastGoodPlan() const { return showsLastGood_; }
    /// The bar above the map that says why the plan failed: outside the viewport, so that it
    /// covers nothing of the field (hidden while the plan succeeds).
    [[nodiscard]] QLabel* errorBar() const { return errorBar_; }

    /// The anchors' and generated points' names and the rows' order numbers (View > Layers >
    /// Labels); on by default.
    void setLabelsVisible(bool visible);
    [[nodiscard]] bool labelsVisible() const { return labelsVisible_; }
    /// Row order badges drawn in the last paint, for tests.
    [[nodiscard]] int rowNumbersDrawn() const { return rowNumbersDrawn_; }
    /// The legend (View > Layers > Legend); on by default. Collapsed, it is one row that a click
    /// opens again (a click on the open legend collapses it). Both refit the field when the user
    /// has not moved the view, since the legend's box is kept free.
    void setLegendVisible(bool visible);
    [[nodiscard]] bool legendVisible() const { return legendVisible_; }
    void setLegendCollapsed(bool collapsed);
    [[nodiscard]] bool legendCollapsed() const { return legendCollapsed_; }
    /// The legend's box, viewport pixels (empty when there is none).
    [[nodiscard]] QRectF legendBox() const;

    /// Measure mode (Edit > Measure): each click adds a point of a polyline; the map shows its
    /// length and, from three points on, the area of the polygon it closes, in metres and square
    /// metres. Escape, or leaving the mode, clears it. Nothing of the mission changes.
    void setMeasureMode(bool on);
    [[nodiscard]] bool measureMode() const { return measureMode_; }
    [[nodiscard]] const std::vector<QPointF>& measurePoints() const { return measurePoints_; }
    /// Length of the measured polyline, m (0 with fewer than two points).
    [[nodiscard]] double measuredLengthM() const;
    /// Area of the polygon the points close, m² (shoelace formula; 0 with fewer than three points).
    [[nodiscard]] double measuredAreaM2() const;
    /// "12.35 m" or "34.20 m, area 56.7 m²" (empty without points).
    [[nodiscard]] QString measureText() const;

    /// In add mode a click on the map adds an anchor there (otherwise Ctrl+click does).
    void setAddMode(bool on);
    [[nodiscard]] bool addMode() const override { return addMode_; }

    /// Selected anchor (0-based) or -1.
    [[nodiscard]] int selectedAnchor() const { return selected_; }
    void selectAnchor(int index) override;

    /// Screen position (viewport pixels) of anchor `index`, for tests and tools; (-1, -1) if none.
    [[nodiscard]] QPoint anchorViewportPos(int index) const;
    /// The anchor whose marker is at `viewportPos` (pixels), or -1 (also while anchors are hidden).
    [[nodiscard]] int anchorAt(const QPoint& viewportPos) const override;

    /// Drags anchor `index` to local position `local` (m) as a mouse drag would; moves within one
    /// drag (between beginDrag calls) are one undo step.
    void dragAnchorTo(int index, const QPointF& local);
    /// Starts a new drag gesture: the next dragAnchorTo is a new undo step.
    void beginDrag();
    /// Moves the view by `delta` viewport pixels, as a drag of the map does.
    void panBy(const QPoint& delta) override;
    /// The zoom: pixels per metre.
    [[nodiscard]] double pixelsPerMetre() const;

    /// Zooms so that the field (or, with no field, the anchors) fills the view. While the plan of
    /// a new document is still being made, the view fits the anchors now and the field once the
    /// plan is in (unless the user has moved the view meanwhile).
    void fitToField();
    /// Centres the view on a local position (m), e.g. a finding from the report.
    void centreOn(const QPointF& local);
    /// Centres on `local` (m) and zooms in until about `spanM` metres around it fill the view's
    /// shorter side (never out): a finding clicked in the report, shown with its surroundings.
    void zoomTo(const QPointF& local, double spanM = 12.0);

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
    [[nodiscard]] map::MapLayer* layerAt(Layer layer) const { return layers_[static_cast<std::size_t>(layer)].get(); }
    [[nodiscard]] map::AnchorsLayer& anchorsLayer() const;
    /// Brings every layer up to date for `changes`, then the field's rectangle and the viewport.
    void updateLayers(map::Changes changes);
    void stateChanged();
    void planChanged();
    void setFaded(bool faded);
    /// Shows or hides the error bar above the viewport for the document's plan error, and fits
    /// the field into what is left if the user has not moved the view (after a gesture under way).
    void updateErrorBar();
    /// Marks what made the plan fail on the last good plan: the rows of a turn that does not fit,
    /// the anchor an error names. Viewport pixels.
    void drawFailure(QPainter* painter) const;
    /// The route's order as numbers on the rows ("1" on the row driven first), each at its row's
    /// middle, where the row is long enough on screen and the badge overlaps no other. With the labels.
    void drawRowOrder(QPainter* painter) const;
    /// The measured polyline and its length (and area) label.
    void drawMeasure(QPainter* painter) const;
    /// The layers the legend lists: visible and not empty.
    [[nodiscard]] std::vector<const map::MapLayer*> legendLayers() const;
    /// Fits the field again if the legend grew or shrank since the last fit and the user has not
    /// moved the view: when a simulated run first appears (its three rows). Not after an edit of
    /// the plan, where the map must stay under the user's mouse.
    void refitIfLegendChanged();
    // MapToolHost, for the tools.
    [[nodiscard]] MissionDocument& toolDocument() const override;
    [[nodiscard]] QPointF toLocal(const QPoint& viewportPos) const override;
    void setToolCursor(const QCursor& cursor) override;
    void toolMessage(const QString& text) override;
    void showToolTip(QHelpEvent* event);
    void zoomBy(double factor);
    bool pinch(QEvent* event);

    MissionDocument* doc_;
    QGraphicsScene* scene_;
    std::array<std::unique_ptr<map::MapLayer>, kLayerCount> layers_;
    map::MapContext context_;
    std::unique_ptr<map::DragAnchorTool> dragTool_;
    std::unique_ptr<map::AddAnchorTool> addTool_;
    std::unique_ptr<map::PanTool> panTool_;
    map::MapTool* activeTool_ = nullptr;  // the tool of the gesture under way
    QTimer* fadeTimer_;
    bool faded_ = false;
    bool showsLastGood_ = false;
    bool labelsVisible_ = true;
    bool measureMode_ = false;
    std::vector<QPointF> measurePoints_;  // local frame, m
    mutable int rowNumbersDrawn_ = 0;
    bool legendVisible_ = true;
    bool legendCollapsed_ = false;
    QLabel* errorBar_;
    bool refitAfterGesture_ = false;  // the error bar came or went during a drag
    bool undoPending_ = false;        // an undo or redo whose plan is not in yet
    int undoCount_ = 0;               // the undo stack's count at its last index change
    QRectF fieldRect_;
    bool userAdjusted_ = false;  // zoomed or panned by the user: a resize keeps their view
    bool fitWhenPlanned_ = false;  // fitToField() ran before the new document's plan was in
    int fittedLegendRows_ = -1;  // the legend's rows at the last fitToField()
    bool addMode_ = false;
    int selected_ = -1;
    double robotT_ = 0.0;
    bool follow_ = false;
};

}  // namespace sp
