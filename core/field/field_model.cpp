#include "field/field_model.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <optional>
#include <utility>

#include <QCoreApplication>

#include <boost/geometry/algorithms/is_valid.hpp>
#include <boost/geometry/geometries/box.hpp>
#include <boost/geometry/geometries/point.hpp>
#include <boost/geometry/geometries/polygon.hpp>
#include <boost/geometry/index/rtree.hpp>
#include <boost/geometry/strategies/strategies.hpp>
#include <boost/iterator/function_output_iterator.hpp>

namespace sp {

namespace bg = boost::geometry;
namespace bgi = boost::geometry::index;

namespace {

using BPoint = bg::model::point<double, 2, bg::cs::cartesian>;
using BBox = bg::model::box<BPoint>;
using Item = std::pair<BBox, int>;  // bounding box, index of the bed or boundary edge
using Tree = bgi::rtree<Item, bgi::rstar<16>>;

constexpr double kInf = std::numeric_limits<double>::infinity();

double cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return a.x() * b.y() - a.y() * b.x(); }

Eigen::Vector2d leftNormal(const Eigen::Vector2d& u) { return {-u.y(), u.x()}; }

BBox toBBox(const Eigen::AlignedBox2d& b)
{
    return BBox(BPoint(b.min().x(), b.min().y()), BPoint(b.max().x(), b.max().y()));
}

Eigen::AlignedBox2d widened(const Eigen::AlignedBox2d& b, double m)
{
    return Eigen::AlignedBox2d(b.min() - Eigen::Vector2d(m, m), b.max() + Eigen::Vector2d(m, m));
}

// Nearest point of segment a -> b to p: its parameter s in [0, 1] and the squared distance.
std::pair<double, double> nearestOnSegment(const Eigen::Vector2d& p, const Eigen::Vector2d& a, const Eigen::Vector2d& b)
{
    const Eigen::Vector2d ab = b - a;
    const double len2 = ab.squaredNorm();
    const double s = len2 > 0.0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
    return {s, (p - (a + s * ab)).squaredNorm()};
}

// True unless c lies clearly to the left of a -> b. Points within a relative 1e-9 of the line
// count as collinear, so a rotated rectangle (whose corners rounding moves by 1e-16 m) stays four
// vertices.
bool notLeftTurn(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c)
{
    return cross(b - a, c - a) <= 1e-9 * (b - a).norm() * (c - a).norm();
}

// Andrew's monotone chain. Counter-clockwise, collinear points dropped, first vertex not repeated.
std::vector<Eigen::Vector2d> convexHull(std::vector<Eigen::Vector2d> pts)
{
    std::sort(pts.begin(), pts.end(), [](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
        return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
    });
    pts.erase(std::unique(pts.begin(), pts.end()), pts.end());
    if (pts.size() < 3)
        return pts;

    std::vector<Eigen::Vector2d> hull(2 * pts.size());
    std::size_t k = 0;
    for (const auto& p : pts) {  // lower hull
        while (k >= 2 && notLeftTurn(hull[k - 2], hull[k - 1], p))
            --k;
        hull[k++] = p;
    }
    const std::size_t lower = k + 1;
    for (auto it = pts.rbegin() + 1; it != pts.rend(); ++it) {  // upper hull
        while (k >= lower && notLeftTurn(hull[k - 2], hull[k - 1], *it))
            --k;
        hull[k++] = *it;
    }
    hull.resize(k - 1);  // the last point repeats the first
    return hull;
}

// The fallback boundary (and the only one before issue 10): the convex hull of every bed's corners
// pushed out by w_b along its row and, for the outermost rows, one furrow sideways. Outermost are
// the rows whose mid-points, projected on the first row's left normal, lie within 1 mm of the
// extreme.
std::vector<Eigen::Vector2d> hullBoundary(const std::vector<Row>& rows, const std::vector<Bed>& beds,
                                          const FieldParams& params)
{
    const Eigen::Vector2d n0 = leftNormal((rows.front().end - rows.front().start).normalized());
    std::vector<double> lateral;
    lateral.reserve(rows.size());
    for (const Row& r : rows)
        lateral.push_back(n0.dot((r.start + r.end) / 2.0));
    const double minLat = *std::min_element(lateral.begin(), lateral.end());
    const double maxLat = *std::max_element(lateral.begin(), lateral.end());
    constexpr double kSameLineM = 1e-3;

    std::vector<Eigen::Vector2d> corners;
    corners.reserve(4 * beds.size());
    const double bedHalf = params.wf / 2.0;
    const double outerHalf = params.wf / 2.0 + params.wp;
    for (std::size_t i = 0; i < beds.size(); ++i) {
        const Bed& b = beds[i];
        const Eigen::Vector2d u = (b.end - b.start).normalized();
        const Eigen::Vector2d n = leftNormal(u);
        double left = bedHalf;
        double right = bedHalf;
        if (lateral[i] <= minLat + kSameLineM)
            (n.dot(-n0) >= 0.0 ? left : right) = outerHalf;
        if (lateral[i] >= maxLat - kSameLineM)
            (n.dot(n0) >= 0.0 ? left : right) = outerHalf;
        const Eigen::Vector2d s = b.start - params.wb * u;
        const Eigen::Vector2d e = b.end + params.wb * u;
        corners.push_back(s + left * n);
        corners.push_back(s - right * n);
        corners.push_back(e + left * n);
        corners.push_back(e - right * n);
    }
    return convexHull(std::move(corners));
}

// The mean direction of the rows as lines (a row and its reverse count alike): half the angle of
// the mean of the doubled angles, signed to agree with row 0. Row 0's own direction when the
// doubled angles cancel (rows at right angles).
Eigen::Vector2d meanDirection(const std::vector<Row>& rows)
{
    const Eigen::Vector2d u0 = (rows.front().end - rows.front().start).normalized();
    double c = 0.0, s = 0.0;
    for (const Row& r : rows) {
        const Eigen::Vector2d u = (r.end - r.start).normalized();
        c += u.x() * u.x() - u.y() * u.y();  // cos 2 theta
        s += 2.0 * u.x() * u.y();            // sin 2 theta
    }
    if (std::hypot(c, s) < 1e-6 * static_cast<double>(rows.size()))
        return u0;
    const double phi = std::atan2(s, c) / 2.0;
    const Eigen::Vector2d u(std::cos(phi), std::sin(phi));
    return u.dot(u0) >= 0.0 ? u : Eigen::Vector2d(-u);
}

// One place across the field: one row, or several laid end to end.
struct Column {
    std::vector<int> rows;    // ascending position along u
    int high = -1, low = -1;  // the rows with the furthest end along +u and along -u
};

struct Layout {
    std::vector<Column> columns;  // ascending lateral position
};

// Rows sorted across the field (ascending n . mid-point, n the left normal of the mean direction
// u) and grouped into columns of rows less than half a row spacing apart across the field (each
// column's rows sorted along it, by u . mid-point).
Layout layoutOf(const std::vector<Row>& rows, const Eigen::Vector2d& u, double spacing)
{
    const Eigen::Vector2d n = leftNormal(u);
    const std::size_t count = rows.size();
    std::vector<double> lat(count), lon(count);
    for (std::size_t i = 0; i < count; ++i) {
        const Eigen::Vector2d mid = (rows[i].start + rows[i].end) / 2.0;
        lat[i] = n.dot(mid);
        lon[i] = u.dot(mid);
    }
    std::vector<int> byLat(count);
    std::iota(byLat.begin(), byLat.end(), 0);
    std::sort(byLat.begin(), byLat.end(), [&](int a, int b) {
        const auto ia = static_cast<std::size_t>(a), ib = static_cast<std::size_t>(b);
        return lat[ia] < lat[ib] || (lat[ia] == lat[ib] && a < b);
    });
    Layout l;
    auto highOf = [&](int r) {
        const Row& row = rows[static_cast<std::size_t>(r)];
        return std::max(u.dot(row.start), u.dot(row.end));
    };
    auto lowOf = [&](int r) {
        const Row& row = rows[static_cast<std::size_t>(r)];
        return std::min(u.dot(row.start), u.dot(row.end));
    };
    double columnLat = 0.0;
    for (int r : byLat) {
        const double rl = lat[static_cast<std::size_t>(r)];
        if (l.columns.empty() || rl - columnLat > spacing / 2.0) {
            l.columns.push_back(Column{{r}, r, r});
            columnLat = rl;
            continue;
        }
        Column& c = l.columns.back();
        c.rows.push_back(r);
        if (highOf(r) > highOf(c.high))
            c.high = r;
        if (lowOf(r) < lowOf(c.low))
            c.low = r;
    }
    for (Column& c : l.columns)
        std::sort(c.rows.begin(), c.rows.end(), [&](int a, int b) {
            const auto ia = static_cast<std::size_t>(a), ib = static_cast<std::size_t>(b);
            return lon[ia] < lon[ib] || (lon[ia] == lon[ib] && a < b);
        });
    return l;
}

// Drops repeated vertices and vertices within a relative 1e-9 of the straight line through their
// neighbours (going on in the same direction), around the closed ring.
std::vector<Eigen::Vector2d> dropCollinear(const std::vector<Eigen::Vector2d>& ring)
{
    auto redundant = [](const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c) {
        const Eigen::Vector2d ab = b - a, bc = c - b;
        if (ab.squaredNorm() == 0.0 || bc.squaredNorm() == 0.0)
            return true;
        return std::abs(cross(ab, bc)) <= 1e-9 * ab.norm() * bc.norm() && ab.dot(bc) > 0.0;
    };
    std::vector<Eigen::Vector2d> out;
    out.reserve(ring.size());
    for (const Eigen::Vector2d& p : ring) {
        while (out.size() >= 2 && redundant(out[out.size() - 2], out.back(), p))
            out.pop_back();
        if (out.empty() || out.back() != p)
            out.push_back(p);
    }
    // Around the closing vertex: the last and the first few may be redundant too.
    bool changed = true;
    while (changed && out.size() >= 3) {
        changed = false;
        const std::size_t n = out.size();
        if (redundant(out[n - 2], out[n - 1], out[0])) {
            out.pop_back();
            changed = true;
        } else if (redundant(out[n - 1], out[0], out[1])) {
            out.erase(out.begin());
            changed = true;
        }
    }
    return out;
}

// The boundary that follows the row ends (docs/field-and-checks.md, "Boundary"), or nullopt when
// rows lie more than 45 degrees off the mean direction or the polygon would not be simple.
std::optional<std::vector<Eigen::Vector2d>> followingBoundary(const std::vector<Row>& rows, const Eigen::Vector2d& u,
                                                              const Layout& layout, const FieldParams& params)
{
    constexpr double kMaxOffAxisCos = 0.7071067811865476;  // cos 45 deg
    for (const Row& r : rows)
        if (std::abs(u.dot((r.end - r.start).normalized())) < kMaxOffAxisCos)
            return std::nullopt;

    // A row's direction along +u, its end furthest along +u and its end furthest along -u.
    auto along = [&](int r) {
        const Row& row = rows[static_cast<std::size_t>(r)];
        const Eigen::Vector2d d = (row.end - row.start).normalized();
        return d.dot(u) >= 0.0 ? d : Eigen::Vector2d(-d);
    };
    auto highEnd = [&](int r) {
        const Row& row = rows[static_cast<std::size_t>(r)];
        return u.dot(row.end) >= u.dot(row.start) ? row.end : row.start;
    };
    auto lowEnd = [&](int r) {
        const Row& row = rows[static_cast<std::size_t>(r)];
        return u.dot(row.end) >= u.dot(row.start) ? row.start : row.end;
    };

    const std::size_t m = layout.columns.size();
    const double half = params.wf / 2.0;
    const double outer = params.wf / 2.0 + params.wp;  // one furrow beyond the outermost bed edge
    std::vector<Eigen::Vector2d> ring;
    ring.reserve(4 * m);
    // Counter-clockwise in the frame (u, n): up the +u headland across the field, ...
    for (std::size_t c = 0; c < m; ++c) {
        const int r = layout.columns[c].high;
        const Eigen::Vector2d d = along(r), n = leftNormal(d);
        const Eigen::Vector2d h = highEnd(r) + params.wb * d;
        ring.push_back(h - (c == 0 ? outer : half) * n);
        ring.push_back(h + (c + 1 == m ? outer : half) * n);
    }
    // ... and back along the -u headland.
    for (std::size_t k = m; k-- > 0;) {
        const int r = layout.columns[k].low;
        const Eigen::Vector2d d = along(r), n = leftNormal(d);
        const Eigen::Vector2d l = lowEnd(r) - params.wb * d;
        ring.push_back(l + (k + 1 == m ? outer : half) * n);
        ring.push_back(l - (k == 0 ? outer : half) * n);
    }
    ring = dropCollinear(ring);
    if (ring.size() < 3)
        return std::nullopt;

    // Simple and counter-clockwise, or not used.
    bg::model::polygon<BPoint, false, false> poly;
    for (const Eigen::Vector2d& p : ring)
        poly.outer().push_back(BPoint(p.x(), p.y()));
    if (!bg::is_valid(poly))
        return std::nullopt;
    return ring;
}

// Rotated so that it starts at its lowest-x (then lowest-y) vertex, as the convex hull does.
void rotateToLowest(std::vector<Eigen::Vector2d>& ring)
{
    if (ring.empty())
        return;
    const auto lowest = std::min_element(ring.begin(), ring.end(), [](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
        return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
    });
    std::rotate(ring.begin(), lowest, ring.end());
}

// Exact overlap of the rectangle (centre c, unit axis u, half extents hu along u and hn across)
// with an axis-aligned box: no separating axis among x, y, u and its normal.
bool rectangleMeetsBox(const Eigen::Vector2d& c, const Eigen::Vector2d& u, double hu, double hn,
                       const Eigen::AlignedBox2d& box)
{
    const Eigen::Vector2d n = leftNormal(u);
    const Eigen::Vector2d bc = box.center(), be = (box.max() - box.min()) / 2.0;
    const Eigen::Vector2d d = bc - c;
    // Box axes.
    if (std::abs(d.x()) > be.x() + hu * std::abs(u.x()) + hn * std::abs(n.x()))
        return false;
    if (std::abs(d.y()) > be.y() + hu * std::abs(u.y()) + hn * std::abs(n.y()))
        return false;
    // Rectangle axes.
    if (std::abs(d.dot(u)) > hu + be.x() * std::abs(u.x()) + be.y() * std::abs(u.y()))
        return false;
    if (std::abs(d.dot(n)) > hn + be.x() * std::abs(n.x()) + be.y() * std::abs(n.y()))
        return false;
    return true;
}

}  // namespace

