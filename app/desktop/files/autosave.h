#pragma once

#include <QDateTime>
#include <QObject>
#include <QString>
#include <QTimer>

#include <vector>

namespace sp {

class MissionDocument;

/// A recovery file left behind by a StripPilot that did not close cleanly.
struct RecoveryCandidate {
    QString recoveryPath;  ///< the autosaved mission (mission file format)
    QString metaPath;      ///< its sidecar: original file, time, process id
    QString originalPath;  ///< the file the document had been opened from or saved to; empty if never saved
    QDateTime savedAt;     ///< when the autosave was written (local time)
};

/// Autosave of the open document to a recovery file, and recovery after a crash (issue 4, "Files").
///
/// Every interval (default one minute) a document with unsaved changes and a plan is written, as
/// a mission file through QSaveFile, to `<dir>/recovery-<pid>.json`, with a sidecar
/// `recovery-<pid>.meta.json` that names the original file and the time. The files go away when the
/// document is saved, made clean, or closed (discard()). A recovery file whose process is no
/// longer running is an orphan: the app offers it at the next start (findOrphans()).
///
/// A document whose current edits cannot be planned (a mission file holds the planned path) is not
/// written; the previous recovery file, if any, stays, and the next tick tries again.
class Autosave : public QObject {
    Q_OBJECT

public:
    /// `dir` is created when first needed; defaultDirectory() if empty.
    explicit Autosave(MissionDocument* doc, QString dir = {}, QObject* parent = nullptr);
    ~Autosave() override;

    /// QStandardPaths::AppLocalDataLocation + "/recovery".
    [[nodiscard]] static QString defaultDirectory();

    void setIntervalMs(int ms) { timer_.setInterval(ms); }
    [[nodiscard]] int intervalMs() const { return timer_.interval(); }
    [[nodiscard]] QString recoveryFilePath() const;
    [[nodiscard]] QString metaFilePath() const;
    /// The last write error, empty after a successful write.
    [[nodiscard]] QString lastError() const { return lastError_; }

    /// Writes the recovery file now if the document has unsaved changes since the last autosave
    /// and a plan. Returns true if it wrote.
    bool saveNow();
    /// Removes this process's recovery file and sidecar.
    void discard();

    /// Recovery files in `dir` (defaultDirectory() if empty) whose process is not running, newest
    /// first. Files without a readable sidecar are reported with an empty originalPath.
    [[nodiscard]] static std::vector<RecoveryCandidate> findOrphans(const QString& dir = {});
    /// Deletes a candidate's files (after it was restored or declined).
    static void remove(const RecoveryCandidate& candidate);

signals:
    /// After every successful write; `path` is the recovery file.
    void autosaved(const QString& path);
    /// A write failed; `message` says why (the status bar shows it).
    void failed(const QString& message);

private:
    void onChanged();

    MissionDocument* doc_;
    QString dir_;
    QTimer timer_;
    QString lastError_;
    bool pending_ = false;  // changed since the last autosave
};

}  // namespace sp
