#pragma once

#include "plan/route_planner.h"
#include "plan/turn_planner.h"

namespace sp {

/// What a re-plan of the same field can reuse from the plans before it (docs/row-order.md,
/// "Re-planning after an edit"): the turn designs by their neighbourhood, and the route search's
/// turn times between rows whose neighbourhood did not change. Keep one per document (or per
/// planning thread; it is not thread-safe) and pass it to every plan of that field.
struct PlanCache {
    TurnCache turns;
    RouteCache routes;

    void clear()
    {
        turns.clear();
        routes.clear();
    }
};

}  // namespace sp
