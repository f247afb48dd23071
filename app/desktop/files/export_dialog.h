#pragma once

#include "common/error.h"

#include <QDialog>
#include <QStringList>

#include <functional>

class QCheckBox;
class QDialogButtonBox;
class QDoubleSpinBox;
class QLabel;
class QLineEdit;
class QListWidget;
class QPushButton;

namespace sp {

class MissionDocument;

/// File > Export robot mission: the mission JSON (the robot's copy of the mission file, with the
/// spline coefficients) and the trajectory CSV (trajectory_csv.h), written side by side.
///
/// The dialog shows the path-check result first. A mission whose checks report an error is refused:
/// Export stays disabled until the user ticks the override, which says in words what they accept.
/// Both files are prepared in memory before either is written, and each goes through QSaveFile, so
/// a failure leaves existing files as they were.
class ExportDialog : public QDialog {
    Q_OBJECT

public:
    explicit ExportDialog(const MissionDocument* doc, QWidget* parent = nullptr);

    /// Whether Export is enabled now: a plan exists, a mission file name is given, and the checks
    /// pass or the override is ticked.
    [[nodiscard]] bool exportEnabled() const;
    /// The checks of the current plan found an error.
    [[nodiscard]] bool checksFailed() const { return checksFailed_; }

    void setMissionPath(const QString& path);
    void setTrajectoryPath(const QString& path);
    void setOverride(bool on);

    /// Writes the files (what Export does). Refuses (Error::Kind::Invalid) when exportEnabled() is
    /// false. Returns the paths written.
    Expected<QStringList> exportFiles();

    /// The files Export would write that exist already (Export asks before replacing them).
    [[nodiscard]] QStringList existingTargets() const;
    /// How Export asks whether to replace `existing` (true: replace). By default a question box
    /// naming the files, "Keep" the default button; tests put an answer in.
    void setReplaceQuestion(std::function<bool(const QStringList& existing)> ask) { askReplace_ = std::move(ask); }
    /// The files the last successful Export wrote (for the status bar's message).
    [[nodiscard]] const QStringList& writtenFiles() const { return written_; }

private:
    void updateState();
    void browseMission();
    void browseTrajectory();
    void accept() override;

    const MissionDocument* doc_;
    bool checksFailed_ = false;
    QLabel* summary_;
    QListWidget* findings_;
    QCheckBox* override_;
    QLineEdit* missionPath_;
    QCheckBox* writeTrajectory_;
    QLineEdit* trajectoryPath_;
    QDoubleSpinBox* period_;
    QDialogButtonBox* buttons_;
    QPushButton* exportButton_;
    std::function<bool(const QStringList&)> askReplace_;
    QStringList written_;
};

}  // namespace sp
