// Throughput of the WGS-84 -> plane CRS transforms. Target: 10^6 geodetic points to EPSG:3826
// at 4 million points per second or more (wall clock, hence UseRealTime: large batches are split
// over threads, whose CPU time the main thread's clock would not see).
#include "geo/anchor_import.h"
#include "geo/crs.h"

#include <benchmark/benchmark.h>

#include <optional>
#include <random>
#include <vector>

namespace {

std::vector<sp::Geodetic> taiwanPoints(std::size_t n)
{
    std::mt19937_64 rng(3826);
    std::uniform_real_distribution<double> lat(21.9, 25.3);
    std::uniform_real_distribution<double> lon(120.0, 122.0);
    std::vector<sp::Geodetic> points(n);
    for (sp::Geodetic& p : points)
        p = {lat(rng), lon(rng), 20.0};
    return points;
}

std::optional<sp::CrsTransformer> tm2(benchmark::State& state)
{
    auto t = sp::CrsTransformer::forEpsg(sp::kEpsgTwd97Tm2);
    if (!t) {
        state.SkipWithError(t.error().toString().toStdString().c_str());
        return std::nullopt;
    }
    return *t;
}

void BM_ForwardBatchTm2(benchmark::State& state)
{
    const auto n = static_cast<std::size_t>(state.range(0));
    const std::vector<sp::Geodetic> in = taiwanPoints(n);
    std::vector<sp::Projected> out(n);
    const auto t = tm2(state);
    if (!t)
        return;
    for (auto _ : state) {
        const auto ok = t->forward(in, out);
        benchmark::DoNotOptimize(ok);
        benchmark::DoNotOptimize(out.data());
        benchmark::ClobberMemory();
    }
    state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()) * state.range(0));
}
// 10^4 stays on one thread (below the split threshold); 10^6 is the target case.
BENCHMARK(BM_ForwardBatchTm2)->Arg(10000)->Arg(1000000)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_InverseBatchTm2(benchmark::State& state)
{
    const auto n = static_cast<std::size_t>(state.range(0));
    const std::vector<sp::Geodetic> geo = taiwanPoints(n);
    std::vector<sp::Projected> in(n);
    const auto t = tm2(state);
    if (!t)
        return;
    if (!t->forward(geo, in)) {
        state.SkipWithError("forward failed");
        return;
    }
    std::vector<sp::Geodetic> out(n);
    for (auto _ : state) {
        const auto ok = t->inverse(in, out);
        benchmark::DoNotOptimize(ok);
        benchmark::DoNotOptimize(out.data());
        benchmark::ClobberMemory();
    }
    state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()) * state.range(0));
}
BENCHMARK(BM_InverseBatchTm2)->Arg(1000000)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_ForwardSingleTm2(benchmark::State& state)
{
    const std::vector<sp::Geodetic> in = taiwanPoints(1024);
    const auto t = tm2(state);
    if (!t)
        return;
    std::size_t i = 0;
    for (auto _ : state) {
        auto p = t->forward(in[i++ & 1023U]);
        benchmark::DoNotOptimize(p);
    }
    state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()));
}
BENCHMARK(BM_ForwardSingleTm2);

void BM_ForEpsgCached(benchmark::State& state)
{
    for (auto _ : state) {
        auto t = sp::CrsTransformer::forEpsg(sp::kEpsgTwd97Tm2);
        benchmark::DoNotOptimize(t);
    }
}
BENCHMARK(BM_ForEpsgCached);

void BM_ImportDemoCsv(benchmark::State& state)
{
    // tests/data/anchors/demo.csv
    const QByteArray bytes = "name,lat,lon,alt_m,fix,hdop\n"
                             "p1,22.646492796,120.606151819,23.51,rtk-fixed,0.6\n"
                             "p3,22.646532795,120.606151705,23.49,rtk-fixed,0.6\n"
                             "p7,22.646532795,120.606186706,23.52,rtk-fixed,0.7\n"
                             "p9,22.646492796,120.606186820,23.50,rtk-fixed,0.6\n";
    for (auto _ : state) {
        auto set = sp::importAnchorsFromBytes(bytes, QStringLiteral("demo.csv"));
        benchmark::DoNotOptimize(set);
    }
}
BENCHMARK(BM_ImportDemoCsv)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
