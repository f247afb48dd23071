#pragma once

#include "link/mavlink_messages.h"

#include <QString>

#include <cstdint>
#include <functional>
#include <optional>
#include <vector>

namespace sp::mavlink {

/// Milliseconds on a monotonic clock the caller provides: a fake clock in tests, a steady clock
/// (e.g. QElapsedTimer) on a serial link.
using NowFn = std::function<std::int64_t()>;
/// Hands a message to the link, which frames it with its FrameEncoder and writes it.
using SendFn = std::function<void(const Message&)>;

/// Timeouts and targets of the mission protocol (mavlink.io/en/services/mission.html).
struct TransferConfig {
    std::int64_t ackTimeoutMs = 1500;  ///< waiting for the first request, the final ACK, or a COUNT
    std::int64_t itemRetryMs = 250;    ///< waiting for the next request (upload) or item (read-back)
    int maxRetries = 5;                ///< resends of one message before the transfer fails
    /// Restarts of the whole upload from MISSION_COUNT after the robot lost it (rebooted): see
    /// MissionUploader for how that is detected. 0 turns restarting off.
    int maxRestarts = 1;
    std::uint8_t targetSystem = 1;     ///< the robot
    std::uint8_t targetComponent = 1;  ///< its autopilot (MAV_COMP_ID_AUTOPILOT1)
    /// Compare item 0's position on read-back. ArduPilot answers item 0 with its own home, not the
    /// uploaded one, so against ArduPilot set this false: item 0's x, y and z are then not compared
    /// (its other fields still are).
    bool compareHomePosition = true;
};

/// How a transfer ended. `reason` is one sentence either way.
struct TransferResult {
    bool verified = false;  ///< uploaded, acknowledged, read back and identical, item by item
    QString reason;
    int items = 0;      ///< items in the mission
    int retries = 0;    ///< resends after a timeout, both phases
    int crcErrors = 0;  ///< frames dropped for a bad checksum during the transfer (from the link)
    int restarts = 0;   ///< uploads restarted from MISSION_COUNT because the robot had lost the mission
    double seconds = 0.0;
    std::optional<MavMissionResult> rejection;  ///< the error ACK's result, if the robot sent one

    /// "verified" or "failed", as the CLI's JSON prints it.
    [[nodiscard]] QString resultName() const
    {
        return verified ? QStringLiteral("verified") : QStringLiteral("failed");
    }
};

enum class TransferPhase { NotStarted, Uploading, ReadingBack, Finished };

struct TransferProgress {
    TransferPhase phase = TransferPhase::NotStarted;
    int done = 0;   ///< items sent (upload) or read back and matching (read-back)
    int total = 0;
    int restarts = 0;  ///< restarts so far (TransferResult::restarts)
};

/// Equal as the read-back compares them: every integer field exactly (target ids excepted: the
/// robot addresses its copy to us), floats bitwise or within 1e-6.
[[nodiscard]] bool sameMissionItem(const MissionItemInt& a, const MissionItemInt& b);

/// The ground side of the MAVLink mission upload, then a read-back that must match.
///
/// Upload: MISSION_COUNT; for each MISSION_REQUEST_INT the MISSION_ITEM_INT; the robot's
/// MISSION_ACK ends it. Read-back: MISSION_REQUEST_LIST; the robot's MISSION_COUNT; a
/// MISSION_REQUEST_INT per item and its MISSION_ITEM_INT, compared as it arrives; then our
/// MISSION_ACK. Timeouts: ackTimeoutMs waiting for the first request, for the ACK after the last
/// item and for the read-back COUNT (resending COUNT, the last item, REQUEST_LIST); itemRetryMs
/// waiting for the next request or item (resending the last item or request). At most maxRetries
/// resends of one message, then the transfer fails. An error ACK fails it at once, naming its
/// MAV_MISSION_RESULT. Nothing here blocks or sleeps: the link calls handle() for each message
/// and poll() every few milliseconds; the uploader sends through SendFn and reads time from NowFn.
/// It updates its state before each send, so a link that answers inside SendFn (in memory) works too.
///
/// A robot that reboots loses the upload in progress (or, during read-back, the mission) and falls
/// silent. Silence alone does not tell a reboot from a bad link, so when a step after the first
/// request runs out of retries the uploader asks the robot with MISSION_REQUEST_LIST. An autopilot
/// still receiving our upload refuses that with an error ACK (ArduPilot: MAV_MISSION_DENIED); one
/// that answers with a MISSION_COUNT is no longer receiving it, so it has lost it. On read-back a
/// COUNT of 0 (the robot's mission is empty though it accepted ours), from the check or from the
/// read-back's own REQUEST_LIST, means the same. Then the whole upload starts again from
/// MISSION_COUNT, at most maxRestarts times; once they are used up the transfer fails with a
/// reason naming the reboot. A check that gets no answer or an error ACK fails with the step's own
/// reason. After the last item, a COUNT equal to ours means only the ACK was lost: the read-back
/// follows at once. Verified still needs the read-back to match item by item.
class MissionUploader {
public:
    /// `items` as missionToItems makes them; their seq and target ids are set here. An empty list
    /// fails at start() with a reason.
    MissionUploader(std::vector<MissionItemInt> items, TransferConfig config, SendFn send, NowFn now);

