#pragma once

// StripPilot's messages in the JSON form the node-mavlink scripts use (tests/peer/mavlink_json.mjs):
// {"name": MAVLink name, "fields": {XML field name: value}}, integers as numbers, floats as their
// IEEE-754 bits ("0x3fc00000"), char[] as its bytes up to the first NUL (one character per byte),
// uint8_t[] as an array of numbers. The field names are spelled out here from common.xml and
// minimal.xml, not taken from either side's code, so a field one side misplaces shows as a mismatch.

#include "link/mavlink_messages.h"

#include <QJsonArray>
#include <QJsonObject>
#include <QString>

#include <bit>
#include <cstdint>
#include <cstring>
#include <span>
#include <variant>

namespace sp::peertest {

inline QString floatBits(float f)
{
    return QStringLiteral("0x%1").arg(std::bit_cast<std::uint32_t>(f), 8, 16, QLatin1Char('0'));
}

inline QJsonArray byteArray(std::span<const std::uint8_t> bytes)
{
    QJsonArray a;
    for (std::uint8_t b : bytes)
        a.append(static_cast<int>(b));
    return a;
}

inline QString charArray(std::span<const char> chars)
{
    const std::size_t n = strnlen(chars.data(), chars.size());
    return QString::fromLatin1(chars.data(), static_cast<qsizetype>(n));
}

template <typename E>
int num(E e)
{
    return static_cast<int>(e);
}

inline QJsonObject fields(const mavlink::Heartbeat& m)
{
    return {{"custom_mode", static_cast<double>(m.customMode)}, {"type", num(m.type)}, {"autopilot", num(m.autopilot)},
            {"base_mode", m.baseMode}, {"system_status", num(m.systemStatus)}, {"mavlink_version", m.mavlinkVersion}};
}

inline QJsonObject fields(const mavlink::GlobalPositionInt& m)
{
    return {{"time_boot_ms", static_cast<double>(m.timeBootMs)}, {"lat", m.lat}, {"lon", m.lon}, {"alt", m.alt},
            {"relative_alt", m.relativeAlt}, {"vx", m.vx}, {"vy", m.vy}, {"vz", m.vz}, {"hdg", m.hdg}};
}

inline QJsonObject fields(const mavlink::MissionCurrent& m)
{
    return {{"seq", m.seq},
            {"total", m.total},
            {"mission_state", m.missionState},
            {"mission_mode", m.missionMode},
            {"mission_id", static_cast<double>(m.missionId)},
            {"fence_id", static_cast<double>(m.fenceId)},
            {"rally_points_id", static_cast<double>(m.rallyPointsId)}};
}

inline QJsonObject fields(const mavlink::MissionRequestList& m)
{
    return {{"target_system", m.targetSystem}, {"target_component", m.targetComponent}, {"mission_type", num(m.missionType)}};
}

inline QJsonObject fields(const mavlink::MissionCount& m)
{
    return {{"count", m.count},
            {"target_system", m.targetSystem},
            {"target_component", m.targetComponent},
            {"mission_type", num(m.missionType)},
            {"opaque_id", static_cast<double>(m.opaqueId)}};
}

inline QJsonObject fields(const mavlink::MissionClearAll& m)
{
    return {{"target_system", m.targetSystem}, {"target_component", m.targetComponent}, {"mission_type", num(m.missionType)}};
}

inline QJsonObject fields(const mavlink::MissionItemReached& m)
{
    return {{"seq", m.seq}};
}

inline QJsonObject fields(const mavlink::MissionAck& m)
{
    return {{"target_system", m.targetSystem},
            {"target_component", m.targetComponent},
            {"type", num(m.type)},
            {"mission_type", num(m.missionType)},
            {"opaque_id", static_cast<double>(m.opaqueId)}};
}

inline QJsonObject fields(const mavlink::MissionRequestInt& m)
{
    return {{"seq", m.seq},
            {"target_system", m.targetSystem},
            {"target_component", m.targetComponent},
            {"mission_type", num(m.missionType)}};
}

inline QJsonObject fields(const mavlink::MissionItemInt& m)
{
    return {{"param1", floatBits(m.param1)},   {"param2", floatBits(m.param2)},
            {"param3", floatBits(m.param3)},   {"param4", floatBits(m.param4)},
            {"x", m.x},                        {"y", m.y},
            {"z", floatBits(m.z)},             {"seq", m.seq},
            {"command", num(m.command)},       {"target_system", m.targetSystem},
            {"target_component", m.targetComponent}, {"frame", num(m.frame)},
            {"current", m.current},            {"autocontinue", m.autocontinue},
            {"mission_type", num(m.missionType)}};
}

inline QJsonObject fields(const mavlink::CommandLong& m)
{
    QJsonObject o{{"command", num(m.command)},
                  {"target_system", m.targetSystem},
                  {"target_component", m.targetComponent},
                  {"confirmation", m.confirmation}};
    for (std::size_t i = 0; i < m.param.size(); ++i)
        o.insert(QStringLiteral("param%1").arg(i + 1), floatBits(m.param[i]));
    return o;
}

inline QJsonObject fields(const mavlink::CommandAck& m)
{
    return {{"command", num(m.command)},         {"result", num(m.result)},
            {"progress", m.progress},            {"result_param2", m.resultParam2},
            {"target_system", m.targetSystem},   {"target_component", m.targetComponent}};
}

inline QJsonObject fields(const mavlink::FileTransferProtocol& m)
{
    return {{"target_network", m.targetNetwork},
            {"target_system", m.targetSystem},
            {"target_component", m.targetComponent},
            {"payload", byteArray(m.payload)}};
}

inline QJsonObject fields(const mavlink::StatusText& m)
{
    return {{"severity", num(m.severity)}, {"text", charArray(m.text)}, {"id", m.id}, {"chunk_seq", m.chunkSeq}};
}

/// {"name": ..., "fields": {...}}.
inline QJsonObject toJson(const mavlink::Message& message)
{
    return {{"name", QString::fromLatin1(mavlink::messageName(message))},
            {"fields", std::visit([](const auto& m) { return fields(m); }, message)}};
}

}  // namespace sp::peertest
