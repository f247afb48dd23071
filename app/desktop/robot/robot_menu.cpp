#include "robot_menu.h"

#include "plan_wait.h"

#include "connect_dialog.h"
#include "live_pose.h"
#include "map_view.h"
#include "mission_document.h"
#include "robot_connection.h"
#include "upload_dialog.h"

#include <QAction>
#include <QApplication>
#include <QLabel>
#include <QMenu>
#include <QMessageBox>
#include <QStyle>
#include <QTime>

namespace sp {

namespace {

QIcon themeIcon(const char* name, QStyle::StandardPixmap fallback)
{
    return QIcon::fromTheme(QString::fromLatin1(name), QApplication::style()->standardIcon(fallback));
}

/// MISSION_STATE (common.xml) as a word.
QString missionStateName(int s)
{
    switch (s) {
    case 1: return RobotMenu::tr("no mission");
    case 2: return RobotMenu::tr("not started");
    case 3: return RobotMenu::tr("active");
    case 4: return RobotMenu::tr("paused");
    case 5: return RobotMenu::tr("complete");
    default: return {};
    }
}

QString severityName(mavlink::MavSeverity s)
{
    switch (s) {
    case mavlink::MavSeverity::Emergency: return RobotMenu::tr("emergency");
    case mavlink::MavSeverity::Alert: return RobotMenu::tr("alert");
    case mavlink::MavSeverity::Critical: return RobotMenu::tr("critical");
    case mavlink::MavSeverity::Error: return RobotMenu::tr("error");
    case mavlink::MavSeverity::Warning: return RobotMenu::tr("warning");
    case mavlink::MavSeverity::Notice: return RobotMenu::tr("notice");
    case mavlink::MavSeverity::Info: return RobotMenu::tr("info");
    case mavlink::MavSeverity::Debug: return RobotMenu::tr("debug");
    }
    return {};
}

}  // namespace

RobotMenu::RobotMenu(MissionDocument* doc, MapView* map, QWidget* window)
    : QObject(window), doc_(doc), map_(map), window_(window), connection_(new RobotConnection(this)),
      menu_(new QMenu(tr("&Robot"), window)), status_(new QLabel(window))
{
    connect_ = menu_->addAction(themeIcon("network-connect", QStyle::SP_DriveNetIcon), tr("&Connect..."), this,
                                &RobotMenu::openConnectDialog);
    connect_->setStatusTip(tr("Open the robot's serial port (MAVLink 2) and wait for its heartbeat"));
    disconnect_ = menu_->addAction(themeIcon("network-disconnect", QStyle::SP_DialogCloseButton), tr("&Disconnect"), this,
                                   [this] {
                                       connection_->disconnectFromRobot();
                                       emit message(tr("Disconnected from the robot."), 5000);
                                   });
    disconnect_->setStatusTip(tr("Close the serial port; an upload still running is cancelled"));
    menu_->addSeparator();
    upload_ = menu_->addAction(themeIcon("document-send", QStyle::SP_ArrowUp), tr("&Upload Mission..."), this,
                               [this] { openUploadDialog(); });
    upload_->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_U));
    upload_->setStatusTip(tr("Send the planned path to the robot as mission items, read them back and compare them"));
    start_ = menu_->addAction(themeIcon("media-playback-start", QStyle::SP_MediaPlay), tr("&Start Mission"), this,
                              &RobotMenu::startMission);
    start_->setStatusTip(tr("Tell the robot to drive its mission (MAV_CMD_MISSION_START)"));

    // A disabled action's tooltip says why it is disabled (not connected, waiting, uploading).
    menu_->setToolTipsVisible(true);
    status_->setObjectName(QStringLiteral("robotStatus"));
    status_->setTextFormat(Qt::RichText);

    connect(connection_, &RobotConnection::stateChanged, this, [this](RobotConnection::State s) {
        if (s == RobotConnection::State::HeartbeatLost || s == RobotConnection::State::PortLost
            || s == RobotConnection::State::Disconnected)
            map_->setLiveRobotStale(true);
        if (s == RobotConnection::State::PortLost)
            emit message(tr("Robot connection lost: %1").arg(connection_->lostReason()), 0);
        else if (s == RobotConnection::State::HeartbeatLost)
            emit message(tr("The robot's heartbeat stopped: nothing heard for more than %1 s.")
                             .arg(connection_->heartbeatTimeoutMs() / 1000.0, 0, 'f', 1),
                         0);
        updateActions();
        updateStatus();
    });
    connect(connection_, &RobotConnection::heartbeat, this, [this] {
        updateStatus();
        updateActions();
    });
    connect(connection_, &RobotConnection::positionReceived, this, &RobotMenu::onPosition);
    connect(connection_, &RobotConnection::missionCurrent, this, [this](int seq, int total, int state) {
        currentSeq_ = seq;
        total_ = total;
        missionState_ = state;
        updateStatus();
    });
    connect(connection_, &RobotConnection::itemReached, this, [this](int seq) {
        reached_ = seq;
        updateStatus();
    });
    connect(connection_, &RobotConnection::statusText, this, [this](mavlink::MavSeverity sev, const QString& text) {
        addLog(tr("%1 %2: %3").arg(QTime::currentTime().toString(QStringLiteral("HH:mm:ss")), severityName(sev), text));
        emit message(tr("Robot (%1): %2").arg(severityName(sev), text), 10000);
    });
    connect(connection_, &RobotConnection::uploadStarted, this, [this] { updateActions(); });
    connect(connection_, &RobotConnection::uploadFinished, this, [this](const mavlink::TransferResult& r) {
        emit message(r.verified ? tr("Upload verified: %n item(s).", nullptr, r.items) : tr("Upload failed: %1").arg(r.reason),
                     r.verified ? 10000 : 0);
        updateActions();
    });
    connect(connection_, &RobotConnection::missionStartAnswered, this, [this](bool accepted, const QString& text) {
        addLog(tr("%1 %2").arg(QTime::currentTime().toString(QStringLiteral("HH:mm:ss")), text));
        emit message(text, accepted ? 10000 : 0);
        updateActions();
    });
    updateActions();
    updateStatus();
}

