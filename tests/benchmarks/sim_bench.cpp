// Performance of the closed-loop simulator (issues 3 and 10).
//
// Issue 3: the demo mission (320 s at T = 40 s, plant at 1 kHz, controller at 100 Hz) with BSMC
// and the default disturbances must take at most 80 ms of wall time on one core.
// Issue 10: the cost per simulated second must not depend on the field: a 300-row field runs
// within 3x of the bare-model floor, the same ratio as the demo.
//
// Every "per simulated second" benchmark reports `s_per_sim_s`: wall seconds per simulated second
// (the counter is inverted, so smaller is faster). Compare it with BM_ModelFloor's, the
// VehicleModel stepping alone (1000 RK4 steps of 1 ms, the command held for ten steps as the
// simulator holds it), to get the ratio to the floor.
//
//   BM_ModelFloor                 the bare model, per simulated second
//   BM_Simulate/<rows>            simulate() (loop and annotation), BSMC, default disturbances,
//                                 per simulated second; rows 0 is the embedded demo, otherwise a
//                                 generated farm field (tests/support/farm_field.h) of <rows> rows,
//                                 8 of 60 m, the others 100 m, straight rows at 0.5 / 0.3 m/s
//   BM_SimulateWindow/<rows>      the loop alone over the first kWindowS simulated seconds of the
//                                 same run (simulate() stopped there), for fields whose whole run
//                                 is too long for a benchmark (300 rows: about 20 simulated hours)
//   BM_PostProcess/<rows>         annotateSeries + computeMetrics of the run, per sample
//   BM_Annotate/<rows>, BM_Metrics/<rows>   the two halves of it
//   BM_SimulateDemo...            the issue-3 figures, whole runs
//   BM_PlantStep                  one plant step at two speeds, for reference
#include "../support/farm_field.h"

#include "field/field_model.h"
#include "field/row.h"
#include "mission/demo.h"
#include "plan/path_planner.h"
#include "sim/sim_metrics.h"
#include "sim/simulator.h"
#include "vehicle/vehicle_model.h"

#include <benchmark/benchmark.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <memory>

