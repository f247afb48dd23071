#pragma once

#include <QFont>
#include <QRect>
#include <QSizeF>

#include <vector>

class QPainter;

namespace sp::map {

class MapLayer;

/// The map's legend: one row per layer that is visible and has something to show, with the
/// symbol the layer draws (MapLayer::drawLegendSymbol) and its name, in a box at the bottom
/// right of the viewport. Collapsed, it is one row, "▸ Legend (8)", that a click opens again.
class MapLegend {
public:
    MapLegend(std::vector<const MapLayer*> shown, const QFont& font, bool collapsed = false);

    [[nodiscard]] bool isEmpty() const { return shown_.empty(); }
    /// Rows drawn: the layers', or the one title row when collapsed.
    [[nodiscard]] int rows() const { return collapsed_ && !shown_.empty() ? 1 : static_cast<int>(shown_.size()); }
    [[nodiscard]] bool isCollapsed() const { return collapsed_; }
    /// The box's size, pixels (empty without rows).
    [[nodiscard]] QSizeF size() const;
    /// The box's place in a viewport of `viewport` (pixels): 14 px from the right, 12 from the bottom.
    [[nodiscard]] QRectF box(const QRect& viewport) const;
    void paint(QPainter* painter, const QRect& viewport) const;

private:
    [[nodiscard]] int rowHeight() const;

    [[nodiscard]] QString title() const;

    std::vector<const MapLayer*> shown_;
    QFont font_;
    bool collapsed_ = false;
    int textWidth_ = 0;
};

}  // namespace sp::map
