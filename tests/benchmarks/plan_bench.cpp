// Performance of planning and checking at farm scale (issue 10, "Whole farms at interactive
// speed"): plan plus every path check of a 300-row field (100 m rows, 3.597 m apart) in at most
// 100 ms of core time, a 50-row field in at most 20 ms; of that budget the checks aim at <= 35 ms
// on 300 rows and <= 7 ms on 50 rows (straight-rows style, 0.5 / 0.3 m/s), linear in the field.
//
// Cases (the name after the slash):
//  - demo-paper, demo-straight: the embedded demo's two rows (the paper's surveyed p1 -> p3,
//    p7 -> p9; READING-NOTES §1) at its T = 40 s, in the paper's style and in straight rows;
//  - 8, 50, 300: generated farm fields (tests/support/farm_field.h) of that many rows, 60 m long
//    for 8 rows and 100 m otherwise, anchors in driving order paired by rowsFromAnchors, straight
//    rows at 0.5 m/s on the rows and 0.3 m/s in the turns, driven in survey order;
//  - 8-auto, 50-auto, 300-auto: the same fields as an imported file gets them by default: the
//    anchors shuffled, paired by pairRows from their geometry and names, the row order auto;
//  - 300-paper: the 300-row field in the paper's style (one global spline, Table III turns).
// Benchmarks:
//  - BM_FieldModel: FieldModel::fromRows (beds, boundary, spatial indexes);
//  - BM_Plan: planPath;
//  - BM_Check: checkPath on a path planned once, outside the timing;
//  - BM_PlanAndCheck: the three together, the "plan plus every path check";
//  - BM_Replan: one anchor moved (row n/2's end, by a different few centimetres each time), then
//    the field model, the plan with the PlanCache of the plans before (only the turns whose
//    neighbourhood changed are designed again, the route search reuses the other turn times, the
//    unchanged turn legs keep their layout and fit) and every check with the cache's piece
//    measures (only the pieces that changed, or whose beds and boundary did, are measured again):
//    what the app does on each step of a drag. Counters per re-plan: turns designed anew, route
//    turn times recomputed, pieces checked anew.
#include "field/field_model.h"
#include "field/row.h"
#include "plan/path_check.h"
#include "field/row_pairing.h"
#include "plan/path_planner.h"
#include "plan/plan_cache.h"

#include "../support/farm_field.h"

#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <random>
#include <string>
#include <vector>

