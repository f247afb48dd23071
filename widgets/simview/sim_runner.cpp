#include "sim_runner.h"

#include "sim/simulator.h"

#include <QMetaObject>

namespace sp {

SimRunner::SimRunner(QObject* parent)
    : QObject(parent)
{
    // Two workers: a new start begins at once even while a stale run is still finishing.
    pool_.setMaxThreadCount(2);
}

SimRunner::~SimRunner()
{
    cancel();
    pool_.waitForDone();
}

void SimRunner::cancel()
{
    latest_->fetch_add(1);
    busy_ = false;
}

void SimRunner::waitForDone()
{
    pool_.waitForDone();
}

int SimRunner::start(Job job)
{
    const int generation = latest_->fetch_add(1) + 1;
    busy_ = true;
    emit started(generation);
    auto latest = latest_;
    pool_.start([this, latest, generation, job = std::move(job)] {
        if (latest->load() != generation)
            return;  // superseded before it began
        const Mission& m = *job.mission;
        Expected<SimResult> result = simulate(m.path, m.field, m.settings.vehicle, job.config, job.kind, job.params,
                                              [&latest, generation] { return latest->load() != generation; });
        if (latest->load() != generation)
            return;
        if (!result) {
            const QString message = result.error().toString();
            QMetaObject::invokeMethod(this, [this, generation, message] {
                if (latest_->load() != generation)
                    return;
                busy_ = false;
                emit failed(generation, message);
            }, Qt::QueuedConnection);
            return;
        }
        auto run = std::make_shared<SimRun>();
        run->generation = generation;
        run->mission = job.mission;
        auto shared = std::make_shared<const SimResult>(std::move(*result));
        run->result = shared;
        if (job.prepare) {
            job.prepare(*run);
            if (latest->load() != generation)
                return;
        }
        QMetaObject::invokeMethod(this, [this, generation, run] {
            if (latest_->load() != generation)
                return;
            busy_ = false;
            emit finished(run);
        }, Qt::QueuedConnection);
        // The worker keeps its own reference to the result; the GUI only reads it meanwhile.
        const SimMetrics metrics = computeMetrics(*shared, m.field, m.settings.vehicle);
        QMetaObject::invokeMethod(this, [this, generation, metrics] {
            if (latest_->load() == generation)
                emit metricsReady(generation, metrics);
        }, Qt::QueuedConnection);
    });
    return generation;
}

}  // namespace sp
