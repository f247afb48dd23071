#pragma once

#include "map_layer.h"

#include <QPointF>
#include <QString>

#include <vector>

namespace sp::map {

class LayerPaintItem;

/// The path checks' findings: red crosses in a ring for errors, triangles for warnings. Findings
/// closer than kClusterPx on screen are drawn as one marker (the worst of them, at its place)
/// with their count beside it, so that a farm's hundreds of findings never pile up; the
/// tooltip of a cluster lists what it holds. The grid the clusters fall in is anchored in the
/// local frame, so that painting and the tooltip agree.
class FindingsLayer final : public MapLayer {
    Q_DECLARE_TR_FUNCTIONS(sp::MapView)

public:
    static constexpr double kClusterPx = 18.0;
    static constexpr double kRadiusPx = 8.0;

    FindingsLayer(QGraphicsScene* scene, double z);

    [[nodiscard]] QString name() const override { return tr("Check errors / warnings"); }
    void update(const MapContext& context, Changes changes) override;
    [[nodiscard]] int featureCount() const override { return static_cast<int>(findings_.size()); }
    void drawLegendSymbol(QPainter* painter, const QPointF& centre) const override;
    [[nodiscard]] QString toolTipAt(const QPointF& scenePos, double pixelsPerMetre) const override;

    /// Markers drawn in the last paint (one per cluster).
    [[nodiscard]] int markersDrawn() const { return markersDrawn_; }

private:
    struct Finding {
        QPointF position;  // m
        bool error = false;
        QString message;
        QString toolTip;
    };
    struct Cluster {
        std::size_t representative = 0;  // the first error, else the first warning
        int count = 0;
        int errors = 0;
        std::vector<std::size_t> members;
    };
    /// The clusters of the findings inside `area` (m) at `pixelsPerMetre`.
    [[nodiscard]] std::vector<Cluster> clusters(const QRectF& area, double pixelsPerMetre) const;
    void paint(QPainter* painter, const QRectF& exposed, double pixelsPerMetre);

    LayerPaintItem* item_;
    std::vector<Finding> findings_;
    int markersDrawn_ = 0;
};

}  // namespace sp::map
