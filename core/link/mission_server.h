#pragma once

#include "link/mavlink_messages.h"
#include "link/mission_transfer.h"

#include <cstdint>
#include <optional>
#include <vector>

namespace sp::mavlink {

/// How the robot side behaves; the faults are for the emulator and the tests.
struct MissionServerConfig {
    std::uint8_t systemId = 1;        ///< our own ids: messages for other targets are ignored
    std::uint8_t componentId = 1;
    int capacity = 700;               ///< a longer MISSION_COUNT is answered MAV_MISSION_NO_SPACE
    /// Answer every upload with this error ACK (at its MISSION_COUNT, or at item rejectAtItem).
    std::optional<MavMissionResult> rejectWith;
    std::optional<int> rejectAtItem;
    /// Lose everything (mission and upload state) once, after receiving this many items.
    std::optional<int> rebootAfterItems;
};

/// The robot side of the mission protocol: accepts uploads (COUNT, REQUEST_INT per item, ACK),
/// keeps the mission, and answers read-back (REQUEST_LIST, COUNT, ITEM_INT per request).
/// A new mission replaces the kept one only when its last item has arrived, so a broken upload
/// leaves the previous mission in place. The vehicle does not retry by itself: a repeated item
/// (our request was lost) is answered by repeating the request, and a repeated last item by
/// repeating the ACK. A read-back request (REQUEST_LIST) during an upload is refused with
/// MAV_MISSION_DENIED, as ArduPilot does. Transport-agnostic like MissionUploader: handle() per message, replies
/// through SendFn.
class MissionServer {
public:
    MissionServer(MissionServerConfig config, SendFn send);

    /// Handles a mission-protocol message from `sysid`/`compid`. Returns false for a message that
    /// is not part of the mission protocol (or not for us), so the caller can handle it.
    bool handle(const Message& message, std::uint8_t sysid, std::uint8_t compid);

    /// The kept mission, seq 0..n-1, as received.
    [[nodiscard]] const std::vector<MissionItemInt>& mission() const { return mission_; }
    /// Items received in uploads since construction (the reboot fault counts these).
    [[nodiscard]] int itemsReceived() const { return itemsReceived_; }
    [[nodiscard]] bool uploading() const { return receiving_; }
    /// Power cycle: the mission and any upload in progress are lost.
    void reboot();
    [[nodiscard]] int reboots() const { return reboots_; }

private:
    void ack(MavMissionResult result, std::uint8_t sysid, std::uint8_t compid);
    void request(int seq, std::uint8_t sysid, std::uint8_t compid);

    MissionServerConfig config_;
    SendFn send_;
    std::vector<MissionItemInt> mission_;
    std::vector<MissionItemInt> staging_;
    bool receiving_ = false;
    int expected_ = 0;
    int lastUploadCount_ = -1;  // items of the last completed upload, to repeat its ACK
    int itemsReceived_ = 0;
    int reboots_ = 0;
    bool rebootDone_ = false;
};

}  // namespace sp::mavlink
