// The desktop app at interactive speed, offscreen:
// - the simulation view's tuning loop on the demo: from a changed gain to the new plots drawn
//   (issue 4: at most 100 ms), and the parts of it that run on the GUI thread;
// - the plan view on a farm of 50 and 300 rows (issue 10): a frame of an anchor drag (target at
//   most 16 ms for the anchor and the map), a re-plan from an edit to the new plan drawn, and a
//   frame of panning and of zooming (60 fps: at most 16.7 ms).
#include "../support/farm_field.h"
#include "commands.h"
#include "main_window.h"
#include "map_view.h"
#include "mission_document.h"
#include "sim_plot_widget.h"
#include "simulation_view.h"
#include "tuning_panel.h"

#include <QAbstractEventDispatcher>
#include <QApplication>
#include <QDoubleSpinBox>
#include <QElapsedTimer>
#include <QMouseEvent>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTimer>

#include <benchmark/benchmark.h>

#include <algorithm>
#include <ctime>
#include <array>
#include <cstdlib>
#include <future>
#include <map>
#include <memory>
#include <vector>

namespace {

using namespace sp;

constexpr int kWaitMs = 600000;  // a 300-row farm takes minutes to plan until the planner's farm work lands

/// Processes events until `done` or the time is up; false on time-out.
template <typename Done>
bool waitFor(Done done, int timeoutMs = kWaitMs)
{
    QElapsedTimer timer;
    timer.start();
    // Wakes the wait below now and then, so that the time-out is seen without any other event.
    QTimer tick;
    tick.start(50);
    while (!done()) {
        if (timer.elapsed() > timeoutMs)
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

// --- the plan view on a farm ------------------------------------------------------------------

/// The main window (1600 x 1000, plan view) on a generated farm of `rows` rows, 100 m long,
/// imported from an EPSG:3826 CSV as a user would (straight rows, the documented defaults) and
/// planned once. Kept for the process: planning a farm is the slow part of setting up.
struct Farm {
    QTemporaryDir dir;
    MissionDocument doc;
    std::unique_ptr<MainWindow> window;
    int anchor = 0;  // the anchor the drags move: row rows/2's start
    QElapsedTimer delivered;  // started when a plan is delivered, before any widget takes it

    explicit Farm(int rows)
    {
        // Connected before the window's widgets, so that it runs first.
        QObject::connect(&doc, &MissionDocument::planChanged, &doc, [this] { delivered.start(); });
        testing::FarmFieldSpec spec;
        spec.rows = rows;
        spec.rowLengthM = 100.0;
        const QString csv = dir.filePath(QStringLiteral("farm.csv"));
        QFile f(csv);
        if (!f.open(QIODevice::WriteOnly) || f.write(testing::farmCsv(spec)) < 0)
            std::abort();
        f.close();
        window = std::make_unique<MainWindow>(&doc);
        window->setImportOptions(AnchorImportOptions{.csvEpsg = 3826});
        window->resize(1600, 1000);
        window->show();
        if (!window->openPath(csv, true) || !waitFor([this] { return doc.planIsCurrent(); }) || !doc.mission())
            std::abort();
        waitFor([] { return false; }, 200);  // the first paints, the fitted view
        map()->fitToField();
        anchor = 2 * (rows / 2);
    }
    [[nodiscard]] MapView* map() const { return window->map(); }

    /// The farms made so far, by rows; main() clears them while the QApplication still exists.
    static std::map<int, std::unique_ptr<Farm>>& all()
    {
        static std::map<int, std::unique_ptr<Farm>> farms;
        return farms;
    }
    static Farm& get(int rows)
    {
        auto& f = all()[rows];
        if (!f)
            f = std::make_unique<Farm>(rows);
        return *f;
    }
};

/// CPU time of the calling thread, ms: the GUI thread's own share of a frame, apart from the
/// planner's worker (Google Benchmark's CPU time is the whole process's) and from other programs
/// on a shared machine (the real time).
double threadCpuMs()
{
    timespec ts{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return static_cast<double>(ts.tv_sec) * 1e3 + static_cast<double>(ts.tv_nsec) / 1e6;
}

void sendMouse(QWidget* w, QEvent::Type type, const QPoint& at, Qt::MouseButton button, Qt::MouseButtons buttons)
{
    QMouseEvent e(type, QPointF(at), w->mapToGlobal(QPointF(at)), button, buttons, Qt::NoModifier);
    QApplication::sendEvent(w, &e);
}

/// One frame of an anchor drag: a mouse move of the drag delivered to the map (the tool's
/// moveAnchor command, the document's new state, every listener: the anchor layer, the anchor
/// table, the parameters) and the map repainted. The plan of each move starts on the worker and
/// is superseded by the next; the drag never waits for it. edit_ms and paint_ms are the GUI
/// thread's CPU in the move's handling and in the paint. Arg: rows.
void BM_DragFrame(benchmark::State& state)
{
    Farm& farm = Farm::get(static_cast<int>(state.range(0)));
    MapView* map = farm.map();
    QWidget* vp = map->viewport();
    const QPoint start = map->anchorViewportPos(farm.anchor);
    sendMouse(vp, QEvent::MouseButtonPress, start, Qt::LeftButton, Qt::LeftButton);
    int k = 0;
    double editMs = 0.0, paintMs = 0.0;  // the GUI thread's CPU in the move's handling and in the paint
    for (auto _ : state) {
        const QPoint at = start + QPoint(0, (++k % 2 == 0) ? -6 : 6);
        const double t0 = threadCpuMs();
        sendMouse(vp, QEvent::MouseMove, at, Qt::NoButton, Qt::LeftButton);
        const double t1 = threadCpuMs();
        vp->repaint();
        editMs += t1 - t0;
        paintMs += threadCpuMs() - t1;
    }
    state.counters["gui_cpu_ms"] = benchmark::Counter(editMs + paintMs, benchmark::Counter::kAvgIterations);
    state.counters["edit_ms"] = benchmark::Counter(editMs, benchmark::Counter::kAvgIterations);
    state.counters["paint_ms"] = benchmark::Counter(paintMs, benchmark::Counter::kAvgIterations);
    // Back to the field as imported for the next benchmark (after the loop: not timed).
    sendMouse(vp, QEvent::MouseButtonRelease, start, Qt::LeftButton, Qt::NoButton);
    waitFor([&] { return farm.doc.planIsCurrent(); });
    farm.doc.undoStack()->undo();
    waitFor([&] { return farm.doc.planIsCurrent(); });
}
BENCHMARK(BM_DragFrame)->Arg(50)->Arg(300)->Unit(benchmark::kMillisecond)->UseRealTime();

/// An edit to the new plan on screen: one anchor moved 0.3 m by its command, then the plan made
/// on the worker (buildMission: the planner and every check), delivered, the map's layers and
/// the check report brought up to date, and the map painted. gui_ms is the GUI thread's share,
/// from the plan's delivery to the end of the map's paint. Arg: rows.
void BM_ReplanToRedraw(benchmark::State& state)
{
    Farm& farm = Farm::get(static_cast<int>(state.range(0)));
    MapView* map = farm.map();
    QElapsedTimer& gui = farm.delivered;
    bool painted = false;
    qint64 guiNs = 0;
    struct PaintEnd : QObject {
        std::function<void()> onPaint;
        bool eventFilter(QObject*, QEvent* e) override
        {
            if (e->type() == QEvent::Paint)
                QTimer::singleShot(0, this, [this] { onPaint(); });  // after the paint has returned
            return false;
        }
    } paintEnd;
    paintEnd.onPaint = [&] {
        if (gui.isValid() && !painted) {
            painted = true;
            guiNs += gui.nsecsElapsed();
        }
    };
    map->viewport()->installEventFilter(&paintEnd);
    const Geodetic origin = farm.doc.anchors().anchors[static_cast<std::size_t>(farm.anchor)].position;
    bool east = false;
    for (auto _ : state) {
        gui.invalidate();  // restarted by the delivery of this iteration's plan
        painted = false;
        Geodetic g = origin;
        east = !east;
        g.lonDeg += east ? 3e-6 : 0.0;  // about 0.3 m
        if (!commands::moveAnchor(farm.doc, farm.anchor, g, -1)) {
            state.SkipWithError("the move was refused");
            break;
        }
        if (!waitFor([&] { return farm.doc.planIsCurrent() && painted; })) {
            state.SkipWithError("no new plan drawn within two minutes");
            break;
        }
    }
    map->viewport()->removeEventFilter(&paintEnd);
    state.counters["gui_ms"] = benchmark::Counter(static_cast<double>(guiNs) / 1e6, benchmark::Counter::kAvgIterations);
    // Back to the field as imported for the next benchmark (after the loop: not timed).
    while (farm.doc.undoStack()->canUndo())
        farm.doc.undoStack()->undo();
    waitFor([&] { return farm.doc.planIsCurrent(); });
}
BENCHMARK(BM_ReplanToRedraw)->Arg(50)->Arg(300)->Unit(benchmark::kMillisecond)->UseRealTime();

/// One frame of panning the whole farm at the zoom that fits it (the most on screen): the view
/// moved by 12 px and repainted. Arg: rows.
void BM_PanFrame(benchmark::State& state)
{
    Farm& farm = Farm::get(static_cast<int>(state.range(0)));
    MapView* map = farm.map();
    map->fitToField();
    int k = 0;
    const double cpu0 = threadCpuMs();
    for (auto _ : state) {
        map->panBy(QPoint((++k % 2 == 0) ? -12 : 12, 0));
        map->viewport()->repaint();
    }
    state.counters["gui_cpu_ms"] = benchmark::Counter(threadCpuMs() - cpu0, benchmark::Counter::kAvgIterations);
    map->fitToField();
}
BENCHMARK(BM_PanFrame)->Arg(50)->Arg(300)->Unit(benchmark::kMillisecond)->UseRealTime();

/// One frame of zooming: in and out by a wheel step (x1.25) about the view's centre, repainted;
/// range(1) selects the zoom: 0 the whole farm, 1 a turn at 150 px/m (its knots drawn). Arg: rows.
void BM_ZoomFrame(benchmark::State& state)
{
    Farm& farm = Farm::get(static_cast<int>(state.range(0)));
    MapView* map = farm.map();
    map->fitToField();
    if (state.range(1) == 1) {
        const Mission& m = *farm.doc.mission();
        const auto& pts = m.path.points;
        const Eigen::Vector2d turn = pts[pts.size() / 2].position;  // the middle of the path: a turn's knots
        const double s = 150.0 / map->pixelsPerMetre();
        map->scale(s, s);
        map->centreOn(QPointF(turn.x(), turn.y()));
    }
    const QPoint centre = map->viewport()->rect().center();
    bool in = true;
    const double cpu0 = threadCpuMs();
    for (auto _ : state) {
        QWheelEvent wheel(QPointF(centre), map->viewport()->mapToGlobal(QPointF(centre)), QPoint(), QPoint(0, in ? 120 : -120),
                          Qt::NoButton, Qt::NoModifier, Qt::NoScrollPhase, false);
        QApplication::sendEvent(map->viewport(), &wheel);
        map->viewport()->repaint();
        in = !in;
    }
    state.counters["gui_cpu_ms"] = benchmark::Counter(threadCpuMs() - cpu0, benchmark::Counter::kAvgIterations);
    map->fitToField();
}
BENCHMARK(BM_ZoomFrame)->Args({50, 0})->Args({50, 1})->Args({300, 0})->Args({300, 1})->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

int main(int argc, char** argv)
{
    if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM"))
        qputenv("QT_QPA_PLATFORM", "offscreen");
    QApplication app(argc, argv);
    QStandardPaths::setTestModeEnabled(true);  // the main window's settings stay out of the user's files
    benchmark::Initialize(&argc, argv);
    if (benchmark::ReportUnrecognizedArguments(argc, argv))
        return 1;
    benchmark::RunSpecifiedBenchmarks();
    Farm::all().clear();  // their windows go before the QApplication
    benchmark::Shutdown();
    return 0;
}
