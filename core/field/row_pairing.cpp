#include "field/row_pairing.h"

#include <QCoreApplication>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>
#include <numeric>
#include <optional>

namespace sp {

namespace {

// docs/row-pairing.md explains each of these.
constexpr double kMinRowLengthM = 1e-3;  // as rowsFromAnchors: coinciding end points
// Neighbouring rows further apart in direction than this are not "roughly parallel": a fan of
// beds opens by a few degrees per row, a mis-paired row by far more.
constexpr double kMaxNeighbourAngleRad = 20.0 * std::numbers::pi / 180.0;
// The link joining the two headland edges (the longest edge of the anchors' spanning tree) must
// be this much longer than every link along an edge; otherwise which links are rows is a tie.
constexpr double kSplitMargin = 1.05;
// Two anchors on one edge closer than this fraction of the edge's median spacing are two
// candidates for one row end.
constexpr double kCloseFraction = 0.5;

/// A translated message with %1..%3, split once and filled in many times (one line per row).
class LineTemplate {
public:
    explicit LineTemplate(const QString& text)
    {
        qsizetype from = 0;
        for (qsizetype i = 0; i + 1 < text.size(); ++i) {
            const int arg = text[i] == u'%' ? text[i + 1].digitValue() : -1;
            if (arg < 1 || arg > 3)
                continue;
            pieces_.push_back({text.mid(from, i - from), arg - 1});
            from = i + 2;
            ++i;
        }
        pieces_.push_back({text.mid(from), -1});
    }

    [[nodiscard]] QString fill(const std::array<QString, 3>& args) const
    {
        QString out;
        out.reserve(64);
        for (const auto& [text, arg] : pieces_) {
            out += text;
            if (arg >= 0)
                out += args[static_cast<std::size_t>(arg)];
        }
        return out;
    }

private:
    std::vector<std::pair<QString, int>> pieces_;  // text, then argument index (or -1)
};

QString display(const LocalAnchor& a)
{
    return a.name.isEmpty() ? QCoreApplication::translate("sp::Field", "(unnamed)") : a.name;
}

QString metres(double m)
{
    return QCoreApplication::translate("sp::Field", "%1 m").arg(m, 0, 'f', 2);
}

std::unexpected<Error> failAt(const LocalAnchor& a, const QString& message)
{
    return std::unexpected(anchorInputError(a, message));
}

/// Two anchors that make a row, before the rows are ordered and directed.
struct Pair {
    int first = -1;  // the start if `directed`, else either end
    int second = -1;
    bool directed = false;  // the names or the line say which end is the start
};

// --- names ---------------------------------------------------------------------------------

bool isSeparator(QChar c)
{
    return c == u' ' || c == u'-' || c == u'_' || c == u'.';
}

struct Marker {
    const char16_t* word;
    int end;
    bool directed;
};

constexpr Marker kMarkers[] = {
    {u"s", 0, true},   {u"start", 0, true}, {u"begin", 0, true}, {u"e", 1, true},
    {u"end", 1, true}, {u"a", 0, false},    {u"b", 1, false},
};

/// a == b ignoring the case of ASCII letters (names are compared often: no QStringView::compare
/// with Qt::CaseInsensitive, which folds full Unicode case per character); other characters exactly.
bool equalNoCase(QStringView a, QStringView b)
{
    if (a.size() != b.size())
        return false;
    for (qsizetype i = 0; i < a.size(); ++i) {
        char16_t x = a[i].unicode(), y = b[i].unicode();
        if (x >= u'A' && x <= u'Z')
            x = static_cast<char16_t>(x + 32);
        if (y >= u'A' && y <= u'Z')
            y = static_cast<char16_t>(y + 32);
        if (x != y)
            return false;
    }
    return true;
}

/// A row-end name taken apart, without allocating (pairing 300 rows parses 600 names).
struct ParsedName {
    QStringView prefix;  // before the row number, trailing separators removed; case as written
    std::uint64_t number = 0;
    int end = 0;
    bool directed = false;
};

std::optional<ParsedName> parseName(QStringView name)
{
    const QStringView s = name.trimmed();
    qsizetype j = s.size();
    while (j > 0 && s[j - 1].isLetter())
        --j;
    ParsedName out;
    qsizetype k = j;
    if (j < s.size()) {
        const QStringView word = s.mid(j);
        const Marker* marker = nullptr;
        for (const Marker& m : kMarkers)
            if (equalNoCase(word, QStringView(m.word)))
                marker = &m;
        if (marker == nullptr)
            return std::nullopt;
        out.end = marker->end;
        out.directed = marker->directed;
        if (k > 0 && isSeparator(s[k - 1]))
            --k;
    } else {
        // A numeric marker needs its separator: "3-1", "3-2" (not "31").
        if (s.size() < 3 || (s.back() != u'1' && s.back() != u'2') || !isSeparator(s[s.size() - 2]))
            return std::nullopt;
        out.end = s.back() == u'1' ? 0 : 1;
        k = s.size() - 2;
    }
    qsizetype d = k;
    while (d > 0 && s[d - 1].isDigit())
        --d;
    if (d == k)
        return std::nullopt;  // no row number before the marker
    QStringView digits = s.mid(d, k - d);
    while (digits.size() > 1 && digits.front() == u'0')
        digits = digits.mid(1);
    if (digits.size() > 18)
        return std::nullopt;  // not a row number
    for (const QChar c : digits) {
        const int v = c.digitValue();
        if (v < 0)
            return std::nullopt;
        out.number = out.number * 10 + static_cast<std::uint64_t>(v);
    }
    out.prefix = s.left(d);
    while (!out.prefix.isEmpty() && isSeparator(out.prefix.back()))
        out.prefix.chop(1);
    return out;
}

// --- geometry helpers ----------------------------------------------------------------------

double cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b)
{
    return a.x() * b.y() - a.y() * b.x();
}

/// The angle between two undirected lines, in [0, pi/2].
double lineAngle(const Eigen::Vector2d& u, const Eigen::Vector2d& v)
{
    const double a = std::atan2(std::abs(cross(u, v)), std::abs(u.dot(v)));
    return a;
}

/// True if the closed segments p1-p2 and q1-q2 share a point (orientation tests).
bool segmentsIntersect(const Eigen::Vector2d& p1, const Eigen::Vector2d& p2, const Eigen::Vector2d& q1,
                       const Eigen::Vector2d& q2)
{
    const auto orient = [](const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c) {
        const double v = cross(b - a, c - a);
        return (v > 0.0) - (v < 0.0);
    };
    const auto onSegment = [](const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c) {
        return std::min(a.x(), b.x()) <= c.x() && c.x() <= std::max(a.x(), b.x()) && std::min(a.y(), b.y()) <= c.y() &&
               c.y() <= std::max(a.y(), b.y());
    };
    const int o1 = orient(p1, p2, q1), o2 = orient(p1, p2, q2), o3 = orient(q1, q2, p1), o4 = orient(q1, q2, p2);
    if (o1 != o2 && o3 != o4)
        return true;
    return (o1 == 0 && onSegment(p1, p2, q1)) || (o2 == 0 && onSegment(p1, p2, q2)) ||
           (o3 == 0 && onSegment(q1, q2, p1)) || (o4 == 0 && onSegment(q1, q2, p2));
}

double pointSegmentDistance(const Eigen::Vector2d& p, const Eigen::Vector2d& a, const Eigen::Vector2d& b)
{
    const Eigen::Vector2d ab = b - a;
    const double len2 = ab.squaredNorm();
    const double t = len2 > 0.0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
    return (a + t * ab - p).norm();
}

/// The median of `gaps` (reordered).
double medianOf(std::vector<double>& gaps)
{
    if (gaps.empty())
        return 0.0;
    std::sort(gaps.begin(), gaps.end());
    const std::size_t mid = gaps.size() / 2;
    return gaps.size() % 2 == 1 ? gaps[mid] : 0.5 * (gaps[mid - 1] + gaps[mid]);
}

// --- the geometry step ---------------------------------------------------------------------

/// The anchors paired by geometry: split into two headland edges, ordered along them.
class GeometryPairing {
public:
    GeometryPairing(std::span<const LocalAnchor> anchors, std::vector<int> ids, const std::vector<Pair>& paired)
        : anchors_(anchors), ids_(std::move(ids)), paired_(paired)
    {
    }

