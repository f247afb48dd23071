#pragma once

#include "link/mavlink_frame.h"

#include <QString>

#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <variant>

// The messages and enums StripPilot speaks, from the official MAVLink definitions
// (github.com/mavlink/mavlink, commit de1e078a3a7c53c9262a95b7417959a0f8bf4150):
// message_definitions/v1.0/minimal.xml (HEARTBEAT, MAV_TYPE, MAV_AUTOPILOT, MAV_STATE, MAV_MODE_FLAG),
// standard.xml (GLOBAL_POSITION_INT, moved there from common.xml) and common.xml (the rest).
// Struct fields are listed in wire order: base fields sorted by type size, largest first, stable;
// then the extension fields in declaration order (serialization.md, "Field Reordering").

namespace sp::mavlink {

// --- enums ----------------------------------------------------------------------------------------

/// MAV_TYPE (minimal.xml); only the values we send or test.
enum class MavType : std::uint8_t { Generic = 0, Gcs = 6, GroundRover = 10 };
/// MAV_AUTOPILOT (minimal.xml); the values a robot or a ground station report.
enum class MavAutopilot : std::uint8_t { Generic = 0, ArduPilotMega = 3, Invalid = 8, Px4 = 12 };
/// MAV_STATE (minimal.xml).
enum class MavState : std::uint8_t {
    Uninit = 0, Boot = 1, Calibrating = 2, Standby = 3, Active = 4, Critical = 5, Emergency = 6, Poweroff = 7,
    FlightTermination = 8,
};
/// MAV_MODE_FLAG bits (minimal.xml).
namespace mode_flag {
inline constexpr std::uint8_t kCustomModeEnabled = 1;
inline constexpr std::uint8_t kTestEnabled = 2;
inline constexpr std::uint8_t kAutoEnabled = 4;
inline constexpr std::uint8_t kGuidedEnabled = 8;
inline constexpr std::uint8_t kStabilizeEnabled = 16;
inline constexpr std::uint8_t kHilEnabled = 32;
inline constexpr std::uint8_t kManualInputEnabled = 64;
inline constexpr std::uint8_t kSafetyArmed = 128;
}  // namespace mode_flag

/// MAV_FRAME (common.xml); the frames mission items use.
enum class MavFrame : std::uint8_t { Global = 0, Mission = 2, GlobalRelativeAlt = 3, GlobalInt = 5, GlobalRelativeAltInt = 6 };
/// MAV_CMD (common.xml); the commands StripPilot sends.
enum class MavCmd : std::uint16_t { NavWaypoint = 16, DoChangeSpeed = 178, DoSetReverse = 194, MissionStart = 300 };
/// SPEED_TYPE (common.xml), param1 of MAV_CMD_DO_CHANGE_SPEED.
enum class SpeedType : std::uint8_t { Airspeed = 0, Groundspeed = 1, ClimbSpeed = 2, DescentSpeed = 3 };
/// MAV_MISSION_TYPE (common.xml).
enum class MavMissionType : std::uint8_t { Mission = 0, Fence = 1, Rally = 2, All = 255 };
/// MAV_RESULT (common.xml), every value.
enum class MavResult : std::uint8_t {
    Accepted = 0, TemporarilyRejected = 1, Denied = 2, Unsupported = 3, Failed = 4, InProgress = 5, Cancelled = 6,
    CommandLongOnly = 7, CommandIntOnly = 8, CommandUnsupportedMavFrame = 9, NotInControl = 10,
};
/// MAV_MISSION_RESULT (common.xml), every value.
enum class MavMissionResult : std::uint8_t {
    Accepted = 0, Error = 1, UnsupportedFrame = 2, Unsupported = 3, NoSpace = 4, Invalid = 5, InvalidParam1 = 6,
    InvalidParam2 = 7, InvalidParam3 = 8, InvalidParam4 = 9, InvalidParam5X = 10, InvalidParam6Y = 11,
    InvalidParam7 = 12, InvalidSequence = 13, Denied = 14, OperationCancelled = 15,
};
inline constexpr int kMavMissionResultCount = 16;
/// MAV_SEVERITY (common.xml).
enum class MavSeverity : std::uint8_t {
    Emergency = 0, Alert = 1, Critical = 2, Error = 3, Warning = 4, Notice = 5, Info = 6, Debug = 7,
};

/// "MAV_MISSION_NO_SPACE"; "MAV_MISSION_RESULT 42" for a value common.xml does not define.
[[nodiscard]] QString toString(MavMissionResult r);
/// The description common.xml gives, as a sentence: "Mission items exceed storage space."
[[nodiscard]] QString describe(MavMissionResult r);
/// The value named `name` (e.g. "MAV_MISSION_NO_SPACE" or "NO_SPACE", case-insensitive), or nullopt.
[[nodiscard]] std::optional<MavMissionResult> missionResultFromString(const QString& name);
/// "MAV_RESULT_DENIED"; "MAV_RESULT 42" for an undefined value.
[[nodiscard]] QString toString(MavResult r);

// --- messages ---------------------------------------------------------------------------------------
// Each struct: kId (msgid), kCrcExtra, kBaseLen (payload bytes without extensions), kMaxLen (with
// the extensions). The CRC_EXTRA values are the published ones (as in the generated c_library_v2
// headers); tests/link/mavlink_messages_test.cpp recomputes each from the XML field list.

/// HEARTBEAT, minimal.xml message 0.
struct Heartbeat {
    static constexpr std::uint32_t kId = 0;
    static constexpr std::uint8_t kCrcExtra = 50;
    static constexpr std::uint8_t kBaseLen = 9;
    static constexpr std::uint8_t kMaxLen = 9;
    std::uint32_t customMode = 0;
    MavType type = MavType::Gcs;
    MavAutopilot autopilot = MavAutopilot::Invalid;
    std::uint8_t baseMode = 0;
    MavState systemStatus = MavState::Active;
    std::uint8_t mavlinkVersion = 3;  ///< uint8_t_mavlink_version: always 3 for MAVLink 2 senders
    friend bool operator==(const Heartbeat&, const Heartbeat&) = default;
};

/// GLOBAL_POSITION_INT, standard.xml message 33.
struct GlobalPositionInt {
    static constexpr std::uint32_t kId = 33;
    static constexpr std::uint8_t kCrcExtra = 104;
    static constexpr std::uint8_t kBaseLen = 28;
    static constexpr std::uint8_t kMaxLen = 28;
    std::uint32_t timeBootMs = 0;
    std::int32_t lat = 0;          ///< degE7
    std::int32_t lon = 0;          ///< degE7
    std::int32_t alt = 0;          ///< mm, MSL
    std::int32_t relativeAlt = 0;  ///< mm above home
    std::int16_t vx = 0;           ///< cm/s, north
    std::int16_t vy = 0;           ///< cm/s, east
    std::int16_t vz = 0;           ///< cm/s, down
    std::uint16_t hdg = 0;         ///< cdeg, 0..35999; UINT16_MAX if unknown
    friend bool operator==(const GlobalPositionInt&, const GlobalPositionInt&) = default;
};

/// MISSION_CURRENT, common.xml message 42 (extensions: total, mission_state, mission_mode,
/// mission_id, fence_id, rally_points_id).
struct MissionCurrent {
    static constexpr std::uint32_t kId = 42;
    static constexpr std::uint8_t kCrcExtra = 28;
    static constexpr std::uint8_t kBaseLen = 2;
    static constexpr std::uint8_t kMaxLen = 18;
    std::uint16_t seq = 0;
    std::uint16_t total = 0;        ///< ext; UINT16_MAX if unknown
    std::uint8_t missionState = 0;  ///< ext; MISSION_STATE
    std::uint8_t missionMode = 0;   ///< ext
    std::uint32_t missionId = 0;    ///< ext
    std::uint32_t fenceId = 0;      ///< ext
    std::uint32_t rallyPointsId = 0;  ///< ext
    friend bool operator==(const MissionCurrent&, const MissionCurrent&) = default;
};

/// MISSION_REQUEST_LIST, common.xml message 43 (extension: mission_type).
struct MissionRequestList {
    static constexpr std::uint32_t kId = 43;
    static constexpr std::uint8_t kCrcExtra = 132;
    static constexpr std::uint8_t kBaseLen = 2;
    static constexpr std::uint8_t kMaxLen = 3;
    std::uint8_t targetSystem = 0;
    std::uint8_t targetComponent = 0;
    MavMissionType missionType = MavMissionType::Mission;  ///< ext
    friend bool operator==(const MissionRequestList&, const MissionRequestList&) = default;
};

/// MISSION_COUNT, common.xml message 44 (extensions: mission_type, opaque_id).
struct MissionCount {
    static constexpr std::uint32_t kId = 44;
    static constexpr std::uint8_t kCrcExtra = 221;
    static constexpr std::uint8_t kBaseLen = 4;
    static constexpr std::uint8_t kMaxLen = 9;
    std::uint16_t count = 0;
    std::uint8_t targetSystem = 0;
    std::uint8_t targetComponent = 0;
    MavMissionType missionType = MavMissionType::Mission;  ///< ext
    std::uint32_t opaqueId = 0;  ///< ext; 0 from a ground station (only the vehicle sets it)
    friend bool operator==(const MissionCount&, const MissionCount&) = default;
};

/// MISSION_CLEAR_ALL, common.xml message 45 (extension: mission_type).
struct MissionClearAll {
    static constexpr std::uint32_t kId = 45;
    static constexpr std::uint8_t kCrcExtra = 232;
    static constexpr std::uint8_t kBaseLen = 2;
    static constexpr std::uint8_t kMaxLen = 3;
    std::uint8_t targetSystem = 0;
    std::uint8_t targetComponent = 0;
    MavMissionType missionType = MavMissionType::Mission;  ///< ext
    friend bool operator==(const MissionClearAll&, const MissionClearAll&) = default;
};

/// MISSION_ITEM_REACHED, common.xml message 46.
struct MissionItemReached {
    static constexpr std::uint32_t kId = 46;
    static constexpr std::uint8_t kCrcExtra = 11;
    static constexpr std::uint8_t kBaseLen = 2;
    static constexpr std::uint8_t kMaxLen = 2;
    std::uint16_t seq = 0;
    friend bool operator==(const MissionItemReached&, const MissionItemReached&) = default;
};

/// MISSION_ACK, common.xml message 47 (extensions: mission_type, opaque_id).
struct MissionAck {
    static constexpr std::uint32_t kId = 47;
    static constexpr std::uint8_t kCrcExtra = 153;
    static constexpr std::uint8_t kBaseLen = 3;
    static constexpr std::uint8_t kMaxLen = 8;
    std::uint8_t targetSystem = 0;
    std::uint8_t targetComponent = 0;
    MavMissionResult type = MavMissionResult::Accepted;
    MavMissionType missionType = MavMissionType::Mission;  ///< ext
    std::uint32_t opaqueId = 0;  ///< ext; the vehicle's id of the accepted mission, 0 if unsupported
    friend bool operator==(const MissionAck&, const MissionAck&) = default;
};

/// MISSION_REQUEST_INT, common.xml message 51 (extension: mission_type).
struct MissionRequestInt {
    static constexpr std::uint32_t kId = 51;
    static constexpr std::uint8_t kCrcExtra = 196;
    static constexpr std::uint8_t kBaseLen = 4;
    static constexpr std::uint8_t kMaxLen = 5;
    std::uint16_t seq = 0;
    std::uint8_t targetSystem = 0;
    std::uint8_t targetComponent = 0;
    MavMissionType missionType = MavMissionType::Mission;  ///< ext
    friend bool operator==(const MissionRequestInt&, const MissionRequestInt&) = default;
};

/// MISSION_ITEM_INT, common.xml message 73 (extension: mission_type).
struct MissionItemInt {
    static constexpr std::uint32_t kId = 73;
    static constexpr std::uint8_t kCrcExtra = 38;
    static constexpr std::uint8_t kBaseLen = 37;
    static constexpr std::uint8_t kMaxLen = 38;
    float param1 = 0.0F;
    float param2 = 0.0F;
    float param3 = 0.0F;
    float param4 = 0.0F;
    std::int32_t x = 0;  ///< latitude, degE7, in a global frame
    std::int32_t y = 0;  ///< longitude, degE7
    float z = 0.0F;      ///< altitude, m (relative to home in MAV_FRAME_GLOBAL_RELATIVE_ALT_INT)
    std::uint16_t seq = 0;
    MavCmd command = MavCmd::NavWaypoint;
    std::uint8_t targetSystem = 0;
    std::uint8_t targetComponent = 0;
    MavFrame frame = MavFrame::GlobalRelativeAltInt;
    std::uint8_t current = 0;
    std::uint8_t autocontinue = 1;
    MavMissionType missionType = MavMissionType::Mission;  ///< ext
    /// Bitwise equality of every field (floats compared as bits, so NaN == NaN).
    friend bool operator==(const MissionItemInt& a, const MissionItemInt& b);
};

/// COMMAND_LONG, common.xml message 76.
struct CommandLong {
    static constexpr std::uint32_t kId = 76;
    static constexpr std::uint8_t kCrcExtra = 152;
    static constexpr std::uint8_t kBaseLen = 33;
    static constexpr std::uint8_t kMaxLen = 33;
    std::array<float, 7> param{};  ///< param1..param7
    MavCmd command = MavCmd::MissionStart;
    std::uint8_t targetSystem = 0;
    std::uint8_t targetComponent = 0;
    std::uint8_t confirmation = 0;
    friend bool operator==(const CommandLong&, const CommandLong&) = default;
};

/// COMMAND_ACK, common.xml message 77 (extensions: progress, result_param2, target_system,
/// target_component).
struct CommandAck {
    static constexpr std::uint32_t kId = 77;
    static constexpr std::uint8_t kCrcExtra = 143;
    static constexpr std::uint8_t kBaseLen = 3;
    static constexpr std::uint8_t kMaxLen = 10;
    MavCmd command = MavCmd::MissionStart;
    MavResult result = MavResult::Accepted;
    std::uint8_t progress = 0;       ///< ext
    std::int32_t resultParam2 = 0;   ///< ext
    std::uint8_t targetSystem = 0;   ///< ext
    std::uint8_t targetComponent = 0;  ///< ext
    friend bool operator==(const CommandAck&, const CommandAck&) = default;
};

/// FILE_TRANSFER_PROTOCOL, common.xml message 110. `payload` is the FTP packet (link/mavlink_ftp.h).
struct FileTransferProtocol {
    static constexpr std::uint32_t kId = 110;
    static constexpr std::uint8_t kCrcExtra = 84;
    static constexpr std::uint8_t kBaseLen = 254;
    static constexpr std::uint8_t kMaxLen = 254;
    std::uint8_t targetNetwork = 0;
    std::uint8_t targetSystem = 0;
    std::uint8_t targetComponent = 0;
    std::array<std::uint8_t, 251> payload{};
    friend bool operator==(const FileTransferProtocol&, const FileTransferProtocol&) = default;
};

/// STATUSTEXT, common.xml message 253 (extensions: id, chunk_seq).
struct StatusText {
    static constexpr std::uint32_t kId = 253;
    static constexpr std::uint8_t kCrcExtra = 83;
    static constexpr std::uint8_t kBaseLen = 51;
    static constexpr std::uint8_t kMaxLen = 54;
    MavSeverity severity = MavSeverity::Info;
    std::array<char, 50> text{};  ///< not NUL-terminated when all 50 are used
    std::uint16_t id = 0;         ///< ext
    std::uint8_t chunkSeq = 0;    ///< ext
    /// The text as UTF-8 up to the first NUL (at most 50 bytes).
    [[nodiscard]] QString textString() const;
    /// Sets the text, cut to 50 bytes of UTF-8.
    void setText(const QString& s);
    friend bool operator==(const StatusText&, const StatusText&) = default;
};

/// Any message StripPilot understands.
using Message = std::variant<Heartbeat, GlobalPositionInt, MissionCurrent, MissionRequestList, MissionCount,
                             MissionClearAll, MissionItemReached, MissionAck, MissionRequestInt, MissionItemInt,
                             CommandLong, CommandAck, FileTransferProtocol, StatusText>;

/// What the parser needs to know about a message id.
struct MessageInfo {
    std::uint32_t id = 0;
    const char* name = "";
    std::uint8_t crcExtra = 0;
    std::uint8_t baseLen = 0;
    std::uint8_t maxLen = 0;
};

/// Every message in the table above, by increasing id.
[[nodiscard]] std::span<const MessageInfo> messageTable();
/// The entry for `msgid`, or nullptr for a message we do not know.
[[nodiscard]] const MessageInfo* findMessage(std::uint32_t msgid);

[[nodiscard]] std::uint32_t messageId(const Message& m);
/// "MISSION_ITEM_INT".
[[nodiscard]] const char* messageName(const Message& m);
/// The full (untruncated, kMaxLen bytes) payload in wire order, little endian.
[[nodiscard]] Bytes encodePayload(const Message& m);
/// Decodes a frame's payload (already zero-extended) for a known msgid, or nullopt.
[[nodiscard]] std::optional<Message> decodeMessage(const Frame& frame);
/// A frame for `m` from `encoder` (next sequence number, its ids).
[[nodiscard]] Bytes encodeMessage(FrameEncoder& encoder, const Message& m);

}  // namespace sp::mavlink
