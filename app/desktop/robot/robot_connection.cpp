#include "robot_connection.h"

#include "serial/mavlink_link.h"
#include "serial/upload_session.h"

#include <cmath>
#include <limits>
#include <numbers>

namespace sp {

namespace {

using namespace sp::mavlink;

/// The tick that watches the heartbeat, sends ours and retries a command: fine enough that a
/// lost robot shows within a quarter second of the timeout.
constexpr int kTickMs = 250;
/// A ground station sends its own HEARTBEAT at 1 Hz (MAVLink heartbeat microservice), so that the
/// robot knows a GCS is there (ArduPilot's GCS failsafe watches for it).
constexpr int kOurHeartbeatMs = 1000;

}  // namespace

RobotConnection::RobotConnection(QObject* parent) : QObject(parent)
{
    tick_.setInterval(kTickMs);
    connect(&tick_, &QTimer::timeout, this, &RobotConnection::onTick);
}

RobotConnection::~RobotConnection()
{
    // The session refers to the link: end it first, without signals to a half-destroyed owner.
    blockSignals(true);
    disconnectFromRobot();
}

bool RobotConnection::isOpen() const
{
    return link_ && link_->isOpen();
}

qint64 RobotConnection::msSinceHeartbeat() const
{
    return lastHeartbeat_.isValid() ? lastHeartbeat_.elapsed() : -1;
}

Expected<void> RobotConnection::connectTo(const QString& port, std::int32_t baud, std::uint8_t ourSysid)
{
    disconnectFromRobot();
    if (port.trimmed().isEmpty())
        return fail(Error::Kind::Invalid, tr("Choose a serial port, or type the path of one (e.g. /dev/ttyUSB0)."));
    if (baud <= 0)
        return fail(Error::Kind::Invalid, tr("The baud rate must be a positive number of bits per second, not %1.").arg(baud));
    auto link = std::make_unique<MavlinkLink>();
    link->setSystemId(ourSysid);
    if (auto opened = link->open(port.trimmed(), baud); !opened)
        return opened;
    link_ = std::move(link);
    connect(link_.get(), &MavlinkLink::messageReceived, this, &RobotConnection::onMessage);
    connect(link_.get(), &MavlinkLink::portLost, this, &RobotConnection::onPortLost);
    portName_ = link_->portName();
    baud_ = baud;
    ourSysid_ = ourSysid;
    lostReason_.clear();
    robot_.reset();
    lastFix_.reset();
    lastHeartbeat_.invalidate();
    ourHeartbeat_.start();
    sendHeartbeat();
    tick_.start();
    setState(State::WaitingForHeartbeat);
    return {};
}

void RobotConnection::disconnectFromRobot()
{
    if (upload_)
        upload_->cancel();  // finishes it (uploadFinished), which lets the session go
    if (commandTries_ > 0)
        endStart(false, tr("No answer to MAV_CMD_MISSION_START: the connection was closed."));
    tick_.stop();
    if (link_) {
        link_->disconnect(this);
        link_->close();
        // Not deleted here: this may run inside one of the link's own signals.
        link_.release()->deleteLater();
    }
    robot_.reset();
    lastHeartbeat_.invalidate();
    setState(State::Disconnected);
}

QString RobotConnection::cannotCommandReason() const
{
    switch (state_) {
    case State::Disconnected:
        return tr("Not connected to a robot: use Robot > Connect first.");
    case State::PortLost:
        return tr("The connection to the robot was lost: %1 Connect again.").arg(lostReason_);
    case State::WaitingForHeartbeat:
        return tr("No robot has answered on %1 yet: waiting for its heartbeat.").arg(portName_);
    case State::Connected:
    case State::HeartbeatLost:
        break;
    }
    if (upload_)
        return tr("An upload to the robot is running.");
    return {};
}

Expected<void> RobotConnection::startUpload(std::vector<MissionItemInt> items, bool compareHome, std::optional<FtpUpload> ftp)
{
    if (const QString why = cannotCommandReason(); !why.isEmpty())
        return fail(Error::Kind::Invalid, why);
    if (items.empty())
        return fail(Error::Kind::Invalid, tr("The mission has no items to upload."));
    TransferConfig config;
    config.targetSystem = robot_->sysid;
    config.targetComponent = robot_->compid;
    config.compareHomePosition = compareHome;
    const int n = static_cast<int>(items.size());
    upload_ = std::make_unique<UploadSession>(*link_, std::move(items), config, std::move(ftp));
    connect(upload_.get(), &UploadSession::progress, this, &RobotConnection::uploadProgress);
    connect(upload_.get(), &UploadSession::fileProgress, this, &RobotConnection::uploadFileProgress);
    connect(upload_.get(), &UploadSession::finished, this, &RobotConnection::onUploadFinished);
    emit uploadStarted(n);
    upload_->start();
    return {};
}

void RobotConnection::cancelUpload()
{
    if (upload_)
        upload_->cancel();
}

double RobotConnection::uploadBudgetSeconds() const
{
    return upload_ ? upload_->budgetSeconds() : 0.0;
}

void RobotConnection::onUploadFinished(const TransferResult& result)
{
    // finished() is emitted from inside the session: let it return before it goes.
    const TransferResult r = result;
    if (upload_)
        upload_.release()->deleteLater();
    emit uploadFinished(r);
}

Expected<void> RobotConnection::startMission()
{
    if (const QString why = cannotCommandReason(); !why.isEmpty())
        return fail(Error::Kind::Invalid, why);
    if (commandTries_ > 0)
        return fail(Error::Kind::Invalid, tr("MAV_CMD_MISSION_START was sent and its answer is awaited."));
    sendStartCommand();
    return {};
}

void RobotConnection::sendStartCommand()
{
    CommandLong c;
    c.command = MavCmd::MissionStart;
    c.targetSystem = robot_->sysid;
    c.targetComponent = robot_->compid;
    // param1 first item, param2 last item: 0 and 0 run the whole mission (common.xml).
    c.confirmation = static_cast<std::uint8_t>(commandTries_);  // 0 first, then counted up per resend
    ++commandTries_;
    commandSent_.start();
    link_->send(c);
}

void RobotConnection::endStart(bool accepted, const QString& text)
{
    commandTries_ = 0;
    emit missionStartAnswered(accepted, text);
}

void RobotConnection::sendHeartbeat()
{
    Heartbeat h;
    h.type = MavType::Gcs;
    h.autopilot = MavAutopilot::Invalid;
    h.systemStatus = MavState::Active;
    link_->send(h);
}

void RobotConnection::onTick()
{
    if (!isOpen())
        return;
    if (ourHeartbeat_.elapsed() >= kOurHeartbeatMs) {
        ourHeartbeat_.start();
        sendHeartbeat();
    }
    if (state_ == State::Connected && lastHeartbeat_.isValid() && lastHeartbeat_.elapsed() > heartbeatTimeoutMs_)
        setState(State::HeartbeatLost);
    if (commandTries_ > 0 && commandSent_.elapsed() >= kCommandTimeoutMs) {
        if (commandTries_ > kCommandRetries)
            endStart(false, tr("The robot did not answer MAV_CMD_MISSION_START: no COMMAND_ACK to %n tries, %1 ms apart.",
                               nullptr, commandTries_)
                                .arg(kCommandTimeoutMs));
        else if (robot_)
            sendStartCommand();
    }
}

void RobotConnection::onMessage(const Message& m, std::uint8_t sysid, std::uint8_t compid)
{
    if (const auto* h = std::get_if<Heartbeat>(&m)) {
        // Other ground stations on the same radio link also send heartbeats: they are not the robot.
        if (h->type == MavType::Gcs)
            return;
        if (robot_ && robot_->sysid != sysid)
            return;  // the first vehicle heard is the one we talk to
        RobotIdentity id;
        id.sysid = sysid;
        id.compid = compid;
        id.type = h->type;
        id.autopilot = h->autopilot;
        id.systemStatus = h->systemStatus;
        id.baseMode = h->baseMode;
        robot_ = id;
        lastHeartbeat_.start();
        setState(State::Connected);
        emit heartbeat(id);
        return;
    }
    if (!robot_ || sysid != robot_->sysid)
        return;
    if (const auto* g = std::get_if<GlobalPositionInt>(&m)) {
        RobotFix fix;
        fix.position = Geodetic{g->lat / 1e7, g->lon / 1e7, g->relativeAlt / 1000.0};
        fix.speedMps = std::hypot(g->vx, g->vy) / 100.0;
        fix.timeBootMs = g->timeBootMs;
        if (g->hdg != std::numeric_limits<std::uint16_t>::max())
            fix.headingRad = g->hdg / 100.0 * std::numbers::pi / 180.0;
        else if (fix.speedMps > 0.01)
            fix.headingRad = std::atan2(static_cast<double>(g->vy), static_cast<double>(g->vx));  // course over ground
        lastFix_ = fix;
        emit positionReceived(fix);
    } else if (const auto* mc = std::get_if<MissionCurrent>(&m)) {
        emit missionCurrent(mc->seq, mc->total == std::numeric_limits<std::uint16_t>::max() ? 0 : mc->total, mc->missionState);
    } else if (const auto* r = std::get_if<MissionItemReached>(&m)) {
        emit itemReached(r->seq);
    } else if (const auto* st = std::get_if<StatusText>(&m)) {
        emit statusText(st->severity, st->textString());
    } else if (const auto* ack = std::get_if<CommandAck>(&m)) {
        if (ack->command != MavCmd::MissionStart || commandTries_ == 0)
            return;
        if (ack->result == MavResult::InProgress)
            return;  // a final ACK follows
        const bool ok = ack->result == MavResult::Accepted;
        endStart(ok, ok ? tr("The robot accepted MAV_CMD_MISSION_START (%1) and is driving the mission.").arg(toString(ack->result))
                        : tr("The robot refused MAV_CMD_MISSION_START with %1.").arg(toString(ack->result)));
    }
}

void RobotConnection::onPortLost(const QString& reason)
{
    lostReason_ = reason;
    tick_.stop();
    // The session has its own portLost connection and ends failed with this reason.
    if (commandTries_ > 0)
        endStart(false, tr("No answer to MAV_CMD_MISSION_START: %1").arg(reason));
    setState(State::PortLost);
}

void RobotConnection::setState(State s)
{
    if (s == state_)
        return;
    state_ = s;
    emit stateChanged(s);
}

QString RobotConnection::typeName(MavType type)
{
    switch (type) {
    case MavType::GroundRover: return tr("ground rover");
    case MavType::Gcs: return tr("ground station");
    case MavType::Generic: return tr("generic vehicle");
    }
    return tr("MAV_TYPE %1").arg(static_cast<int>(type));
}

QString RobotConnection::stateName(MavState state)
{
    switch (state) {
    case MavState::Uninit: return tr("booting");
    case MavState::Boot: return tr("booting");
    case MavState::Calibrating: return tr("calibrating");
    case MavState::Standby: return tr("standby");
    case MavState::Active: return tr("active");
    case MavState::Critical: return tr("critical");
    case MavState::Emergency: return tr("emergency");
    case MavState::Poweroff: return tr("powering off");
    case MavState::FlightTermination: return tr("terminated");
    }
    return tr("MAV_STATE %1").arg(static_cast<int>(state));
}

}  // namespace sp