    Expected<std::vector<Pair>> run()
    {
        if (ids_.empty())
            return std::vector<Pair>{};
        if (ids_.size() == 1)
            return loneAnchor(ids_.front());
        if (ids_.size() == 2)
            return std::vector<Pair>{Pair{ids_[0], ids_[1], false}};
        if (auto ok = splitEdges(); !ok)
            return std::unexpected(ok.error());
        orderEdges();
        if (edgeA_.size() != edgeB_.size())
            return countMismatch();
        if (auto ok = checkCloseAnchors(edgeA_, edgeB_); !ok)
            return std::unexpected(ok.error());
        if (auto ok = checkCloseAnchors(edgeB_, edgeA_); !ok)
            return std::unexpected(ok.error());
        std::vector<Pair> pairs;
        pairs.reserve(edgeA_.size());
        for (std::size_t i = 0; i < edgeA_.size(); ++i)
            pairs.push_back(Pair{edgeA_[i], edgeB_[i], false});
        if (auto ok = checkEdgesAreEdges(pairs); !ok)
            return std::unexpected(ok.error());
        return pairs;
    }

private:
    const Eigen::Vector2d& pos(int i) const { return anchors_[static_cast<std::size_t>(i)].position; }
    const LocalAnchor& anchor(int i) const { return anchors_[static_cast<std::size_t>(i)]; }

    /// The partner of `i` among the anchors already paired by line or name, if any.
    std::optional<int> partnerOf(int i) const
    {
        for (const Pair& p : paired_) {
            if (p.first == i)
                return p.second;
            if (p.second == i)
                return p.first;
        }
        return std::nullopt;
    }