struct FieldModel::Index {
    Tree beds;
    Tree edges;
};

double Bed::lateralOffset(const Eigen::Vector2d& p) const
{
    const Eigen::Vector2d u = (end - start).normalized();
    return cross(u, p - start);
}

double Bed::along(const Eigen::Vector2d& p) const
{
    const Eigen::Vector2d u = (end - start).normalized();
    return u.dot(p - start);
}

bool Bed::contains(const Eigen::Vector2d& p, double margin) const
{
    const double s = along(p);
    return std::abs(lateralOffset(p)) < width / 2.0 + margin && s >= 0.0 && s <= length();
}

Expected<FieldModel> FieldModel::fromRows(std::vector<Row> rows, const FieldParams& params)
{
    if (auto ok = validate(params); !ok)
        return std::unexpected(ok.error());
    if (rows.empty())
        return fail(
            Error::Kind::Invalid,
            QCoreApplication::translate("sp::Field", "The field has no rows: give at least one row (two anchors)."));
    for (std::size_t i = 0; i < rows.size(); ++i) {
        const Row& r = rows[i];
        if (!r.start.allFinite() || !r.end.allFinite() || !(r.length() > 0.0))
            return fail(Error::Kind::Invalid,
                        QCoreApplication::translate("sp::Field", "Row %1 (%2 to %3) has no finite, non-zero length.")
                            .arg(i + 1)
                            .arg(r.startName, r.endName),
                        {}, -1, r.startName);
    }

    FieldModel m;
    m.params_ = params;
    m.rows_ = std::move(rows);
    m.beds_.reserve(m.rows_.size());
    for (const Row& r : m.rows_)
        m.beds_.push_back(Bed{r.start, r.end, params.wf});

    const Eigen::Vector2d u = meanDirection(m.rows_);
    const Layout layout = layoutOf(m.rows_, u, params.rowSpacing());
    // Across the field from the side of row 0: the columns reversed when row 0 lies nearer the far
    // side; rows laid end to end stay in their order along u (row 0's direction).
    {
        const Eigen::Vector2d n = leftNormal(u);
        auto lat = [&](int r) {
            const Row& row = m.rows_[static_cast<std::size_t>(r)];
            return n.dot((row.start + row.end) / 2.0);
        };
        const double lo = lat(layout.columns.front().rows.front()), hi = lat(layout.columns.back().rows.front());
        const double l0 = lat(0);
        const bool reversed = l0 - lo > hi - l0;
        m.acrossOrder_.reserve(m.rows_.size());
        for (std::size_t k = 0; k < layout.columns.size(); ++k) {
            const Column& c = layout.columns[reversed ? layout.columns.size() - 1 - k : k];
            m.acrossOrder_.insert(m.acrossOrder_.end(), c.rows.begin(), c.rows.end());
        }
    }

    if (auto ring = followingBoundary(m.rows_, u, layout, params))
        m.boundary_ = std::move(*ring);
    else
        m.boundary_ = hullBoundary(m.rows_, m.beds_, params);
    rotateToLowest(m.boundary_);

    auto index = std::make_shared<Index>();
    {
        std::vector<Item> items;
        items.reserve(m.beds_.size());
        for (std::size_t i = 0; i < m.beds_.size(); ++i) {
            const Bed& b = m.beds_[i];
            const Eigen::Vector2d n = leftNormal((b.end - b.start).normalized()) * (b.width / 2.0);
            Eigen::AlignedBox2d box(b.start + n);
            box.extend(b.start - n);
            box.extend(b.end + n);
            box.extend(b.end - n);
            items.emplace_back(toBBox(box), static_cast<int>(i));
        }
        index->beds = Tree(items.begin(), items.end());  // bulk loading (packed)
    }
    {
        std::vector<Item> items;
        const std::size_t nv = m.boundary_.size();
        items.reserve(nv);
        for (std::size_t i = 0; i < nv; ++i) {
            Eigen::AlignedBox2d box(m.boundary_[i]);
            box.extend(m.boundary_[(i + 1) % nv]);
            items.emplace_back(toBBox(box), static_cast<int>(i));
        }
        index->edges = Tree(items.begin(), items.end());
    }
    m.index_ = std::move(index);
    return m;
}

