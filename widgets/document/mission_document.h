#pragma once

#include "common/error.h"
#include "geo/anchor.h"
#include "geo/coordinates.h"
#include "mission/mission.h"

#include <QObject>
#include <QString>
#include <QUndoStack>

#include <Eigen/Core>

#include <optional>

namespace sp {

/// The open mission as the desktop app edits it: the anchors and settings the user controls, and
/// what buildMission made of them (the planned Mission, or the planning Error for display).
///
/// Every change goes through the undo stack (see commands.h) and is re-planned at once. A failed
/// plan is not a failed edit: the document keeps the edit, reports the error, and stays usable.
/// Widgets read the document and push commands; they never plan themselves.
class MissionDocument : public QObject {
    Q_OBJECT

public:
    explicit MissionDocument(QObject* parent = nullptr);

    [[nodiscard]] const AnchorSet& anchors() const { return anchors_; }
    /// The user's settings, with the CRS and the local origin pinned when the document was loaded
    /// (so that the map does not shift while anchors move).
    [[nodiscard]] const MissionSettings& settings() const { return settings_; }
    /// The last successful plan of the current anchors and settings, or nullptr if planning failed.
    [[nodiscard]] const Mission* mission() const { return mission_ ? &*mission_ : nullptr; }
    /// Why the current anchors and settings could not be planned, if they could not.
    [[nodiscard]] const std::optional<Error>& planError() const { return planError_; }

    [[nodiscard]] bool isDirty() const;
    /// The mission file this document was opened from or saved to; empty for a new document.
    [[nodiscard]] QString filePath() const { return filePath_; }
    [[nodiscard]] QUndoStack* undoStack() { return &undoStack_; }
    /// CRS name for display, e.g. "TWD97 / TM2 zone 121 (EPSG:3826)"; empty if the CRS is unknown.
    [[nodiscard]] QString crsDisplayName() const { return crsDisplayName_; }

    /// Replaces the whole document (clears the undo stack, not dirty). Fails only if the CRS and
    /// origin cannot be determined (no anchors and none given, unknown EPSG code); a failed plan
    /// is kept as planError().
    Expected<void> reset(AnchorSet anchors, MissionSettings settings, const QString& filePath = {});
    /// The embedded demo field (sp::demoAnchors, sp::demoSettings), as a new unsaved document.
    Expected<void> loadDemo();
    /// Opens a mission file (sp::loadMission). On failure the document is unchanged.
    Expected<void> open(const QString& path);
    /// Opens an autosaved recovery file (sp::Autosave) in place of the document: its anchors and
    /// settings, with `originalPath` (possibly empty) as the document's file and the document dirty,
    /// since the recovered edits were never saved there. On failure the document is unchanged.
    Expected<void> recover(const QString& recoveryPath, const QString& originalPath);
    /// Saves to filePath() (QSaveFile through sp::saveMission). Fails while planning fails, since
    /// a mission file holds the planned path.
    Expected<void> save();
    /// Saves to `path` and makes it the document's file.
    Expected<void> saveAs(const QString& path);
    /// Replaces the anchors with those of a survey file (sp::importAnchors), keeping the field,
    /// vehicle and timing. The CRS and origin are chosen anew for the new anchors. The undo stack
    /// is cleared and the document is dirty. On failure the document is unchanged.
    Expected<void> importAnchors(const QString& path);

    /// Local frame (m) -> WGS-84, through the pinned CRS and origin. Height in metres.
    [[nodiscard]] Expected<Geodetic> localToGeodetic(const Eigen::Vector2d& local, double heightM = 0.0) const;
    /// Local frame (m) -> mission CRS easting/northing (m).
    [[nodiscard]] Projected localToProjected(const Eigen::Vector2d& local) const;
    /// WGS-84 -> local frame (m).
    [[nodiscard]] Expected<Eigen::Vector2d> geodeticToLocal(const Geodetic& g) const;

    /// Sets anchors and settings and re-plans; for commands.h only (widgets push commands).
    void applyState(const AnchorSet& anchors, const MissionSettings& settings);

signals:
    /// Anchors or settings changed and the plan was redone (successfully or not).
    void changed();
    /// The plan succeeded; mission() is the new plan.
    void planned();
    void dirtyChanged(bool dirty);
    void filePathChanged(const QString& path);

private:
    void replan();
    void setFilePath(const QString& path);
    void setForcedDirty(bool dirty);

    AnchorSet anchors_;
    MissionSettings settings_;
    std::optional<Mission> mission_;
    std::optional<Error> planError_;
    QString filePath_;
    QString crsDisplayName_;
    QUndoStack undoStack_;
    bool forcedDirty_ = false;  // dirty without an undo step (an import replaced the anchors)
};

}  // namespace sp
