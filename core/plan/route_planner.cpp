#include "plan/route_planner.h"

#include "plan/plan_text.h"

#include <QCoreApplication>

#include <algorithm>
#include <bit>
#include <cmath>
#include <limits>
#include <map>
#include <numeric>
#include <optional>
#include <tuple>
#include <unordered_map>

namespace sp {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

/// Auto's class of routes: turns span at most kWindow row spacings, and the route runs at most
/// kLookAhead - 1 rows ahead of the lowest row it has not driven yet.
constexpr int kWindow = 3;
constexpr int kLookAhead = 2 * kWindow;

Eigen::Vector2d leftNormal(const Eigen::Vector2d& u) { return {-u.y(), u.x()}; }

/// The field's rows as the route sees them: across-field positions, and which headland each row's
/// start lies on (0: row 0's start side, 1: the other).
struct Layout {
    std::vector<int> across;     // position -> field row
    std::vector<int> startSide;  // field row -> side of its start
};

Eigen::Vector2d meanDirection(const std::vector<Row>& rows)
{
    const Eigen::Vector2d u0 = (rows.front().end - rows.front().start).normalized();
    Eigen::Vector2d sum = Eigen::Vector2d::Zero();
    for (const Row& r : rows) {
        const Eigen::Vector2d d = (r.end - r.start).normalized();
        sum += d.dot(u0) >= 0.0 ? d : Eigen::Vector2d(-d);
    }
    return sum.norm() > 0.0 ? Eigen::Vector2d(sum.normalized()) : u0;
}

Layout layoutOf(const std::vector<Row>& rows)
{
    Layout l;
    l.across = rowsAcrossField(rows);
    const Eigen::Vector2d u = meanDirection(rows);
    l.startSide.resize(rows.size());
    for (std::size_t i = 0; i < rows.size(); ++i)
        l.startSide[i] = (rows[i].start - rows[i].end).dot(u) < 0.0 ? 0 : 1;
    return l;
}

/// The row at route position p, driven from the headland `entrySide` (0: row 0's start side).
RouteStep stepAt(const Layout& layout, int p, int entrySide)
{
    const int r = layout.across[static_cast<std::size_t>(p)];
    return RouteStep{r, layout.startSide[static_cast<std::size_t>(r)] == entrySide};
}

/// Positions 0, 1, 2, ... across the field: the serpentine's route.
std::vector<int> serpentinePositions(int n)
{
    std::vector<int> p(static_cast<std::size_t>(std::max(n, 0)));
    std::iota(p.begin(), p.end(), 0);
    return p;
}

QString turnName(const std::vector<Row>& rows, int a, int b)
{
    return QCoreApplication::translate("sp::Planner", "the turn from %1 to %2")
        .arg(plan_text::describeRow(rows, static_cast<std::size_t>(a)),
             plan_text::describeRow(rows, static_cast<std::size_t>(b)));
}

}  // namespace

struct RouteCacheData {
    struct Entry {
        double duration = kInf;
        Eigen::AlignedBox2d box;  // the turn's neighbourhood when it was computed
    };
    std::vector<Row> rows;
    std::vector<Eigen::Vector2d> boundary;
    std::uint64_t fingerprint = 0;
    std::unordered_map<std::uint64_t, Entry> durations;  // key: (row a, row b, headland)
    std::size_t recomputed = 0;

    static std::uint64_t key(int a, int b, int side)
    {
        return (static_cast<std::uint64_t>(a) << 33) | (static_cast<std::uint64_t>(b) << 1) | static_cast<std::uint64_t>(side);
    }