bool FieldModel::insideField(const Eigen::Vector2d& p) const { return boundaryClearance(p) >= 0.0; }

double FieldModel::signedFromNearest(const Eigen::Vector2d& p, int e, double s, double d) const
{
    if (d == 0.0)
        return 0.0;
    const auto n = static_cast<int>(boundary_.size());
    // Indices within one lap of [0, n).
    auto vertex = [&](int i) -> const Eigen::Vector2d& {
        return boundary_[static_cast<std::size_t>(i < 0 ? i + n : (i >= n ? i - n : i))];
    };
    if (s > 0.0 && s < 1.0) {
        // The nearest point is inside the edge: the polygon is counter-clockwise, inside on its left.
        const Eigen::Vector2d& a = vertex(e);
        const Eigen::Vector2d& b = vertex(e + 1);
        return cross(b - a, p - a) >= 0.0 ? d : -d;
    }
    // The nearest point is a vertex: inside iff left of both edges at a convex corner, of either at
    // a reflex one.
    const int v = s <= 0.0 ? e : e + 1;
    const Eigen::Vector2d& a = vertex(v - 1);
    const Eigen::Vector2d& c = vertex(v);
    const Eigen::Vector2d& b = vertex(v + 1);
    const bool leftOfIn = cross(c - a, p - a) >= 0.0;
    const bool leftOfOut = cross(b - c, p - c) >= 0.0;
    const bool convex = cross(c - a, b - c) > 0.0;
    const bool inside = convex ? (leftOfIn && leftOfOut) : (leftOfIn || leftOfOut);
    return inside ? d : -d;
}