    /// Sends MISSION_COUNT and starts the clock.
    void start();
    /// A message from the link; messages from other systems, and those that do not fit the
    /// current step (duplicates, stale answers), are ignored.
    void handle(const Message& message, std::uint8_t sysid, std::uint8_t compid);
    /// Resends or fails on timeouts, and fails once the whole budget has passed.
    void poll();
    /// Ends the transfer as failed with "The upload was cancelled." and tells the robot
    /// (MISSION_ACK MAV_MISSION_OPERATION_CANCELLED).
    void cancel();
    /// Ends the transfer as failed with `reason` (e.g. the serial port disappeared).
    void abort(const QString& reason);
    /// The link's count of frames dropped for a bad checksum since start().
    void setCrcErrors(int count) { crcErrors_ = count; }

    [[nodiscard]] bool finished() const { return result_.has_value(); }
    [[nodiscard]] const std::optional<TransferResult>& result() const { return result_; }
    [[nodiscard]] TransferProgress progress() const;

    /// Longest a transfer of `items` items can take before it ends either way, seconds: every
    /// step, and two checks (MISSION_REQUEST_LIST) per attempt, taking all their retries, for the
    /// first attempt and each restart. poll() fails the transfer when it is exceeded.
    [[nodiscard]] static double budgetSeconds(int items, const TransferConfig& config);

private:
    enum class Step { Idle, WaitFirstRequest, WaitNextRequest, WaitAck, WaitCount, WaitItem, Check, Done };

    void finish(bool verified, QString reason, std::optional<MavMissionResult> rejection = std::nullopt);
    void sendCount();
    void sendItem(int seq);
    void sendRequestList();
    void requestItem(int seq);
    void arm(std::int64_t timeoutMs);
    void startReadBack();
    void onRequest(int seq);
    void onAck(const MissionAck& ack);
    void onCount(const MissionCount& count);
    void onItem(const MissionItemInt& item);
    void onTimeout();
    // The step `stalled` ran out of retries (or was refused): ask the robot whether it still
    // holds the upload; `reason` is the failure if it does not answer.
    void startCheck(Step stalled, QString reason, std::optional<MavMissionResult> rejection = std::nullopt);
    void onCheckCount(const MissionCount& count);
    // The robot lost the upload (`what`, a clause): restart from MISSION_COUNT or fail.
    void robotLostUpload(const QString& what);

    std::vector<MissionItemInt> items_;
    TransferConfig config_;
    SendFn send_;
    NowFn now_;

    Step step_ = Step::Idle;
    std::int64_t startMs_ = 0;
    std::int64_t deadlineMs_ = 0;
    int tries_ = 0;          // resends of the message of the current step
    int highest_ = -1;       // highest item requested (upload) / next item expected (read-back)
    std::vector<std::int64_t> lastSentMs_;  // per item, for rate-limiting answers to duplicate requests
    int retries_ = 0;
    int crcErrors_ = 0;
    int restarts_ = 0;
    Step stalled_ = Step::Idle;     // the step the check (Step::Check) is about
    QString stallReason_;           // its failure, if the check does not settle it
    std::optional<MavMissionResult> stallRejection_;
    QString lostWhat_;              // what the last restart was for, for the final reason
    std::optional<TransferResult> result_;
};

}  // namespace sp::mavlink
