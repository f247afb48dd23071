#pragma once

#include <QHash>
#include <QRectF>

#include <vector>

namespace sp::map {

/// Places labels on screen so that they never overlap: the first label to claim a place keeps
/// it, later ones that would overlap it are left out (greedy, in the order asked, as a map's
/// labelling engine does with priorities). Viewport pixels; one placer per painted frame.
class LabelPlacer {
public:
    /// `gapPx` is the room kept free around each label.
    explicit LabelPlacer(double gapPx = 2.0);

    /// Reserves `rect` and returns true if it overlaps no label placed so far; false otherwise.
    bool place(const QRectF& rect);
    [[nodiscard]] int placed() const { return placed_; }

private:
    static constexpr double kCellPx = 64.0;
    double gap_;
    int placed_ = 0;
    QHash<quint64, std::vector<QRectF>> cells_;  // the placed rectangles by the grid cells they touch
};

}  // namespace sp::map
