#include "label_placer.h"

#include <cmath>

namespace sp::map {

namespace {

quint64 cellKey(int cx, int cy)
{
    return (static_cast<quint64>(static_cast<quint32>(cx)) << 32) | static_cast<quint32>(cy);
}

}  // namespace

LabelPlacer::LabelPlacer(double gapPx)
    : gap_(gapPx)
{
}

bool LabelPlacer::place(const QRectF& rect)
{
    const QRectF r = rect.adjusted(-gap_, -gap_, gap_, gap_);
    const int x0 = static_cast<int>(std::floor(r.left() / kCellPx));
    const int x1 = static_cast<int>(std::floor(r.right() / kCellPx));
    const int y0 = static_cast<int>(std::floor(r.top() / kCellPx));
    const int y1 = static_cast<int>(std::floor(r.bottom() / kCellPx));
    for (int cx = x0; cx <= x1; ++cx)
        for (int cy = y0; cy <= y1; ++cy) {
            const auto it = cells_.constFind(cellKey(cx, cy));
            if (it == cells_.cend())
                continue;
            for (const QRectF& other : *it)
                if (other.intersects(r))
                    return false;
        }
    for (int cx = x0; cx <= x1; ++cx)
        for (int cy = y0; cy <= y1; ++cy)
            cells_[cellKey(cx, cy)].push_back(r);
    ++placed_;
    return true;
}

}  // namespace sp::map