    /// One anchor left over after the lines and names: either a second candidate for a row end
    /// that its names already pair, or an end without a partner.
    Expected<std::vector<Pair>> loneAnchor(int lone) const
    {
        const LocalAnchor& a = anchor(lone);
        int nearest = -1;
        double nearestD = std::numeric_limits<double>::infinity();
        for (std::size_t k = 0; k < anchors_.size(); ++k) {
            const double d = (anchors_[k].position - a.position).norm();
            if (static_cast<int>(k) != lone && d < nearestD) {
                nearestD = d;
                nearest = static_cast<int>(k);
            }
        }
        if (nearest >= 0) {
            // Is `lone` as close to `nearest` as a second survey of the same end would be, i.e.
            // much closer than `nearest` is to any other anchor?
            double otherD = std::numeric_limits<double>::infinity();
            for (std::size_t k = 0; k < anchors_.size(); ++k)
                if (static_cast<int>(k) != lone && static_cast<int>(k) != nearest)
                    otherD = std::min(otherD, (anchors_[k].position - pos(nearest)).norm());
            const std::optional<int> partner = partnerOf(nearest);
            if (partner && nearestD < kCloseFraction * otherD)
                return failAt(
                    a, QCoreApplication::translate(
                           "sp::Field", "%1 and %2 are both candidates for the end of the row starting at %3 "
                                        "(%4 apart): remove one of them or name them apart.")
                           .arg(display(anchor(nearest)), display(a), display(anchor(*partner)), metres(nearestD)));
        }
        return failAt(a, QCoreApplication::translate(
                             "sp::Field", "%1 has no end: no anchor lies across the field from it (every other anchor "
                                          "already belongs to a row, by its names or its line).")
                             .arg(display(a)));
    }

    /// Splits the anchors into the two headland edges at the longest link of their Euclidean
    /// minimum spanning tree: the two chains of row ends are each held together by links of about
    /// one row spacing, and joined to each other by a row. First by the nearest neighbours
    /// (splitByNeighbours, O(n log n)), which proves its split is that one; otherwise, or when
    /// it cannot tell, the whole tree (Prim, O(n^2)).
    Expected<void> splitEdges()
    {
        if (splitByNeighbours())
            return {};
        const std::size_t n = ids_.size();
        std::vector<double> best(n, std::numeric_limits<double>::infinity());
        std::vector<int> parent(n, -1);
        std::vector<int> order;  // insertion order: a node's parent comes before it
        order.reserve(n);
        // The nodes not yet in the tree, packed at the front (swap-remove), with their positions,
        // squared distance to the tree and nearest tree node alongside: a branch-free inner loop.
        std::vector<int> rest(n);
        std::vector<double> rx(n), ry(n), rBest(n, std::numeric_limits<double>::infinity());
        std::vector<std::int64_t> rParent(n, -1);  // as wide as a double: the update loop vectorises
        for (std::size_t k = 0; k < n; ++k) {
            rest[k] = static_cast<int>(k);
            rx[k] = pos(ids_[k]).x();
            ry[k] = pos(ids_[k]).y();
        }
        std::size_t remaining = n;
        std::size_t pick = 0;  // index into the packed arrays of the node to add next
        best[0] = 0.0;
        while (remaining > 0) {
            const int u = rest[pick];
            const double ux = rx[pick], uy = ry[pick];
            best[static_cast<std::size_t>(u)] = rBest[pick];
            parent[static_cast<std::size_t>(u)] = static_cast<int>(rParent[pick]);
            order.push_back(u);
            --remaining;
            rest[pick] = rest[remaining];
            rx[pick] = rx[remaining];
            ry[pick] = ry[remaining];
            rBest[pick] = rBest[remaining];
            rParent[pick] = rParent[remaining];
            double* const bestOf = rBest.data();
            std::int64_t* const parentOf = rParent.data();
            const double* const xOf = rx.data();
            const double* const yOf = ry.data();
            for (std::size_t v = 0; v < remaining; ++v) {
                const double dx = xOf[v] - ux, dy = yOf[v] - uy;
                const double d2 = dx * dx + dy * dy;
                const bool closer = d2 < bestOf[v];
                bestOf[v] = closer ? d2 : bestOf[v];
                parentOf[v] = closer ? std::int64_t{u} : parentOf[v];
            }
            double nextD = std::numeric_limits<double>::infinity();
            for (std::size_t v = 0; v < remaining; ++v)
                if (bestOf[v] < nextD) {
                    nextD = bestOf[v];
                    pick = v;
                }
        }
        best[static_cast<std::size_t>(order.front())] = 0.0;
        parent[static_cast<std::size_t>(order.front())] = -1;

        // The longest link (the bridge) and the longest of the others.
        std::size_t bridge = n, runnerUp = n;
        for (std::size_t v = 0; v < n; ++v) {
            if (parent[v] < 0)
                continue;
            if (bridge == n || best[v] > best[bridge]) {
                runnerUp = bridge;
                bridge = v;
            } else if (runnerUp == n || best[v] > best[runnerUp]) {
                runnerUp = v;
            }
        }
        const double bridgeM = std::sqrt(best[bridge]);
        const double runnerUpM = std::sqrt(best[runnerUp]);
        if (bridgeM < kSplitMargin * runnerUpM) {
            const LocalAnchor& a = anchor(ids_[static_cast<std::size_t>(parent[bridge])]);
            const LocalAnchor& b = anchor(ids_[bridge]);
            const LocalAnchor& c = anchor(ids_[static_cast<std::size_t>(parent[runnerUp])]);
            const LocalAnchor& d = anchor(ids_[runnerUp]);
            return failAt(
                a, QCoreApplication::translate(
                       "sp::Field", "The anchors do not fall into two headland edges: %1 to %2 (%3) and %4 to %5 (%6) "
                                    "are about as far apart, so it is not clear which joins the two ends of a row. "
                                    "Name the row ends (e.g. r3s and r3e) or list the anchors in driving order "
                                    "(--anchor-order driving).")
                       .arg(display(a), display(b), metres(bridgeM), display(c), display(d), metres(runnerUpM)));
        }
        // Everything below the bridge's child is edge B: one pass in insertion order.
        std::vector<char> side(n, 0);
        for (int v : order) {
            const auto vi = static_cast<std::size_t>(v);
            if (vi == bridge)
                side[vi] = 1;
            else if (parent[vi] >= 0)
                side[vi] = side[static_cast<std::size_t>(parent[vi])];
        }
        for (std::size_t k = 0; k < n; ++k)
            (side[k] ? edgeB_ : edgeA_).push_back(ids_[k]);
        return {};
    }

