#pragma once

// The map's layers, after QGIS's map layers and their renderers (qgsmaplayer.h,
// qgsmaplayerrenderer.h): each layer owns what it draws, keeps it between changes, and remakes
// only what a change touched. The view (MapView) owns the transform, the list of layers and the
// interaction; it tells the layers what changed and asks them for tooltips, hits and legend
// symbols. Private to sp_map.

#include <QCoreApplication>
#include <QFlags>
#include <QPointF>
#include <QString>

#include <memory>

class QGraphicsItem;
class QGraphicsScene;
class QPainter;

namespace sp {

class MissionDocument;
struct Mission;
struct SimResult;
struct SimulatedPaths;

namespace map {

struct PlanGeometry;

/// What changed since the layers were last told (MapLayer::update).
enum class Change : unsigned {
    Anchors = 1u << 0,    ///< the document's anchors, or its frame (CRS, origin)
    Plan = 1u << 1,       ///< a plan (or a planning error) was delivered
    Selection = 1u << 2,  ///< the selected anchor
    Run = 1u << 3,        ///< the simulated run or its ghost
};
Q_DECLARE_FLAGS(Changes, Change)
Q_DECLARE_OPERATORS_FOR_FLAGS(Changes)

/// What the layers draw from: the document and the view's own state.
struct MapContext {
    const MissionDocument* doc = nullptr;
    /// The plan delivered last; it lags the anchors while a plan is in flight. Null if none.
    std::shared_ptr<const Mission> mission;
    /// The path and wheel traces of `mission`, sampled once for the layers that draw them.
    std::shared_ptr<const PlanGeometry> geometry;
    int selectedAnchor = -1;
    std::shared_ptr<const SimResult> run, ghost;
    std::shared_ptr<const SimulatedPaths> runPaths, ghostPaths;
};

/// One layer of the map. Its root item holds everything it draws (few large items: one path for
/// a polyline, one item for a set of markers), so that showing, hiding and stacking it is one
/// call and the scene has little to index.
class MapLayer {
    Q_DECLARE_TR_FUNCTIONS(sp::MapView)

public:
    virtual ~MapLayer();
    MapLayer(const MapLayer&) = delete;
    MapLayer& operator=(const MapLayer&) = delete;

    /// The layer's name, as the legend and View > Layers show it.
    [[nodiscard]] virtual QString name() const = 0;
    /// Brings the layer up to date with `context` for what `changes` says changed; a layer
    /// ignores the changes it does not draw, and keeps its items when its input is the same.
    virtual void update(const MapContext& context, Changes changes) = 0;
    /// Features drawn (beds, anchors, findings, points, polylines), whatever the zoom hides.
    [[nodiscard]] virtual int featureCount() const = 0;
    /// Draws the legend's symbol centred on `centre` (viewport pixels, unscaled painter).
    virtual void drawLegendSymbol(QPainter* painter, const QPointF& centre) const = 0;
    /// The tooltip of the feature at `scenePos` (local frame, m), or empty. `pixelsPerMetre` is
    /// the zoom, for hit radii given in pixels.
    [[nodiscard]] virtual QString toolTipAt(const QPointF& scenePos, double pixelsPerMetre) const;

    void setVisible(bool visible);
    [[nodiscard]] bool isVisible() const;
    /// Drawn faded (the plan shown is of an earlier state while the new one is planned).
    void setFaded(bool faded);
    [[nodiscard]] QGraphicsItem* root() const { return root_; }

protected:
    /// The root item is added to `scene` at stacking order `z` and deleted with the layer.
    MapLayer(QGraphicsScene* scene, double z);

private:
    QGraphicsItem* root_;
};

}  // namespace map
}  // namespace sp