    /// Forgets the turn times an edit may have changed: those of turns from or to a changed row, and
    /// those whose neighbourhood meets a changed bed or boundary edge (old or new).
    void update(const std::vector<Row>& newRows, const FieldModel& field, std::uint64_t newFingerprint)
    {
        recomputed = 0;
        if (newRows.size() != rows.size() || newFingerprint != fingerprint) {
            durations.clear();
        } else {
            std::vector<Eigen::AlignedBox2d> changed;
            std::vector<bool> rowChanged(rows.size(), false);
            const double halfWidth = field.params().wf / 2.0 + 1.0;
            const auto bedBox = [&](const Row& r) {
                Eigen::AlignedBox2d b(r.start.cwiseMin(r.end), r.start.cwiseMax(r.end));
                b.min() -= Eigen::Vector2d::Constant(halfWidth);
                b.max() += Eigen::Vector2d::Constant(halfWidth);
                return b;
            };
            for (std::size_t i = 0; i < rows.size(); ++i)
                if (rows[i].start != newRows[i].start || rows[i].end != newRows[i].end) {
                    rowChanged[i] = true;
                    changed.push_back(bedBox(rows[i]));
                    changed.push_back(bedBox(newRows[i]));
                }
            // Boundary edges in one polygon and not the other.
            const auto edgeBoxes = [&](const std::vector<Eigen::Vector2d>& a, const std::vector<Eigen::Vector2d>& b) {
                const auto same = [](const Eigen::Vector2d& p, const Eigen::Vector2d& q) { return p == q; };
                for (std::size_t i = 0; i < a.size(); ++i) {
                    const Eigen::Vector2d& p = a[i];
                    const Eigen::Vector2d& q = a[(i + 1) % a.size()];
                    bool found = false;
                    for (std::size_t j = 0; j < b.size() && !found; ++j)
                        found = same(b[j], p) && same(b[(j + 1) % b.size()], q);
                    if (!found)
                        changed.emplace_back(p.cwiseMin(q), p.cwiseMax(q));
                }
            };
            if (boundary != field.boundary()) {
                edgeBoxes(boundary, field.boundary());
                edgeBoxes(field.boundary(), boundary);
            }
            if (!changed.empty()) {
                for (auto it = durations.begin(); it != durations.end();) {
                    const int a = static_cast<int>(it->first >> 33);
                    const int b = static_cast<int>((it->first >> 1) & 0xffffffffu);
                    bool stale = rowChanged[static_cast<std::size_t>(a)] || rowChanged[static_cast<std::size_t>(b)];
                    for (std::size_t c = 0; c < changed.size() && !stale; ++c)
                        stale = changed[c].intersects(it->second.box);
                    it = stale ? durations.erase(it) : std::next(it);
                }
            }
        }
        rows = newRows;
        boundary = field.boundary();
        fingerprint = newFingerprint;
    }
};

namespace {

/// Designs and remembers the turns between rows, by route positions and headland side.
class TurnTable {
public:
    TurnTable(const std::vector<Row>& rows, const Layout& layout, TurnPlanner& planner, RouteCacheData* cache)
        : rows_(rows), layout_(layout), planner_(planner), cache_(cache)
    {
    }

    struct Entry {
        std::optional<TurnDesign> design;
        std::optional<TurnFailure> failure;
        double duration = kInf;
    };

    /// Pose where the row at route position p is left, when it is entered on `entrySide`.
    [[nodiscard]] RouteStep step(int p, int entrySide) const { return stepAt(layout_, p, entrySide); }

    /// The time of the turn at headland `side` from the row at position a (left there) to the row
    /// at b, or inf when nothing fits (remembered: the dynamic programme asks again and again).
    double duration(int a, int b, int side)
    {
        const auto key = std::make_tuple(a, b, side);
        if (auto it = durations_.find(key); it != durations_.end())
            return it->second;
        const RouteStep sa = step(a, 1 - side), sb = step(b, side);
        const std::uint64_t rowKey = RouteCacheData::key(sa.row, sb.row, side);
        if (cache_)
            if (auto it = cache_->durations.find(rowKey); it != cache_->durations.end())
                return durations_.emplace(key, it->second.duration).first->second;
        const auto [from, to] = poses(sa, sb);
        const std::optional<double> d = planner_.duration(from, to);
        const double value = d ? *d : kInf;
        if (cache_) {
            cache_->durations.emplace(rowKey, RouteCacheData::Entry{value, planner_.neighbourhood(from, to)});
            ++cache_->recomputed;
        }
        return durations_.emplace(key, value).first->second;
    }