    /// The split by each anchor's kNeighbours nearest neighbours (a uniform grid finds them):
    /// the minimum spanning forest of that graph (Kruskal). It is the spanning tree's split if the
    /// forest has exactly two trees and every anchor's k-th neighbour is kSplitMargin times
    /// farther than the forest's longest link: no link between the trees can then be shorter
    /// than that (neither end has the other among its k nearest), so the longest link of the
    /// whole tree joins the two trees and is clearly the longest. False (nothing split) when that
    /// is not shown, e.g. for rows not much longer than k row spacings.
    bool splitByNeighbours()
    {
        constexpr std::size_t kNeighbours = 6;
        const std::size_t n = ids_.size();
        if (n < 4 * kNeighbours)
            return false;
        Eigen::Vector2d lo = pos(ids_[0]), hi = lo;
        for (int i : ids_) {
            lo = lo.cwiseMin(pos(i));
            hi = hi.cwiseMax(pos(i));
        }
        const Eigen::Vector2d extent = hi - lo;
        // About one anchor per cell over the bounding box (the edges are lines across it, so a
        // cell holds a few consecutive row ends).
        const double cell = std::max({std::sqrt(extent.x() * extent.y() / static_cast<double>(n)),
                                      extent.maxCoeff() / static_cast<double>(n), 1e-6});
        const auto cols = static_cast<std::size_t>(extent.x() / cell) + 1;
        const auto rows = static_cast<std::size_t>(extent.y() / cell) + 1;
        if (cols * rows > 8 * n)
            return false;
        const auto cellOf = [&](const Eigen::Vector2d& p) {
            const auto cx = std::min(cols - 1, static_cast<std::size_t>((p.x() - lo.x()) / cell));
            const auto cy = std::min(rows - 1, static_cast<std::size_t>((p.y() - lo.y()) / cell));
            return std::pair{cx, cy};
        };
        // Anchors by cell (counting sort).
        std::vector<std::size_t> start(cols * rows + 1, 0), members(n);
        for (std::size_t k = 0; k < n; ++k) {
            const auto [cx, cy] = cellOf(pos(ids_[k]));
            ++start[cy * cols + cx + 1];
        }
        for (std::size_t c = 0; c < cols * rows; ++c)
            start[c + 1] += start[c];
        std::vector<std::size_t> fill(start.begin(), start.end() - 1);
        for (std::size_t k = 0; k < n; ++k) {
            const auto [cx, cy] = cellOf(pos(ids_[k]));
            members[fill[cy * cols + cx]++] = k;
        }

        struct Link {
            double d;
            std::uint32_t a, b;
        };
        std::vector<Link> links;
        links.reserve(n * kNeighbours);
        double minKth = std::numeric_limits<double>::infinity();
        std::array<std::pair<double, std::size_t>, kNeighbours> nearest{};
        for (std::size_t k = 0; k < n; ++k) {
            const Eigen::Vector2d p = pos(ids_[k]);
            const auto [cx, cy] = cellOf(p);
            std::size_t found = 0;
            for (std::size_t r = 0;; ++r) {
                // The cells r rings out; anything beyond is at least r cells away.
                const std::size_t x0 = cx >= r ? cx - r : 0, x1 = std::min(cols - 1, cx + r);
                const std::size_t y0 = cy >= r ? cy - r : 0, y1 = std::min(rows - 1, cy + r);
                for (std::size_t y = y0; y <= y1; ++y)
                    for (std::size_t x = x0; x <= x1; ++x) {
                        if (std::max(x > cx ? x - cx : cx - x, y > cy ? y - cy : cy - y) != r)
                            continue;  // an inner ring, done before
                        for (std::size_t m = start[y * cols + x]; m < start[y * cols + x + 1]; ++m) {
                            const std::size_t j = members[m];
                            if (j == k)
                                continue;
                            const double d = (pos(ids_[j]) - p).norm();
                            if (found < kNeighbours) {
                                nearest[found++] = {d, j};
                                std::push_heap(nearest.begin(), nearest.begin() + static_cast<std::ptrdiff_t>(found));
                            } else if (d < nearest.front().first) {
                                std::pop_heap(nearest.begin(), nearest.end());
                                nearest.back() = {d, j};
                                std::push_heap(nearest.begin(), nearest.end());
                            }
                        }
                    }
                const bool whole = x0 == 0 && y0 == 0 && x1 == cols - 1 && y1 == rows - 1;
                if ((found == kNeighbours && nearest.front().first <= static_cast<double>(r) * cell) || whole)
                    break;
            }
            if (found < kNeighbours)
                return false;
            minKth = std::min(minKth, nearest.front().first);
            for (const auto& [d, j] : nearest)
                links.push_back({d, static_cast<std::uint32_t>(k), static_cast<std::uint32_t>(j)});
        }

        // Kruskal over the neighbour links.
        std::sort(links.begin(), links.end(), [](const Link& x, const Link& y) { return x.d < y.d; });
        std::vector<std::uint32_t> up(n);
        std::iota(up.begin(), up.end(), 0u);
        const auto root = [&up](std::uint32_t v) {
            while (up[v] != v)
                v = up[v] = up[up[v]];
            return v;
        };
        std::size_t trees = n;
        double longest = 0.0;
        for (const Link& l : links) {
            const std::uint32_t ra = root(l.a), rb = root(l.b);
            if (ra == rb)
                continue;
            up[ra] = rb;
            --trees;
            longest = std::max(longest, l.d);
        }
        if (trees != 2 || minKth < kSplitMargin * longest)
            return false;
        const std::uint32_t first = root(0);
        for (std::size_t k = 0; k < n; ++k)
            (root(static_cast<std::uint32_t>(k)) == first ? edgeA_ : edgeB_).push_back(ids_[k]);
        return true;
    }

