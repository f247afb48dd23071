#pragma once

#include "common/error.h"
#include "link/mavlink_messages.h"

#include <QDialog>
#include <QPointer>
#include <QTimer>

#include <optional>
#include <vector>

class QCheckBox;
class QDoubleSpinBox;
class QLabel;
class QProgressBar;
class QPushButton;
class QSpinBox;

namespace sp {

class MissionDocument;
class RobotConnection;
namespace mavlink {
struct TransferProgress;
struct TransferResult;
}  // namespace mavlink

/// Robot > Upload Mission: the current plan as MAVLink mission items (missionToItems, the same as
/// `strippilot-cli upload`), optionally with the mission file by MAVLink FTP, sent to the connected
/// robot with a progress bar and Cancel; the result is shown as "Verified: N items" or
/// "Failed: reason".
///
/// It refuses, saying why, when there is no plan, when the items cannot be made (the item-limit
/// error names the tolerance that fits), when the robot is not connected, and when the path checks
/// report an error, unless the user ticks the same explicit override as File > Export. Closing the
/// dialog during an upload cancels it.
class UploadDialog : public QDialog {
    Q_OBJECT

public:
    UploadDialog(const MissionDocument* doc, RobotConnection* robot, QWidget* parent = nullptr);
    ~UploadDialog() override;

    /// Upload is possible now: items made, robot connected, checks pass or overridden, none running.
    [[nodiscard]] bool uploadEnabled() const;
    /// Why Upload is refused now, one sentence; empty if it is not.
    [[nodiscard]] QString refusal() const;
    [[nodiscard]] bool checksFailed() const { return checksFailed_; }
    /// Items the current options make, 0 if they cannot be made.
    [[nodiscard]] int itemCount() const;
    [[nodiscard]] bool isUploading() const { return uploading_; }
    /// "Verified: 25 items" or "Failed: reason", empty before the first result.
    [[nodiscard]] QString resultText() const;
    [[nodiscard]] const std::optional<bool>& lastVerified() const { return lastVerified_; }

    void setTolerance(double metres);
    void setItemLimit(int items);
    void setFtp(bool on);
    void setOverride(bool on);

    /// What the Upload button does. Fails, with the refusal, when uploadEnabled() is false.
    Expected<void> upload();
    /// What the Cancel button does during an upload.
    void cancelUpload();

signals:
    /// The upload ended; `text` is resultText().
    void uploadEnded(bool verified, const QString& text);

private:
    void makeItems();
    void updateState();
    void onProgress(const mavlink::TransferProgress& p);
    void onFileProgress(int done, int total);
    void onFinished(const mavlink::TransferResult& r);
    void reject() override;

    const MissionDocument* doc_;
    QPointer<RobotConnection> robot_;  // the main window may delete it first
    bool checksFailed_ = false;
    bool uploading_ = false;
    bool stale_ = true;  // the options changed since the items were made
    std::vector<mavlink::MissionItemInt> items_;
    QString itemsError_;
    std::optional<bool> lastVerified_;
    QString resultText_;
    QTimer remake_;

    QLabel* checks_;
    QCheckBox* override_;
    QDoubleSpinBox* tolerance_;
    QSpinBox* itemLimit_;
    QCheckBox* ftp_;
    QCheckBox* ignoreHome_;
    QLabel* itemsLabel_;
    QLabel* robotLabel_;
    QLabel* phase_;
    QProgressBar* itemsBar_;
    QProgressBar* bytesBar_;
    QLabel* result_;
    QPushButton* uploadButton_;
    QPushButton* cancelButton_;
    QPushButton* closeButton_;
};

}  // namespace sp
