#pragma once

#include "common/error.h"
#include "geo/coordinates.h"
#include "link/mavlink_messages.h"
#include "link/mission_transfer.h"

#include <QElapsedTimer>
#include <QObject>
#include <QString>
#include <QTimer>

#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

namespace sp {

namespace mavlink {
class MavlinkLink;
class UploadSession;
struct FtpUpload;
}  // namespace mavlink

/// The robot that answered: the ids and the last HEARTBEAT it sent.
struct RobotIdentity {
    std::uint8_t sysid = 0;
    std::uint8_t compid = 0;
    mavlink::MavType type = mavlink::MavType::Generic;
    mavlink::MavAutopilot autopilot = mavlink::MavAutopilot::Generic;
    mavlink::MavState systemStatus = mavlink::MavState::Uninit;
    std::uint8_t baseMode = 0;
};

/// One GLOBAL_POSITION_INT, in SI units.
struct RobotFix {
    Geodetic position;                  ///< WGS-84, degrees; height is the altitude above home, m
    std::optional<double> headingRad;   ///< from true north, clockwise; empty if the robot does not know
    double speedMps = 0.0;              ///< horizontal ground speed
    std::uint32_t timeBootMs = 0;
};

/// The desktop app's link to one robot, without widgets: it owns the MavlinkLink, follows the robot's
/// HEARTBEAT, relays its telemetry (position, mission progress, status texts), runs one mission
/// upload at a time (UploadSession) and sends MAV_CMD_MISSION_START. Nothing blocks: everything is
/// driven by the port's readyRead and by timers, and the results arrive as signals.
class RobotConnection : public QObject {
    Q_OBJECT

public:
    enum class State {
        Disconnected,        ///< no port open
        WaitingForHeartbeat, ///< port open, no robot heard yet
        Connected,           ///< the robot's HEARTBEAT arrives
        HeartbeatLost,       ///< port open, but no HEARTBEAT for longer than heartbeatTimeoutMs()
        PortLost,            ///< the port went away (cable pulled); lostReason() says how
    };

    /// A robot is "lost" after this long without a HEARTBEAT; robots send one every second.
    static constexpr int kHeartbeatTimeoutMs = 3000;
    /// MAV_CMD_MISSION_START is sent again after this long without a COMMAND_ACK, at most
    /// kCommandRetries more times (the MAVLink command protocol, with confirmation counted up).
    static constexpr int kCommandTimeoutMs = 1000;
    static constexpr int kCommandRetries = 2;

    explicit RobotConnection(QObject* parent = nullptr);
    ~RobotConnection() override;

    /// Opens `port` at `baud` and speaks as system `ourSysid` (component 190, a ground station).
    /// Closes any previous connection first. The error names the port, the baud and why.
    Expected<void> connectTo(const QString& port, std::int32_t baud, std::uint8_t ourSysid = 255);
    /// Ends an upload in progress (failed, "cancelled") and closes the port.
    void disconnectFromRobot();

    [[nodiscard]] State state() const { return state_; }
    [[nodiscard]] bool isOpen() const;
    /// A robot has been heard on the open port (Connected or HeartbeatLost).
    [[nodiscard]] bool hasRobot() const { return robot_.has_value() && isOpen(); }
    [[nodiscard]] const std::optional<RobotIdentity>& robot() const { return robot_; }
    [[nodiscard]] QString portName() const { return portName_; }
    [[nodiscard]] std::int32_t baudRate() const { return baud_; }
    /// The system id we speak as.
    [[nodiscard]] std::uint8_t ourSystemId() const { return ourSysid_; }
    [[nodiscard]] QString lostReason() const { return lostReason_; }
    /// Milliseconds since the robot's last HEARTBEAT, or -1 if none arrived.
    [[nodiscard]] qint64 msSinceHeartbeat() const;
    void setHeartbeatTimeoutMs(int ms) { heartbeatTimeoutMs_ = ms; }
    [[nodiscard]] int heartbeatTimeoutMs() const { return heartbeatTimeoutMs_; }

