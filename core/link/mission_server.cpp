#include "link/mission_server.h"

namespace sp::mavlink {

namespace {

template <typename T>
bool forUs(const T& m, const MissionServerConfig& c)
{
    return (m.targetSystem == c.systemId || m.targetSystem == 0)
        && (m.targetComponent == c.componentId || m.targetComponent == 0);
}

}  // namespace

MissionServer::MissionServer(MissionServerConfig config, SendFn send) : config_(config), send_(std::move(send)) {}

void MissionServer::reboot()
{
    mission_.clear();
    staging_.clear();
    receiving_ = false;
    expected_ = 0;
    lastUploadCount_ = -1;
    ++reboots_;
}

void MissionServer::ack(MavMissionResult result, std::uint8_t sysid, std::uint8_t compid)
{
    MissionAck a;
    a.targetSystem = sysid;
    a.targetComponent = compid;
    a.type = result;
    a.missionType = MavMissionType::Mission;
    send_(a);
}

void MissionServer::request(int seq, std::uint8_t sysid, std::uint8_t compid)
{
    MissionRequestInt r;
    r.seq = static_cast<std::uint16_t>(seq);
    r.targetSystem = sysid;
    r.targetComponent = compid;
    r.missionType = MavMissionType::Mission;
    send_(r);
}

bool MissionServer::handle(const Message& message, std::uint8_t sysid, std::uint8_t compid)
{
    if (const auto* c = std::get_if<MissionCount>(&message)) {
        if (!forUs(*c, config_) || c->missionType != MavMissionType::Mission)
            return false;
        // A COUNT always (re)starts an upload, as on ArduPilot and PX4.
        receiving_ = false;
        lastUploadCount_ = -1;
        if (config_.rejectWith && !config_.rejectAtItem) {
            ack(*config_.rejectWith, sysid, compid);
            return true;
        }
        if (c->count > config_.capacity) {
            ack(MavMissionResult::NoSpace, sysid, compid);
            return true;
        }
        if (c->count == 0) {
            mission_.clear();
            ack(MavMissionResult::Accepted, sysid, compid);
            return true;
        }
        staging_.assign(c->count, MissionItemInt{});
        receiving_ = true;
        expected_ = 0;
        request(0, sysid, compid);
        return true;
    }
    if (const auto* it = std::get_if<MissionItemInt>(&message)) {
        if (!forUs(*it, config_) || it->missionType != MavMissionType::Mission)
            return false;
        if (!receiving_) {
            if (lastUploadCount_ > 0 && it->seq == lastUploadCount_ - 1)
                ack(MavMissionResult::Accepted, sysid, compid);  // our ACK was lost
            return true;
        }
        if (it->seq + 1 == expected_) {
            request(expected_, sysid, compid);  // our request was lost
            return true;
        }
        if (it->seq != expected_)
            return true;
        ++itemsReceived_;
        if (config_.rebootAfterItems && !rebootDone_ && itemsReceived_ >= *config_.rebootAfterItems) {
            rebootDone_ = true;
            reboot();
            return true;
        }
        if (config_.rejectWith && config_.rejectAtItem && it->seq == *config_.rejectAtItem) {
            receiving_ = false;
            ack(*config_.rejectWith, sysid, compid);
            return true;
        }
        staging_[static_cast<std::size_t>(expected_)] = *it;
        ++expected_;
        if (expected_ == static_cast<int>(staging_.size())) {
            mission_ = std::move(staging_);
            staging_.clear();
            receiving_ = false;
            lastUploadCount_ = static_cast<int>(mission_.size());
            ack(MavMissionResult::Accepted, sysid, compid);
        } else {
            request(expected_, sysid, compid);
        }
        return true;
    }
    if (const auto* l = std::get_if<MissionRequestList>(&message)) {
        if (!forUs(*l, config_) || l->missionType != MavMissionType::Mission)
            return false;
        if (receiving_) {
            // One operation at a time, as on ArduPilot: a list request during an upload is refused.
            // The uploader's check relies on this to tell "still receiving" from "lost the upload".
            ack(MavMissionResult::Denied, sysid, compid);
            return true;
        }
        MissionCount c;
        c.count = static_cast<std::uint16_t>(mission_.size());
        c.targetSystem = sysid;
        c.targetComponent = compid;
        c.missionType = MavMissionType::Mission;
        send_(c);
        return true;
    }
    if (const auto* r = std::get_if<MissionRequestInt>(&message)) {
        if (!forUs(*r, config_) || r->missionType != MavMissionType::Mission)
            return false;
        if (r->seq < mission_.size()) {
            MissionItemInt item = mission_[r->seq];
            item.targetSystem = sysid;
            item.targetComponent = compid;
            send_(item);
        } else {
            ack(MavMissionResult::InvalidSequence, sysid, compid);
        }
        return true;
    }
    if (const auto* a = std::get_if<MissionClearAll>(&message)) {
        if (!forUs(*a, config_))
            return false;
        if (a->missionType == MavMissionType::Mission || a->missionType == MavMissionType::All) {
            mission_.clear();
            receiving_ = false;
        }
        ack(MavMissionResult::Accepted, sysid, compid);
        return true;
    }
    if (const auto* a = std::get_if<MissionAck>(&message)) {
        // The ground station's ACK ends a read-back; a cancel ends an upload.
        if (!forUs(*a, config_))
            return false;
        if (a->type == MavMissionResult::OperationCancelled)
            receiving_ = false;
        return true;
    }
    return false;
}

}  // namespace sp::mavlink