    /// The same turn, designed.
    Entry get(int a, int b, int side) { return design(step(a, 1 - side), step(b, side)); }

    /// The turn from one driven row to the next, whatever their positions.
    Entry design(const RouteStep& from, const RouteStep& to)
    {
        const auto [a, b] = poses(from, to);
        Entry e;
        auto d = planner_.design(a, b, from.row, to.row);
        if (d) {
            e.duration = planner_.estimatedDurationS(*d);
            e.design = std::move(*d);
        } else {
            e.failure = std::move(d.error());
        }
        return e;
    }

    [[nodiscard]] const TurnPlanner& planner() const { return planner_; }

private:
    /// Where the turn from driving `from` to driving `to` starts and ends.
    [[nodiscard]] std::pair<Pose2, Pose2> poses(const RouteStep& from, const RouteStep& to) const
    {
        const Row& ra = rows_[static_cast<std::size_t>(from.row)];
        const Row& rb = rows_[static_cast<std::size_t>(to.row)];
        const Eigen::Vector2d aExit = from.forward ? ra.end : ra.start;
        const Eigen::Vector2d aEntry = from.forward ? ra.start : ra.end;
        const Eigen::Vector2d bEntry = to.forward ? rb.start : rb.end;
        const Eigen::Vector2d bExit = to.forward ? rb.end : rb.start;
        const Eigen::Vector2d ua = aExit - aEntry, ub = bExit - bEntry;
        return {Pose2{aExit, std::atan2(ua.y(), ua.x())}, Pose2{bEntry, std::atan2(ub.y(), ub.x())}};
    }

