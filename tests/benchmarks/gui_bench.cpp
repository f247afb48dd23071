// The simulation view's tuning loop on the demo: from a changed gain to the new plots drawn
// (issue 4: at most 100 ms), and the parts of it that run on the GUI thread. Offscreen platform.
#include "map_view.h"
#include "mission_document.h"
#include "sim_plot_widget.h"
#include "simulation_view.h"
#include "tuning_panel.h"

#include <QApplication>
#include <QDoubleSpinBox>
#include <QElapsedTimer>

#include <benchmark/benchmark.h>

#include <cstdlib>
#include <memory>

namespace {

using namespace sp;

constexpr int kWaitMs = 120000;

/// Processes events until `done` or the time is up; false on time-out.
template <typename Done>
bool waitFor(Done done)
{
    QElapsedTimer timer;
    timer.start();
    while (!done()) {
        if (timer.elapsed() > kWaitMs)
            return false;
        // Sleep until the next event (the worker's queued result, a timer): a busy loop here
        // would take a core from the simulation it is waiting for.
        QCoreApplication::processEvents(QEventLoop::AllEvents | QEventLoop::WaitForMoreEvents, 5);
    }
    return true;
}

struct Demo {
    MissionDocument doc;
    std::unique_ptr<SimulationView> view;

    Demo()
    {
        if (!doc.loadDemo())
            std::abort();
        view = std::make_unique<SimulationView>(&doc);
        view->resize(1600, 1000);
        view->show();
        if (!waitFor([this] { return view->currentRun() && !view->isBusy(); }))
            std::abort();
    }
};

/// Change of C1 in the spin box -> simulate() off the GUI thread -> map and five plots redrawn
/// with the new run (SimulationView::plotsUpdated). The metrics that follow from the same worker
/// are waited for outside the timing, so that each change starts from an idle view.
void BM_GainChangeToPlots(benchmark::State& state)
{
    Demo demo;
    QDoubleSpinBox* c1 = demo.view->tuning()->gainSpinBox(QStringLiteral("C1"));
    double value = c1->value();
    double simulateS = 0.0;  // simulate()'s own wall time, to tell it from the GUI's share
    for (auto _ : state) {
        const int generation = demo.view->currentRun()->generation;
        value = value == 2.0 ? 2.5 : 2.0;
        c1->setValue(value);
        if (!waitFor([&] { return demo.view->currentRun()->generation > generation; })) {
            state.SkipWithError("no new run within two minutes");
            break;
        }
        state.PauseTiming();
        simulateS += demo.view->currentRun()->result->wallTimeS;
        waitFor([&] { return !demo.view->isBusy(); });
        state.ResumeTiming();
    }
    state.counters["simulate_ms"] = benchmark::Counter(simulateS * 1000.0, benchmark::Counter::kAvgIterations);
}
BENCHMARK(BM_GainChangeToPlots)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(3.0);

/// The GUI thread's share of a new run, plots: five plots given the run and its ghost (copy the
/// columns, thin to the pixels, replot).
void BM_ShowRunOnPlots(benchmark::State& state)
{
    Demo demo;
    // Two runs shown in turn, each with the other as its ghost, as after each change.
    const std::shared_ptr<const SimRun> a = demo.view->currentRun();
    auto b = std::make_shared<SimRun>(*a);
    bool flip = false;
    for (auto _ : state) {
        const std::shared_ptr<const SimRun> now = flip ? a : b;
        const std::shared_ptr<const SimRun> before = flip ? std::shared_ptr<const SimRun>(b) : a;
        for (SimPlotKind k : kAllSimPlotKinds)
            demo.view->plot(k)->setRuns(now, before);
        flip = !flip;
    }
}
BENCHMARK(BM_ShowRunOnPlots)->Unit(benchmark::kMillisecond)->UseRealTime();

/// The GUI thread's share of a new run, map: the simulated layers rebuilt and the map repainted.
void BM_ShowRunOnMap(benchmark::State& state)
{
    Demo demo;
    const auto run = demo.view->currentRun();
    for (auto _ : state) {
        demo.view->map()->setSimulatedRun(run->result, run->result);
        demo.view->map()->viewport()->repaint();
    }
}
BENCHMARK(BM_ShowRunOnMap)->Unit(benchmark::kMillisecond)->UseRealTime();

/// One playback frame: the robot and five cursors moved, the map repainted.
void BM_PlaybackFrame(benchmark::State& state)
{
    Demo demo;
    double t = 0.0;
    for (auto _ : state) {
        t = t > 300.0 ? 0.0 : t + 0.33;
        demo.view->setTime(t);
        demo.view->map()->viewport()->repaint();
    }
}
BENCHMARK(BM_PlaybackFrame)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

int main(int argc, char** argv)
{
    if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM"))
        qputenv("QT_QPA_PLATFORM", "offscreen");
    QApplication app(argc, argv);
    benchmark::Initialize(&argc, argv);
    if (benchmark::ReportUnrecognizedArguments(argc, argv))
        return 1;
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
