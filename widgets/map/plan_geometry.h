#pragma once

#include "lod_polyline.h"
#include "plan_runner.h"

#include <array>
#include <memory>

namespace sp {
struct Mission;
}

namespace sp::map {

/// What the map draws of a planned path (local frame, m), sampled once per plan for the path,
/// wheel-track and wheel layers: the path, the paper's wheel tracks at +/- w/2 along its normal,
/// and the traces of the four wheels at +/- L/2 along the body and +/- w/2 across it (the checks
/// follow the same, docs/field-and-checks.md). MapView has the planning worker make it with each
/// plan (a PlanDecoration), so that a 300-row plan's 200 000 points are sampled and simplified off
/// the GUI thread.
struct PlanGeometry : PlanDecoration {
    std::shared_ptr<const LodPolyline> path;
    std::shared_ptr<const LodPolyline> left, right;                   ///< +/- w/2
    std::array<std::shared_ptr<const LodPolyline>, 4> wheels;         ///< front-left, front-right, rear-left, rear-right
    double durationS = 0.0;
    double halfTrackM = 0.0;  ///< w/2
    double halfBaseM = 0.0;   ///< L/2

    /// Samples `mission`'s spline: every segment in as many steps as keep the chords within
    /// kSagittaM of the curve (judged from the curvature at its ends and middle; a straight row's
    /// segment is one step, a 2.5 m turn a step every 14 cm), at most kMaxSamplesPerSegment (the
    /// paper's long curved rows). Touches no widget: safe on any thread.
    [[nodiscard]] static std::shared_ptr<const PlanGeometry> sample(const Mission& mission);

    static constexpr double kSagittaM = 0.001;
    static constexpr int kMaxSamplesPerSegment = 64;

    /// Same polylines and dimensions.
    friend bool operator==(const PlanGeometry& a, const PlanGeometry& b);
};

}  // namespace sp::map
