#pragma once

#include "common/error.h"
#include "geo/anchor.h"
#include "mission/mission.h"

#include <QObject>
#include <QThreadPool>

#include <functional>
#include <memory>
#include <optional>

namespace sp {

/// What a view derives from a plan, made on the planning worker with the plan so that the GUI
/// thread only swaps it in (the map's sampled path and wheel tracks: map::PlanGeometry). The view
/// that installs the decorator knows the type it made.
struct PlanDecoration {
    virtual ~PlanDecoration() = default;
};
/// Derives a decoration from a plan; called on the worker, so it must touch no widget.
using PlanDecorator = std::function<std::shared_ptr<const PlanDecoration>(const Mission&)>;

/// Runs buildMission off the GUI thread. Each start() gets a new generation; only the latest
/// generation's outcome is ever delivered, so a newer edit supersedes an older run: a queued
/// start that is already stale never runs, and a run that finishes after a newer start has its
/// result dropped. One worker, so that planning never takes both cores of a small machine from
/// the GUI thread (a drag starts a plan at every move); buildMission cannot be interrupted, so
/// the newest plan begins when the run in flight has finished.
class PlanRunner : public QObject {
    Q_OBJECT

public:
    /// The plan of one state of the document: a mission, or why there is none.
    struct Outcome {
        int generation = 0;
        std::shared_ptr<const Mission> mission;  ///< null when planning failed
        std::optional<Error> error;              ///< set when planning failed
        std::shared_ptr<const PlanDecoration> decoration;  ///< of the mission, when a decorator is set
    };

    explicit PlanRunner(QObject* parent = nullptr);
    /// Waits for the runs in flight (buildMission has no stop callback); their results are dropped.
    ~PlanRunner() override;

    /// Derives a decoration of every plan from now on, on the worker (nullptr: none).
    void setDecorator(PlanDecorator decorator);

    /// Plans `anchors` with `settings` on a worker; returns the run's generation.
    int start(AnchorSet anchors, MissionSettings settings);
    /// The latest generation given out.
    [[nodiscard]] int latest() const;
    /// Blocks until the run of the latest generation has finished and returns its outcome, which
    /// is then not delivered by `finished` any more. Nullopt if nothing was ever started.
    [[nodiscard]] std::optional<Outcome> waitForLatest();

signals:
    /// The run of the latest generation finished (delivered on the runner's thread).
    void finished(const sp::PlanRunner::Outcome& outcome);

private:
    struct Shared;
    void deliver(int generation);

    QThreadPool pool_;
    std::shared_ptr<Shared> shared_;
};

}  // namespace sp