    const std::vector<Row>& rows_;
    const Layout& layout_;
    TurnPlanner& planner_;
    RouteCacheData* cache_;
    std::map<std::tuple<int, int, int>, double> durations_;
};

std::unexpected<Error> turnError(const std::vector<Row>& rows, const TurnFailure& f, const TurnPlanner& planner)
{
    const double wb = planner.headlandDepthM();
    const QString what = turnName(rows, f.fromRow, f.toRow);
    QString message;
    if (!f.geometryError.isEmpty())
        message = plan_text::sentence(
            QCoreApplication::translate("sp::Planner", "Cannot plan %1: %2").arg(what, f.geometryError));
    else
        message = plan_text::sentence(
            QCoreApplication::translate("sp::Planner",
                                        "Cannot fit %1 into the headland of w_b = %2 with bends of radius %3 or more "
                                        "(%4 x the vehicle's physical minimum %5): %6. A deeper headland (w_b), a "
                                        "smaller steering-limited radius or another row order is needed.")
                .arg(what, plan_text::metres(wb), plan_text::metres(planner.minRadiusM()))
                .arg(planner.safetyFactor(), 0, 'f', 2)
                .arg(plan_text::metres(planner.physicalMinRadiusM()), f.describe()));
    auto error = fail(Error::Kind::Geometry, message, {}, -1,
                      QCoreApplication::translate("sp::Planner", "row %1 -> row %2").arg(f.fromRow + 1).arg(f.toRow + 1));
    error.error().rows = {f.fromRow, f.toRow};
    return error;
}

/// A fixed sequence of route positions (Serpentine, Skip): its turns, or the first that fails.
Expected<RouteChoice> follow(const std::vector<Row>& rows, const std::vector<int>& positions, TurnTable& table,
                             const RowOrder& order)
{
    RouteChoice c;
    c.order = order;
    for (std::size_t k = 0; k < positions.size(); ++k)
        c.route.push_back(table.step(positions[k], static_cast<int>(k % 2)));
    for (std::size_t k = 0; k + 1 < positions.size(); ++k) {
        const auto e = table.get(positions[k], positions[k + 1], static_cast<int>((k + 1) % 2));
        if (!e.design)
            return turnError(rows, *e.failure, table.planner());
        c.turns.push_back(*e.design);
        c.turnTimeS += e.duration;
    }
    return c;
}

std::vector<int> skipPositions(int n, int k)
{
    std::vector<int> out;
    for (int cls = 0; cls <= k; ++cls) {
        std::vector<int> members;
        for (int p = cls; p < n; p += k + 1)
            members.push_back(p);
        if (cls % 2 == 1)
            std::reverse(members.begin(), members.end());
        out.insert(out.end(), members.begin(), members.end());
    }
    return out;
}

/// Auto: the dynamic programme over (lowest undriven position L, which of the next kLookAhead - 1
/// positions are driven, current position). The number of rows driven, and so the headland of
/// the next turn, follows from the state. Returns the positions in driving order, or nothing.
std::optional<std::vector<int>> bestPositions(int n, TurnTable& table, double* turnTime)
{
    constexpr int kMaskBits = kLookAhead - 1;
    constexpr int kMasks = 1 << kMaskBits;
    constexpr int kOffsets = kWindow + kLookAhead;  // current = L - kWindow + off
    const auto index = [&](int L, int mask, int off) {
        return (static_cast<std::size_t>(L) * kMasks + static_cast<std::size_t>(mask)) * kOffsets + static_cast<std::size_t>(off);
    };
    const std::size_t states = static_cast<std::size_t>(n + 1) * kMasks * kOffsets;
    std::vector<double> cost(states, kInf);
    std::vector<std::int64_t> parent(states, -1);
    std::vector<int> moveTo(states, -1);
    const auto visited = [&](int L, int mask, int p) {
        return p < L || (p > L && p <= L + kMaskBits && ((mask >> (p - L - 1)) & 1));
    };
    // Start: position 0 driven.
    const auto advance = [&](int L, int mask) {
        // L was just driven: move L to the next undriven position, shifting the mask with it.
        while (true) {
            ++L;
            const bool bit0 = mask & 1;
            mask >>= 1;
            if (!bit0)
                break;
        }
        return std::pair{L, mask};
    };
    {
        const auto [L, mask] = advance(0, 0);
        cost[index(L, mask, 0 - L + kWindow)] = 0.0;
    }
    for (int v = 1; v < n; ++v) {
        for (int L = std::max(0, v - kMaskBits); L <= std::min(v, n - 1); ++L) {
            for (int mask = 0; mask < kMasks; ++mask) {
                if (L + std::popcount(static_cast<unsigned>(mask)) != v)
                    continue;
                if (mask != 0 && L + static_cast<int>(std::bit_width(static_cast<unsigned>(mask))) >= n)
                    continue;
                for (int off = 0; off < kOffsets; ++off) {
                    const double here = cost[index(L, mask, off)];
                    if (!std::isfinite(here))
                        continue;
                    const int c = L - kWindow + off;
                    const int side = v % 2;  // the headland the current row is left at
                    for (int b = std::max(L, c - kWindow); b <= std::min({c + kWindow, L + kMaskBits, n - 1}); ++b) {
                        if (b == c || visited(L, mask, b))
                            continue;
                        const double turn = table.duration(c, b, side);
                        if (!std::isfinite(turn))
                            continue;
                        int L2 = L, mask2 = mask;
                        if (b == L)
                            std::tie(L2, mask2) = advance(L, mask);
                        else
                            mask2 |= 1 << (b - L - 1);
                        const int off2 = b - L2 + kWindow;
                        if (off2 < 0 || off2 >= kOffsets)
                            continue;
                        if (v + 1 < n && L2 > b + kWindow)
                            continue;  // nothing left within reach
                        const std::size_t to = index(L2, mask2, off2);
                        const double total = here + turn;
                        if (total < cost[to]) {
                            cost[to] = total;
                            parent[to] = static_cast<std::int64_t>(index(L, mask, off));
                            moveTo[to] = b;
                        }
                    }
                }
            }
        }
    }
    double best = kInf;
    std::int64_t at = -1;
    for (int off = 0; off < kOffsets; ++off) {
        const std::size_t i = index(n, 0, off);
        if (cost[i] < best) {
            best = cost[i];
            at = static_cast<std::int64_t>(i);
        }
    }
    if (at < 0)
        return std::nullopt;
    std::vector<int> positions;
    while (at >= 0 && moveTo[static_cast<std::size_t>(at)] >= 0) {
        positions.push_back(moveTo[static_cast<std::size_t>(at)]);
        at = parent[static_cast<std::size_t>(at)];
    }
    positions.push_back(0);
    std::reverse(positions.begin(), positions.end());
    *turnTime = best;
    return positions;
}

/// Whether a position sequence is Serpentine or Skip (K), for naming what Auto chose.
RowOrder classify(const std::vector<int>& positions)
{
    const int n = static_cast<int>(positions.size());
    if (positions == serpentinePositions(n))
        return RowOrder{RowOrder::Kind::Serpentine, 1};
    for (int k = 1; k <= kWindow; ++k)
        if (positions == skipPositions(n, k))
            return RowOrder{RowOrder::Kind::Skip, k};
    return RowOrder{RowOrder::Kind::Auto, 1};
}

}  // namespace