    /// Sorts both edges across the field, the same way. Across is perpendicular to the line
    /// between the two edges' centroids: with as many anchors on each edge, that line is the
    /// rows' mean direction exactly (the mean of the row vectors), whatever the edges' shape
    /// (staggered, jagged by rows of unequal length, or a fan).
    void orderEdges()
    {
        const auto centroid = [this](const std::vector<int>& edge) {
            Eigen::Vector2d c = Eigen::Vector2d::Zero();
            for (int i : edge)
                c += pos(i);
            return Eigen::Vector2d(c / static_cast<double>(edge.size()));
        };
        const Eigen::Vector2d along = (centroid(edgeB_) - centroid(edgeA_)).normalized();
        across_ = Eigen::Vector2d(-along.y(), along.x());
        for (std::vector<int>* edge : {&edgeA_, &edgeB_}) {
            std::vector<std::pair<double, int>> keyed;
            keyed.reserve(edge->size());
            for (int i : *edge)
                keyed.emplace_back(across_.dot(pos(i)), i);
            std::sort(keyed.begin(), keyed.end());
            for (std::size_t k = 0; k < edge->size(); ++k)
                (*edge)[k] = keyed[k].second;
        }
    }

    /// "from r1s to r8s", or "at r1s" for an edge of one anchor.
    QString edgeText(const std::vector<int>& edge) const
    {
        if (edge.size() == 1)
            return QCoreApplication::translate("sp::Field", "at %1").arg(display(anchor(edge.front())));
        return QCoreApplication::translate("sp::Field", "from %1 to %2")
            .arg(display(anchor(edge.front())), display(anchor(edge.back())));
    }

    /// Two anchors on one edge much closer together across the field than its other neighbours
    /// (measured across the rows, so that a jagged edge of rows of unequal length does not
    /// count): two candidates for the same row end. `other` is the opposite edge, to name the
    /// row's other end.
    Expected<void> checkCloseAnchors(const std::vector<int>& edge, const std::vector<int>& other) const
    {
        if (edge.size() < 3)
            return {};
        std::vector<double> gaps;
        gaps.reserve(edge.size() - 1);
        for (std::size_t k = 0; k + 1 < edge.size(); ++k)
            gaps.push_back(across_.dot(pos(edge[k + 1]) - pos(edge[k])));
        std::vector<double> sorted = gaps;
        const double typical = medianOf(sorted);
        for (std::size_t k = 0; k < gaps.size(); ++k) {
            if (gaps[k] >= kCloseFraction * typical)
                continue;
            // Named in the order given.
            const int x = std::min(edge[k], edge[k + 1]), y = std::max(edge[k], edge[k + 1]);
            // The other end: by rank once one of the two is left out, if that makes the counts
            // agree; otherwise the nearest anchor of the other edge.
            int partner = other.front();
            if (edge.size() == other.size() + 1) {
                partner = other[std::min(k, other.size() - 1)];
            } else {
                double best = std::numeric_limits<double>::infinity();
                for (int o : other)
                    if ((pos(o) - pos(x)).norm() < best) {
                        best = (pos(o) - pos(x)).norm();
                        partner = o;
                    }
            }
            return failAt(anchor(y),
                          QCoreApplication::translate(
                              "sp::Field", "%1 and %2 are both candidates for the end of the row starting at %3 "
                                           "(%4 apart, where the row ends on this headland are %5 apart across the "
                                           "field): remove one of them or name the row ends.")
                              .arg(display(anchor(x)), display(anchor(y)), display(anchor(partner)),
                                   metres((pos(y) - pos(x)).norm()), metres(typical)));
        }
        return {};
    }