RobotMenu::~RobotMenu() = default;

UploadDialog* RobotMenu::uploadDialog() const
{
    return uploadDialog_;
}

Expected<void> RobotMenu::connectTo(const QString& port, std::int32_t baud, std::uint8_t ourSysid)
{
    map_->clearLiveRobot();
    currentSeq_ = -1;
    total_ = 0;
    missionState_ = 0;
    reached_ = -1;
    poseErrorShown_ = false;
    auto ok = connection_->connectTo(port, baud, ourSysid);
    if (!ok)
        emit message(ok.error().toString(), 0);
    else
        emit message(tr("Opened %1 at %2 baud; waiting for the robot's heartbeat.").arg(connection_->portName()).arg(baud), 6000);
    updateActions();
    updateStatus();
    return ok;
}

void RobotMenu::openConnectDialog()
{
    ConnectDialog dialog(window_);
    if (dialog.exec() != QDialog::Accepted)
        return;
    if (auto ok = connectTo(dialog.port(), dialog.baud(), dialog.systemId()); !ok)
        QMessageBox::warning(window_, tr("Connect to robot"), ok.error().toString());
}

UploadDialog* RobotMenu::openUploadDialog()
{
    if (uploadDialog_) {
        uploadDialog_->raise();
        uploadDialog_->activateWindow();
        return uploadDialog_;
    }
    // The dialog checks and sends the plan of what the map shows, not one of an earlier edit.
    if (!waitForCurrentPlan(*doc_, window_, tr("uploading")))
        return nullptr;
    auto* dialog = new UploadDialog(doc_, connection_, window_);
    dialog->setAttribute(Qt::WA_DeleteOnClose);
    dialog->setWindowModality(Qt::WindowModal);
    connect(dialog, &UploadDialog::uploadEnded, this, [this] { updateActions(); });
    uploadDialog_ = dialog;
    dialog->show();
    return dialog;
}

void RobotMenu::startMission()
{
    if (auto ok = connection_->startMission(); !ok) {
        emit message(ok.error().message, 0);
        return;
    }
    emit message(tr("Sent MAV_CMD_MISSION_START to the robot; waiting for its COMMAND_ACK."), 0);
    updateActions();
}