namespace {

// Calls f(index) for every item whose box meets the query box. The visitor recurses; unlike the
// query iterators it allocates nothing.
template <typename F>
void forEachMeeting(const Tree& tree, const BBox& query, F&& f)
{
    tree.query(bgi::intersects(query), boost::make_function_output_iterator([&](const Item& item) { f(item.second); }));
}

}  // namespace

double FieldModel::boundaryClearance(const Eigen::Vector2d& p) const
{
    if (!index_ || boundary_.size() < 3)
        return -kInf;
    // The nearest edge: the edges whose boxes meet a square about p, grown until the nearest of them
    // lies within it (then no edge outside can be nearer).
    const auto nv = boundary_.size();
    double best2 = kInf, bestS = 0.0;
    int bestE = -1;
    const BBox all = index_->edges.bounds();
    // A square of this half-size about p holds every edge.
    const double whole = std::max({p.x() - all.min_corner().get<0>(), all.max_corner().get<0>() - p.x(),
                                   p.y() - all.min_corner().get<1>(), all.max_corner().get<1>() - p.y()});
    for (double r = std::max(params_.wb, 1.0);; r *= 4.0) {
        const BBox query(BPoint(p.x() - r, p.y() - r), BPoint(p.x() + r, p.y() + r));
        forEachMeeting(index_->edges, query, [&](int e) {
            const auto i = static_cast<std::size_t>(e);
            const auto [s, d2] = nearestOnSegment(p, boundary_[i], boundary_[i + 1 == nv ? 0 : i + 1]);
            if (d2 < best2 || (d2 == best2 && e < bestE)) {
                best2 = d2;
                bestS = s;
                bestE = e;
            }
        });
        if ((bestE >= 0 && best2 <= r * r) || r >= whole)
            break;
    }
    return signedFromNearest(p, bestE, bestS, std::sqrt(best2));
}

