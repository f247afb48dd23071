#include "link/mission_transfer.h"

#include <bit>
#include <cmath>

#include <QCoreApplication>

namespace sp::mavlink {

namespace {

bool sameFloat(float a, float b)
{
    return std::bit_cast<std::uint32_t>(a) == std::bit_cast<std::uint32_t>(b) || std::abs(a - b) <= 1e-6F;
}

// The first field that differs, for the failure message.
QString firstDifference(const MissionItemInt& sent, const MissionItemInt& got)
{
    const auto num = [](auto v) { return QString::number(static_cast<double>(v), 'g', 9); };
    const auto diff = [&](const char* name, auto a, auto b) {
        return QCoreApplication::translate("sp::RobotLink", "%1 %2 was sent, %3 came back")
            .arg(QLatin1String(name), num(a), num(b));
    };
    if (sent.command != got.command)
        return diff("command", static_cast<int>(sent.command), static_cast<int>(got.command));
    if (sent.frame != got.frame)
        return diff("frame", static_cast<int>(sent.frame), static_cast<int>(got.frame));
    if (sent.x != got.x)
        return diff("x (latitude degE7)", sent.x, got.x);
    if (sent.y != got.y)
        return diff("y (longitude degE7)", sent.y, got.y);
    if (!sameFloat(sent.z, got.z))
        return diff("z", sent.z, got.z);
    if (!sameFloat(sent.param1, got.param1))
        return diff("param1", sent.param1, got.param1);
    if (!sameFloat(sent.param2, got.param2))
        return diff("param2", sent.param2, got.param2);
    if (!sameFloat(sent.param3, got.param3))
        return diff("param3", sent.param3, got.param3);
    if (!sameFloat(sent.param4, got.param4))
        return diff("param4", sent.param4, got.param4);
    if (sent.current != got.current)
        return diff("current", sent.current, got.current);
    if (sent.autocontinue != got.autocontinue)
        return diff("autocontinue", sent.autocontinue, got.autocontinue);
    if (sent.missionType != got.missionType)
        return diff("mission_type", static_cast<int>(sent.missionType), static_cast<int>(got.missionType));
    return diff("seq", sent.seq, got.seq);
}

}  // namespace

bool sameMissionItem(const MissionItemInt& a, const MissionItemInt& b)
{
    return a.seq == b.seq && a.command == b.command && a.frame == b.frame && a.x == b.x && a.y == b.y
        && a.current == b.current && a.autocontinue == b.autocontinue && a.missionType == b.missionType
        && sameFloat(a.param1, b.param1) && sameFloat(a.param2, b.param2) && sameFloat(a.param3, b.param3)
        && sameFloat(a.param4, b.param4) && sameFloat(a.z, b.z);
}

MissionUploader::MissionUploader(std::vector<MissionItemInt> items, TransferConfig config, SendFn send, NowFn now)
    : items_(std::move(items)), config_(config), send_(std::move(send)), now_(std::move(now))
{
    for (std::size_t i = 0; i < items_.size(); ++i) {
        items_[i].seq = static_cast<std::uint16_t>(i);
        items_[i].targetSystem = config_.targetSystem;
        items_[i].targetComponent = config_.targetComponent;
    }
    lastSentMs_.assign(items_.size(), -1);
}

double MissionUploader::budgetSeconds(int items, const TransferConfig& c)
{
    // One attempt. Upload: COUNT, n-1 items waiting for the next request, the last waiting for the
    // ACK. Read-back: REQUEST_LIST, n item requests. At most two checks (REQUEST_LIST): one after
    // the upload (a lost ACK leads on to the read-back), one in the read-back; any other check
    // ends the attempt. Each step at most (maxRetries + 1) timeouts. A restart is a new attempt.
    const double tries = c.maxRetries + 1.0;
    const double n = std::max(items, 1);
    const double attemptMs = tries
        * (c.ackTimeoutMs + (n - 1) * c.itemRetryMs + c.ackTimeoutMs + c.ackTimeoutMs + n * c.itemRetryMs
           + 2.0 * c.ackTimeoutMs);
    return (std::max(c.maxRestarts, 0) + 1.0) * attemptMs / 1000.0;
}

TransferProgress MissionUploader::progress() const
{
    TransferProgress p;
    p.total = static_cast<int>(items_.size());
    p.restarts = restarts_;
    // A check belongs to the phase of the step it is about.
    const Step step = step_ == Step::Check ? stalled_ : step_;
    switch (step) {
    case Step::Idle: p.phase = TransferPhase::NotStarted; break;
    case Step::WaitFirstRequest:
    case Step::WaitNextRequest:
    case Step::WaitAck:
        p.phase = TransferPhase::Uploading;
        p.done = std::max(0, highest_);
        if (step == Step::WaitAck)
            p.done = p.total;
        break;
    case Step::WaitCount:
    case Step::WaitItem:
        p.phase = TransferPhase::ReadingBack;
        p.done = std::max(0, highest_);
        break;
    case Step::Done:
        p.phase = TransferPhase::Finished;
        p.done = result_ && result_->verified ? p.total : std::max(0, highest_);
        break;
    case Step::Check: break;  // replaced by stalled_ above
    }
    return p;
}

void MissionUploader::arm(std::int64_t timeoutMs)
{
    deadlineMs_ = now_() + timeoutMs;
}

void MissionUploader::finish(bool verified, QString reason, std::optional<MavMissionResult> rejection)
{
    if (result_)
        return;
    TransferResult r;
    r.verified = verified;
    r.reason = std::move(reason);
    r.items = static_cast<int>(items_.size());
    r.retries = retries_;
    r.crcErrors = crcErrors_;
    r.restarts = restarts_;
    r.seconds = static_cast<double>(now_() - startMs_) / 1000.0;
    r.rejection = rejection;
    result_ = r;
    step_ = Step::Done;
}

void MissionUploader::sendCount()
{
    MissionCount c;
    c.count = static_cast<std::uint16_t>(items_.size());
    c.targetSystem = config_.targetSystem;
    c.targetComponent = config_.targetComponent;
    c.missionType = MavMissionType::Mission;
    send_(c);
}

void MissionUploader::sendItem(int seq)
{
    lastSentMs_[static_cast<std::size_t>(seq)] = now_();
    send_(items_[static_cast<std::size_t>(seq)]);
}

void MissionUploader::sendRequestList()
{
    MissionRequestList r;
    r.targetSystem = config_.targetSystem;
    r.targetComponent = config_.targetComponent;
    send_(r);
}

void MissionUploader::requestItem(int seq)
{
    MissionRequestInt r;
    r.seq = static_cast<std::uint16_t>(seq);
    r.targetSystem = config_.targetSystem;
    r.targetComponent = config_.targetComponent;
    send_(r);
}

void MissionUploader::start()
{
    if (step_ != Step::Idle)
        return;
    startMs_ = now_();
    if (items_.empty()) {
        finish(false, QCoreApplication::translate("sp::RobotLink", "There are no mission items to upload."));
        return;
    }
    step_ = Step::WaitFirstRequest;
    tries_ = 0;
    arm(config_.ackTimeoutMs);
    sendCount();
}

void MissionUploader::cancel()
{
    if (finished() || step_ == Step::Idle)
        return;
    MissionAck a;
    a.targetSystem = config_.targetSystem;
    a.targetComponent = config_.targetComponent;
    a.type = MavMissionResult::OperationCancelled;
    send_(a);
    finish(false, QCoreApplication::translate("sp::RobotLink", "The upload was cancelled."));
}

void MissionUploader::abort(const QString& reason)
{
    if (step_ == Step::Idle)
        startMs_ = now_();
    finish(false, reason);
}

void MissionUploader::handle(const Message& message, std::uint8_t sysid, std::uint8_t /*compid*/)
{
    if (finished() || step_ == Step::Idle || sysid != config_.targetSystem)
        return;
    if (const auto* r = std::get_if<MissionRequestInt>(&message)) {
        if (r->missionType == MavMissionType::Mission)
            onRequest(r->seq);
    } else if (const auto* a = std::get_if<MissionAck>(&message)) {
        if (a->missionType == MavMissionType::Mission)
            onAck(*a);
    } else if (const auto* c = std::get_if<MissionCount>(&message)) {
        if (c->missionType == MavMissionType::Mission)
            onCount(*c);
    } else if (const auto* it = std::get_if<MissionItemInt>(&message)) {
        if (it->missionType == MavMissionType::Mission)
            onItem(*it);
    }
}

void MissionUploader::onRequest(int seq)
{
    if (step_ != Step::WaitFirstRequest && step_ != Step::WaitNextRequest && step_ != Step::WaitAck)
        return;
    const int n = static_cast<int>(items_.size());
    // The robot asks for item k + 1 only after receiving item k, which we send only when asked for
    // it (or resend the last one asked for), so a request beyond highest_ + 1 cannot belong to this
    // attempt: it is a late request from before a restart.
    if (seq < 0 || seq >= n || seq > highest_ + 1)
        return;
    if (seq > highest_) {
        // Progress: the robot has the items before seq.
        // State first, then send: a synchronous link may answer before send_ returns.
        highest_ = seq;
        tries_ = 0;
        step_ = seq == n - 1 ? Step::WaitAck : Step::WaitNextRequest;
        arm(seq == n - 1 ? config_.ackTimeoutMs : config_.itemRetryMs);
        sendItem(seq);
        return;
    }
    // A repeated request (the robot missed our item, or a late duplicate): answer it, but no more
    // than once per item retry period, so duplicates on a slow link cannot multiply.
    const std::int64_t last = lastSentMs_[static_cast<std::size_t>(seq)];
    if (last < 0 || now_() - last >= config_.itemRetryMs)
        sendItem(seq);
}

void MissionUploader::onAck(const MissionAck& ack)
{
    const int n = static_cast<int>(items_.size());
    if (step_ == Step::Check) {
        if (ack.type == MavMissionResult::Accepted)
            return;  // a late answer to something before the check
        if (stalled_ == Step::WaitItem) {
            finish(false, stallReason_, stallRejection_);
            return;
        }
        QString reason = stallReason_;
        reason.chop(1);  // its full stop
        finish(false,
               QCoreApplication::translate(
                   "sp::RobotLink",
                   "%1, though it still holds the upload open: it refused a mission list request with %2.")
                   .arg(reason, toString(ack.type)),
               ack.type);
        return;
    }
    if (step_ == Step::WaitFirstRequest && restarts_ > 0 && ack.type == MavMissionResult::InvalidSequence)
        return;  // no item was sent yet: it answers a read-back request from before the restart
    if (step_ == Step::WaitFirstRequest || step_ == Step::WaitNextRequest || step_ == Step::WaitAck) {
        if (ack.type != MavMissionResult::Accepted) {
            finish(false,
                   QCoreApplication::translate("sp::RobotLink", "The robot rejected the mission with %1: %2")
                       .arg(toString(ack.type), describe(ack.type)),
                   ack.type);
            return;
        }
        if (step_ != Step::WaitAck) {
            finish(false, QCoreApplication::translate(
                              "sp::RobotLink",
                              "The robot acknowledged the mission after %1 of %2 items were requested; "
                              "it cannot hold all of them.")
                              .arg(highest_ + 1)
                              .arg(n));
            return;
        }
        startReadBack();
        return;
    }
    if ((step_ == Step::WaitCount || step_ == Step::WaitItem) && ack.type != MavMissionResult::Accepted) {
        QString reason = QCoreApplication::translate("sp::RobotLink", "The robot refused the read-back with %1: %2")
                             .arg(toString(ack.type), describe(ack.type));
        // A robot that lost the mission answers item requests with an error (MAV_MISSION_INVALID_SEQUENCE);
        // the check tells that from a refusal.
        if (step_ == Step::WaitItem)
            startCheck(Step::WaitItem, std::move(reason), ack.type);
        else
            finish(false, std::move(reason), ack.type);
    }
}

void MissionUploader::startReadBack()
{
    step_ = Step::WaitCount;
    tries_ = 0;
    highest_ = 0;
    arm(config_.ackTimeoutMs);
    sendRequestList();
}

void MissionUploader::onCount(const MissionCount& count)
{
    if (step_ == Step::Check) {
        onCheckCount(count);
        return;
    }
    if (step_ != Step::WaitCount)
        return;
    const int n = static_cast<int>(items_.size());
    if (count.count == 0) {
        robotLostUpload(
            QCoreApplication::translate("sp::RobotLink",
                                        "its mission was empty on read-back (MISSION_COUNT 0) after it had accepted "
                                        "the %1 items")
                .arg(n));
        return;
    }
    if (count.count != n) {
        finish(false, QCoreApplication::translate("sp::RobotLink",
                                                  "The robot holds %1 items after the upload, but %2 were sent.")
                          .arg(count.count)
                          .arg(n));
        return;
    }
    step_ = Step::WaitItem;
    tries_ = 0;
    highest_ = 0;
    arm(config_.itemRetryMs);
    requestItem(0);
}

void MissionUploader::startCheck(Step stalled, QString reason, std::optional<MavMissionResult> rejection)
{
    stalled_ = stalled;
    stallReason_ = std::move(reason);
    stallRejection_ = rejection;
    step_ = Step::Check;
    tries_ = 0;
    arm(config_.ackTimeoutMs);
    sendRequestList();
}

void MissionUploader::onCheckCount(const MissionCount& count)
{
    const int n = static_cast<int>(items_.size());
    if (stalled_ == Step::WaitItem) {
        if (count.count == 0) {
            robotLostUpload(
                QCoreApplication::translate("sp::RobotLink",
                                            "its mission was empty on read-back (MISSION_COUNT 0 after item %1 of %2 "
                                            "had been read back)")
                    .arg(highest_)
                    .arg(n));
            return;
        }
        finish(false, stallReason_, stallRejection_);
        return;
    }
    if (stalled_ == Step::WaitAck && count.count == n) {
        // It received every item and is no longer receiving: only its ACK was lost. The read-back
        // tells whether it holds our mission.
        step_ = Step::WaitCount;
        onCount(count);
        return;
    }
    robotLostUpload(
        QCoreApplication::translate("sp::RobotLink",
                                    "it stopped requesting items after item %1 of %2, then answered a mission list "
                                    "request with a count of %3, so it was no longer receiving the upload")
            .arg(highest_)
            .arg(n)
            .arg(count.count));
}

void MissionUploader::robotLostUpload(const QString& what)
{
    const int allowed = std::max(0, config_.maxRestarts);
    if (restarts_ >= allowed) {
        if (allowed == 0)
            finish(false,
                   QCoreApplication::translate("sp::RobotLink",
                                               "The robot appears to have rebooted: %1; restarting the upload is off "
                                               "(maxRestarts 0).")
                       .arg(what));
        else
            finish(
                false,
                QCoreApplication::translate("sp::RobotLink",
                                            "The robot appears to have rebooted again: %1; the upload was already "
                                            "restarted %2, the most allowed (maxRestarts %3).")
                    .arg(what, restarts_ == 1 ? QCoreApplication::translate("sp::RobotLink", "once")
                                              : QCoreApplication::translate("sp::RobotLink", "%1 times").arg(restarts_))
                    .arg(allowed));
        return;
    }
    // The robot keeps nothing of the attempt, so everything starts again; the clock and the
    // retry count do not (the budget covers every attempt).
    ++restarts_;
    lostWhat_ = what;
    step_ = Step::WaitFirstRequest;
    tries_ = 0;
    highest_ = -1;
    lastSentMs_.assign(items_.size(), -1);
    arm(config_.ackTimeoutMs);
    sendCount();
}

void MissionUploader::onItem(const MissionItemInt& item)
{
    if (step_ != Step::WaitItem || item.seq != highest_)
        return;
    const int n = static_cast<int>(items_.size());
    MissionItemInt sent = items_[static_cast<std::size_t>(highest_)];
    if (highest_ == 0 && !config_.compareHomePosition) {
        sent.x = item.x;
        sent.y = item.y;
        sent.z = item.z;
    }
    if (!sameMissionItem(sent, item)) {
        MissionAck a;
        a.targetSystem = config_.targetSystem;
        a.targetComponent = config_.targetComponent;
        a.type = MavMissionResult::OperationCancelled;
        send_(a);
        finish(false,
               QCoreApplication::translate("sp::RobotLink", "Item %1 of %2 read back differs from the one sent: %3.")
                   .arg(highest_)
                   .arg(n)
                   .arg(firstDifference(sent, item)));
        return;
    }
    ++highest_;
    tries_ = 0;
    if (highest_ == n) {
        MissionAck a;
        a.targetSystem = config_.targetSystem;
        a.targetComponent = config_.targetComponent;
        a.type = MavMissionResult::Accepted;
        send_(a);
        if (restarts_ == 0)
            finish(true,
                   QCoreApplication::translate(
                       "sp::RobotLink", "The robot holds the %1 items sent: read back and identical, item by item.")
                       .arg(n));
        else
            finish(
                true,
                QCoreApplication::translate("sp::RobotLink",
                                            "The robot holds the %1 items sent: read back and identical, item by item, "
                                            "after restarting the upload %2 (the robot appears to have rebooted: %3).")
                    .arg(n)
                    .arg(restarts_ == 1 ? QCoreApplication::translate("sp::RobotLink", "once")
                                        : QCoreApplication::translate("sp::RobotLink", "%1 times").arg(restarts_))
                    .arg(lostWhat_));
        return;
    }
    arm(config_.itemRetryMs);
    requestItem(highest_);
}

void MissionUploader::poll()
{
    if (finished() || step_ == Step::Idle)
        return;
    const std::int64_t now = now_();
    const double budget = budgetSeconds(static_cast<int>(items_.size()), config_);
    if (static_cast<double>(now - startMs_) / 1000.0 > budget) {
        finish(false, QCoreApplication::translate("sp::RobotLink", "The transfer took longer than its budget of %1 s.")
                          .arg(budget, 0, 'f', 1));
        return;
    }
    if (now >= deadlineMs_)
        onTimeout();
}

void MissionUploader::onTimeout()
{
    const int n = static_cast<int>(items_.size());
    const int tries = config_.maxRetries + 1;
    if (tries_ >= config_.maxRetries) {
        switch (step_) {
        case Step::WaitFirstRequest:
            finish(false, QCoreApplication::translate(
                              "sp::RobotLink",
                              "The robot did not answer the mission count: no MISSION_REQUEST_INT after "
                              "%1 tries, %2 ms apart.")
                              .arg(tries)
                              .arg(config_.ackTimeoutMs));
            break;
        case Step::WaitNextRequest:
            startCheck(
                Step::WaitNextRequest,
                QCoreApplication::translate("sp::RobotLink",
                                            "The robot stopped requesting items after item %1 of %2: no answer to %3 "
                                            "tries, %4 ms apart.")
                    .arg(highest_)
                    .arg(n)
                    .arg(tries)
                    .arg(config_.itemRetryMs));
            break;
        case Step::WaitAck:
            startCheck(Step::WaitAck, QCoreApplication::translate(
                                          "sp::RobotLink",
                                          "The robot did not acknowledge the mission after its last item: %1 tries, "
                                          "%2 ms apart.")
                                          .arg(tries)
                                          .arg(config_.ackTimeoutMs));
            break;
        case Step::WaitCount:
            // The check would be this very request again.
            finish(false, QCoreApplication::translate(
                              "sp::RobotLink",
                              "The robot did not answer the read-back request (MISSION_REQUEST_LIST): %1 "
                              "tries, %2 ms apart.")
                              .arg(tries)
                              .arg(config_.ackTimeoutMs));
            break;
        case Step::WaitItem:
            startCheck(
                Step::WaitItem,
                QCoreApplication::translate(
                    "sp::RobotLink", "The robot did not send item %1 of %2 on read-back: %3 requests, %4 ms apart.")
                    .arg(highest_)
                    .arg(n)
                    .arg(tries)
                    .arg(config_.itemRetryMs));
            break;
        case Step::Check: {
            QString reason = stallReason_;
            reason.chop(1);  // its full stop
            finish(false,
                   QCoreApplication::translate(
                       "sp::RobotLink",
                       "%1, and it did not answer %2 mission list requests (MISSION_REQUEST_LIST) either, "
                       "%3 ms apart.")
                       .arg(reason)
                       .arg(tries)
                       .arg(config_.ackTimeoutMs),
                   stallRejection_);
            break;
        }
        case Step::Idle:
        case Step::Done: break;
        }
        return;
    }
    ++tries_;
    ++retries_;
    switch (step_) {
    case Step::WaitFirstRequest:
        arm(config_.ackTimeoutMs);
        sendCount();
        break;
    case Step::WaitNextRequest:
        arm(config_.itemRetryMs);
        sendItem(highest_);
        break;
    case Step::WaitAck:
        arm(config_.ackTimeoutMs);
        sendItem(highest_);
        break;
    case Step::WaitCount:
    case Step::Check:
        arm(config_.ackTimeoutMs);
        sendRequestList();
        break;
    case Step::WaitItem:
        arm(config_.itemRetryMs);
        requestItem(highest_);
        break;
    case Step::Idle:
    case Step::Done: break;
    }
}

}  // namespace sp::mavlink
