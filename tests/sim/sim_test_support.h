#pragma once

#include "mission/demo.h"
#include "mission/mission.h"
#include "plan/path_planner.h"
#include "sim/sim_config.h"
#include "sim/sim_metrics.h"
#include "sim/simulator.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <deque>
#include <optional>

namespace sp::simtest {

/// The planned demo mission (rows p1 -> p3 and p7 -> p9, T = 40 s), built once.
inline const Mission& demo()
{
    static const Mission m = [] {
        auto r = demoMission();
        if (!r)
            throw std::runtime_error(r.error().toString().toStdString());
        return *r;
    }();
    return m;
}

/// The demo re-planned with other timing (e.g. 0.5 m/s rows, 0.3 m/s turns), built once per timing.
inline const PlannedPath& demoPath(const Timing& timing)
{
    static std::deque<std::pair<Timing, PlannedPath>> cache;  // references stay valid on emplace_back
    for (const auto& [t, p] : cache)
        if (t == timing)
            return p;
    auto r = planPath(demo().field.rows(), demo().settings.field, timing);
    if (!r)
        throw std::runtime_error(r.error().toString().toStdString());
    cache.emplace_back(timing, *r);
    return cache.back().second;
}

inline Timing paperTiming() { return Timing{40.0, 0.5, 0.3}; }
inline Timing speedTiming(double row = 0.5, double turn = 0.3) { return Timing{std::nullopt, row, turn}; }

struct SimRun {
    SimResult result;
    SimMetrics metrics;
};

/// Simulates the demo field with the given path, config and controller, and computes the metrics.
inline SimRun run(const PlannedPath& path, const SimConfig& config, ControllerKind kind = ControllerKind::Bsmc,
               const ControllerParams& params = {})
{
    const Mission& m = demo();
    auto r = simulate(path, m.field, m.settings.vehicle, config, kind, params);
    if (!r)
        throw std::runtime_error(r.error().toString().toStdString());
    SimRun out{std::move(*r), {}};
    out.metrics = computeMetrics(out.result, m.field, m.settings.vehicle);
    return out;
}

/// Prints a line of figures to the test log (the figures docs/simulator.md quotes come from here).
inline void report(const char* what, const SimMetrics& m)
{
    std::printf("[figures] %-48s ct_rms %.4f m  ct_max %.4f m  ct_p95 %.4f m  hdg_rms %.4f rad  margin %.4f m  "
                "on_bed %.3f m  tv %.4f rad/s  hf %.4f  conv %.2f s  row rms/max %.4f/%.4f m  turn rms/max %.4f/%.4f m\n",
                what, m.crossTrackRmsM, m.crossTrackMaxM, m.crossTrackP95M, m.headingRmsRad, m.minLaneMarginM,
                m.wheelOnBedM, m.steerTvRadPerS, m.steerHfShare, m.convergeTimeS, m.crossTrackRowRmsM,
                m.crossTrackRowMaxM, m.crossTrackTurnRmsM, m.crossTrackTurnMaxM);
}

}  // namespace sp::simtest
