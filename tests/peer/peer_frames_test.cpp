// Every message StripPilot speaks, checked field for field by an independent implementation:
// frames StripPilot encodes are decoded by node-mavlink (decode_frames.mjs), and frames node-mavlink
// encodes (encode_frames.mjs) are decoded by StripPilot's parser.

#include "peer_harness.h"
#include "peer_json.h"

#include "link/mavlink_frame.h"
#include "link/mavlink_ftp.h"
#include "link/mavlink_parser.h"

#include <QJsonArray>

#include <limits>
#include <set>

namespace sp::peertest {
namespace {

using namespace sp::mavlink;

/// One or more of every message, with distinctive values: negative numbers, the ends of the
/// types' ranges, full and short strings, a full FTP payload and one mostly zeros, and payloads
/// that lose trailing zeros (extensions and more) to truncation.
std::vector<Message> distinctiveMessages()
{
    std::vector<Message> out;
    Heartbeat hb;
    hb.customMode = 0xDEADBEEF;
    hb.type = MavType::GroundRover;
    hb.autopilot = MavAutopilot::ArduPilotMega;
    hb.baseMode = mode_flag::kSafetyArmed | mode_flag::kAutoEnabled | mode_flag::kCustomModeEnabled;
    hb.systemStatus = MavState::Critical;
    out.emplace_back(hb);

    GlobalPositionInt pos;
    pos.timeBootMs = std::numeric_limits<std::uint32_t>::max();
    pos.lat = -338765432;
    pos.lon = 1512345678;
    pos.alt = -12345;
    pos.relativeAlt = std::numeric_limits<std::int32_t>::max();
    pos.vx = std::numeric_limits<std::int16_t>::min();
    pos.vy = std::numeric_limits<std::int16_t>::max();
    pos.vz = -1;
    pos.hdg = 35999;
    out.emplace_back(pos);

    MissionCurrent current;
    current.seq = 65535;
    current.total = 700;
    current.missionState = 3;
    current.missionMode = 1;
    current.missionId = 0x12345678;
    current.fenceId = 0xFFFFFFFF;
    current.rallyPointsId = 7;
    out.emplace_back(current);
    MissionCurrent shortCurrent;  // every extension zero: truncated to 1 byte
    shortCurrent.seq = 5;
    out.emplace_back(shortCurrent);

    MissionRequestList list;
    list.targetSystem = 1;
    list.targetComponent = 1;
    out.emplace_back(list);
    list.missionType = MavMissionType::All;
    out.emplace_back(list);

    MissionCount count;
    count.count = 597;
    count.targetSystem = 1;
    count.targetComponent = 1;
    count.missionType = MavMissionType::Fence;
    count.opaqueId = 0xCAFEBABE;
    out.emplace_back(count);

    MissionClearAll clear;
    clear.targetSystem = 200;
    clear.targetComponent = 190;
    clear.missionType = MavMissionType::Rally;
    out.emplace_back(clear);

    MissionItemReached reached;
    reached.seq = 54321;
    out.emplace_back(reached);

    MissionAck ack;
    ack.targetSystem = 255;
    ack.targetComponent = 190;
    ack.type = MavMissionResult::NoSpace;
    ack.opaqueId = 0x01020304;  // after a zero mission_type: nothing may be truncated
    out.emplace_back(ack);

    MissionRequestInt request;
    request.seq = 42;
    request.targetSystem = 255;
    request.targetComponent = 190;
    out.emplace_back(request);

    MissionItemInt item;
    item.param1 = 1.5F;
    item.param2 = -0.25F;
    item.param3 = -0.0F;
    item.param4 = std::numeric_limits<float>::quiet_NaN();
    item.x = -338765432;
    item.y = -1799999999;
    item.z = 12.75F;
    item.seq = 699;
    item.command = MavCmd::DoChangeSpeed;
    item.targetSystem = 1;
    item.targetComponent = 1;
    item.frame = MavFrame::GlobalRelativeAltInt;
    item.current = 1;
    item.autocontinue = 1;
    item.missionType = MavMissionType::Fence;
    out.emplace_back(item);
    MissionItemInt home;  // as missionToItems makes item 0
    home.x = 226512345;
    home.y = 1205012345;
    home.targetSystem = 1;
    home.targetComponent = 1;
    out.emplace_back(home);

    CommandLong command;
    command.param = {1.0F, -2.0F, 3.5F, std::numeric_limits<float>::quiet_NaN(), 1e30F, -1e-30F,
                     std::numeric_limits<float>::max()};
    command.command = MavCmd::MissionStart;
    command.targetSystem = 1;
    command.targetComponent = 1;
    command.confirmation = 255;
    out.emplace_back(command);

    CommandAck commandAck;
    commandAck.command = static_cast<MavCmd>(65535);
    commandAck.result = MavResult::Denied;
    commandAck.progress = 100;
    commandAck.resultParam2 = -123456789;
    commandAck.targetSystem = 255;
    commandAck.targetComponent = 190;
    out.emplace_back(commandAck);
    CommandAck shortAck;  // extensions zero: truncated to 2 bytes
    shortAck.command = MavCmd::MissionStart;
    shortAck.result = MavResult::InProgress;
    out.emplace_back(shortAck);

    FileTransferProtocol full;
    full.targetNetwork = 3;
    full.targetSystem = 1;
    full.targetComponent = 1;
    for (std::size_t i = 0; i < full.payload.size(); ++i)
        full.payload[i] = static_cast<std::uint8_t>((i * 7 + 3) & 0xFF);
    out.emplace_back(full);
    ftp::Packet write;  // a real FTP write of 5 bytes: the rest of the 251 are zeros and truncated
    write.seq = 513;
    write.session = 2;
    write.opcode = ftp::Opcode::WriteFile;
    write.offset = 0x00010200;
    const std::array<std::uint8_t, 5> data{0x7B, 0x22, 0x70, 0xFF, 0x01};
    write.setData(data);
    FileTransferProtocol partial;
    partial.targetSystem = 1;
    partial.targetComponent = 1;
    partial.payload = write.encode();
    out.emplace_back(partial);

    StatusText longText;
    longText.severity = MavSeverity::Warning;
    longText.setText(QStringLiteral("Front left wheel 4.2 deg off; steering recalibrated"));  // 51: cut to 50, no NUL
    longText.id = 0xBEEF;
    longText.chunkSeq = 3;
    out.emplace_back(longText);
    StatusText shortText;
    shortText.severity = MavSeverity::Emergency;  // a zero first byte, kept
    shortText.setText(QStringLiteral("Motor 25 \u00B0C"));  // UTF-8; node-mavlink reads one character per byte
    out.emplace_back(shortText);
    return out;
}

std::set<std::uint32_t> idsOf(const std::vector<Message>& messages)
{
    std::set<std::uint32_t> ids;
    for (const Message& m : messages)
        ids.insert(messageId(m));
    return ids;
}

QJsonObject frameJson(const Message& m, const Bytes& frame)
{
    QJsonObject o = toJson(m);
    o.insert(QStringLiteral("msgid"), static_cast<int>(messageId(m)));
    o.insert(QStringLiteral("seq"), frame[4]);
    o.insert(QStringLiteral("sysid"), frame[5]);
    o.insert(QStringLiteral("compid"), frame[6]);
    o.insert(QStringLiteral("len"), frame[1]);
    return o;
}

bool writeFile(const QString& path, const QByteArray& bytes)
{
    QFile f(path);
    return f.open(QIODevice::WriteOnly) && f.write(bytes) == bytes.size();
}

class PeerFrames : public ::testing::Test {
protected:
    QTemporaryDir dir_;
    QString path(const char* name) const { return dir_.filePath(QLatin1String(name)); }
};

TEST_F(PeerFrames, everyMessageIsCovered)
{
    // Every message of StripPilot's table is among the distinctive ones.
    const auto ids = idsOf(distinctiveMessages());
    for (const MessageInfo& info : messageTable())
        EXPECT_TRUE(ids.contains(info.id)) << info.name;
    EXPECT_EQ(ids.size(), messageTable().size());
}

TEST_F(PeerFrames, strippilotFramesDecodeFieldForFieldInNodeMavlink)
{
    const auto messages = distinctiveMessages();
    QByteArray bin("\x01\x02garbage before the first frame", 32);
    QJsonArray expected;
    FrameEncoder ground;                // 255/190, as the upload sends
    FrameEncoder robot(1, 1);           // the robot-side messages from a rover's ids
    for (int i = 0; i < 250; ++i)       // sequence numbers wrap on the way
        (void)ground.encode(Heartbeat::kId, Heartbeat::kCrcExtra, encodePayload(Heartbeat{}));
    int corrupted = 0;
    for (std::size_t i = 0; i < messages.size(); ++i) {
        const Message& m = messages[i];
        const Bytes frame = encodeMessage(i % 3 == 1 ? robot : ground, m);
        bin.append(reinterpret_cast<const char*>(frame.data()), static_cast<qsizetype>(frame.size()));
        expected.append(frameJson(m, frame));
        if (i == 1 || i == 8) {
            // The same frame with one payload bit flipped, then one checksummed with a wrong
            // CRC_EXTRA: node-mavlink must reject both.
            Bytes bad = frame;
            bad[kHeaderLen] ^= 0x04;
            bin.append(reinterpret_cast<const char*>(bad.data()), static_cast<qsizetype>(bad.size()));
            const Bytes payload = encodePayload(m);
            const auto* info = findMessage(messageId(m));
            ASSERT_NE(info, nullptr);
            const Bytes wrong = encodeFrame(frame[4], frame[5], frame[6], info->id,
                                            static_cast<std::uint8_t>(info->crcExtra ^ 0x10), payload);
            bin.append(reinterpret_cast<const char*>(wrong.data()), static_cast<qsizetype>(wrong.size()));
            corrupted += 2;
        }
    }
    const QJsonObject doc{{"frames", expected}, {"crc_failures", corrupted}};
    ASSERT_TRUE(writeFile(path("frames.bin"), bin));
    ASSERT_TRUE(writeFile(path("expected.json"), QJsonDocument(doc).toJson()));

    const ProcessRun r = runNode(QStringLiteral("decode_frames.mjs"), {path("frames.bin"), path("expected.json")});
    EXPECT_EQ(r.exitCode, 0) << r.out.toStdString() << r.err.toStdString();
    const auto summary = parseObject(r.out);
    ASSERT_TRUE(summary.has_value()) << r.out.toStdString() << r.err.toStdString();
    EXPECT_EQ(summary->value(QStringLiteral("decoded")).toInt(), static_cast<int>(messages.size()));
    EXPECT_EQ(summary->value(QStringLiteral("crc_failures")).toInt(), corrupted);
    EXPECT_EQ(summary->value(QStringLiteral("mismatches")).toArray(), QJsonArray{});

    // The comparison is not vacuous: one field changed in what StripPilot claims to have sent
    // is reported, by name.
    QJsonArray tampered = expected;
    QJsonObject pos = tampered[1].toObject();
    QJsonObject posFields = pos.value(QStringLiteral("fields")).toObject();
    posFields.insert(QStringLiteral("vz"), -2);
    pos.insert(QStringLiteral("fields"), posFields);
    tampered[1] = pos;
    ASSERT_TRUE(writeFile(path("tampered.json"),
                          QJsonDocument(QJsonObject{{"frames", tampered}, {"crc_failures", corrupted}}).toJson()));
    const ProcessRun t = runNode(QStringLiteral("decode_frames.mjs"), {path("frames.bin"), path("tampered.json")});
    EXPECT_EQ(t.exitCode, 1) << t.out.toStdString();
    EXPECT_TRUE(t.out.contains("field vz decodes as -1, StripPilot sent -2")) << t.out.toStdString();
}

TEST_F(PeerFrames, nodeMavlinkFramesDecodeFieldForFieldInStripPilot)
{
    const ProcessRun r = runNode(QStringLiteral("encode_frames.mjs"), {path("node.bin"), path("node.json")});
    ASSERT_EQ(r.exitCode, 0) << r.err.toStdString();
    QFile binFile(path("node.bin"));
    ASSERT_TRUE(binFile.open(QIODevice::ReadOnly));
    const QByteArray bin = binFile.readAll();
    QFile jsonFile(path("node.json"));
    ASSERT_TRUE(jsonFile.open(QIODevice::ReadOnly));
    const auto doc = parseObject(jsonFile.readAll());
    ASSERT_TRUE(doc.has_value());
    const QJsonArray expected = doc->value(QStringLiteral("frames")).toArray();

    MavlinkParser parser;
    std::vector<Frame> got;
    parser.feed(std::span(reinterpret_cast<const std::uint8_t*>(bin.constData()), static_cast<std::size_t>(bin.size())),
                [&](const Frame& f) { got.push_back(f); });
    const ParserStats& s = parser.stats();
    EXPECT_EQ(s.crcErrors, 0U);
    EXPECT_EQ(s.unknownIds, 0U);
    EXPECT_EQ(s.invalidLength, 0U);
    EXPECT_EQ(s.bytesSkipped, 0U);
    ASSERT_EQ(got.size(), static_cast<std::size_t>(expected.size()));

    std::set<std::uint32_t> ids;
    for (std::size_t i = 0; i < got.size(); ++i) {
        const QJsonObject want = expected[static_cast<qsizetype>(i)].toObject();
        const Frame& f = got[i];
        const std::string where = "frame " + std::to_string(i) + " (" + want.value(QStringLiteral("name")).toString().toStdString() + ")";
        EXPECT_EQ(f.msgid, static_cast<std::uint32_t>(want.value(QStringLiteral("msgid")).toInt())) << where;
        EXPECT_EQ(f.seq, want.value(QStringLiteral("seq")).toInt()) << where;
        EXPECT_EQ(f.sysid, want.value(QStringLiteral("sysid")).toInt()) << where;
        EXPECT_EQ(f.compid, want.value(QStringLiteral("compid")).toInt()) << where;
        EXPECT_EQ(f.payloadLen, want.value(QStringLiteral("len")).toInt()) << where;
        const auto m = decodeMessage(f);
        ASSERT_TRUE(m.has_value()) << where;
        ids.insert(messageId(*m));
        const QJsonObject decoded = toJson(*m);
        EXPECT_EQ(decoded.value(QStringLiteral("name")), want.value(QStringLiteral("name"))) << where;
        const QJsonObject gotFields = decoded.value(QStringLiteral("fields")).toObject();
        const QJsonObject wantFields = want.value(QStringLiteral("fields")).toObject();
        EXPECT_EQ(gotFields.keys(), wantFields.keys()) << where;
        for (const QString& key : wantFields.keys())
            EXPECT_EQ(gotFields.value(key), wantFields.value(key))
                << where << " field " << key.toStdString() << ": StripPilot decoded "
                << QJsonDocument(QJsonArray{gotFields.value(key)}).toJson(QJsonDocument::Compact).toStdString()
                << ", node-mavlink sent "
                << QJsonDocument(QJsonArray{wantFields.value(key)}).toJson(QJsonDocument::Compact).toStdString();
    }
    EXPECT_EQ(ids, idsOf(distinctiveMessages())) << "node-mavlink's frames must cover every message";
}

}  // namespace
}  // namespace sp::peertest