int FieldModel::bedAt(const Eigen::Vector2d& p, double margin) const
{
    if (!index_)
        return -1;
    const double m = std::max(margin, 0.0);
    const BBox query(BPoint(p.x() - m, p.y() - m), BPoint(p.x() + m, p.y() + m));
    int found = -1;
    forEachMeeting(index_->beds, query, [&](int i) {
        if ((found < 0 || i < found) && beds_[static_cast<std::size_t>(i)].contains(p, margin))
            found = i;
    });
    return found;
}

std::vector<int> FieldModel::bedsNear(const Eigen::AlignedBox2d& box, double margin) const
{
    std::vector<int> out;
    if (!index_ || box.isEmpty())
        return out;
    const double m = std::max(margin, 0.0);
    forEachMeeting(index_->beds, toBBox(widened(box, m)), [&](int i) {
        const Bed& b = beds_[static_cast<std::size_t>(i)];
        const double len = b.length();
        if (rectangleMeetsBox((b.start + b.end) / 2.0, (b.end - b.start) / len, len / 2.0 + m, b.width / 2.0 + m, box))
            out.push_back(i);
    });
    std::sort(out.begin(), out.end());
    return out;
}

BoundaryPatch FieldModel::boundaryNear(const Eigen::AlignedBox2d& box, double reach) const
{
    BoundaryPatch patch;
    patch.field_ = this;
    if (!index_ || box.isEmpty())
        return patch;
    patch.covered_ = widened(box, std::max(reach, 0.0));
    forEachMeeting(index_->edges, toBBox(patch.covered_), [&](int e) { patch.edges_.push_back(e); });
    std::sort(patch.edges_.begin(), patch.edges_.end());
    return patch;
}