    /// Why an upload or a start cannot be done now, or empty if it can.
    [[nodiscard]] QString cannotCommandReason() const;

    /// Starts uploading `items` (missionToItems) to the robot, with the mission file by FTP if
    /// `ftp` is set. Refused while not connected to a robot or while another upload runs. The
    /// upload ends with uploadFinished(), exactly once.
    Expected<void> startUpload(std::vector<mavlink::MissionItemInt> items, bool compareHome,
                               std::optional<mavlink::FtpUpload> ftp);
    /// Ends the running upload as failed, "The upload was cancelled." (the robot is told).
    void cancelUpload();
    [[nodiscard]] bool isUploading() const { return upload_ != nullptr; }
    /// The longest the running upload can take, s (0 without one).
    [[nodiscard]] double uploadBudgetSeconds() const;

    /// Sends COMMAND_LONG MAV_CMD_MISSION_START (first to last item); the answer arrives as
    /// missionStartAnswered(). Refused while not connected or while a start is waiting.
    Expected<void> startMission();
    [[nodiscard]] bool isStartPending() const { return commandTries_ > 0; }

    /// The last position the robot reported, if any since connecting.
    [[nodiscard]] const std::optional<RobotFix>& lastFix() const { return lastFix_; }

    /// "ground rover" for MAV_TYPE_GROUND_ROVER, "MAV_TYPE 42" for others.
    [[nodiscard]] static QString typeName(mavlink::MavType type);
    /// "MAV_STATE_STANDBY" as a word ("standby").
    [[nodiscard]] static QString stateName(mavlink::MavState state);

signals:
    void stateChanged(sp::RobotConnection::State state);
    /// Every HEARTBEAT of the robot.
    void heartbeat(const sp::RobotIdentity& robot);
    void positionReceived(const sp::RobotFix& fix);
    /// MISSION_CURRENT: the item the robot is heading for, of `total` (0 if it does not say),
    /// and its MISSION_STATE (common.xml: 1 no mission, 2 not started, 3 active, 4 paused, 5 complete).
    void missionCurrent(int seq, int total, int missionState);
    void itemReached(int seq);
    /// STATUSTEXT from the robot.
    void statusText(sp::mavlink::MavSeverity severity, const QString& text);
    void uploadStarted(int items);
    void uploadProgress(const sp::mavlink::TransferProgress& progress);
    void uploadFileProgress(int bytesDone, int bytesTotal);
    void uploadFinished(const sp::mavlink::TransferResult& result);
    /// The COMMAND_ACK of MAV_CMD_MISSION_START, or no answer. `text` is one sentence either way.
    void missionStartAnswered(bool accepted, const QString& text);

private:
    void onMessage(const mavlink::Message& m, std::uint8_t sysid, std::uint8_t compid);
    void onPortLost(const QString& reason);
    void onTick();
    void onUploadFinished(const mavlink::TransferResult& result);
    void sendHeartbeat();
    void sendStartCommand();
    void endStart(bool accepted, const QString& text);
    void setState(State s);

    std::unique_ptr<mavlink::MavlinkLink> link_;
    std::unique_ptr<mavlink::UploadSession> upload_;
    State state_ = State::Disconnected;
    QString portName_;
    std::int32_t baud_ = 0;
    std::uint8_t ourSysid_ = 255;
    QString lostReason_;
    std::optional<RobotIdentity> robot_;
    std::optional<RobotFix> lastFix_;
    QElapsedTimer lastHeartbeat_;
    int heartbeatTimeoutMs_ = kHeartbeatTimeoutMs;
    QTimer tick_;            // heartbeat watch, our own HEARTBEAT, the command retry
    QElapsedTimer ourHeartbeat_;
    QElapsedTimer commandSent_;
    int commandTries_ = 0;   // MISSION_START sends without an answer yet; 0 when none is waiting
};

}  // namespace sp
