#include "mission_document.h"

#include "geo/anchor_import.h"
#include "geo/crs.h"
#include "mission/demo.h"
#include "mission/mission_file.h"

#include <cmath>
#include <vector>

namespace sp {

namespace {

// The same choice buildMission makes for unset settings, made once here so that later edits
// keep the frame: a map that shifted under the cursor while an anchor is dragged is unusable.
Expected<MissionSettings> pinFrame(const AnchorSet& anchors, MissionSettings settings)
{
    if (settings.epsg && settings.origin)
        return settings;
    std::vector<Geodetic> geodetic;
    geodetic.reserve(anchors.anchors.size());
    for (const Anchor& a : anchors.anchors)
        geodetic.push_back(a.position);
    if (!settings.epsg) {
        if (geodetic.empty())
            return fail(Error::Kind::Invalid,
                        QObject::tr("The mission has no anchors and no CRS, so there is no map frame to show it in."));
        settings.epsg = defaultEpsgFor(geodetic);
    }
    auto crs = CrsTransformer::forEpsg(*settings.epsg);
    if (!crs)
        return std::unexpected(crs.error());
    if (!settings.origin) {
        std::vector<Projected> projected(geodetic.size());
        if (auto ok = crs->forward(geodetic, projected); !ok)
            return std::unexpected(ok.error());
        double e = 0.0, n = 0.0;
        for (const Projected& p : projected) {
            e += p.easting;
            n += p.northing;
        }
        const auto count = static_cast<double>(projected.size());
        settings.origin = Projected{std::round(e / count), std::round(n / count)};
    }
    return settings;
}

}  // namespace

MissionDocument::MissionDocument(QObject* parent)
    : QObject(parent)
{
    connect(&undoStack_, &QUndoStack::cleanChanged, this, [this] { emit dirtyChanged(isDirty()); });
    connect(&runner_, &PlanRunner::finished, this, &MissionDocument::accept);
}

MissionDocument::~MissionDocument() = default;

bool MissionDocument::isDirty() const
{
    return forcedDirty_ || !undoStack_.isClean();
}

Expected<void> MissionDocument::reset(AnchorSet anchors, MissionSettings settings, const QString& filePath,
                                      const Tuning& tuning)
{
    auto pinned = pinFrame(anchors, std::move(settings));
    if (!pinned)
        return std::unexpected(pinned.error());
    const bool wasDirty = isDirty();
    undoStack_.clear();
    forcedDirty_ = false;
    anchors_ = std::move(anchors);
    settings_ = std::move(*pinned);
    const bool tuningDiffers = tuning != tuning_;
    tuning_ = tuning;
    setFilePath(filePath);
    stateWasSet();
    if (tuningDiffers)
        emit tuningChanged();
    // The plan of the document before belongs to another field: gone at once, not shown faded
    // under the new anchors until their plan is in.
    const bool hadPlan = mission_ || planError_;
    lastGood_.reset();
    lastGoodDecoration_.reset();
    if (hadPlan) {
        mission_.reset();
        decoration_.reset();
        planError_.reset();
        emit planChanged();
    }
    emit replaced();
    if (wasDirty)
        emit dirtyChanged(false);
    return {};
}

Expected<void> MissionDocument::loadDemo()
{
    auto anchors = demoAnchors();
    if (!anchors)
        return std::unexpected(anchors.error());
    auto settings = demoSettings();
    if (!settings)
        return std::unexpected(settings.error());
    return reset(std::move(*anchors), std::move(*settings));
}

Expected<void> MissionDocument::open(const QString& path)
{
    auto loaded = loadMission(path);
    if (!loaded)
        return std::unexpected(loaded.error());
    return reset(std::move(loaded->anchors), loaded->settings, path, loaded->tuning);
}

Expected<void> MissionDocument::recover(const QString& recoveryPath, const QString& originalPath)
{
    auto loaded = loadMission(recoveryPath);
    if (!loaded)
        return std::unexpected(loaded.error());
    if (auto ok = reset(std::move(loaded->anchors), loaded->settings, originalPath, loaded->tuning); !ok)
        return ok;
    setForcedDirty(true);
    return {};
}

Expected<void> MissionDocument::save()
{
    if (filePath_.isEmpty())
        return fail(Error::Kind::Io, tr("The mission has no file yet; choose one with Save As."));
    waitForPlan();  // the file holds the plan of what the user sees, never an older one
    if (!mission_)
        return fail(Error::Kind::Invalid,
                    tr("The mission cannot be saved while it cannot be planned: %1")
                        .arg(planError_ ? planError_->toString() : QString()),
                    filePath_);
    if (auto ok = saveMission(*mission_, tuning_, filePath_); !ok)
        return ok;
    undoStack_.setClean();
    setForcedDirty(false);
    return {};
}

Expected<void> MissionDocument::saveAs(const QString& path)
{
    const QString previous = filePath_;
    filePath_ = path;
    if (auto ok = save(); !ok) {
        filePath_ = previous;
        return ok;
    }
    filePath_ = previous;
    setFilePath(path);
    return {};
}

Expected<void> MissionDocument::importAnchors(const QString& path, const AnchorImportOptions& options)
{
    auto imported = sp::importAnchors(path, options);
    if (!imported)
        return std::unexpected(imported.error());
    // A new field starts from the documented defaults, not from what the open mission had (the
    // demo's paper spline and 40 s segments would make a 300-row field bulge off every row).
    MissionSettings settings;
    if (imported->sourceEpsg)
        settings.epsg = imported->sourceEpsg;
    if (auto ok = reset(std::move(*imported), settings); !ok)
        return ok;
    setForcedDirty(true);
    return {};
}

Projected MissionDocument::localToProjected(const Eigen::Vector2d& local) const
{
    return LocalFrame{settings_.origin.value_or(Projected{})}.toProjected(local);
}

Expected<Geodetic> MissionDocument::localToGeodetic(const Eigen::Vector2d& local, double heightM) const
{
    if (!settings_.epsg)
        return fail(Error::Kind::Crs, tr("The mission has no CRS yet."));
    auto crs = CrsTransformer::forEpsg(*settings_.epsg);
    if (!crs)
        return std::unexpected(crs.error());
    return crs->inverse(localToProjected(local), heightM);
}

Expected<Eigen::Vector2d> MissionDocument::geodeticToLocal(const Geodetic& g) const
{
    if (!settings_.epsg)
        return fail(Error::Kind::Crs, tr("The mission has no CRS yet."));
    auto crs = CrsTransformer::forEpsg(*settings_.epsg);
    if (!crs)
        return std::unexpected(crs.error());
    auto p = crs->forward(g);
    if (!p)
        return std::unexpected(p.error());
    return LocalFrame{settings_.origin.value_or(Projected{})}.toLocal(*p);
}

void MissionDocument::applyState(const AnchorSet& anchors, const MissionSettings& settings)
{
    anchors_ = anchors;
    settings_ = settings;
    stateWasSet();
}

void MissionDocument::applyTuning(const Tuning& tuning)
{
    if (tuning == tuning_)
        return;
    tuning_ = tuning;
    emit tuningChanged();
}

QString MissionDocument::planErrorText() const
{
    if (!planError_)
        return {};
    // The state planned is the undo stack's current one when the plan is current (the usual case
    // by the time anyone reads this); its last command is the edit that broke the plan.
    const int index = undoStack_.index();
    if (index == 0)
        return planError_->toString();
    Error e = *planError_;
    e.file.clear();  // the file the anchors came from did not fail; the edit did
    e.line = -1;
    return tr("After “%1”: %2").arg(undoStack_.text(index - 1), e.toString());
}

QByteArray MissionDocument::missionFileBytes() const
{
    return mission_ ? missionToJson(*mission_, tuning_) : QByteArray();
}

void MissionDocument::stateWasSet()
{
    crsDisplayName_.clear();
    if (settings_.epsg) {
        if (auto crs = CrsTransformer::forEpsg(*settings_.epsg))
            crsDisplayName_ = QStringLiteral("%1 (%2)").arg(crs->name(), crs->authorityCode());
    }
    const bool wasPlanning = !planIsCurrent();
    stateGeneration_ = runner_.start(anchors_, settings_);
    emit stateChanged();
    if (!wasPlanning)
        emit planningChanged(true);
}

void MissionDocument::waitForPlan()
{
    if (planIsCurrent())
        return;
    if (auto outcome = runner_.waitForLatest())
        accept(*outcome);
}

void MissionDocument::accept(const PlanRunner::Outcome& outcome)
{
    if (outcome.generation != stateGeneration_)
        return;  // a state that has been left since (the runner delivers only its latest anyway)
    mission_ = outcome.mission;
    decoration_ = outcome.decoration;
    planError_ = outcome.error;
    if (mission_) {
        lastGood_ = mission_;
        lastGoodDecoration_ = decoration_;
    }
    plannedGeneration_ = outcome.generation;
    emit planChanged();
    if (mission_)
        emit planned();
    emit planningChanged(false);
}

void MissionDocument::setFilePath(const QString& path)
{
    if (path == filePath_)
        return;
    filePath_ = path;
    emit filePathChanged(path);
}

void MissionDocument::setForcedDirty(bool dirty)
{
    const bool before = isDirty();
    forcedDirty_ = dirty;
    if (before != isDirty())
        emit dirtyChanged(isDirty());
}

}  // namespace sp
