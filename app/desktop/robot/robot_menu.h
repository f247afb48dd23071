#pragma once

#include "common/error.h"

#include <QObject>
#include <QPointer>
#include <QStringList>

#include <cstdint>

class QAction;
class QLabel;
class QMenu;
class QWidget;

namespace sp {

class MapView;
class MissionDocument;
class RobotConnection;
class UploadDialog;
struct RobotFix;

/// The Robot menu of the main window and what it shows: Connect, Disconnect, Upload Mission and
/// Start Mission over a RobotConnection; a status-bar label with the robot's state (waiting for its
/// heartbeat, its id and type, a lost heartbeat or port, the mission item it drives to); its
/// position on the plan map's "Robot (live)" layer; its STATUSTEXT messages in the status bar
/// (message()) and in the label's tooltip. Each action is enabled only when it can work.
class RobotMenu : public QObject {
    Q_OBJECT

public:
    /// `window` parents the dialogs and the menu; `map` draws the live robot.
    RobotMenu(MissionDocument* doc, MapView* map, QWidget* window);
    ~RobotMenu() override;

    [[nodiscard]] QMenu* menu() const { return menu_; }
    [[nodiscard]] QLabel* statusLabel() const { return status_; }
    [[nodiscard]] RobotConnection* connection() const { return connection_; }
    [[nodiscard]] QAction* connectAction() const { return connect_; }
    [[nodiscard]] QAction* disconnectAction() const { return disconnect_; }
    [[nodiscard]] QAction* uploadAction() const { return upload_; }
    [[nodiscard]] QAction* startAction() const { return start_; }
    /// The open upload dialog, if any.
    [[nodiscard]] UploadDialog* uploadDialog() const;
    /// The robot's recent STATUSTEXT messages, oldest first (at most kLogLines).
    [[nodiscard]] const QStringList& log() const { return log_; }
    static constexpr int kLogLines = 20;

    /// Robot > Connect without the dialog: opens the port; a failure is also sent to message().
    Expected<void> connectTo(const QString& port, std::int32_t baud, std::uint8_t ourSysid = 255);
    /// Robot > Connect: the dialog (modal), then connectTo.
    void openConnectDialog();
    /// Robot > Upload Mission: once the plan of the current edits is in (waitForCurrentPlan),
    /// opens the upload dialog (window-modal, not blocking) and returns it; nullptr if the user
    /// cancelled the wait.
    UploadDialog* openUploadDialog();
    /// Robot > Start Mission.
    void startMission();

signals:
    /// A message for the status bar, shown for `timeoutMs` (0: until the next one).
    void message(const QString& text, int timeoutMs);

private:
    void updateActions();
    void updateStatus();
    void onPosition(const RobotFix& fix);
    void addLog(const QString& line);

    MissionDocument* doc_;
    MapView* map_;
    QWidget* window_;
    RobotConnection* connection_;
    QMenu* menu_;
    QAction* connect_;
    QAction* disconnect_;
    QAction* upload_;
    QAction* start_;
    QLabel* status_;
    QPointer<UploadDialog> uploadDialog_;
    QStringList log_;
    int currentSeq_ = -1;
    int total_ = 0;
    int missionState_ = 0;
    int reached_ = -1;
    bool poseErrorShown_ = false;
};

}  // namespace sp