void RobotMenu::onPosition(const RobotFix& fix)
{
    auto pose = livePose(*doc_, fix);
    if (!pose) {
        // Once per connection: at 10 Hz the same reason would flood the status bar.
        if (!poseErrorShown_)
            emit message(tr("The robot's position cannot be drawn on the map: %1").arg(pose.error().toString()), 0);
        poseErrorShown_ = true;
        return;
    }
    map_->setLiveRobotFix(pose->local, pose->psi);
}

void RobotMenu::addLog(const QString& line)
{
    log_.push_back(line);
    while (log_.size() > kLogLines)
        log_.pop_front();
    updateStatus();
}

void RobotMenu::updateActions()
{
    const bool open = connection_->isOpen();
    const bool can = connection_->cannotCommandReason().isEmpty();
    disconnect_->setEnabled(open || connection_->state() == RobotConnection::State::PortLost);
    upload_->setEnabled(can);
    start_->setEnabled(can && !connection_->isStartPending());
    const QString why = connection_->cannotCommandReason();
    upload_->setToolTip(can ? tr("Upload the planned path to the robot (Ctrl+U)") : why);
    start_->setToolTip(can ? tr("Start the robot's mission") : why);
}

void RobotMenu::updateStatus()
{
    // Short, since it shares the status bar with the messages; the details are in the tooltip.
    const QString port = connection_->portName().toHtmlEscaped();
    QString text;
    QString tip;
    switch (connection_->state()) {
    case RobotConnection::State::Disconnected:
        text = tr("Robot: not connected");
        tip = tr("No robot link: Robot > Connect opens one (MAVLink 2 over a serial port).");
        break;
    case RobotConnection::State::WaitingForHeartbeat:
        text = tr("Robot: waiting for heartbeat on %1…").arg(port);
        tip = tr("%1 is open at %2 baud; no robot has sent a HEARTBEAT yet.").arg(connection_->portName()).arg(connection_->baudRate());
        break;
    case RobotConnection::State::Connected:
    case RobotConnection::State::HeartbeatLost: {
        const RobotIdentity& r = *connection_->robot();
        if (connection_->state() == RobotConnection::State::HeartbeatLost)
            text = tr("<b style='color:#c00000'>Robot %1: heartbeat lost (none for over %2 s)</b>")
                       .arg(r.sysid)
                       .arg(connection_->heartbeatTimeoutMs() / 1000.0, 0, 'f', 1);
        else
            text = tr("Robot %1: %2, %3").arg(r.sysid).arg(RobotConnection::typeName(r.type), RobotConnection::stateName(r.systemStatus));
        if (currentSeq_ >= 0) {
            const QString state = missionStateName(missionState_);
            text += total_ > 0 ? tr(" · item %1/%2").arg(currentSeq_).arg(total_) : tr(" · item %1").arg(currentSeq_);
            if (!state.isEmpty())
                text += tr(", %1").arg(state);
        }
        if (reached_ >= 0)
            text += tr(" · reached %1").arg(reached_);
        tip = tr("System %1, component %2 (%3) on %4 at %5 baud; we are system %6.")
                  .arg(r.sysid)
                  .arg(r.compid)
                  .arg(RobotConnection::typeName(r.type), connection_->portName())
                  .arg(connection_->baudRate())
                  .arg(connection_->ourSystemId());
        if (currentSeq_ >= 0)
            tip += QLatin1Char('\n') + tr("The robot heads for mission item %1 (MISSION_CURRENT); the last it reached is %2.")
                                           .arg(currentSeq_)
                                           .arg(reached_ >= 0 ? QString::number(reached_) : tr("none"));
        break;
    }
    case RobotConnection::State::PortLost:
        text = tr("<b style='color:#c00000'>Robot: port lost</b>");
        tip = connection_->lostReason();
        break;
    }
    status_->setText(text);
    if (!log_.isEmpty())
        tip += QStringLiteral("\n\n") + tr("Messages from the robot:") + QStringLiteral("\n") + log_.join(QLatin1Char('\n'));
    status_->setToolTip(tip);
}

}  // namespace sp
