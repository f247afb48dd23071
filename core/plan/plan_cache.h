#pragma once

#include "plan/route_planner.h"
#include "plan/turn_planner.h"

#include <cstddef>

namespace sp {

/// What a re-plan of the same field can reuse from the plans before it (docs/row-order.md,
/// "Re-planning after an edit"): the turn designs by their neighbourhood, and the route search's
/// turn times between rows whose neighbourhood did not change. Keep one per document (or per
/// planning thread; it is not thread-safe) and pass it to every plan of that field.
struct PlanCache {
    TurnCache turns;
    RouteCache routes;

    /// Turn designs kept at most; beyond it trim() forgets them all (a day of dragging anchors
    /// on one field stays far below it: a 300-row field has about 1 200 distinct turns).
    static constexpr std::size_t kMaxTurns = 100000;

    void clear()
    {
        turns.clear();
        routes.clear();
    }
    /// Bounds the memory: called at the start of a plan, never while designs are in use.
    void trim()
    {
        if (turns.size() > kMaxTurns)
            clear();
    }
};

}  // namespace sp