RouteCache::RouteCache() : d_(std::make_unique<RouteCacheData>()) {}
RouteCache::~RouteCache() = default;
void RouteCache::clear()
{
    d_->durations.clear();
    d_->rows.clear();
}
std::size_t RouteCache::size() const { return d_->durations.size(); }
std::size_t RouteCache::recomputed() const { return d_->recomputed; }

std::vector<int> rowsAcrossField(const std::vector<Row>& rows)
{
    std::vector<int> order(rows.size());
    std::iota(order.begin(), order.end(), 0);
    if (rows.empty())
        return order;
    const Eigen::Vector2d n = leftNormal(meanDirection(rows));
    std::vector<double> pos(rows.size());
    for (std::size_t i = 0; i < rows.size(); ++i)
        pos[i] = n.dot((rows[i].start + rows[i].end) / 2.0);
    std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return pos[static_cast<std::size_t>(a)] < pos[static_cast<std::size_t>(b)]; });
    // Start on row 0's side: row 0 nearer the last position than the first reverses the order.
    const double lo = pos[static_cast<std::size_t>(order.front())], hi = pos[static_cast<std::size_t>(order.back())];
    if (hi - pos[0] < pos[0] - lo)
        std::reverse(order.begin(), order.end());
    return order;
}

std::vector<RouteStep> fixedRoute(const std::vector<Row>& rows, const RowOrder& order, RowOrder* used)
{
    const int n = static_cast<int>(rows.size());
    std::vector<RouteStep> route;
    route.reserve(rows.size());
    if (order.kind == RowOrder::Kind::Survey || n == 0) {
        for (int k = 0; k < n; ++k)
            route.push_back(RouteStep{k, true});
        if (used)
            *used = RowOrder{RowOrder::Kind::Survey, 1};
        return route;
    }
    const Layout layout = layoutOf(rows);
    const RowOrder kind = order.kind == RowOrder::Kind::Skip ? RowOrder{RowOrder::Kind::Skip, std::max(1, order.skip)}
                                                             : RowOrder{RowOrder::Kind::Serpentine, 1};
    const std::vector<int> positions =
        kind.kind == RowOrder::Kind::Skip ? skipPositions(n, kind.skip) : serpentinePositions(n);
    // Each row entered at headland k % 2, the first at row 0's start side, as follow() drives them.
    for (std::size_t k = 0; k < positions.size(); ++k)
        route.push_back(stepAt(layout, positions[k], static_cast<int>(k % 2)));
    if (used)
        *used = kind;
    return route;
}

