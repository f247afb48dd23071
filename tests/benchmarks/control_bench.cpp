// One plant step (RK4, 1 kHz) with the controller at its rate (100 Hz: one update per 10 steps),
// on the paper's demo path at 0.5 m/s rows and 0.3 m/s turns. Target: >= 5 million plant steps
// per second on one core (issue 3). items_per_second is plant steps per second.

#include "control/controller.h"
#include "field/field_params.h"
#include "field/row.h"
#include "plan/path_planner.h"
#include "vehicle/vehicle_model.h"

#include <benchmark/benchmark.h>

#include <vector>

namespace {

const sp::PlannedPath& demoPath()
{
    static const sp::PlannedPath path = [] {
        std::vector<sp::Row> rows(2);
        rows[0].start = {4.2990, 0.2982};
        rows[0].end = {4.2990, 4.7273};
        rows[1].start = {7.8963, 4.7178};
        rows[1].end = {7.8963, 0.2886};
        sp::Timing timing;
        timing.rowSpeedMps = 0.5;
        timing.turnSpeedMps = 0.3;
        return *sp::planPath(rows, sp::FieldParams{}, timing);
    }();
    return path;
}

void runLoop(benchmark::State& state, sp::ControllerKind kind)
{
    const sp::CubicSpline& path = demoPath().spline;
    const sp::VehicleParams params;
    const sp::ActuatorLimits limits;
    const sp::VehicleModel plant(params, limits);
    auto controller = sp::makeController(kind, sp::ControllerParams{}, params, limits, path);
    constexpr double kDt = 1e-3;
    const double duration = path.duration();
    sp::PlantState s;
    sp::ActuatorCommand u;
    double t = 0.0;
    long step = 0;
    for (auto _ : state) {
        if (step % 10 == 0) {
            if (t > duration) {  // start the mission again
                t = 0.0;
                s = {};
                controller->reset();
            }
            const sp::ControlInput in{t, s.pose, s.nu, s.deltaF, s.deltaR};
            u = controller->update(in).cmd;
        }
        plant.step(s, u, Eigen::Vector2d::Zero(), kDt);
        benchmark::DoNotOptimize(s);
        t += kDt;
        ++step;
    }
    state.SetItemsProcessed(state.iterations());
}

void BM_PlantStepWithBsmc(benchmark::State& state) { runLoop(state, sp::ControllerKind::Bsmc); }
void BM_PlantStepWithFeedForward(benchmark::State& state) { runLoop(state, sp::ControllerKind::FeedForward); }
void BM_PlantStepWithPurePursuit(benchmark::State& state) { runLoop(state, sp::ControllerKind::PurePursuit); }
void BM_PlantStepWithStanley(benchmark::State& state) { runLoop(state, sp::ControllerKind::Stanley); }

void BM_PlantStepOnly(benchmark::State& state)
{
    const sp::VehicleModel plant(sp::VehicleParams{}, sp::ActuatorLimits{});
    sp::PlantState s;
    s.nu.x() = 0.5;
    const sp::ActuatorCommand u{0.1, -0.1, 0.0};
    for (auto _ : state) {
        plant.step(s, u, Eigen::Vector2d::Zero(), 1e-3);
        benchmark::DoNotOptimize(s);
    }
    state.SetItemsProcessed(state.iterations());
}

}  // namespace

BENCHMARK(BM_PlantStepWithBsmc);
BENCHMARK(BM_PlantStepWithFeedForward);
BENCHMARK(BM_PlantStepWithPurePursuit);
BENCHMARK(BM_PlantStepWithStanley);
BENCHMARK(BM_PlantStepOnly);
BENCHMARK_MAIN();
