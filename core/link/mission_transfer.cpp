#include "link/mission_transfer.h"

#include <bit>
#include <cmath>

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
        return QStringLiteral("%1 %2 was sent, %3 came back").arg(QLatin1String(name), num(a), num(b));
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
    // Upload: COUNT, n-1 items waiting for the next request, the last waiting for the ACK.
    // Read-back: REQUEST_LIST, n item requests. Each step at most (maxRetries + 1) timeouts.
    const double tries = c.maxRetries + 1.0;
    const double n = std::max(items, 1);
    const double ms = tries * (c.ackTimeoutMs + (n - 1) * c.itemRetryMs + c.ackTimeoutMs + c.ackTimeoutMs + n * c.itemRetryMs);
    return ms / 1000.0;
}

TransferProgress MissionUploader::progress() const
{
    TransferProgress p;
    p.total = static_cast<int>(items_.size());
    switch (step_) {
    case Step::Idle: p.phase = TransferPhase::NotStarted; break;
    case Step::WaitFirstRequest:
    case Step::WaitNextRequest:
    case Step::WaitAck:
        p.phase = TransferPhase::Uploading;
        p.done = std::max(0, highest_);
        if (step_ == Step::WaitAck)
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
        finish(false, QStringLiteral("There are no mission items to upload."));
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
    finish(false, QStringLiteral("The upload was cancelled."));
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
    if (seq < 0 || seq >= n)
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
    if (step_ == Step::WaitFirstRequest || step_ == Step::WaitNextRequest || step_ == Step::WaitAck) {
        if (ack.type != MavMissionResult::Accepted) {
            finish(false,
                   QStringLiteral("The robot rejected the mission with %1: %2")
                       .arg(toString(ack.type), describe(ack.type)),
                   ack.type);
            return;
        }
        if (step_ != Step::WaitAck) {
            finish(false, QStringLiteral("The robot acknowledged the mission after %1 of %2 items were requested; "
                                         "it cannot hold all of them.")
                              .arg(highest_ + 1)
                              .arg(n));
            return;
        }
        startReadBack();
        return;
    }
    if ((step_ == Step::WaitCount || step_ == Step::WaitItem) && ack.type != MavMissionResult::Accepted) {
        finish(false,
               QStringLiteral("The robot refused the read-back with %1: %2").arg(toString(ack.type), describe(ack.type)),
               ack.type);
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
    if (step_ != Step::WaitCount)
        return;
    const int n = static_cast<int>(items_.size());
    if (count.count != n) {
        finish(false, QStringLiteral("The robot holds %1 items after the upload, but %2 were sent.").arg(count.count).arg(n));
        return;
    }
    step_ = Step::WaitItem;
    tries_ = 0;
    highest_ = 0;
    arm(config_.itemRetryMs);
    requestItem(0);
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
        finish(false, QStringLiteral("Item %1 of %2 read back differs from the one sent: %3.")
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
        finish(true, QStringLiteral("The robot holds the %1 items sent: read back and identical, item by item.").arg(n));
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
        finish(false, QStringLiteral("The transfer took longer than its budget of %1 s.").arg(budget, 0, 'f', 1));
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
            finish(false, QStringLiteral("The robot did not answer the mission count: no MISSION_REQUEST_INT after "
                                         "%1 tries, %2 ms apart.")
                              .arg(tries)
                              .arg(config_.ackTimeoutMs));
            break;
        case Step::WaitNextRequest:
            finish(false, QStringLiteral("The robot stopped requesting items after item %1 of %2: no answer to %3 "
                                         "tries, %4 ms apart.")
                              .arg(highest_)
                              .arg(n)
                              .arg(tries)
                              .arg(config_.itemRetryMs));
            break;
        case Step::WaitAck:
            finish(false, QStringLiteral("The robot did not acknowledge the mission after its last item: %1 tries, "
                                         "%2 ms apart.")
                              .arg(tries)
                              .arg(config_.ackTimeoutMs));
            break;
        case Step::WaitCount:
            finish(false, QStringLiteral("The robot did not answer the read-back request (MISSION_REQUEST_LIST): %1 "
                                         "tries, %2 ms apart.")
                              .arg(tries)
                              .arg(config_.ackTimeoutMs));
            break;
        case Step::WaitItem:
            finish(false, QStringLiteral("The robot did not send item %1 of %2 on read-back: %3 requests, %4 ms apart.")
                              .arg(highest_)
                              .arg(n)
                              .arg(tries)
                              .arg(config_.itemRetryMs));
            break;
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
