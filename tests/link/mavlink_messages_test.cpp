#include "link/mavlink_frame.h"
#include "link/mavlink_messages.h"
#include "link/mavlink_parser.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <map>
#include <random>
#include <string>
#include <vector>

namespace sp::mavlink {
namespace {

// The field lists of message_definitions/v1.0/{minimal,standard,common}.xml of mavlink/mavlink
// (commit de1e078a3a7c53c9262a95b7417959a0f8bf4150), in XML declaration order, exactly as
// written there (type attribute, name attribute, whether the field follows <extensions/>).
struct XmlField {
    std::string type;
    std::string name;
    bool extension = false;
};
struct XmlMessage {
    std::string name;
    std::uint32_t id = 0;
    std::string file;
    std::vector<XmlField> fields;
};

const std::vector<XmlMessage>& xmlMessages()
{
    static const std::vector<XmlMessage> all = {
    {"HEARTBEAT", 0, "minimal.xml", {
        {"uint8_t", "type", false},
        {"uint8_t", "autopilot", false},
        {"uint8_t", "base_mode", false},
        {"uint32_t", "custom_mode", false},
        {"uint8_t", "system_status", false},
        {"uint8_t_mavlink_version", "mavlink_version", false},
    }},
    {"GLOBAL_POSITION_INT", 33, "standard.xml", {
        {"uint32_t", "time_boot_ms", false},
        {"int32_t", "lat", false},
        {"int32_t", "lon", false},
        {"int32_t", "alt", false},
        {"int32_t", "relative_alt", false},
        {"int16_t", "vx", false},
        {"int16_t", "vy", false},
        {"int16_t", "vz", false},
        {"uint16_t", "hdg", false},
    }},
    {"MISSION_CURRENT", 42, "common.xml", {
        {"uint16_t", "seq", false},
        {"uint16_t", "total", true},
        {"uint8_t", "mission_state", true},
        {"uint8_t", "mission_mode", true},
        {"uint32_t", "mission_id", true},
        {"uint32_t", "fence_id", true},
        {"uint32_t", "rally_points_id", true},
    }},
    {"MISSION_REQUEST_LIST", 43, "common.xml", {
        {"uint8_t", "target_system", false},
        {"uint8_t", "target_component", false},
        {"uint8_t", "mission_type", true},
    }},
    {"MISSION_COUNT", 44, "common.xml", {
        {"uint8_t", "target_system", false},
        {"uint8_t", "target_component", false},
        {"uint16_t", "count", false},
        {"uint8_t", "mission_type", true},
        {"uint32_t", "opaque_id", true},
    }},
    {"MISSION_CLEAR_ALL", 45, "common.xml", {
        {"uint8_t", "target_system", false},
        {"uint8_t", "target_component", false},
        {"uint8_t", "mission_type", true},
    }},
    {"MISSION_ITEM_REACHED", 46, "common.xml", {
        {"uint16_t", "seq", false},
    }},
    {"MISSION_ACK", 47, "common.xml", {
        {"uint8_t", "target_system", false},
        {"uint8_t", "target_component", false},
        {"uint8_t", "type", false},
        {"uint8_t", "mission_type", true},
        {"uint32_t", "opaque_id", true},
    }},
    {"MISSION_REQUEST_INT", 51, "common.xml", {
        {"uint8_t", "target_system", false},
        {"uint8_t", "target_component", false},
        {"uint16_t", "seq", false},
        {"uint8_t", "mission_type", true},
    }},
    {"MISSION_ITEM_INT", 73, "common.xml", {
        {"uint8_t", "target_system", false},
        {"uint8_t", "target_component", false},
        {"uint16_t", "seq", false},
        {"uint8_t", "frame", false},
        {"uint16_t", "command", false},
        {"uint8_t", "current", false},
        {"uint8_t", "autocontinue", false},
        {"float", "param1", false},
        {"float", "param2", false},
        {"float", "param3", false},
        {"float", "param4", false},
        {"int32_t", "x", false},
        {"int32_t", "y", false},
        {"float", "z", false},
        {"uint8_t", "mission_type", true},
    }},
    {"COMMAND_LONG", 76, "common.xml", {
        {"uint8_t", "target_system", false},
        {"uint8_t", "target_component", false},
        {"uint16_t", "command", false},
        {"uint8_t", "confirmation", false},
        {"float", "param1", false},
        {"float", "param2", false},
        {"float", "param3", false},
        {"float", "param4", false},
        {"float", "param5", false},
        {"float", "param6", false},
        {"float", "param7", false},
    }},
    {"COMMAND_ACK", 77, "common.xml", {
        {"uint16_t", "command", false},
        {"uint8_t", "result", false},
        {"uint8_t", "progress", true},
        {"int32_t", "result_param2", true},
        {"uint8_t", "target_system", true},
        {"uint8_t", "target_component", true},
    }},
    {"FILE_TRANSFER_PROTOCOL", 110, "common.xml", {
        {"uint8_t", "target_network", false},
        {"uint8_t", "target_system", false},
        {"uint8_t", "target_component", false},
        {"uint8_t[251]", "payload", false},
    }},
    {"STATUSTEXT", 253, "common.xml", {
        {"uint8_t", "severity", false},
        {"char[50]", "text", false},
        {"uint16_t", "id", true},
        {"uint8_t", "chunk_seq", true},
    }},
    };
    return all;
}

// A field as mavgen sees it: base type, array length (0 for a scalar), size of one element.
struct WireField {
    std::string type;
    std::string name;
    int arrayLength = 0;
    int elementSize = 0;
    bool extension = false;
};

WireField wireField(const XmlField& f)
{
    WireField w{f.type, f.name, 0, 0, f.extension};
    if (const auto open = w.type.find('['); open != std::string::npos) {
        w.arrayLength = std::stoi(w.type.substr(open + 1));
        w.type = w.type.substr(0, open);
    }
    if (w.type == "uint8_t_mavlink_version")  // mavparse: a uint8_t the library fills in
        w.type = "uint8_t";
    static const std::map<std::string, int> sizes = {
        {"char", 1}, {"int8_t", 1}, {"uint8_t", 1}, {"int16_t", 2}, {"uint16_t", 2}, {"int32_t", 4},
        {"uint32_t", 4}, {"float", 4}, {"int64_t", 8}, {"uint64_t", 8}, {"double", 8}};
    w.elementSize = sizes.at(w.type);
    return w;
}

// Wire order: base fields stably sorted by element size, largest first; then extensions in
// declaration order (mavlink-devguide serialization.md, "Field Reordering").
std::vector<WireField> wireOrder(const XmlMessage& m)
{
    std::vector<WireField> base;
    std::vector<WireField> ext;
    for (const XmlField& f : m.fields)
        (f.extension ? ext : base).push_back(wireField(f));
    std::stable_sort(base.begin(), base.end(),
                     [](const WireField& a, const WireField& b) { return a.elementSize > b.elementSize; });
    base.insert(base.end(), ext.begin(), ext.end());
    return base;
}

void accumulate(const std::string& s, std::uint16_t& crc)
{
    for (char c : s)
        crc = crcAccumulate(static_cast<std::uint8_t>(c), crc);
}

// mavgen's message_checksum: CRC-16/MCRF4XX over "NAME ", then "type name " of every base field in
// wire order, plus the array length byte for arrays; the two bytes xor-folded.
std::uint8_t crcExtraFromXml(const XmlMessage& m)
{
    std::uint16_t crc = kCrcInit;
    accumulate(m.name + " ", crc);
    for (const WireField& f : wireOrder(m)) {
        if (f.extension)
            continue;
        accumulate(f.type + " ", crc);
        accumulate(f.name + " ", crc);
        if (f.arrayLength > 0)
            crc = crcAccumulate(static_cast<std::uint8_t>(f.arrayLength), crc);
    }
    return static_cast<std::uint8_t>((crc & 0xFF) ^ (crc >> 8));
}

std::map<std::string, int> offsets(const XmlMessage& m)
{
    std::map<std::string, int> out;
    int at = 0;
    for (const WireField& f : wireOrder(m)) {
        out[f.name] = at;
        at += f.elementSize * std::max(1, f.arrayLength);
    }
    out["<end>"] = at;
    return out;
}

const XmlMessage& xml(const std::string& name)
{
    for (const XmlMessage& m : xmlMessages())
        if (m.name == name)
            return m;
    throw std::logic_error("no such message in the test table: " + name);
}

TEST(MavlinkMessages, CrcExtraComputedFromTheXmlMatchesTheTable)
{
    ASSERT_EQ(xmlMessages().size(), messageTable().size());
    for (const XmlMessage& m : xmlMessages()) {
        const MessageInfo* info = findMessage(m.id);
        ASSERT_NE(info, nullptr) << m.name;
        EXPECT_EQ(std::string(info->name), m.name);
        EXPECT_EQ(static_cast<int>(info->crcExtra), static_cast<int>(crcExtraFromXml(m))) << m.name << " (" << m.file << ")";
        int baseLen = 0;
        for (const WireField& f : wireOrder(m))
            if (!f.extension)
                baseLen += f.elementSize * std::max(1, f.arrayLength);
        EXPECT_EQ(info->baseLen, baseLen) << m.name;
        EXPECT_EQ(info->maxLen, offsets(m).at("<end>")) << m.name;
    }
}

TEST(MavlinkMessages, PublishedCrcExtras)
{
    // The values generated headers publish (MAVLINK_MESSAGE_CRCS); also checked against the XML above.
    const std::map<std::uint32_t, int> published = {{0, 50}, {33, 104}, {42, 28}, {43, 132}, {44, 221},
                                                    {45, 232}, {46, 11}, {47, 153}, {51, 196}, {73, 38},
                                                    {76, 152}, {77, 143}, {110, 84}, {253, 83}};
    for (const auto& [id, extra] : published) {
        const MessageInfo* info = findMessage(id);
        ASSERT_NE(info, nullptr) << id;
        EXPECT_EQ(info->crcExtra, extra) << info->name;
    }
    EXPECT_EQ(findMessage(1), nullptr);
    EXPECT_EQ(findMessage(0xFFFFFF), nullptr);
}

template <typename T>
std::uint32_t readLe(const Bytes& b, int at, int size)
{
    std::uint32_t v = 0;
    for (int i = 0; i < size; ++i)
        v |= static_cast<std::uint32_t>(b.at(static_cast<std::size_t>(at + i))) << (8 * i);
    return v;
}

TEST(MavlinkMessages, MissionItemIntFieldsSitAtTheXmlWireOffsets)
{
    const auto at = offsets(xml("MISSION_ITEM_INT"));
    MissionItemInt m;
    m.param1 = 1.5F;
    m.param4 = -2.25F;
    m.x = 226000001;
    m.y = -1204000002;
    m.z = 3.0F;
    m.seq = 0x0203;
    m.command = MavCmd::DoChangeSpeed;
    m.targetSystem = 9;
    m.targetComponent = 8;
    m.frame = MavFrame::GlobalRelativeAltInt;
    m.current = 1;
    m.autocontinue = 1;
    m.missionType = MavMissionType::Rally;
    const Bytes b = encodePayload(m);
    ASSERT_EQ(static_cast<int>(b.size()), at.at("<end>"));
    EXPECT_EQ(readLe<std::uint32_t>(b, at.at("param1"), 4), std::bit_cast<std::uint32_t>(1.5F));
    EXPECT_EQ(readLe<std::uint32_t>(b, at.at("param4"), 4), std::bit_cast<std::uint32_t>(-2.25F));
    EXPECT_EQ(static_cast<std::int32_t>(readLe<std::uint32_t>(b, at.at("x"), 4)), 226000001);
    EXPECT_EQ(static_cast<std::int32_t>(readLe<std::uint32_t>(b, at.at("y"), 4)), -1204000002);
    EXPECT_EQ(readLe<std::uint32_t>(b, at.at("z"), 4), std::bit_cast<std::uint32_t>(3.0F));
    EXPECT_EQ(readLe<std::uint32_t>(b, at.at("seq"), 2), 0x0203u);
    EXPECT_EQ(readLe<std::uint32_t>(b, at.at("command"), 2), 178u);
    EXPECT_EQ(b[static_cast<std::size_t>(at.at("target_system"))], 9);
    EXPECT_EQ(b[static_cast<std::size_t>(at.at("target_component"))], 8);
    EXPECT_EQ(b[static_cast<std::size_t>(at.at("frame"))], 6);
    EXPECT_EQ(b[static_cast<std::size_t>(at.at("current"))], 1);
    EXPECT_EQ(b[static_cast<std::size_t>(at.at("autocontinue"))], 1);
    EXPECT_EQ(b[static_cast<std::size_t>(at.at("mission_type"))], 2);
}

TEST(MavlinkMessages, OtherMessagesFollowTheXmlWireOffsets)
{
    {
        const auto at = offsets(xml("HEARTBEAT"));
        Heartbeat m;
        m.customMode = 0x01020304;
        m.type = MavType::GroundRover;
        m.systemStatus = MavState::Standby;
        const Bytes b = encodePayload(m);
        EXPECT_EQ(readLe<std::uint32_t>(b, at.at("custom_mode"), 4), 0x01020304u);
        EXPECT_EQ(b[static_cast<std::size_t>(at.at("type"))], 10);
        EXPECT_EQ(b[static_cast<std::size_t>(at.at("system_status"))], 3);
        EXPECT_EQ(b[static_cast<std::size_t>(at.at("mavlink_version"))], 3);
    }
    {
        const auto at = offsets(xml("GLOBAL_POSITION_INT"));
        GlobalPositionInt m;
        m.lat = 226543210;
        m.hdg = 35999;
        m.vz = -5;
        const Bytes b = encodePayload(m);
        EXPECT_EQ(readLe<std::uint32_t>(b, at.at("lat"), 4), 226543210u);
        EXPECT_EQ(readLe<std::uint32_t>(b, at.at("hdg"), 2), 35999u);
        EXPECT_EQ(readLe<std::uint32_t>(b, at.at("vz"), 2), 0xFFFBu);
    }
    {
        const auto at = offsets(xml("MISSION_COUNT"));
        MissionCount m;
        m.count = 700;
        m.missionType = MavMissionType::Fence;
        m.opaqueId = 0xA0B0C0D0;
        const Bytes b = encodePayload(m);
        EXPECT_EQ(readLe<std::uint32_t>(b, at.at("count"), 2), 700u);
        EXPECT_EQ(b[static_cast<std::size_t>(at.at("mission_type"))], 1);
        EXPECT_EQ(readLe<std::uint32_t>(b, at.at("opaque_id"), 4), 0xA0B0C0D0u);
    }
    {
        const auto at = offsets(xml("MISSION_ACK"));
        MissionAck m;
        m.type = MavMissionResult::InvalidSequence;
        m.opaqueId = 77;
        const Bytes b = encodePayload(m);
        EXPECT_EQ(b[static_cast<std::size_t>(at.at("type"))], 13);
        EXPECT_EQ(readLe<std::uint32_t>(b, at.at("opaque_id"), 4), 77u);
    }
    {
        const auto at = offsets(xml("STATUSTEXT"));
        StatusText m;
        m.severity = MavSeverity::Warning;
        m.setText(QStringLiteral("row 3"));
        m.id = 0x1234;
        m.chunkSeq = 2;
        const Bytes b = encodePayload(m);
        EXPECT_EQ(b[static_cast<std::size_t>(at.at("severity"))], 4);
        EXPECT_EQ(b[static_cast<std::size_t>(at.at("text"))], 'r');
        EXPECT_EQ(readLe<std::uint32_t>(b, at.at("id"), 2), 0x1234u);
        EXPECT_EQ(b[static_cast<std::size_t>(at.at("chunk_seq"))], 2);
    }
    {
        const auto at = offsets(xml("COMMAND_LONG"));
        CommandLong m;
        m.param[6] = 7.0F;
        m.command = MavCmd::MissionStart;
        m.confirmation = 1;
        const Bytes b = encodePayload(m);
        EXPECT_EQ(readLe<std::uint32_t>(b, at.at("param7"), 4), std::bit_cast<std::uint32_t>(7.0F));
        EXPECT_EQ(readLe<std::uint32_t>(b, at.at("command"), 2), 300u);
        EXPECT_EQ(b[static_cast<std::size_t>(at.at("confirmation"))], 1);
    }
    {
        const auto at = offsets(xml("COMMAND_ACK"));
        CommandAck m;
        m.result = MavResult::Denied;
        m.resultParam2 = -3;
        m.targetComponent = 190;
        const Bytes b = encodePayload(m);
        EXPECT_EQ(readLe<std::uint32_t>(b, at.at("command"), 2), 300u);
        EXPECT_EQ(b[static_cast<std::size_t>(at.at("result"))], 2);
        EXPECT_EQ(readLe<std::uint32_t>(b, at.at("result_param2"), 4), 0xFFFFFFFDu);
        EXPECT_EQ(b[static_cast<std::size_t>(at.at("target_component"))], 190);
    }
    {
        const auto at = offsets(xml("FILE_TRANSFER_PROTOCOL"));
        FileTransferProtocol m;
        m.targetSystem = 1;
        m.payload[250] = 0xEE;
        const Bytes b = encodePayload(m);
        EXPECT_EQ(b[static_cast<std::size_t>(at.at("target_system"))], 1);
        EXPECT_EQ(b[static_cast<std::size_t>(at.at("payload") + 250)], 0xEE);
    }
    {
        const auto at = offsets(xml("MISSION_CURRENT"));
        MissionCurrent m;
        m.seq = 5;
        m.total = 600;
        m.rallyPointsId = 0x11223344;
        const Bytes b = encodePayload(m);
        EXPECT_EQ(readLe<std::uint32_t>(b, at.at("total"), 2), 600u);
        EXPECT_EQ(readLe<std::uint32_t>(b, at.at("rally_points_id"), 4), 0x11223344u);
    }
}

// Random values for every field of every message survive encode -> frame -> parse -> decode.
template <typename T>
T randomMessage(std::mt19937& rng);

std::uint32_t u32(std::mt19937& rng) { return static_cast<std::uint32_t>(rng()); }
template <typename E>
E e8(std::mt19937& rng) { return static_cast<E>(static_cast<std::uint8_t>(rng())); }
float f32(std::mt19937& rng) { return std::uniform_real_distribution<float>(-1e6F, 1e6F)(rng); }

std::vector<Message> randomMessages(std::mt19937& rng)
{
    Heartbeat hb{u32(rng), e8<MavType>(rng), e8<MavAutopilot>(rng), static_cast<std::uint8_t>(rng()),
                 e8<MavState>(rng), static_cast<std::uint8_t>(rng())};
    GlobalPositionInt gp{u32(rng), static_cast<std::int32_t>(rng()), static_cast<std::int32_t>(rng()),
                         static_cast<std::int32_t>(rng()), static_cast<std::int32_t>(rng()),
                         static_cast<std::int16_t>(rng()), static_cast<std::int16_t>(rng()),
                         static_cast<std::int16_t>(rng()), static_cast<std::uint16_t>(rng())};
    MissionCurrent mc{static_cast<std::uint16_t>(rng()), static_cast<std::uint16_t>(rng()),
                      static_cast<std::uint8_t>(rng()), static_cast<std::uint8_t>(rng()), u32(rng), u32(rng), u32(rng)};
    MissionRequestList rl{static_cast<std::uint8_t>(rng()), static_cast<std::uint8_t>(rng()), e8<MavMissionType>(rng)};
    MissionCount cnt{static_cast<std::uint16_t>(rng()), static_cast<std::uint8_t>(rng()),
                     static_cast<std::uint8_t>(rng()), e8<MavMissionType>(rng), u32(rng)};
    MissionClearAll ca{static_cast<std::uint8_t>(rng()), static_cast<std::uint8_t>(rng()), e8<MavMissionType>(rng)};
    MissionItemReached ir{static_cast<std::uint16_t>(rng())};
    MissionAck ack{static_cast<std::uint8_t>(rng()), static_cast<std::uint8_t>(rng()), e8<MavMissionResult>(rng),
                   e8<MavMissionType>(rng), u32(rng)};
    MissionRequestInt rq{static_cast<std::uint16_t>(rng()), static_cast<std::uint8_t>(rng()),
                         static_cast<std::uint8_t>(rng()), e8<MavMissionType>(rng)};
    MissionItemInt it;
    it.param1 = f32(rng);
    it.param2 = f32(rng);
    it.param3 = f32(rng);
    it.param4 = f32(rng);
    it.x = static_cast<std::int32_t>(rng());
    it.y = static_cast<std::int32_t>(rng());
    it.z = f32(rng);
    it.seq = static_cast<std::uint16_t>(rng());
    it.command = static_cast<MavCmd>(static_cast<std::uint16_t>(rng()));
    it.targetSystem = static_cast<std::uint8_t>(rng());
    it.targetComponent = static_cast<std::uint8_t>(rng());
    it.frame = e8<MavFrame>(rng);
    it.current = static_cast<std::uint8_t>(rng());
    it.autocontinue = static_cast<std::uint8_t>(rng());
    it.missionType = e8<MavMissionType>(rng);
    CommandLong cl;
    for (float& p : cl.param)
        p = f32(rng);
    cl.command = static_cast<MavCmd>(static_cast<std::uint16_t>(rng()));
    cl.targetSystem = static_cast<std::uint8_t>(rng());
    cl.targetComponent = static_cast<std::uint8_t>(rng());
    cl.confirmation = static_cast<std::uint8_t>(rng());
    CommandAck ca2{static_cast<MavCmd>(static_cast<std::uint16_t>(rng())), e8<MavResult>(rng),
                   static_cast<std::uint8_t>(rng()), static_cast<std::int32_t>(rng()), static_cast<std::uint8_t>(rng()),
                   static_cast<std::uint8_t>(rng())};
    FileTransferProtocol ftp;
    ftp.targetNetwork = static_cast<std::uint8_t>(rng());
    ftp.targetSystem = static_cast<std::uint8_t>(rng());
    ftp.targetComponent = static_cast<std::uint8_t>(rng());
    for (auto& b : ftp.payload)
        b = static_cast<std::uint8_t>(rng());
    StatusText st;
    st.severity = e8<MavSeverity>(rng);
    for (char& c : st.text)
        c = static_cast<char>('a' + rng() % 26);
    st.id = static_cast<std::uint16_t>(rng());
    st.chunkSeq = static_cast<std::uint8_t>(rng());
    return {hb, gp, mc, rl, cnt, ca, ir, ack, rq, it, cl, ca2, ftp, st};
}

TEST(MavlinkMessages, EveryMessageRoundTripsThroughFrameAndParser)
{
    std::mt19937 rng(20261213);
    FrameEncoder enc(1, 1);
    MavlinkParser parser;
    for (int round = 0; round < 200; ++round) {
        const std::vector<Message> sent = randomMessages(rng);
        std::vector<Message> got;
        for (const Message& m : sent) {
            const Bytes frame = encodeMessage(enc, m);
            parser.feed(frame, [&](const Frame& f) {
                auto decoded = decodeMessage(f);
                ASSERT_TRUE(decoded.has_value());
                got.push_back(*decoded);
            });
        }
        ASSERT_EQ(got.size(), sent.size());
        for (std::size_t i = 0; i < sent.size(); ++i)
            EXPECT_TRUE(got[i] == sent[i]) << messageName(sent[i]) << " in round " << round;
    }
    EXPECT_EQ(parser.stats().crcErrors, 0u);
    EXPECT_EQ(parser.stats().bytesSkipped, 0u);
}

TEST(MavlinkMessages, TruncatedExtensionsDecodeAsZero)
{
    // An older sender without the extension fields: MISSION_ACK of 3 bytes.
    Frame f;
    f.msgid = MissionAck::kId;
    f.payloadLen = 3;
    f.payload[0] = 1;
    f.payload[1] = 1;
    f.payload[2] = static_cast<std::uint8_t>(MavMissionResult::NoSpace);
    auto m = decodeMessage(f);
    ASSERT_TRUE(m.has_value());
    const auto& ack = std::get<MissionAck>(*m);
    EXPECT_EQ(ack.type, MavMissionResult::NoSpace);
    EXPECT_EQ(ack.missionType, MavMissionType::Mission);
    EXPECT_EQ(ack.opaqueId, 0u);

    // And our own all-default COUNT goes out as count's low byte only.
    FrameEncoder enc;
    MissionCount c;
    c.count = 5;
    const Bytes bytes = encodeMessage(enc, c);
    EXPECT_EQ(bytes[1], 1);
}

TEST(MavlinkMessages, EveryMissionResultHasItsXmlName)
{
    for (int i = 0; i < kMavMissionResultCount; ++i) {
        const auto r = static_cast<MavMissionResult>(i);
        const QString name = toString(r);
        EXPECT_TRUE(name.startsWith(QStringLiteral("MAV_MISSION_"))) << name.toStdString();
        EXPECT_TRUE(describe(r).endsWith(QLatin1Char('.')));
        EXPECT_EQ(missionResultFromString(name), r);
        EXPECT_EQ(missionResultFromString(name.mid(12).toLower()), r);
    }
    EXPECT_EQ(toString(MavMissionResult::NoSpace), QStringLiteral("MAV_MISSION_NO_SPACE"));
    EXPECT_EQ(toString(MavMissionResult::OperationCancelled), QStringLiteral("MAV_MISSION_OPERATION_CANCELLED"));
    EXPECT_EQ(toString(static_cast<MavMissionResult>(99)), QStringLiteral("MAV_MISSION_RESULT 99"));
    EXPECT_FALSE(missionResultFromString(QStringLiteral("NOPE")).has_value());
    EXPECT_EQ(toString(MavResult::NotInControl), QStringLiteral("MAV_RESULT_NOT_IN_CONTROL"));
}

TEST(MavlinkMessages, StatusTextCutsAtFiftyBytesOnACharacterBoundary)
{
    StatusText st;
    st.setText(QString(49, QLatin1Char('x')) + QStringLiteral("\u00e9"));  // 49 + 2 UTF-8 bytes
    EXPECT_EQ(st.textString(), QString(49, QLatin1Char('x')));
    st.setText(QStringLiteral("Upload verified"));
    EXPECT_EQ(st.textString(), QStringLiteral("Upload verified"));
}

TEST(MavlinkMessages, EnumValuesFromTheXml)
{
    EXPECT_EQ(static_cast<int>(MavFrame::GlobalRelativeAltInt), 6);
    EXPECT_EQ(static_cast<int>(MavCmd::NavWaypoint), 16);
    EXPECT_EQ(static_cast<int>(MavCmd::DoChangeSpeed), 178);
    EXPECT_EQ(static_cast<int>(MavCmd::MissionStart), 300);
    EXPECT_EQ(static_cast<int>(MavType::GroundRover), 10);
    EXPECT_EQ(static_cast<int>(MavAutopilot::Invalid), 8);
    EXPECT_EQ(static_cast<int>(MavMissionType::All), 255);
    EXPECT_EQ(static_cast<int>(MavResult::NotInControl), 10);
    EXPECT_EQ(static_cast<int>(SpeedType::Groundspeed), 1);
}

}  // namespace
}  // namespace sp::mavlink