double BoundaryPatch::clearance(const Eigen::Vector2d& p) const
{
    if (!field_)
        return -kInf;
    const auto& poly = field_->boundary_;
    const auto nv = poly.size();
    double best2 = kInf, bestS = 0.0;
    int bestE = -1;
    for (int e : edges_) {
        const auto i = static_cast<std::size_t>(e);
        const auto [s, d2] = nearestOnSegment(p, poly[i], poly[i + 1 == nv ? 0 : i + 1]);
        if (d2 < best2) {
            best2 = d2;
            bestS = s;
            bestE = e;
        }
    }
    // Exact when no edge outside the patch can be nearer: the disc of that radius about p lies in
    // the covered box, which every held edge meets and no other does.
    if (bestE >= 0 && !covered_.isEmpty()) {
        const Eigen::Vector2d lo = p - covered_.min(), hi = covered_.max() - p;
        const double room = std::min({lo.x(), lo.y(), hi.x(), hi.y()});
        const double d = std::sqrt(best2);
        if (d <= room) {
            if (bestS > 0.0 && bestS < 1.0 && d > 0.0) {  // inside the edge: its side (signedFromNearest)
                const auto i = static_cast<std::size_t>(bestE);
                const Eigen::Vector2d& a = poly[i];
                const Eigen::Vector2d& b = poly[i + 1 == nv ? 0 : i + 1];
                return cross(b - a, p - a) >= 0.0 ? d : -d;
            }
            return field_->signedFromNearest(p, bestE, bestS, d);
        }
    }
    return field_->boundaryClearance(p);
}