    /// The edges hold different numbers of anchors: find and name what is missing or extra.
    Expected<std::vector<Pair>> countMismatch() const
    {
        const bool aLonger = edgeA_.size() > edgeB_.size();
        const std::vector<int>& longer = aLonger ? edgeA_ : edgeB_;
        const std::vector<int>& shorter = aLonger ? edgeB_ : edgeA_;
        if (auto ok = checkCloseAnchors(longer, shorter); !ok)
            return std::unexpected(ok.error());
        const std::size_t extra = longer.size() - shorter.size();
        if (extra == 1 && !shorter.empty()) {
            // Leave out each anchor of the longer edge in turn and pair the rest in order: the
            // right one leaves the rows' directions smooth (least total turning from row to
            // row), ties broken by the shorter rows (straight across the field).
            std::vector<std::pair<double, double>> score(longer.size());
            for (std::size_t skip = 0; skip < longer.size(); ++skip) {
                double turning = 0.0, length = 0.0;
                Eigen::Vector2d previous = Eigen::Vector2d::Zero();
                for (std::size_t j = 0, k = 0; j < longer.size(); ++j) {
                    if (j == skip)
                        continue;
                    const Eigen::Vector2d row = pos(shorter[k]) - pos(longer[j]);
                    length += row.norm();
                    if (k > 0)
                        turning += lineAngle(previous, row);
                    previous = row;
                    ++k;
                }
                score[skip] = {turning, length};
            }
            const auto best = *std::min_element(score.begin(), score.end());
            std::vector<int> culprits;
            for (std::size_t skip = 0; skip < longer.size(); ++skip)
                if (score[skip].first <= best.first + 1e-9 && score[skip].second <= best.second + 1e-6)
                    culprits.push_back(longer[skip]);
            QStringList names;
            for (int c : culprits)
                names << display(anchor(c));
            return failAt(anchor(culprits.front()),
                          QCoreApplication::translate(
                              "sp::Field",
                              "%1 has no end: no anchor lies across the field from it (the headland edge %2 has %3 "
                              "anchors, the one %4 has %5).")
                              .arg(names.join(QCoreApplication::translate("sp::Field", " or ")), edgeText(longer))
                              .arg(longer.size())
                              .arg(edgeText(shorter))
                              .arg(shorter.size()));
        }
        return failAt(anchor(longer.front()),
                      QCoreApplication::translate(
                          "sp::Field",
                          "The two headland edges hold different numbers of anchors: %1 %2, %3 %4; %5 row ends have "
                          "no partner. Check the survey, or name the row ends (e.g. r3s and r3e).")
                          .arg(longer.size())
                          .arg(edgeText(longer))
                          .arg(shorter.size())
                          .arg(edgeText(shorter))
                          .arg(extra));
    }

    /// Rows are longer than the spacing of the row ends along the edges; otherwise the anchors
    /// do not lie on two headland edges (e.g. a second block of rows) and the pairing means nothing.
    Expected<void> checkEdgesAreEdges(const std::vector<Pair>& pairs) const
    {
        double shortest = std::numeric_limits<double>::infinity();
        std::size_t shortestRow = 0;
        for (std::size_t k = 0; k < pairs.size(); ++k) {
            const double len = (pos(pairs[k].second) - pos(pairs[k].first)).norm();
            if (len < shortest) {
                shortest = len;
                shortestRow = k;
            }
        }
        for (const std::vector<int>* edge : {&edgeA_, &edgeB_}) {
            for (std::size_t k = 0; k + 1 < edge->size(); ++k) {
                const double gap = (pos((*edge)[k + 1]) - pos((*edge)[k])).norm();
                if (gap < shortest)
                    continue;
                const Pair& p = pairs[shortestRow];
                return failAt(anchor((*edge)[k + 1]),
                              QCoreApplication::translate(
                                  "sp::Field",
                                  "The anchors do not lie on two headland edges with the rows between them: %1 and "
                                  "%2, neighbours along one edge, are %3 apart, farther than the shortest row "
                                  "(%4 to %5, %6) is long. Name the row ends (e.g. r3s and r3e) or list the anchors "
                                  "in driving order (--anchor-order driving).")
                                  .arg(display(anchor((*edge)[k])), display(anchor((*edge)[k + 1])), metres(gap),
                                       display(anchor(p.first)), display(anchor(p.second)), metres(shortest)));
            }
        }
        return {};
    }

