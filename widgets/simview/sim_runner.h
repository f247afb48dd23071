#pragma once

#include "control/controller.h"
#include "mission/mission.h"
#include "sim/sim_config.h"
#include "sim/sim_metrics.h"
#include "sim/sim_result.h"

#include <QObject>
#include <QString>
#include <QThreadPool>

#include <array>
#include <atomic>
#include <functional>
#include <memory>
#include <optional>

namespace sp {

struct SimPlotData;
struct SimulatedPaths;

/// One finished simulation run, shared read-only between the map, the plots and the table.
struct SimRun {
    int generation = 0;                      ///< the SimRunner::start() that made it
    std::shared_ptr<const Mission> mission;  ///< the plan it ran on
    std::shared_ptr<const SimResult> result;
    /// What the plots (indexed by SimPlotKind) and the map draw of the run, made by the worker
    /// (Job::prepare) so that the GUI thread only swaps it in; empty if none was made.
    std::array<std::shared_ptr<const SimPlotData>, 5> plots{};
    std::shared_ptr<const SimulatedPaths> mapPaths;
    /// Set on the GUI thread when SimRunner::metricsReady arrives (the plots do not wait for it).
    std::optional<SimMetrics> metrics;
};

/// Runs simulate() off the GUI thread. Each start() gets a new generation; a result or a failure
/// is delivered only while its generation is still the latest, so a newer start supersedes an
/// older one (simulate() cannot be interrupted, but its stale result is dropped, and a queued
/// start whose generation is already stale never runs, and a running one stops within a fraction
/// of a millisecond, freeing its core for the newest). The run is delivered as soon as simulate()
/// and Job::prepare return; its metrics follow from the same worker, so that plots need not wait.
class SimRunner : public QObject {
    Q_OBJECT

public:
    struct Job {
        std::shared_ptr<const Mission> mission;
        SimConfig config;
        ControllerKind kind = ControllerKind::Bsmc;
        ControllerParams params;
        /// Run on the worker after simulate(), before the run is delivered: fills what the GUI
        /// draws (SimRun::plots, SimRun::mapPaths). May be empty.
        std::function<void(SimRun&)> prepare;
    };

    explicit SimRunner(QObject* parent = nullptr);
    ~SimRunner() override;

    /// Starts a run of `job`; returns its generation.
    int start(Job job);
    /// Forgets every run in flight (their results are dropped), e.g. when there is nothing to simulate.
    void cancel();
    /// The latest generation given out.
    [[nodiscard]] int generation() const { return latest_->load(); }
    /// A run of the latest generation is in flight.
    [[nodiscard]] bool isBusy() const { return busy_; }
    /// Blocks until every worker has returned (for shutdown and tests); results still arrive by events.
    void waitForDone();

signals:
    void started(int generation);
    void finished(const std::shared_ptr<sp::SimRun>& run);
    void metricsReady(int generation, const sp::SimMetrics& metrics);
    /// `message` says what failed, in a sentence for the user.
    void failed(int generation, const QString& message);

private:
    QThreadPool pool_;
    // Shared with the workers so that they can see a newer start without touching `this`.
    std::shared_ptr<std::atomic<int>> latest_ = std::make_shared<std::atomic<int>>(0);
    bool busy_ = false;
};

}  // namespace sp