double BoundaryPatch::distanceBound(const Eigen::Vector2d& a, const Eigen::Vector2d& b) const
{
    if (!field_ || covered_.isEmpty())
        return 0.0;
    // Room: from the segment's box to the outside of the covered box; none if it sticks out.
    const Eigen::Vector2d lo = a.cwiseMin(b) - covered_.min(), hi = covered_.max() - a.cwiseMax(b);
    const double room = std::max(0.0, std::min({lo.x(), lo.y(), hi.x(), hi.y()}));
    const auto& poly = field_->boundary_;
    const auto nv = poly.size();
    double best2 = room * room;
    for (int e : edges_) {
        const auto i = static_cast<std::size_t>(e);
        const Eigen::Vector2d& c = poly[i];
        const Eigen::Vector2d& d = poly[i + 1 == nv ? 0 : i + 1];
        // Segments that cross are 0 apart; otherwise the nearest pair involves an end point.
        const double o1 = cross(b - a, c - a), o2 = cross(b - a, d - a);
        const double o3 = cross(d - c, a - c), o4 = cross(d - c, b - c);
        if (((o1 > 0.0) != (o2 > 0.0)) && ((o3 > 0.0) != (o4 > 0.0)) && o1 != 0.0 && o2 != 0.0 && o3 != 0.0 &&
            o4 != 0.0)
            return 0.0;
        best2 = std::min({best2, nearestOnSegment(a, c, d).second, nearestOnSegment(b, c, d).second,
                          nearestOnSegment(c, a, b).second, nearestOnSegment(d, a, b).second});
    }
    return std::sqrt(best2);
}

}  // namespace sp
