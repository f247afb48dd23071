#pragma once

#include "common/error.h"
#include "field/row.h"
#include "plan/path_planner.h"
#include "plan/turn_planner.h"

#include <memory>
#include <vector>

namespace sp {

/// The route through the rows and the turns between them (docs/row-order.md).
struct RouteChoice {
    std::vector<RouteStep> route;    ///< every row once, in driving order
    std::vector<TurnDesign> turns;   ///< route.size() - 1: the turn after each step
    RowOrder order;                  ///< the order followed (Auto resolved: what it chose)
    double turnTimeS = 0.0;          ///< the turns' estimated time, s (TurnPlanner::estimatedDurationS)
};

struct RouteCacheData;

/// The route search's turn times between rows, kept from one search over a field to the next: a
/// search after an edit recomputes only the times of turns whose neighbourhood (the beds and
/// boundary edges a turn between those rows can reach) changed. Not thread-safe.
class RouteCache {
public:
    RouteCache();
    ~RouteCache();
    RouteCache(const RouteCache&) = delete;
    RouteCache& operator=(const RouteCache&) = delete;

    void clear();
    /// Turn times kept, and those the last search had to compute anew.
    [[nodiscard]] std::size_t size() const;
    [[nodiscard]] std::size_t recomputed() const;

private:
    friend Expected<RouteChoice> planRoute(const std::vector<Row>&, const RowOrder&, TurnPlanner&, RouteCache*);
    std::unique_ptr<RouteCacheData> d_;
};

/// Rows from one side of the field to the other: field row indices sorted by the position of their
/// mid-points along the mean row normal, starting with row 0's side (rows that run either way are
/// aligned first). Ties keep index order.
[[nodiscard]] std::vector<int> rowsAcrossField(const std::vector<Row>& rows);

/// Plans the route in `order` through `rows` (the field's rows, field indices) and designs its turns
/// with `turns`:
/// - Survey: the rows as given, each from its start to its end;
/// - Serpentine: across the field from row 0, entering row 0 at its start, the rows alternately up
///   and down;
/// - Skip (K): every (K+1)-th row across the field, then back for the next class of rows, and so on
///   (rows i, i + K + 1, ... ), so that most turns span K + 1 row spacings;
/// - Auto: of all routes that start like Serpentine and whose turns span at most three row
///   spacings, the one whose turns take the least time and all fit (a dynamic programme over the
///   rows with a window of look-ahead, exact within that class; docs/row-order.md).
/// Fails (Error::Kind::Geometry) when a turn of the route does not fit (Auto: when no route of the
/// class does); the message names the turn and gives, for each turn type, the headland it needs.
/// `cache`, if given, carries the turn times from the previous search over the same field.
/// The route of a fixed row order without designing turns (the paper's style, whose turns are the
/// Table III points): Survey as given; Serpentine, and Auto (the paper's style has no other turn
/// to choose), across the field from row 0 with the rows alternately up and down; Skip (K) as in
/// planRoute. The order the route follows is returned in `used` when given.
[[nodiscard]] std::vector<RouteStep> fixedRoute(const std::vector<Row>& rows, const RowOrder& order,
                                                RowOrder* used = nullptr);

[[nodiscard]] Expected<RouteChoice> planRoute(const std::vector<Row>& rows, const RowOrder& order, TurnPlanner& turns,
                                              RouteCache* cache = nullptr);

}  // namespace sp
