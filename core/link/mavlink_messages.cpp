#include "link/mavlink_messages.h"

#include <algorithm>
#include <bit>
#include <cstring>
#include <type_traits>

#include <QCoreApplication>

namespace sp::mavlink {

namespace {

// Little-endian field writer/reader over a fixed buffer; each message writes its fields in wire
// order, so the offsets follow from the order of the calls.
class Writer {
public:
    explicit Writer(std::size_t size) : bytes_(size, 0) {}
    template <typename T>
    void put(T v)
    {
        if constexpr (std::is_enum_v<T>) {
            put(static_cast<std::underlying_type_t<T>>(v));
        } else if constexpr (std::is_same_v<T, float>) {
            put(std::bit_cast<std::uint32_t>(v));
        } else {
            using U = std::make_unsigned_t<T>;
            const U u = static_cast<U>(v);
            for (std::size_t i = 0; i < sizeof(T); ++i)
                bytes_[pos_++] = static_cast<std::uint8_t>((u >> (8 * i)) & 0xFF);
        }
    }
    template <typename T, std::size_t N>
    void putArray(const std::array<T, N>& a)
    {
        for (const T& v : a)
            put(v);
    }
    [[nodiscard]] Bytes take() { return std::move(bytes_); }

private:
    Bytes bytes_;
    std::size_t pos_ = 0;
};

class Reader {
public:
    explicit Reader(std::span<const std::uint8_t> bytes) : bytes_(bytes) {}
    template <typename T>
    void get(T& v)
    {
        if constexpr (std::is_enum_v<T>) {
            std::underlying_type_t<T> u{};
            get(u);
            v = static_cast<T>(u);
        } else if constexpr (std::is_same_v<T, float>) {
            std::uint32_t u = 0;
            get(u);
            v = std::bit_cast<float>(u);
        } else {
            using U = std::make_unsigned_t<T>;
            U u = 0;
            for (std::size_t i = 0; i < sizeof(T); ++i)
                u = static_cast<U>(u | static_cast<U>(static_cast<U>(byte()) << (8 * i)));
            v = static_cast<T>(u);
        }
    }
    template <typename T, std::size_t N>
    void getArray(std::array<T, N>& a)
    {
        for (T& v : a)
            get(v);
    }

private:
    // Bytes past the span read as zero: MAVLink 2 zero-extension, and no read past the buffer.
    std::uint8_t byte() { return pos_ < bytes_.size() ? bytes_[pos_++] : (++pos_, std::uint8_t{0}); }
    std::span<const std::uint8_t> bytes_;
    std::size_t pos_ = 0;
};

// One encode and one decode per message, fields in wire order (see the structs' comments).
Bytes encode(const Heartbeat& m)
{
    Writer w(Heartbeat::kMaxLen);
    w.put(m.customMode);
    w.put(m.type);
    w.put(m.autopilot);
    w.put(m.baseMode);
    w.put(m.systemStatus);
    w.put(m.mavlinkVersion);
    return w.take();
}
void decode(Reader& r, Heartbeat& m)
{
    r.get(m.customMode);
    r.get(m.type);
    r.get(m.autopilot);
    r.get(m.baseMode);
    r.get(m.systemStatus);
    r.get(m.mavlinkVersion);
}

Bytes encode(const GlobalPositionInt& m)
{
    Writer w(GlobalPositionInt::kMaxLen);
    w.put(m.timeBootMs);
    w.put(m.lat);
    w.put(m.lon);
    w.put(m.alt);
    w.put(m.relativeAlt);
    w.put(m.vx);
    w.put(m.vy);
    w.put(m.vz);
    w.put(m.hdg);
    return w.take();
}
void decode(Reader& r, GlobalPositionInt& m)
{
    r.get(m.timeBootMs);
    r.get(m.lat);
    r.get(m.lon);
    r.get(m.alt);
    r.get(m.relativeAlt);
    r.get(m.vx);
    r.get(m.vy);
    r.get(m.vz);
    r.get(m.hdg);
}

Bytes encode(const MissionCurrent& m)
{
    Writer w(MissionCurrent::kMaxLen);
    w.put(m.seq);
    w.put(m.total);
    w.put(m.missionState);
    w.put(m.missionMode);
    w.put(m.missionId);
    w.put(m.fenceId);
    w.put(m.rallyPointsId);
    return w.take();
}
void decode(Reader& r, MissionCurrent& m)
{
    r.get(m.seq);
    r.get(m.total);
    r.get(m.missionState);
    r.get(m.missionMode);
    r.get(m.missionId);
    r.get(m.fenceId);
    r.get(m.rallyPointsId);
}

template <typename T>
Bytes encodeTargetsAndType(const T& m)
{
    Writer w(T::kMaxLen);
    w.put(m.targetSystem);
    w.put(m.targetComponent);
    w.put(m.missionType);
    return w.take();
}
template <typename T>
void decodeTargetsAndType(Reader& r, T& m)
{
    r.get(m.targetSystem);
    r.get(m.targetComponent);
    r.get(m.missionType);
}
Bytes encode(const MissionRequestList& m) { return encodeTargetsAndType(m); }
void decode(Reader& r, MissionRequestList& m) { decodeTargetsAndType(r, m); }
Bytes encode(const MissionClearAll& m) { return encodeTargetsAndType(m); }
void decode(Reader& r, MissionClearAll& m) { decodeTargetsAndType(r, m); }

Bytes encode(const MissionCount& m)
{
    Writer w(MissionCount::kMaxLen);
    w.put(m.count);
    w.put(m.targetSystem);
    w.put(m.targetComponent);
    w.put(m.missionType);
    w.put(m.opaqueId);
    return w.take();
}
void decode(Reader& r, MissionCount& m)
{
    r.get(m.count);
    r.get(m.targetSystem);
    r.get(m.targetComponent);
    r.get(m.missionType);
    r.get(m.opaqueId);
}

Bytes encode(const MissionItemReached& m)
{
    Writer w(MissionItemReached::kMaxLen);
    w.put(m.seq);
    return w.take();
}
void decode(Reader& r, MissionItemReached& m) { r.get(m.seq); }

Bytes encode(const MissionAck& m)
{
    Writer w(MissionAck::kMaxLen);
    w.put(m.targetSystem);
    w.put(m.targetComponent);
    w.put(m.type);
    w.put(m.missionType);
    w.put(m.opaqueId);
    return w.take();
}
void decode(Reader& r, MissionAck& m)
{
    r.get(m.targetSystem);
    r.get(m.targetComponent);
    r.get(m.type);
    r.get(m.missionType);
    r.get(m.opaqueId);
}

Bytes encode(const MissionRequestInt& m)
{
    Writer w(MissionRequestInt::kMaxLen);
    w.put(m.seq);
    w.put(m.targetSystem);
    w.put(m.targetComponent);
    w.put(m.missionType);
    return w.take();
}
void decode(Reader& r, MissionRequestInt& m)
{
    r.get(m.seq);
    r.get(m.targetSystem);
    r.get(m.targetComponent);
    r.get(m.missionType);
}

Bytes encode(const MissionItemInt& m)
{
    Writer w(MissionItemInt::kMaxLen);
    w.put(m.param1);
    w.put(m.param2);
    w.put(m.param3);
    w.put(m.param4);
    w.put(m.x);
    w.put(m.y);
    w.put(m.z);
    w.put(m.seq);
    w.put(m.command);
    w.put(m.targetSystem);
    w.put(m.targetComponent);
    w.put(m.frame);
    w.put(m.current);
    w.put(m.autocontinue);
    w.put(m.missionType);
    return w.take();
}
void decode(Reader& r, MissionItemInt& m)
{
    r.get(m.param1);
    r.get(m.param2);
    r.get(m.param3);
    r.get(m.param4);
    r.get(m.x);
    r.get(m.y);
    r.get(m.z);
    r.get(m.seq);
    r.get(m.command);
    r.get(m.targetSystem);
    r.get(m.targetComponent);
    r.get(m.frame);
    r.get(m.current);
    r.get(m.autocontinue);
    r.get(m.missionType);
}

Bytes encode(const CommandLong& m)
{
    Writer w(CommandLong::kMaxLen);
    w.putArray(m.param);
    w.put(m.command);
    w.put(m.targetSystem);
    w.put(m.targetComponent);
    w.put(m.confirmation);
    return w.take();
}
void decode(Reader& r, CommandLong& m)
{
    r.getArray(m.param);
    r.get(m.command);
    r.get(m.targetSystem);
    r.get(m.targetComponent);
    r.get(m.confirmation);
}

Bytes encode(const CommandAck& m)
{
    Writer w(CommandAck::kMaxLen);
    w.put(m.command);
    w.put(m.result);
    w.put(m.progress);
    w.put(m.resultParam2);
    w.put(m.targetSystem);
    w.put(m.targetComponent);
    return w.take();
}
void decode(Reader& r, CommandAck& m)
{
    r.get(m.command);
    r.get(m.result);
    r.get(m.progress);
    r.get(m.resultParam2);
    r.get(m.targetSystem);
    r.get(m.targetComponent);
}

Bytes encode(const FileTransferProtocol& m)
{
    Writer w(FileTransferProtocol::kMaxLen);
    w.put(m.targetNetwork);
    w.put(m.targetSystem);
    w.put(m.targetComponent);
    w.putArray(m.payload);
    return w.take();
}
void decode(Reader& r, FileTransferProtocol& m)
{
    r.get(m.targetNetwork);
    r.get(m.targetSystem);
    r.get(m.targetComponent);
    r.getArray(m.payload);
}

Bytes encode(const StatusText& m)
{
    Writer w(StatusText::kMaxLen);
    w.put(m.severity);
    w.putArray(m.text);
    w.put(m.id);
    w.put(m.chunkSeq);
    return w.take();
}
void decode(Reader& r, StatusText& m)
{
    r.get(m.severity);
    r.getArray(m.text);
    r.get(m.id);
    r.get(m.chunkSeq);
}

template <typename T>
constexpr MessageInfo infoOf(const char* name)
{
    return MessageInfo{T::kId, name, T::kCrcExtra, T::kBaseLen, T::kMaxLen};
}

// By increasing id. Names as in the XML.
constexpr std::array<MessageInfo, 14> kTable = {
    infoOf<Heartbeat>("HEARTBEAT"),
    infoOf<GlobalPositionInt>("GLOBAL_POSITION_INT"),
    infoOf<MissionCurrent>("MISSION_CURRENT"),
    infoOf<MissionRequestList>("MISSION_REQUEST_LIST"),
    infoOf<MissionCount>("MISSION_COUNT"),
    infoOf<MissionClearAll>("MISSION_CLEAR_ALL"),
    infoOf<MissionItemReached>("MISSION_ITEM_REACHED"),
    infoOf<MissionAck>("MISSION_ACK"),
    infoOf<MissionRequestInt>("MISSION_REQUEST_INT"),
    infoOf<MissionItemInt>("MISSION_ITEM_INT"),
    infoOf<CommandLong>("COMMAND_LONG"),
    infoOf<CommandAck>("COMMAND_ACK"),
    infoOf<FileTransferProtocol>("FILE_TRANSFER_PROTOCOL"),
    infoOf<StatusText>("STATUSTEXT"),
};

template <typename T>
std::optional<Message> decodeAs(const Frame& f)
{
    T m;
    Reader r(std::span<const std::uint8_t>(f.payload.data(), T::kMaxLen));
    decode(r, m);
    return Message{m};
}

struct ResultName {
    const char* name;
    const char* description;
};

// MAV_MISSION_RESULT, common.xml: entry names and descriptions, by value.
constexpr std::array<ResultName, kMavMissionResultCount> kMissionResults = {{
    {"MAV_MISSION_ACCEPTED", "Mission accepted OK."},
    {"MAV_MISSION_ERROR", "Generic error / not accepting mission commands at all right now."},
    {"MAV_MISSION_UNSUPPORTED_FRAME", "Coordinate frame is not supported."},
    {"MAV_MISSION_UNSUPPORTED", "Command is not supported."},
    {"MAV_MISSION_NO_SPACE", "Mission items exceed storage space."},
    {"MAV_MISSION_INVALID", "One of the parameters has an invalid value."},
    {"MAV_MISSION_INVALID_PARAM1", "param1 has an invalid value."},
    {"MAV_MISSION_INVALID_PARAM2", "param2 has an invalid value."},
    {"MAV_MISSION_INVALID_PARAM3", "param3 has an invalid value."},
    {"MAV_MISSION_INVALID_PARAM4", "param4 has an invalid value."},
    {"MAV_MISSION_INVALID_PARAM5_X", "x / param5 has an invalid value."},
    {"MAV_MISSION_INVALID_PARAM6_Y", "y / param6 has an invalid value."},
    {"MAV_MISSION_INVALID_PARAM7", "z / param7 has an invalid value."},
    {"MAV_MISSION_INVALID_SEQUENCE", "Mission item received out of sequence."},
    {"MAV_MISSION_DENIED", "Not accepting any mission commands from this communication partner."},
    {"MAV_MISSION_OPERATION_CANCELLED", "Current mission operation cancelled (e.g. mission upload, mission download)."},
}};

// MAV_RESULT, common.xml.
constexpr std::array<const char*, 11> kResults = {
    "MAV_RESULT_ACCEPTED", "MAV_RESULT_TEMPORARILY_REJECTED", "MAV_RESULT_DENIED", "MAV_RESULT_UNSUPPORTED",
    "MAV_RESULT_FAILED", "MAV_RESULT_IN_PROGRESS", "MAV_RESULT_CANCELLED", "MAV_RESULT_COMMAND_LONG_ONLY",
    "MAV_RESULT_COMMAND_INT_ONLY", "MAV_RESULT_COMMAND_UNSUPPORTED_MAV_FRAME", "MAV_RESULT_NOT_IN_CONTROL",
};

}  // namespace

bool operator==(const MissionItemInt& a, const MissionItemInt& b)
{
    const auto bits = [](float f) { return std::bit_cast<std::uint32_t>(f); };
    return bits(a.param1) == bits(b.param1) && bits(a.param2) == bits(b.param2) && bits(a.param3) == bits(b.param3)
        && bits(a.param4) == bits(b.param4) && a.x == b.x && a.y == b.y && bits(a.z) == bits(b.z) && a.seq == b.seq
        && a.command == b.command && a.targetSystem == b.targetSystem && a.targetComponent == b.targetComponent
        && a.frame == b.frame && a.current == b.current && a.autocontinue == b.autocontinue
        && a.missionType == b.missionType;
}

QString StatusText::textString() const
{
    const auto end = std::find(text.begin(), text.end(), '\0');
    return QString::fromUtf8(text.data(), static_cast<qsizetype>(end - text.begin()));
}

void StatusText::setText(const QString& s)
{
    text.fill('\0');
    QByteArray utf8 = s.toUtf8();
    // Cut at a character boundary so the receiver never sees half a UTF-8 sequence.
    qsizetype n = std::min<qsizetype>(utf8.size(), static_cast<qsizetype>(text.size()));
    while (n > 0 && n < utf8.size() && (static_cast<unsigned char>(utf8[n]) & 0xC0) == 0x80)
        --n;
    std::memcpy(text.data(), utf8.constData(), static_cast<std::size_t>(n));
}

QString toString(MavMissionResult r)
{
    const auto i = static_cast<std::size_t>(r);
    if (i < kMissionResults.size())
        return QString::fromLatin1(kMissionResults[i].name);
    return QCoreApplication::translate("sp::RobotLink", "MAV_MISSION_RESULT %1").arg(static_cast<int>(r));
}

QString describe(MavMissionResult r)
{
    const auto i = static_cast<std::size_t>(r);
    if (i < kMissionResults.size())
        return QString::fromLatin1(kMissionResults[i].description);
    return QCoreApplication::translate("sp::RobotLink", "An unknown mission result (%1).").arg(static_cast<int>(r));
}

std::optional<MavMissionResult> missionResultFromString(const QString& name)
{
    const QString upper = name.trimmed().toUpper();
    for (std::size_t i = 0; i < kMissionResults.size(); ++i) {
        const QString full = QString::fromLatin1(kMissionResults[i].name);
        if (upper == full || QStringLiteral("MAV_MISSION_") + upper == full)
            return static_cast<MavMissionResult>(i);
    }
    return std::nullopt;
}

QString toString(MavResult r)
{
    const auto i = static_cast<std::size_t>(r);
    if (i < kResults.size())
        return QString::fromLatin1(kResults[i]);
    return QCoreApplication::translate("sp::RobotLink", "MAV_RESULT %1").arg(static_cast<int>(r));
}

std::span<const MessageInfo> messageTable() { return kTable; }

const MessageInfo* findMessage(std::uint32_t msgid)
{
    const auto it = std::lower_bound(kTable.begin(), kTable.end(), msgid,
                                     [](const MessageInfo& m, std::uint32_t id) { return m.id < id; });
    return it != kTable.end() && it->id == msgid ? &*it : nullptr;
}

std::uint32_t messageId(const Message& m)
{
    return std::visit([](const auto& x) { return std::decay_t<decltype(x)>::kId; }, m);
}

const char* messageName(const Message& m)
{
    const MessageInfo* info = findMessage(messageId(m));
    return info ? info->name : "";
}

Bytes encodePayload(const Message& m)
{
    return std::visit([](const auto& x) { return encode(x); }, m);
}

std::optional<Message> decodeMessage(const Frame& f)
{
    switch (f.msgid) {
    case Heartbeat::kId: return decodeAs<Heartbeat>(f);
    case GlobalPositionInt::kId: return decodeAs<GlobalPositionInt>(f);
    case MissionCurrent::kId: return decodeAs<MissionCurrent>(f);
    case MissionRequestList::kId: return decodeAs<MissionRequestList>(f);
    case MissionCount::kId: return decodeAs<MissionCount>(f);
    case MissionClearAll::kId: return decodeAs<MissionClearAll>(f);
    case MissionItemReached::kId: return decodeAs<MissionItemReached>(f);
    case MissionAck::kId: return decodeAs<MissionAck>(f);
    case MissionRequestInt::kId: return decodeAs<MissionRequestInt>(f);
    case MissionItemInt::kId: return decodeAs<MissionItemInt>(f);
    case CommandLong::kId: return decodeAs<CommandLong>(f);
    case CommandAck::kId: return decodeAs<CommandAck>(f);
    case FileTransferProtocol::kId: return decodeAs<FileTransferProtocol>(f);
    case StatusText::kId: return decodeAs<StatusText>(f);
    default: return std::nullopt;
    }
}

Bytes encodeMessage(FrameEncoder& encoder, const Message& m)
{
    const std::uint32_t id = messageId(m);
    const MessageInfo* info = findMessage(id);
    const Bytes payload = encodePayload(m);
    return encoder.encode(id, info->crcExtra, payload);
}

}  // namespace sp::mavlink
