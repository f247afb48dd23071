// The simulation view's tuning loop on the demo: from a changed gain to the new plots drawn
// (issue 4: at most 100 ms), and the parts of it that run on the GUI thread. Offscreen platform.
#include "map_view.h"
#include "mission_document.h"
#include "sim_plot_widget.h"
#include "simulation_view.h"
#include "tuning_panel.h"

#include <QAbstractEventDispatcher>
#include <QApplication>
#include <QDoubleSpinBox>
#include <QElapsedTimer>
#include <QTimer>

#include <benchmark/benchmark.h>

#include <algorithm>
#include <array>
#include <cstdlib>
#include <future>
#include <memory>
#include <vector>

namespace {

using namespace sp;

constexpr int kWaitMs = 120000;

/// Processes events until `done` or the time is up; false on time-out.
template <typename Done>
bool waitFor(Done done)
{
    QElapsedTimer timer;
    timer.start();
    // Wakes the wait below now and then, so that the time-out is seen without any other event.
    QTimer tick;
    tick.start(50);
    while (!done()) {
        if (timer.elapsed() > kWaitMs)
            return false;
        // Sleep until the next event (the worker's queued result, a paint, the tick): a busy loop
        // here would take a core from the simulation it is waiting for. (The dispatcher, not
        // QCoreApplication::processEvents(flags, ms), which drops WaitForMoreEvents and spins.)
        QAbstractEventDispatcher::instance()->processEvents(QEventLoop::AllEvents | QEventLoop::WaitForMoreEvents);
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

/// Counts the paint events of the widgets that show a run: the map's viewport and the five
/// QCustomPlots, from the moment the view shows a new run (SimulationView::plotsUpdated).
class PaintWatch : public QObject {
public:
    explicit PaintWatch(SimulationView* view)
    {
        targets_.push_back(view->map()->viewport());
        for (SimPlotKind k : kAllSimPlotKinds)
            for (QWidget* w : view->plot(k)->findChildren<QWidget*>())
                if (QLatin1String(w->metaObject()->className()) == QLatin1String("QCustomPlot"))
                    targets_.push_back(w);
        painted_.assign(targets_.size(), false);
        for (QWidget* w : targets_)
            w->installEventFilter(this);
        connect(view, &SimulationView::plotsUpdated, this, [this] { painted_.assign(targets_.size(), false); });
    }
    /// The map and every plot have been painted since the last new run.
    [[nodiscard]] bool allPainted() const { return targets_.size() == 6 && std::find(painted_.begin(), painted_.end(), false) == painted_.end(); }

protected:
    bool eventFilter(QObject* watched, QEvent* event) override
    {
        if (event->type() == QEvent::Paint)
            for (std::size_t i = 0; i < targets_.size(); ++i)
                if (targets_[i] == watched)
                    painted_[i] = true;
        return false;
    }

private:
    std::vector<QWidget*> targets_;
    std::vector<bool> painted_;
};

/// Change of C1 in the spin box -> simulate() and the drawn data prepared off the GUI thread ->
/// map and five plots given the new run (SimulationView::plotsUpdated) and painted on screen
/// (a paint event of the map's viewport and of each plot after that). The metrics that follow
/// from the same worker are waited for outside the timing, so that each change starts from an
/// idle view.
void BM_GainChangeToPlots(benchmark::State& state)
{
    Demo demo;
    PaintWatch paints(demo.view.get());
    QDoubleSpinBox* c1 = demo.view->tuning()->gainSpinBox(QStringLiteral("C1"));
    double value = c1->value();
    double simulateS = 0.0;  // simulate()'s own wall time, to tell it from the GUI's share
    for (auto _ : state) {
        const int generation = demo.view->currentRun()->generation;
        value = value == 2.0 ? 2.5 : 2.0;
        c1->setValue(value);
        if (!waitFor([&] { return demo.view->currentRun()->generation > generation && paints.allPainted(); })) {
            state.SkipWithError("no new run drawn within two minutes");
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

/// The GUI thread's share of a new run, plots: five plots given the run and its ghost, both
/// prepared by the worker as in the view (the reference levels made again, the axes fitted, the
/// thinned data swapped in, replotted).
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

/// The GUI thread's share of a new run, map: the simulated layers rebuilt from the worker's
/// geometry, as in the view, and the map repainted.
void BM_ShowRunOnMap(benchmark::State& state)
{
    Demo demo;
    const auto run = demo.view->currentRun();
    for (auto _ : state) {
        demo.view->map()->setSimulatedRun(run->result, run->result, run->mapPaths, run->mapPaths);
        demo.view->map()->viewport()->repaint();
    }
}
BENCHMARK(BM_ShowRunOnMap)->Unit(benchmark::kMillisecond)->UseRealTime();

/// The worker's share after simulate(): the five plots' columns thinned to their widths, and the
/// map's geometry beside them on a second thread (SimulationView's Job::prepare).
void BM_PrepareRun(benchmark::State& state)
{
    Demo demo;
    const auto run = demo.view->currentRun();
    std::array<int, 5> columns{};
    for (SimPlotKind k : kAllSimPlotKinds)
        columns[static_cast<std::size_t>(k)] = demo.view->plot(k)->thinningColumns();
    for (auto _ : state) {
        auto paths = std::async(std::launch::async, [&] { return MapView::prepareSimulatedPaths(*run->result); });
        auto plots = SimPlotWidget::prepareAll(*run->result, columns);
        benchmark::DoNotOptimize(plots);
        benchmark::DoNotOptimize(paths.get());
    }
}
BENCHMARK(BM_PrepareRun)->Unit(benchmark::kMillisecond)->UseRealTime();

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