    std::span<const LocalAnchor> anchors_;
    std::vector<int> ids_;
    const std::vector<Pair>& paired_;
    std::vector<int> edgeA_, edgeB_;
    Eigen::Vector2d across_ = Eigen::Vector2d::UnitX();  // across the field, the edges sorted along it
};

// --- the steps before and after ------------------------------------------------------------

/// Anchors of one line feature: its first vertex then its last.
Expected<void> pairLines(std::span<const LocalAnchor> anchors, std::vector<Pair>& pairs, std::vector<char>& used)
{
    std::vector<std::pair<int, int>> byFeature;  // (rowFeature, index)
    for (std::size_t i = 0; i < anchors.size(); ++i)
        if (anchors[i].rowFeature >= 0)
            byFeature.emplace_back(anchors[i].rowFeature, static_cast<int>(i));
    std::stable_sort(byFeature.begin(), byFeature.end(),
                     [](const auto& a, const auto& b) { return a.first < b.first; });
    for (std::size_t k = 0; k < byFeature.size();) {
        std::size_t end = k;
        while (end < byFeature.size() && byFeature[end].first == byFeature[k].first)
            ++end;
        if (end - k != 2)
            return failAt(anchors[static_cast<std::size_t>(byFeature[k].second)],
                          QCoreApplication::translate("sp::Field",
                                                      "%1 comes from line feature %2, which gave %3 anchors; a row "
                                                      "drawn as a line gives exactly two, its first and last vertex.")
                              .arg(display(anchors[static_cast<std::size_t>(byFeature[k].second)]))
                              .arg(byFeature[k].first + 1)
                              .arg(end - k));
        const int a = byFeature[k].second, b = byFeature[k + 1].second;
        pairs.push_back(Pair{a, b, true});
        used[static_cast<std::size_t>(a)] = used[static_cast<std::size_t>(b)] = 1;
        k = end;
    }
    return {};
}

/// Anchors whose names mark the same row, one each end.
Expected<void> pairNames(std::span<const LocalAnchor> anchors, std::vector<Pair>& pairs, std::vector<char>& used)
{
    struct Named {
        int prefix;  // index into `prefixes`
        std::uint64_t number;
        int end;
        bool directed;
        int index;
    };
    // Prefixes compared without (ASCII) case; a file has few, usually one ("r"), so a list with
    // the last one found tried first is enough.
    std::vector<QStringView> prefixes;
    int last = -1;
    const auto prefixId = [&](QStringView p) {
        if (last >= 0 && equalNoCase(prefixes[static_cast<std::size_t>(last)], p))
            return last;
        for (std::size_t k = 0; k < prefixes.size(); ++k)
            if (equalNoCase(prefixes[k], p))
                return last = static_cast<int>(k);
        prefixes.push_back(p);
        return last = static_cast<int>(prefixes.size() - 1);
    };
    std::vector<Named> named;
    named.reserve(anchors.size());
    for (std::size_t i = 0; i < anchors.size(); ++i) {
        if (used[i])
            continue;
        if (const auto n = parseName(anchors[i].name))
            named.push_back(Named{prefixId(n->prefix), n->number, n->end, n->directed, static_cast<int>(i)});
    }
    std::sort(named.begin(), named.end(), [](const Named& a, const Named& b) {
        return std::tie(a.prefix, a.number, a.end, a.index) < std::tie(b.prefix, b.number, b.end, b.index);
    });
    for (std::size_t k = 0; k < named.size();) {
        std::size_t end = k;
        while (end < named.size() && named[end].prefix == named[k].prefix && named[end].number == named[k].number)
            ++end;
        std::array<std::vector<const Named*>, 2> ends;
        for (std::size_t j = k; j < end; ++j)
            ends[static_cast<std::size_t>(named[j].end)].push_back(&named[j]);
        for (int e = 0; e < 2; ++e) {
            const auto& list = ends[static_cast<std::size_t>(e)];
            if (list.size() < 2)
                continue;
            const LocalAnchor& a = anchors[static_cast<std::size_t>(list[0]->index)];
            const LocalAnchor& b = anchors[static_cast<std::size_t>(list[1]->index)];
            return failAt(b, QCoreApplication::translate(
                                 "sp::Field", "%1 (%2) and %3 (%4) both name the %5 of the same row: each row end "
                                              "needs one anchor, and names must tell the rows apart.")
                                 .arg(display(a), a.source, display(b), b.source,
                                      e == 0 ? QCoreApplication::translate("sp::Field", "first end")
                                             : QCoreApplication::translate("sp::Field", "second end")));
        }
        if (ends[0].size() == 1 && ends[1].size() == 1) {
            const int a = ends[0].front()->index, b = ends[1].front()->index;
            pairs.push_back(Pair{a, b, ends[0].front()->directed || ends[1].front()->directed});
            used[static_cast<std::size_t>(a)] = used[static_cast<std::size_t>(b)] = 1;
        }
        k = end;
    }
    return {};
}

QString rowText(const RowPairing& p, std::size_t k)
{
    return QCoreApplication::translate("sp::Field", "%1 (%2 -> %3)")
        .arg(k + 1)
        .arg(p.rows[k].startName.isEmpty() ? QStringLiteral("?") : p.rows[k].startName,
             p.rows[k].endName.isEmpty() ? QStringLiteral("?") : p.rows[k].endName);
}

/// Orders the rows across the field, gives each its direction, and checks neighbours.
Expected<RowPairing> orderRows(std::span<const LocalAnchor> anchors, std::vector<Pair> pairs)
{
    const auto at = [&](int i) -> const LocalAnchor& { return anchors[static_cast<std::size_t>(i)]; };
    for (const Pair& p : pairs) {
        const double len = (at(p.second).position - at(p.first).position).norm();
        if (len < kMinRowLengthM)
            return failAt(at(p.second), QCoreApplication::translate(
                                            "sp::Field", "The row %1 -> %2 has zero length: %2 lies %3 mm from %1.")
                                            .arg(display(at(p.first)), display(at(p.second)))
                                            .arg(len * 1e3, 0, 'f', 1));
    }

    // The field's row direction (rows flipped to agree with the first), and across it.
    const Eigen::Vector2d ref = (at(pairs.front().second).position - at(pairs.front().first).position).normalized();
    Eigen::Vector2d mean = Eigen::Vector2d::Zero();
    for (const Pair& p : pairs) {
        const Eigen::Vector2d u = (at(p.second).position - at(p.first).position).normalized();
        mean += u.dot(ref) >= 0.0 ? u : Eigen::Vector2d(-u);
    }
    const Eigen::Vector2d along = mean.norm() > 0.0 ? mean.normalized() : ref;
    const Eigen::Vector2d across(-along.y(), along.x());
    std::vector<std::pair<double, std::size_t>> keyed;
    keyed.reserve(pairs.size());
    for (std::size_t k = 0; k < pairs.size(); ++k)
        keyed.emplace_back(across.dot(0.5 * (at(pairs[k].first).position + at(pairs[k].second).position)), k);
    std::sort(keyed.begin(), keyed.end());

    // Row 1: the outer row nearest to the first anchor given.
    const Eigen::Vector2d first = anchors.front().position;
    const auto distanceTo = [&](const Pair& p) {
        return pointSegmentDistance(first, at(p.first).position, at(p.second).position);
    };
    if (distanceTo(pairs[keyed.back().second]) < distanceTo(pairs[keyed.front().second]))
        std::reverse(keyed.begin(), keyed.end());

    std::vector<Pair> ordered;
    ordered.reserve(pairs.size());
    for (const auto& [key, k] : keyed)
        ordered.push_back(pairs[k]);
    // Directions: the names' or the line's where they say; row 1 otherwise from its end nearest
    // the first anchor; every other row with its start on row 1's start headland.
    Pair& row1 = ordered.front();
    if (!row1.directed && (at(row1.second).position - first).norm() < (at(row1.first).position - first).norm())
        std::swap(row1.first, row1.second);
    const Eigen::Vector2d dir1 = at(row1.second).position - at(row1.first).position;
    for (std::size_t k = 1; k < ordered.size(); ++k) {
        Pair& p = ordered[k];
        if (!p.directed && (at(p.second).position - at(p.first).position).dot(dir1) < 0.0)
            std::swap(p.first, p.second);
    }

    RowPairing out;
    out.rows.reserve(ordered.size());
    out.anchorIndex.reserve(ordered.size());
    out.lines.reserve(static_cast<qsizetype>(ordered.size()));
    const LineTemplate line(QCoreApplication::translate("sp::Field", "row %1: %2 -> %3"));
    for (std::size_t k = 0; k < ordered.size(); ++k) {
        const LocalAnchor& s = at(ordered[k].first);
        const LocalAnchor& e = at(ordered[k].second);
        out.rows.push_back(Row{s.position, e.position, s.name, e.name, s.source, e.source});
        out.anchorIndex.push_back({ordered[k].first, ordered[k].second});
        out.lines << line.fill({QString::number(k + 1), display(s), display(e)});
    }

    // Neighbours: roughly parallel, not crossing.
    for (std::size_t k = 0; k + 1 < out.rows.size(); ++k) {
        const Row& r = out.rows[k];
        const Row& q = out.rows[k + 1];
        const double angle = lineAngle(r.end - r.start, q.end - q.start);
        if (angle > kMaxNeighbourAngleRad)
            return failAt(at(ordered[k + 1].first),
                          QCoreApplication::translate("sp::Field",
                                                      "Neighbouring rows %1 and %2 differ in direction by %3 degrees "
                                                      "(at most %4 expected): check which anchors make these rows.")
                              .arg(rowText(out, k), rowText(out, k + 1))
                              .arg(angle * 180.0 / std::numbers::pi, 0, 'f', 1)
                              .arg(kMaxNeighbourAngleRad * 180.0 / std::numbers::pi, 0, 'f', 0));
        if (segmentsIntersect(r.start, r.end, q.start, q.end))
            return failAt(at(ordered[k + 1].first),
                          QCoreApplication::translate("sp::Field",
                                                      "Row %1 and row %2 cross each other: check which anchors make "
                                                      "these rows.")
                              .arg(rowText(out, k), rowText(out, k + 1)));
    }
    return out;
}

}  // namespace

