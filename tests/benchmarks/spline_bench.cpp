// Performance of the clamped spline fit (eqs. (7)-(10)): the tridiagonal solve plus the
// coefficients must stay linear in the knot count; target <= 50 ms for 10^6 knots on one core.
//
// A fit through 10^6 knots writes ~88 MB (80 B per segment plus the knot times). Two variants:
//  - BM_FitClamped: every fit gets fresh memory from the OS (glibc maps blocks this large with
//    mmap and unmaps them on free), so it includes the kernel's first-touch page faults.
//  - BM_RefitClamped: CubicSpline::refitClamped into a spline that holds a fit of the same size,
//    so no memory is new, as when the planner re-plans after an edit; this is the cost of the
//    solve and the coefficients (the 50 ms target).
//  BM_FirstTouchBaseline allocates and writes the same 88 MB and does nothing else: it is the
//  page-fault floor of the first variant on this machine.
#include "plan/cubic_spline.h"

#include <benchmark/benchmark.h>

#include <cstring>
#include <random>
#include <vector>

namespace {

struct Input {
    std::vector<Eigen::Vector2d> knots;
    std::vector<double> times;
};

Input makeInput(std::size_t n)
{
    std::mt19937 rng(1234u);
    std::uniform_real_distribution<double> coord(-100.0, 100.0);
    std::uniform_real_distribution<double> dur(0.1, 50.0);
    Input in;
    in.knots.resize(n);
    in.times.resize(n - 1);
    for (auto& k : in.knots)
        k = {coord(rng), coord(rng)};
    for (auto& t : in.times)
        t = dur(rng);
    return in;
}

void runFit(benchmark::State& state)
{
    const Input in = makeInput(static_cast<std::size_t>(state.range(0)));
    const Eigen::Vector2d zero = Eigen::Vector2d::Zero();
    for (auto _ : state) {
        auto s = sp::CubicSpline::fitClamped(in.knots, in.times, zero, zero);
        benchmark::DoNotOptimize(s);
        if (!s)
            state.SkipWithError("fitClamped failed");
    }
    state.SetItemsProcessed(state.iterations() * state.range(0));
    state.SetComplexityN(state.range(0));
}

void BM_FitClamped(benchmark::State& state)
{
    runFit(state);
}
BENCHMARK(BM_FitClamped)->RangeMultiplier(10)->Range(1000, 1000000)->Unit(benchmark::kMillisecond)->Complexity(benchmark::oN);

void BM_RefitClamped(benchmark::State& state)
{
    // The re-planning case: refit into a spline that already holds a fit of this size, so its
    // storage is reused and the figure is the solve and the coefficients alone.
    const Input in = makeInput(static_cast<std::size_t>(state.range(0)));
    const Eigen::Vector2d zero = Eigen::Vector2d::Zero();
    auto s = sp::CubicSpline::fitClamped(in.knots, in.times, zero, zero);
    if (!s) {
        state.SkipWithError("fitClamped failed");
        return;
    }
    for (auto _ : state) {
        auto ok = s->refitClamped(in.knots, in.times, zero, zero);
        benchmark::DoNotOptimize(ok);
        benchmark::ClobberMemory();
    }
    state.SetItemsProcessed(state.iterations() * state.range(0));
    state.SetComplexityN(state.range(0));
}
BENCHMARK(BM_RefitClamped)
    ->RangeMultiplier(10)
    ->Range(1000, 1000000)
    ->Unit(benchmark::kMillisecond)
    ->Complexity(benchmark::oN);

void BM_FirstTouchBaseline(benchmark::State& state)
{
    const auto n = static_cast<std::size_t>(state.range(0));
    for (auto _ : state) {
        std::vector<char> seg(n * sizeof(sp::SplineSegment));
        std::vector<char> times((n + 1) * sizeof(double));
        benchmark::DoNotOptimize(seg.data());
        benchmark::DoNotOptimize(times.data());
    }
}
BENCHMARK(BM_FirstTouchBaseline)->Arg(1000000)->Unit(benchmark::kMillisecond);

void BM_Sample(benchmark::State& state)
{
    const Input in = makeInput(static_cast<std::size_t>(state.range(0)));
    auto s = sp::CubicSpline::fitClamped(in.knots, in.times, Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero());
    std::mt19937 rng(5u);
    std::uniform_real_distribution<double> when(0.0, s->duration());
    for (auto _ : state) {
        auto smp = s->sample(when(rng));
        benchmark::DoNotOptimize(smp);
    }
}
BENCHMARK(BM_Sample)->Arg(9)->Arg(1000000);

}  // namespace

BENCHMARK_MAIN();