Expected<RouteChoice> planRoute(const std::vector<Row>& rows, const RowOrder& order, TurnPlanner& turns, RouteCache* cache)
{
    if (rows.empty())
        return fail(Error::Kind::Invalid,
                    QCoreApplication::translate("sp::Planner", "There are no rows to plan a path through."));
    const double wb = turns.headlandDepthM();
    Layout layout = layoutOf(rows);
    RouteCacheData* data = cache ? cache->d_.get() : nullptr;
    if (data)
        data->update(rows, turns.field(), turns.fingerprint());
    TurnTable table(rows, layout, turns, data);
    const int n = static_cast<int>(rows.size());

    switch (order.kind) {
    case RowOrder::Kind::Survey: {
        RouteChoice c;
        c.order = order;
        for (int k = 0; k < n; ++k)
            c.route.push_back(RouteStep{k, true});
        for (int k = 0; k + 1 < n; ++k) {
            auto e = table.design(c.route[static_cast<std::size_t>(k)], c.route[static_cast<std::size_t>(k) + 1]);
            if (!e.design)
                return turnError(rows, *e.failure, table.planner());
            c.turns.push_back(std::move(*e.design));
            c.turnTimeS += e.duration;
        }
        return c;
    }
    case RowOrder::Kind::Serpentine:
        return follow(rows, serpentinePositions(n), table, order);
    case RowOrder::Kind::Skip:
        return follow(rows, skipPositions(n, std::max(1, order.skip)), table, order);
    case RowOrder::Kind::Auto: {
        if (n == 1) {
            std::vector<int> p{0};
            return follow(rows, p, table, RowOrder{RowOrder::Kind::Serpentine, 1});
        }
        // Optimal by construction: when every turn of the serpentine is a plain U of radius r_m,
        // any other order only adds turns across more rows, each a longer U.
        {
            auto serpentine = follow(rows, serpentinePositions(n), table, RowOrder{RowOrder::Kind::Serpentine, 1});
            if (serpentine && std::all_of(serpentine->turns.begin(), serpentine->turns.end(), [&](const TurnDesign& t) {
                    return t.type == TurnType::U && t.radiusM >= turns.maxRadiusM();
                }))
                return serpentine;
        }
        double turnTime = 0.0;
        auto best = bestPositions(n, table, &turnTime);
        if (!best) {
            // Nothing fits: say why for the simplest candidates, the neighbouring row and the row after.
            // Nothing fits: say why for the turns that fail along the serpentine (the turn from each
            // row to its neighbour, at the headland the serpentine takes it): where an edit broke
            // the field, that names the rows it broke. Failing that, the turns from the first row
            // to its two neighbours.
            QStringList why;
            std::vector<int> failing;  // the first turn named, to mark on a map
            const auto explain = [&](int a, int b, int side) {
                const auto e = table.get(a, b, side);
                if (e.failure) {
                    why << QCoreApplication::translate("sp::Planner", "for %1, %2")
                               .arg(turnName(rows, e.failure->fromRow, e.failure->toRow), e.failure->describe());
                    if (failing.empty())
                        failing = {e.failure->fromRow, e.failure->toRow};
                }
            };
            for (int a = 0; a + 1 < n && why.size() < 2; ++a)
                explain(a, a + 1, (a + 1) % 2);
            for (int b : {1, 2})
                if (why.isEmpty() && b < n)
                    explain(0, b, 1);
            if (why.isEmpty())  // every neighbouring turn fits, but no route joins them all
                why << QCoreApplication::translate("sp::Planner", "every turn to a neighbouring row fits, but no route "
                                                                  "through all the rows does");
            auto error = fail(Error::Kind::Geometry,
                              QCoreApplication::translate(
                                  "sp::Planner",
                                  "No row order fits every turn into the headland of w_b = %1 (routes whose turns span "
                                  "up to %2 rows were tried): %3. A deeper headland (w_b) or a smaller steering-limited "
                                  "radius is needed.")
                                  .arg(plan_text::metres(wb))
                                  .arg(kWindow)
                                  .arg(why.join(QStringLiteral("; "))));
            error.error().rows = std::move(failing);
            return error;
        }
        auto c = follow(rows, *best, table, classify(*best));
        if (c)
            c->order = classify(*best);
        return c;
    }
    }
    return fail(Error::Kind::Invalid, QStringLiteral("unknown row order"));
}

}  // namespace sp