std::optional<RowEndName> parseRowEndName(const QString& name)
{
    const auto p = parseName(name);
    if (!p)
        return std::nullopt;
    QString prefix = p->prefix.toString();
    for (QChar& c : prefix)  // ASCII only, as the pairing compares them
        if (c >= u'A' && c <= u'Z')
            c = QChar(c.unicode() + 32);
    return RowEndName{prefix + u'#' + QString::number(p->number), p->end, p->directed};
}

Expected<RowPairing> pairRows(std::span<const LocalAnchor> anchors, AnchorOrder order)
{
    if (order == AnchorOrder::Driving || anchors.size() < 2) {
        auto rows = rowsFromAnchors(anchors);
        if (!rows)
            return std::unexpected(rows.error());
        RowPairing out;
        out.rows = std::move(*rows);
        const LineTemplate line(QCoreApplication::translate("sp::Field", "row %1: %2 -> %3"));
        for (std::size_t k = 0; k < out.rows.size(); ++k) {
            out.anchorIndex.push_back({static_cast<int>(2 * k), static_cast<int>(2 * k + 1)});
            out.lines << line.fill({QString::number(k + 1), display(anchors[2 * k]), display(anchors[2 * k + 1])});
        }
        return out;
    }
    for (const LocalAnchor& a : anchors)
        if (!a.position.allFinite())
            return failAt(
                a, QCoreApplication::translate("sp::Field", "Anchor %1 has no finite local position.").arg(display(a)));

    std::vector<Pair> pairs;
    pairs.reserve(anchors.size() / 2);
    std::vector<char> used(anchors.size(), 0);
    if (auto ok = pairLines(anchors, pairs, used); !ok)
        return std::unexpected(ok.error());
    if (auto ok = pairNames(anchors, pairs, used); !ok)
        return std::unexpected(ok.error());
    std::vector<int> rest;
    for (std::size_t i = 0; i < anchors.size(); ++i)
        if (!used[i])
            rest.push_back(static_cast<int>(i));
    auto byGeometry = GeometryPairing(anchors, std::move(rest), pairs).run();
    if (!byGeometry)
        return std::unexpected(byGeometry.error());
    pairs.insert(pairs.end(), byGeometry->begin(), byGeometry->end());
    return orderRows(anchors, std::move(pairs));
}

}  // namespace sp