namespace {

[[noreturn]] void die(const sp::Error& e)
{
    std::fprintf(stderr, "%s\n", qPrintable(e.toString()));
    std::abort();
}

const sp::Mission& demo()
{
    static const sp::Mission m = [] {
        auto r = sp::demoMission();
        if (!r)
            die(r.error());
        return *r;
    }();
    return m;
}

/// A field and its planned path, planned once per process.
struct Farm {
    sp::FieldModel field;
    sp::PlannedPath path;
    sp::VehicleFootprint footprint;
};

const Farm& farm(int rows)
{
    static std::map<int, std::unique_ptr<Farm>> cache;
    if (auto it = cache.find(rows); it != cache.end())
        return *it->second;
    auto f = std::make_unique<Farm>();
    if (rows == 0) {
        const sp::Mission& m = demo();
        f->field = m.field;
        f->path = m.path;
        f->footprint = m.settings.vehicle;
    } else {
        sp::testing::FarmFieldSpec spec;
        spec.rows = rows;
        spec.rowLengthM = rows == 8 ? 60.0 : 100.0;
        const auto anchors = sp::testing::farmLocalAnchors(spec);
        auto rowList = sp::rowsFromAnchors(anchors);
        if (!rowList)
            die(rowList.error());
        const sp::FieldParams params;
        auto field = sp::FieldModel::fromRows(*rowList, params);
        if (!field)
            die(field.error());
        sp::PlanOptions options;
        options.style = sp::PathStyle::StraightRows;
        options.rowOrder.kind = sp::RowOrder::Kind::Survey;
        const auto t0 = std::chrono::steady_clock::now();
        auto path = sp::planPath(*rowList, params, sp::Timing{}, options);
        if (!path)
            die(path.error());
        std::fprintf(stderr, "planned %d rows in %.1f s: %zu segments, %.0f s of path\n", rows,
                     std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(),
                     path->spline.segmentCount(), path->spline.duration());
        f->field = std::move(*field);
        f->path = std::move(*path);
        f->footprint = options.vehicle;
    }
    return *cache.emplace(rows, std::move(f)).first->second;
}

sp::SimConfig configFor(const Farm& f)
{
    sp::SimConfig c;
    c.applyFootprint(f.footprint);
    return c;
}

/// The BSMC run of a field with the default disturbances, simulated once per process (the
/// post-processing benchmarks time what comes after it).
const sp::SimResult& farmRun(int rows)
{
    static std::map<int, std::unique_ptr<sp::SimResult>> cache;
    if (auto it = cache.find(rows); it != cache.end())
        return *it->second;
    const Farm& f = farm(rows);
    auto r = sp::simulate(f.path, f.field, f.footprint, configFor(f), sp::ControllerKind::Bsmc, {});
    if (!r)
        die(r.error());
    return *cache.emplace(rows, std::make_unique<sp::SimResult>(std::move(*r))).first->second;
}

benchmark::Counter perSimSecond(double simS)
{
    return benchmark::Counter(simS, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

void BM_ModelFloor(benchmark::State& state)
{
    const sp::VehicleModel model(sp::VehicleParams{}, sp::ActuatorLimits{});
    sp::PlantState s;
    s.nu.x() = 0.5;
    const sp::ActuatorCommand u{0.02, -0.02, 0.0};
    for (auto _ : state) {
        for (int k = 0; k < 100; ++k)  // 100 controller periods of 10 plant steps: 1 simulated second
            model.advance(s, u, Eigen::Vector2d::Zero(), 1e-3, 10);
        benchmark::DoNotOptimize(s);
    }
    state.counters["s_per_sim_s"] = perSimSecond(1.0);
}
BENCHMARK(BM_ModelFloor);

void BM_Simulate(benchmark::State& state)
{
    const Farm& f = farm(static_cast<int>(state.range(0)));
    const sp::SimConfig config = configFor(f);
    double simS = 0.0;
    for (auto _ : state) {
        auto r = sp::simulate(f.path, f.field, f.footprint, config, sp::ControllerKind::Bsmc, {});
        if (!r)
            die(r.error());
        simS = r->samples.back().t;
        benchmark::DoNotOptimize(r);
    }
    state.counters["s_per_sim_s"] = perSimSecond(simS);
    state.counters["sim_s"] = simS;
}
BENCHMARK(BM_Simulate)->Arg(0)->Arg(8)->Arg(50)->Unit(benchmark::kMillisecond);

// simulate() asks stop() every 64 controller updates: 0.64 s of simulated time at 100 Hz.
constexpr int kStopCheckTicks = 64;
constexpr double kWindowS = 600.0;

void BM_SimulateWindow(benchmark::State& state)
{
    const Farm& f = farm(static_cast<int>(state.range(0)));
    const sp::SimConfig config = configFor(f);
    const sp::ControllerParams params;
    const double checkS = kStopCheckTicks * params.controlPeriodS;
    const int checks = static_cast<int>(kWindowS / checkS);
    for (auto _ : state) {
        int asked = 0;
        auto r = sp::simulate(f.path, f.field, f.footprint, config, sp::ControllerKind::Bsmc, params,
                              [&] { return ++asked >= checks; });
        benchmark::DoNotOptimize(r);
    }
    state.counters["s_per_sim_s"] = perSimSecond(checks * checkS);
}
BENCHMARK(BM_SimulateWindow)->Arg(8)->Arg(50)->Unit(benchmark::kMillisecond);

// The 300-row field only on request (STRIPPILOT_BENCH_300=1): planning it alone takes minutes
// until the planner is farm-scale, and its whole run is about 20 simulated hours (one iteration).
[[maybe_unused]] const bool kFarm300 = [] {
    const char* v = std::getenv("STRIPPILOT_BENCH_300");
    if (v == nullptr || *v == '\0' || *v == '0')
        return false;
    benchmark::RegisterBenchmark("BM_SimulateWindow", BM_SimulateWindow)
        ->Arg(300)
        ->Unit(benchmark::kMillisecond);
    benchmark::RegisterBenchmark("BM_Simulate", BM_Simulate)->Arg(300)->Iterations(1)->Unit(benchmark::kSecond);
    return true;
}();

void BM_PostProcess(benchmark::State& state)
{
    const Farm& f = farm(static_cast<int>(state.range(0)));
    const sp::SimConfig config = configFor(f);
    auto r = std::make_unique<sp::SimResult>(farmRun(static_cast<int>(state.range(0))));
    for (auto _ : state) {
        sp::annotateSeries(r->samples, f.path, f.field, f.footprint, config.vehicle.lf);
        const sp::SimMetrics m = sp::computeMetrics(*r, f.field, f.footprint);
        benchmark::DoNotOptimize(m);
    }
    state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * r->samples.size()));
    state.counters["s_per_sample"] =
        benchmark::Counter(static_cast<double>(r->samples.size()),
                           benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_PostProcess)->Arg(0)->Arg(8)->Arg(50)->Unit(benchmark::kMillisecond);

// The two halves of BM_PostProcess: annotateSeries alone (closest point, lane margins), and
// computeMetrics alone (whose on-bed and headland checks ask FieldModel::bedAt and
// boundaryClearance for every sample).
void BM_Annotate(benchmark::State& state)
{
    const Farm& f = farm(static_cast<int>(state.range(0)));
    const sp::SimConfig config = configFor(f);
    auto r = std::make_unique<sp::SimResult>(farmRun(static_cast<int>(state.range(0))));
    for (auto _ : state) {
        sp::annotateSeries(r->samples, f.path, f.field, f.footprint, config.vehicle.lf);
        benchmark::DoNotOptimize(r->samples.data());
    }
    state.counters["s_per_sample"] =
        benchmark::Counter(static_cast<double>(r->samples.size()),
                           benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_Annotate)->Arg(0)->Arg(8)->Arg(50)->Unit(benchmark::kMillisecond);

void BM_Metrics(benchmark::State& state)
{
    const Farm& f = farm(static_cast<int>(state.range(0)));
    const sp::SimResult& r = farmRun(static_cast<int>(state.range(0)));
    for (auto _ : state) {
        const sp::SimMetrics m = sp::computeMetrics(r, f.field, f.footprint);
        benchmark::DoNotOptimize(m);
    }
    state.counters["s_per_sample"] =
        benchmark::Counter(static_cast<double>(r.samples.size()),
                           benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_Metrics)->Arg(0)->Arg(8)->Arg(50)->Unit(benchmark::kMillisecond);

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