namespace {

struct Case {
    std::string name;
    std::vector<sp::Row> rows;
    sp::FieldParams field;
    sp::Timing timing;
    sp::PlanOptions options;
    bool slowPlan = false;  // planning takes seconds: one iteration per repetition
};

[[noreturn]] void die(const char* what, const sp::Error& e)
{
    std::fprintf(stderr, "%s: %s\n", what, qPrintable(e.toString()));
    std::abort();
}

sp::Row demoRow(Eigen::Vector2d a, Eigen::Vector2d b, const char* an, const char* bn)
{
    sp::Row r;
    r.start = a;
    r.end = b;
    r.startName = QString::fromLatin1(an);
    r.endName = QString::fromLatin1(bn);
    return r;
}

Case demoCase(sp::PathStyle style)
{
    Case c;
    c.name = style == sp::PathStyle::PaperSpline ? "demo-paper" : "demo-straight";
    // The demo's surveyed row ends in its local frame (READING-NOTES §1: p1, p3, p7, p9).
    c.rows = {demoRow({4.2990, 0.2982}, {4.2990, 4.7273}, "p1", "p3"),
              demoRow({7.8963, 4.7178}, {7.8963, 0.2886}, "p7", "p9")};
    c.timing.segmentTimeS = 40.0;
    c.options.style = style;
    c.options.rowOrder = sp::RowOrder{sp::RowOrder::Kind::Survey, 1};
    return c;
}

Case farmCase(int rows)
{
    sp::testing::FarmFieldSpec spec;
    spec.rows = rows;
    spec.rowLengthM = rows == 8 ? 60.0 : 100.0;
    const std::vector<sp::LocalAnchor> anchors = sp::testing::farmLocalAnchors(spec);
    auto paired = sp::rowsFromAnchors(anchors);
    if (!paired)
        die("rowsFromAnchors", paired.error());
    Case c;
    c.name = std::to_string(rows);
    c.rows = std::move(*paired);
    c.timing.rowSpeedMps = 0.5;
    c.timing.turnSpeedMps = 0.3;
    c.options.style = sp::PathStyle::StraightRows;
    c.options.rowOrder = sp::RowOrder{sp::RowOrder::Kind::Survey, 1};
    c.slowPlan = rows >= 300;
    return c;
}

// The field as an imported file gets it by default (sp::MissionSettings): anchors in any order
// paired by their geometry and names, the row order auto.
Case importedCase(int rows)
{
    sp::testing::FarmFieldSpec spec;
    spec.rows = rows;
    spec.rowLengthM = rows == 8 ? 60.0 : 100.0;
    std::vector<sp::LocalAnchor> anchors = sp::testing::farmLocalAnchors(spec);
    std::mt19937 rng(7);
    std::shuffle(anchors.begin(), anchors.end(), rng);
    auto paired = sp::pairRows(anchors, sp::AnchorOrder::Geometry);
    if (!paired)
        die("pairRows", paired.error());
    Case c;
    c.name = std::to_string(rows) + "-auto";
    c.rows = std::move(paired->rows);
    c.timing.rowSpeedMps = 0.5;
    c.timing.turnSpeedMps = 0.3;
    c.options.style = sp::PathStyle::StraightRows;
    c.options.rowOrder = sp::RowOrder{sp::RowOrder::Kind::Auto, 1};
    return c;
}

Case paperCase(int rows)
{
    Case c = farmCase(rows);
    c.name = std::to_string(rows) + "-paper";
    c.options.style = sp::PathStyle::PaperSpline;
    return c;
}

sp::FieldModel fieldOf(const Case& c)
{
    auto f = sp::FieldModel::fromRows(c.rows, c.field);
    if (!f)
        die("FieldModel::fromRows", f.error());
    return std::move(*f);
}

sp::PlannedPath planOf(const Case& c)
{
    auto p = sp::planPath(c.rows, c.field, c.timing, c.options);
    if (!p)
        die("planPath", p.error());
    return std::move(*p);
}

// Planned once per case, on first use, outside any timing.
const sp::PlannedPath& cachedPlan(const Case& c)
{
    static std::map<std::string, sp::PlannedPath> plans;
    auto it = plans.find(c.name);
    if (it == plans.end())
        it = plans.emplace(c.name, planOf(c)).first;
    return it->second;
}

void BM_FieldModel(benchmark::State& state, const Case& c)
{
    for (auto _ : state) {
        auto f = sp::FieldModel::fromRows(c.rows, c.field);
        benchmark::DoNotOptimize(f);
    }
    state.counters["rows"] = static_cast<double>(c.rows.size());
}

void BM_Plan(benchmark::State& state, const Case& c)
{
    for (auto _ : state) {
        auto p = sp::planPath(c.rows, c.field, c.timing, c.options);
        benchmark::DoNotOptimize(p);
        if (!p)
            state.SkipWithError("planPath failed");
    }
    state.counters["rows"] = static_cast<double>(c.rows.size());
}

void BM_Check(benchmark::State& state, const Case& c)
{
    const sp::FieldModel field = fieldOf(c);
    const sp::PlannedPath& path = cachedPlan(c);
    for (auto _ : state) {
        sp::PathReport r = sp::checkPath(path, field, c.options.vehicle);
        benchmark::DoNotOptimize(r);
    }
    state.counters["rows"] = static_cast<double>(c.rows.size());
    state.counters["segments"] = static_cast<double>(path.spline.segmentCount());
}

void BM_PlanAndCheck(benchmark::State& state, const Case& c)
{
    for (auto _ : state) {
        auto f = sp::FieldModel::fromRows(c.rows, c.field);
        auto p = sp::planPath(c.rows, c.field, c.timing, c.options);
        if (!f || !p) {
            state.SkipWithError("fromRows or planPath failed");
            break;
        }
        sp::PathReport r = sp::checkPath(*p, *f, c.options.vehicle);
        benchmark::DoNotOptimize(r);
    }
    state.counters["rows"] = static_cast<double>(c.rows.size());
}

void BM_Replan(benchmark::State& state, const Case& c)
{
    std::vector<sp::Row> rows = c.rows;
    sp::PlanCache cache;
    auto warm = sp::planPath(rows, c.field, c.timing, c.options, &cache);
    if (!warm)
        die("planPath", warm.error());
    const std::size_t moved = rows.size() / 2;
    const Eigen::Vector2d end = rows[moved].end;
    const std::size_t missesBefore = cache.turns.misses();
    {
        auto f = sp::FieldModel::fromRows(rows, c.field);
        if (!f)
            die("FieldModel::fromRows", f.error());
        benchmark::DoNotOptimize(sp::checkPath(*warm, *f, c.options.vehicle, {}, &cache.checks));
    }
    const std::size_t checkedBefore = cache.checks.misses();
    std::size_t routeRecomputed = 0;
    std::int64_t k = 0;
    for (auto _ : state) {
        // A different offset every time (never back to a state the cache has seen), within 5 cm.
        ++k;
        rows[moved].end = end + 0.05 * Eigen::Vector2d(std::sin(0.7 * static_cast<double>(k)), std::cos(1.3 * static_cast<double>(k)));
        auto f = sp::FieldModel::fromRows(rows, c.field);
        auto p = sp::planPath(rows, c.field, c.timing, c.options, &cache);
        if (!f || !p) {
            state.SkipWithError("fromRows or planPath failed");
            break;
        }
        routeRecomputed += cache.routes.recomputed();
        sp::PathReport r = sp::checkPath(*p, *f, c.options.vehicle, {}, &cache.checks);
        benchmark::DoNotOptimize(r);
    }
    state.counters["rows"] = static_cast<double>(c.rows.size());
    state.counters["pieces_checked"] = benchmark::Counter(static_cast<double>(cache.checks.misses() - checkedBefore),
                                                          benchmark::Counter::kAvgIterations);
    state.counters["turns_designed"] = benchmark::Counter(static_cast<double>(cache.turns.misses() - missesBefore),
                                                          benchmark::Counter::kAvgIterations);
    state.counters["route_times_recomputed"] =
        benchmark::Counter(static_cast<double>(routeRecomputed), benchmark::Counter::kAvgIterations);
}

}  // namespace

