// Performance of the closed-loop simulator (issue 3): the demo mission (320 s at T = 40 s, plant
// at 1 kHz, controller at 100 Hz) with BSMC and the default disturbances must take at most 80 ms
// of wall time on one core. BM_SimulateDemo is simulate() alone (loop and annotation of the
// series), BM_SimulateDemoWithMetrics adds computeMetrics (FFTs, wheel and footprint checks), and
// BM_PlantStep one plant step (RK4, 1 kHz) at two speeds, for reference.
#include "mission/demo.h"
#include "sim/sim_metrics.h"
#include "sim/simulator.h"
#include "vehicle/vehicle_model.h"

#include <benchmark/benchmark.h>

#include <cstdio>
#include <cstdlib>

namespace {

const sp::Mission& demo()
{
    static const sp::Mission m = [] {
        auto r = sp::demoMission();
        if (!r) {
            std::fprintf(stderr, "%s\n", qPrintable(r.error().toString()));
            std::abort();
        }
        return *r;
    }();
    return m;
}

void BM_SimulateDemo(benchmark::State& state)
{
    const sp::Mission& m = demo();
    const sp::SimConfig config;
    for (auto _ : state) {
        auto r = sp::simulate(m.path, m.field, m.settings.vehicle, config, sp::ControllerKind::Bsmc, {});
        benchmark::DoNotOptimize(r);
        state.counters["inner_wall_ms"] = r->wallTimeS * 1e3;
    }
    state.counters["plant_steps"] = 325000;
}
BENCHMARK(BM_SimulateDemo)->Unit(benchmark::kMillisecond);

void BM_SimulateDemoWithMetrics(benchmark::State& state)
{
    const sp::Mission& m = demo();
    const sp::SimConfig config;
    for (auto _ : state) {
        auto r = sp::simulate(m.path, m.field, m.settings.vehicle, config, sp::ControllerKind::Bsmc, {});
        const sp::SimMetrics metrics = sp::computeMetrics(*r, m.field, m.settings.vehicle);
        benchmark::DoNotOptimize(metrics);
    }
}
BENCHMARK(BM_SimulateDemoWithMetrics)->Unit(benchmark::kMillisecond);

// One plant step at v_x (m/s, the argument in cm/s): 50 is the dynamic range of the 0.5 m/s rows,
// 7 the blend of kinematic and dynamic model that most of the T = 40 s demo runs in.
void BM_PlantStep(benchmark::State& state)
{
    const sp::VehicleModel model(sp::VehicleParams{}, sp::ActuatorLimits{});
    sp::PlantState s;
    s.nu.x() = static_cast<double>(state.range(0)) / 100.0;
    const sp::ActuatorCommand u{0.05, -0.05, 0.0};
    for (auto _ : state) {
        model.step(s, u, Eigen::Vector2d::Zero(), 1e-3);
        benchmark::DoNotOptimize(s);
    }
    state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_PlantStep)->Arg(50)->Arg(7);

}  // namespace

BENCHMARK_MAIN();
