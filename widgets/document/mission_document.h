#pragma once

#include "common/error.h"
#include "geo/anchor.h"
#include "geo/anchor_import.h"
#include "geo/coordinates.h"
#include "mission/mission.h"
#include "plan_runner.h"

#include <QObject>
#include <QString>
#include <QUndoStack>

#include <Eigen/Core>

#include <memory>
#include <optional>

namespace sp {

/// The open mission as the desktop app edits it: the anchors and settings the user controls, and
/// what buildMission made of them (the planned Mission, or the planning Error for display).
///
/// Every change goes through the undo stack (see commands.h) and takes effect at once: anchors()
/// and settings() are the new state, and stateChanged() says so. The plan follows off the GUI
/// thread (PlanRunner): planChanged() says when mission() and planError() are those of the
/// current state. Until then they are the last plan delivered, of an earlier state, so that the
/// map keeps showing it while an anchor is dragged; a newer edit supersedes a run in flight, whose
/// result is dropped. Saving waits for the plan of the current state (waitForPlan()), never writes
/// an older one.
///
/// A failed plan is not a failed edit: the document keeps the edit, reports the error, and stays
/// usable. Widgets read the document and push commands; they never plan themselves.
class MissionDocument : public QObject {
    Q_OBJECT

public:
    explicit MissionDocument(QObject* parent = nullptr);
    ~MissionDocument() override;

    [[nodiscard]] const AnchorSet& anchors() const { return anchors_; }
    /// The user's settings, with the CRS and the local origin pinned when the document was loaded
    /// (so that the map does not shift while anchors move).
    [[nodiscard]] const MissionSettings& settings() const { return settings_; }
    /// What the mission is simulated with: the controller, its gains, the vehicle model and the
    /// disturbances (the mission file's "controller" and "simulation" sections). Edited through
    /// commands::setTuning, undoable, and saved with the mission; a change does not re-plan.
    [[nodiscard]] const Tuning& tuning() const { return tuning_; }
    /// The last plan delivered, or nullptr if that planning failed (or nothing was planned yet).
    /// It is the plan of anchors() and settings() once planIsCurrent(); before, that of the edit
    /// before (a new document, reset(), starts without one).
    [[nodiscard]] const Mission* mission() const { return mission_.get(); }
    /// The same plan, to keep beyond the next change (the simulation runs on it).
    [[nodiscard]] std::shared_ptr<const Mission> sharedMission() const { return mission_; }
    /// What the decorator (setPlanDecorator) made of mission() on the worker, or nullptr: none
    /// set, or a plan that did not come from the worker.
    [[nodiscard]] std::shared_ptr<const PlanDecoration> planDecoration() const { return decoration_; }
    /// Derives a decoration of every plan on the planning worker from now on (the map's geometry).
    void setPlanDecorator(PlanDecorator decorator) { runner_.setDecorator(std::move(decorator)); }
    /// Why the last plan delivered failed, if it did.
    [[nodiscard]] const std::optional<Error>& planError() const { return planError_; }
    /// The planning error for people, naming the edit that caused it rather than the file the
    /// anchors came from: "After “Delete anchor r8s”: r8s has no end: …". Without an edit since
    /// the document was opened, Error::toString() (the file and line). Empty if the plan succeeded.
    [[nodiscard]] QString planErrorText() const;
    /// The last plan of this document that succeeded, and its decoration: mission() while that
    /// is set; while the current edits fail to plan, the plan before them (the map shows it faded
    /// with the failure marked). Null for a new document until its first plan succeeds.
    [[nodiscard]] std::shared_ptr<const Mission> lastGoodMission() const { return lastGood_; }
    [[nodiscard]] std::shared_ptr<const PlanDecoration> lastGoodDecoration() const { return lastGoodDecoration_; }
    /// mission() and planError() are those of the current anchors and settings: no plan is in flight.
    [[nodiscard]] bool planIsCurrent() const { return plannedGeneration_ == stateGeneration_; }
    /// Numbers the states: every change of the anchors or settings gets the next one.
    [[nodiscard]] int stateGeneration() const { return stateGeneration_; }
    /// Blocks until the plan of the current state is in, and delivers it (planChanged() and, if it
    /// succeeded, planned() are emitted before this returns). Returns at once if it is in already.
    /// Widgets that must not freeze wait on planChanged() instead (see MainWindow).
    void waitForPlan();

    [[nodiscard]] bool isDirty() const;
    /// The mission file this document was opened from or saved to; empty for a new document.
    [[nodiscard]] QString filePath() const { return filePath_; }
    [[nodiscard]] QUndoStack* undoStack() { return &undoStack_; }
    /// CRS name for display, e.g. "TWD97 / TM2 zone 121 (EPSG:3826)"; empty if the CRS is unknown.
    [[nodiscard]] QString crsDisplayName() const { return crsDisplayName_; }

