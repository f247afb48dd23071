#pragma once

#include "plan/cubic_spline.h"
#include "plan/exact_key.h"
#include "plan/path_check.h"
#include "plan/route_planner.h"
#include "plan/turn_planner.h"

#include <Eigen/Core>

#include <cstddef>
#include <unordered_map>
#include <vector>

namespace sp {

/// A turn leg of the straight-rows style laid out for the spline (docs/uturn.md, "One spline"):
/// its knot times and knots, its end velocities, and the segments of the clamped fit through the
/// knots with the end knots it shares with its neighbours, as they were when it was fitted.
struct LegLayout {
    std::vector<double> times;            ///< s, from 0
    std::vector<Eigen::Vector2d> knots;   ///< m, before the pieces share their end knots
    Eigen::Vector2d vStart{0.0, 0.0}, vEnd{0.0, 0.0};  ///< m/s
    bool fitted = false;
    Eigen::Vector2d fittedFront{0.0, 0.0}, fittedBack{0.0, 0.0};  ///< the shared end knots of the fit, m
    std::vector<SplineSegment> segments;  ///< the fit, when fitted
};

/// Turn legs laid out before, by everything a layout is made of (an ExactKey of the leg's curve in
/// the field, its speed law, the knot spacing and whether it starts or ends at a cusp): a re-plan
/// lays out and fits again only the legs that changed. Not thread-safe.
class LegLayoutCache {
public:
    /// The entry for `key`: the one laid out before (`found` true), or a new empty one to fill.
    LegLayout& at(const ExactKey& key, bool& found)
    {
        auto [it, inserted] = map_.try_emplace(key);
        found = !inserted;
        ++(found ? hits_ : misses_);
        return it->second;
    }
    [[nodiscard]] std::size_t size() const { return map_.size(); }
    [[nodiscard]] std::size_t hits() const { return hits_; }
    [[nodiscard]] std::size_t misses() const { return misses_; }
    void clear() { map_.clear(); }

private:
    std::unordered_map<ExactKey, LegLayout, ExactKeyHash> map_;  // references stay valid as it grows
    std::size_t hits_ = 0, misses_ = 0;
};

/// What a re-plan of the same field can reuse from the plans before it (docs/row-order.md,
/// "Re-planning after an edit"): the turn designs by their neighbourhood, and the route search's
/// turn times between rows whose neighbourhood did not change. Keep one per document (or per
/// planning thread; it is not thread-safe) and pass it to every plan of that field.
struct PlanCache {
    TurnCache turns;
    RouteCache routes;
    LegLayoutCache legs;
    PathCheckCache checks;

    /// Turn designs kept at most; beyond it trim() forgets them all (a day of dragging anchors
    /// on one field stays far below it: a 300-row field has about 1 200 distinct turns).
    static constexpr std::size_t kMaxTurns = 100000;
    /// Leg layouts kept at most (about 12 kB each: a 300-row field has about 600 legs, and a drag
    /// adds a few per step); beyond it trim() forgets them, and the next plan lays out every leg.
    static constexpr std::size_t kMaxLegs = 4000;

    void clear()
    {
        turns.clear();
        routes.clear();
        legs.clear();
        checks.clear();
    }
    /// Bounds the memory: called at the start of a plan, never while designs are in use.
    void trim()
    {
        if (turns.size() > kMaxTurns)
            clear();
        if (legs.size() > kMaxLegs)
            legs.clear();
    }
};

}  // namespace sp
