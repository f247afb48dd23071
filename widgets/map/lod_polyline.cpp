#include "lod_polyline.h"

#include <QPainter>

#include <algorithm>
#include <cmath>

namespace sp::map {

namespace {

// Level k keeps the line within 1 cm x 2^(k-1) of the full one: 1 cm to 2.56 m, a pixel at
// 100 px/m down to 0.4 px/m.
constexpr std::array<double, LodPolyline::kLevels> kToleranceM = {0.0, 0.01, 0.02, 0.04, 0.08, 0.16, 0.32, 0.64, 1.28, 2.56};
constexpr double kPadM = 1e-3;

// Douglas-Peucker: keeps the ends, and of the points between two kept ones the furthest from
// their chord while it lies further than the tolerance; every point dropped then lies within the
// tolerance of the simplified line. Straight runs (a row's many samples) collapse to their ends,
// which a distance-between-points rule never does. Iterative, on one chunk.
QPolygonF simplified(const QPolygonF& full, double toleranceM)
{
    const qsizetype n = full.size();
    if (toleranceM <= 0.0 || n <= 2)
        return full;
    std::vector<bool> keep(static_cast<std::size_t>(n), false);
    keep.front() = keep.back() = true;
    std::vector<std::pair<qsizetype, qsizetype>> stack{{0, n - 1}};
    const double t2 = toleranceM * toleranceM;
    while (!stack.empty()) {
        const auto [a, b] = stack.back();
        stack.pop_back();
        const QPointF pa = full[a], ab = full[b] - pa;
        const double len2 = QPointF::dotProduct(ab, ab);
        double worst = -1.0;
        qsizetype at = -1;
        for (qsizetype i = a + 1; i < b; ++i) {
            const QPointF ap = full[i] - pa;
            const double u = len2 > 0.0 ? std::clamp(QPointF::dotProduct(ap, ab) / len2, 0.0, 1.0) : 0.0;
            const QPointF d = ap - ab * u;
            const double d2 = QPointF::dotProduct(d, d);
            if (d2 > worst) {
                worst = d2;
                at = i;
            }
        }
        if (at >= 0 && worst > t2) {
            keep[static_cast<std::size_t>(at)] = true;
            stack.emplace_back(a, at);
            stack.emplace_back(at, b);
        }
    }
    QPolygonF out;
    for (qsizetype i = 0; i < n; ++i)
        if (keep[static_cast<std::size_t>(i)])
            out << full[i];
    return out;
}

}  // namespace

double LodPolyline::toleranceM(int level)
{
    return kToleranceM[static_cast<std::size_t>(std::clamp(level, 0, kLevels - 1))];
}

int LodPolyline::levelFor(double pixelsPerMetre)
{
    int level = 0;
    for (int k = 1; k < kLevels; ++k)
        if (kToleranceM[static_cast<std::size_t>(k)] * pixelsPerMetre <= kMaxErrorPx)
            level = k;
    return level;
}

LodPolyline::LodPolyline(const QPolygonF& points)
{
    if (points.isEmpty())
        return;
    bounds_ = points.boundingRect();
    for (qsizetype start = 0; start < points.size(); start += kChunkPoints - 1) {
        const qsizetype n = std::min<qsizetype>(kChunkPoints, points.size() - start);
        if (n < 2 && start > 0)
            break;  // the previous chunk ended on the last point
        Chunk c;
        c.levels[0] = points.mid(start, n);
        c.bounds = c.levels[0].boundingRect().adjusted(-kPadM, -kPadM, kPadM, kPadM);
        for (std::size_t k = 0; k < static_cast<std::size_t>(kLevels); ++k) {
            // Each level from the one before, which is already short: level k - 1 lies within
            // tol(k - 1) of the full line, and simplifying it by tol(k) - tol(k - 1) keeps level k
            // within tol(k) of it (the tolerances double, so that is tol(k - 1) again).
            if (k > 0)
                c.levels[k] = simplified(c.levels[k - 1], kToleranceM[k] - kToleranceM[k - 1]);
            const QPolygonF& line = c.levels[k];
            c.segments[k].reserve(static_cast<std::size_t>(std::max<qsizetype>(line.size() - 1, 0)));
            for (qsizetype i = 0; i + 1 < line.size(); ++i)
                c.segments[k].emplace_back(line[i], line[i + 1]);
        }
        chunks_.push_back(std::move(c));
    }
}

int LodPolyline::pointCount(int level) const
{
    int n = 0;
    for (const Chunk& c : chunks_)
        n += static_cast<int>(c.levels[static_cast<std::size_t>(std::clamp(level, 0, kLevels - 1))].size());
    return n;
}

QPolygonF LodPolyline::points() const
{
    QPolygonF out;
    for (const Chunk& c : chunks_) {
        const QPolygonF& p = c.levels[0];
        for (qsizetype i = out.isEmpty() ? 0 : 1; i < p.size(); ++i)
            out << p[i];
    }
    return out;
}

void LodPolyline::draw(QPainter* painter, const QRectF& exposed, int level) const
{
    const auto k = static_cast<std::size_t>(std::clamp(level, 0, kLevels - 1));
    for (const Chunk& c : chunks_)
        if (c.bounds.intersects(exposed) && !c.segments[k].empty())
            painter->drawLines(c.segments[k].data(), static_cast<int>(c.segments[k].size()));
}

bool LodPolyline::isNear(const QPointF& p, double distanceM, int level) const
{
    const auto k = static_cast<std::size_t>(std::clamp(level, 0, kLevels - 1));
    const double d2 = distanceM * distanceM;
    for (const Chunk& c : chunks_) {
        if (!c.bounds.adjusted(-distanceM, -distanceM, distanceM, distanceM).contains(p))
            continue;
        const QPolygonF& line = c.levels[k];
        for (qsizetype i = 0; i + 1 < line.size(); ++i) {
            const QPointF a = line[i], ab = line[i + 1] - a, ap = p - a;
            const double len2 = QPointF::dotProduct(ab, ab);
            const double u = len2 > 0.0 ? std::clamp(QPointF::dotProduct(ap, ab) / len2, 0.0, 1.0) : 0.0;
            const QPointF d = ap - ab * u;
            if (QPointF::dotProduct(d, d) <= d2)
                return true;
        }
    }
    return false;
}

bool operator==(const LodPolyline& a, const LodPolyline& b)
{
    if (a.chunks_.size() != b.chunks_.size())
        return false;
    for (std::size_t i = 0; i < a.chunks_.size(); ++i)
        if (a.chunks_[i].levels[0] != b.chunks_[i].levels[0])
            return false;
    return true;
}

}  // namespace sp::map
