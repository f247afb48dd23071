#include "plan_runner.h"

#include "plan/plan_cache.h"

#include <QMetaObject>

#include <atomic>
#include <condition_variable>
#include <mutex>

namespace sp {

// What the workers share with the runner: they never touch the runner itself except to post the
// delivery to it, and the runner waits for them before it goes.
struct PlanRunner::Shared {
    std::atomic<int> latest{0};
    std::mutex mutex;
    std::condition_variable doneChanged;
    std::optional<Outcome> done;  // the latest generation's outcome, until it is delivered or taken
    int taken = 0;                // the last generation whose outcome was delivered or taken
    // The turn designs and route times of the plans before, for the next: touched only by the
    // one worker, one run at a time (pool_ has one thread), so a drag re-designs only the turns
    // near the moved anchor (core/plan/plan_cache.h).
    PlanCache cache;
    PlanDecorator decorator;  // set on the GUI thread, copied by each run: under the mutex
};

PlanRunner::PlanRunner(QObject* parent)
    : QObject(parent)
    , shared_(std::make_shared<Shared>())
{
    pool_.setMaxThreadCount(1);
    // Keep the workers: each holds its own PROJ context, made again by a new thread.
    pool_.setExpiryTimeout(-1);
}

PlanRunner::~PlanRunner()
{
    shared_->latest.fetch_add(1);  // whatever is still running is stale now
    pool_.waitForDone();
}

int PlanRunner::latest() const
{
    return shared_->latest.load();
}

void PlanRunner::setDecorator(PlanDecorator decorator)
{
    const std::lock_guard lock(shared_->mutex);
    shared_->decorator = std::move(decorator);
}

int PlanRunner::start(AnchorSet anchors, MissionSettings settings)
{
    const int generation = shared_->latest.fetch_add(1) + 1;
    {
        const std::lock_guard lock(shared_->mutex);
        shared_->done.reset();  // an older outcome no longer counts
    }
    pool_.start([this, shared = shared_, generation, anchors = std::move(anchors), settings = std::move(settings)]() mutable {
        if (shared->latest.load() != generation)
            return;  // superseded before it began
        Outcome outcome;
        outcome.generation = generation;
        auto built = buildMission(std::move(anchors), settings, &shared->cache);
        if (built) {
            outcome.mission = std::make_shared<const Mission>(std::move(*built));
            PlanDecorator decorate;
            {
                const std::lock_guard lock(shared->mutex);
                decorate = shared->decorator;
            }
            if (decorate && shared->latest.load() == generation)
                outcome.decoration = decorate(*outcome.mission);
        } else {
            outcome.error = built.error();
        }
        {
            const std::lock_guard lock(shared->mutex);
            if (shared->latest.load() != generation)
                return;  // superseded while it ran: dropped
            shared->done = std::move(outcome);
        }
        shared->doneChanged.notify_all();
        QMetaObject::invokeMethod(this, [this, generation] { deliver(generation); }, Qt::QueuedConnection);
    });
    return generation;
}

std::optional<PlanRunner::Outcome> PlanRunner::waitForLatest()
{
    const int generation = shared_->latest.load();
    std::unique_lock lock(shared_->mutex);
    if (generation == 0 || shared_->taken == generation)
        return std::nullopt;
    // The latest run never skips itself, so its outcome comes.
    shared_->doneChanged.wait(lock, [&] { return shared_->done && shared_->done->generation == generation; });
    Outcome outcome = std::move(*shared_->done);
    shared_->done.reset();
    shared_->taken = generation;
    return outcome;
}

void PlanRunner::deliver(int generation)
{
    std::optional<Outcome> outcome;
    {
        const std::lock_guard lock(shared_->mutex);
        if (!shared_->done || shared_->done->generation != generation)
            return;  // taken by waitForLatest(), or superseded since it was posted
        outcome = std::move(shared_->done);
        shared_->done.reset();
        shared_->taken = generation;
    }
    emit finished(*outcome);
}

}  // namespace sp