    /// Replaces the whole document (clears the undo stack, not dirty). Fails only if the CRS and
    /// origin cannot be determined (no anchors and none given, unknown EPSG code); a failed plan
    /// is kept as planError().
    Expected<void> reset(AnchorSet anchors, MissionSettings settings, const QString& filePath = {},
                         const Tuning& tuning = {});
    /// The embedded demo field (sp::demoAnchors, sp::demoSettings), as a new unsaved document.
    Expected<void> loadDemo();
    /// Opens a mission file (sp::loadMission). On failure the document is unchanged.
    Expected<void> open(const QString& path);
    /// Opens an autosaved recovery file (sp::Autosave) in place of the document: its anchors and
    /// settings, with `originalPath` (possibly empty) as the document's file and the document dirty,
    /// since the recovered edits were never saved there. On failure the document is unchanged.
    Expected<void> recover(const QString& recoveryPath, const QString& originalPath);
    /// Saves to filePath() (QSaveFile through sp::saveMission), after waitForPlan(): the file holds
    /// the plan of the current state. Fails while planning fails, since a mission file holds the
    /// planned path.
    Expected<void> save();
    /// Saves to `path` and makes it the document's file.
    Expected<void> saveAs(const QString& path);
    /// Replaces the document with the anchors of a survey file (sp::importAnchors) and the
    /// documented defaults of a new field (MissionSettings{}: straight rows, anchors paired by
    /// their geometry, the row order chosen automatically, Table I and II, rows at 0.5 m/s and
    /// turns at 0.3 m/s; docs/desktop-app.md), whatever the open mission had: as
    /// `strippilot-cli plan --anchors` plans it. The CRS is the file's own (easting/northing in
    /// options.csvEpsg) or the default for the anchors, the origin their centroid. The undo stack
    /// is cleared and the document is dirty. On failure the document is unchanged.
    Expected<void> importAnchors(const QString& path, const AnchorImportOptions& options = {});

    /// The mission file of the last plan delivered with the current tuning (sp::missionToJson), as
    /// Save writes it; empty if there is no plan. For the autosave, the export and the upload.
    [[nodiscard]] QByteArray missionFileBytes() const;

    /// Local frame (m) -> WGS-84, through the pinned CRS and origin. Height in metres.
    [[nodiscard]] Expected<Geodetic> localToGeodetic(const Eigen::Vector2d& local, double heightM = 0.0) const;
    /// Local frame (m) -> mission CRS easting/northing (m).
    [[nodiscard]] Projected localToProjected(const Eigen::Vector2d& local) const;
    /// WGS-84 -> local frame (m).
    [[nodiscard]] Expected<Eigen::Vector2d> geodeticToLocal(const Geodetic& g) const;

    /// Sets anchors and settings and starts their plan; for commands.h only (widgets push commands).
    void applyState(const AnchorSet& anchors, const MissionSettings& settings);
    /// Sets the tuning; for commands.h only.
    void applyTuning(const Tuning& tuning);

signals:
    /// Anchors or settings changed (an edit, an undo, a new document); their plan follows.
    void stateChanged();
    /// tuning() changed (an edit, an undo, a new document).
    void tuningChanged();
    /// A new document replaced the one before (reset(), and so loadDemo, open, recover and
    /// importAnchors): whatever was shown of the one before (a simulated run to compare with, the
    /// map's extent) belongs to another field. Emitted after the new state's stateChanged() (and the
    /// planChanged() that drops the old plan), while the new plan is on its way.
    void replaced();
    /// mission() and planError() changed: a plan was delivered (successfully planned or not), or
    /// a new document dropped the old one's.
    void planChanged();
    /// The plan delivered succeeded; mission() is the new plan.
    void planned();
    /// A plan is in flight (true) or the plan of the current state is in (false).
    void planningChanged(bool planning);
    void dirtyChanged(bool dirty);
    void filePathChanged(const QString& path);

private:
    void stateWasSet();
    void accept(const PlanRunner::Outcome& outcome);
    void setFilePath(const QString& path);
    void setForcedDirty(bool dirty);

    AnchorSet anchors_;
    MissionSettings settings_;
    Tuning tuning_;
    std::shared_ptr<const Mission> mission_;
    std::shared_ptr<const PlanDecoration> decoration_;
    std::shared_ptr<const Mission> lastGood_;
    std::shared_ptr<const PlanDecoration> lastGoodDecoration_;
    std::optional<Error> planError_;
    PlanRunner runner_;
    int stateGeneration_ = 0;    // the runner's generation of the current state
    int plannedGeneration_ = 0;  // the runner's generation of mission_ / planError_
    QString filePath_;
    QString crsDisplayName_;
    QUndoStack undoStack_;
    bool forcedDirty_ = false;  // dirty without an undo step (an import replaced the anchors)
};

}  // namespace sp