int main(int argc, char** argv)
{
    static const std::vector<Case> cases = {demoCase(sp::PathStyle::PaperSpline),
                                            demoCase(sp::PathStyle::StraightRows), farmCase(8), farmCase(50),
                                            farmCase(300), importedCase(8), importedCase(50), importedCase(300),
                                            paperCase(300)};
    for (const Case& c : cases) {
        benchmark::RegisterBenchmark(("BM_FieldModel/" + c.name).c_str(), BM_FieldModel, c)
            ->Unit(benchmark::kMicrosecond);
        auto* plan = benchmark::RegisterBenchmark(("BM_Plan/" + c.name).c_str(), BM_Plan, c)
                         ->Unit(benchmark::kMillisecond);
        benchmark::RegisterBenchmark(("BM_Check/" + c.name).c_str(), BM_Check, c)->Unit(benchmark::kMillisecond);
        auto* both = benchmark::RegisterBenchmark(("BM_PlanAndCheck/" + c.name).c_str(), BM_PlanAndCheck, c)
                         ->Unit(benchmark::kMillisecond);
        if (c.options.style == sp::PathStyle::StraightRows && c.rows.size() >= 50)
            benchmark::RegisterBenchmark(("BM_Replan/" + c.name).c_str(), BM_Replan, c)->Unit(benchmark::kMillisecond);
        if (c.slowPlan) {
            plan->Iterations(1);
            both->Iterations(1);
        }
    }
    benchmark::Initialize(&argc, argv);
    if (benchmark::ReportUnrecognizedArguments(argc, argv))
        return 1;
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
