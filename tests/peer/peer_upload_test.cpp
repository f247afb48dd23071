// StripPilot's upload against an independent MAVLink implementation: robot_peer.mjs (node-mavlink)
// behind a socat pty decodes and CRC-checks every frame strippilot-cli sends and answers the
// mission protocol. The upload must verify, and the peer's stored mission must equal, field for
// field, the items StripPilot computed.

#include "peer_harness.h"
#include "peer_json.h"

#include "link/mavlink_frame.h"
#include "link/mission_items.h"
#include "mission/demo.h"
#include "mission/mission_file.h"
#include "serial/mavlink_link.h"

#include <QJsonArray>

#include <utility>

namespace sp::peertest {
namespace {

using namespace sp::mavlink;

QString demoFile(const Peer& peer)
{
    return serialtest::writeDemoMission(peer.path(QStringLiteral("demo.json")));
}

/// The items strippilot-cli sends for `path`: missionToItems, numbered, addressed to robot 1/1.
std::vector<MissionItemInt> sentItems(const QString& path, double tolerance)
{
    std::vector<MissionItemInt> out = serialtest::missionItemsOfFile(path, tolerance);
    for (std::size_t i = 0; i < out.size(); ++i) {
        out[i].seq = static_cast<std::uint16_t>(i);
        out[i].targetSystem = 1;
        out[i].targetComponent = 1;
    }
    return out;
}

int frames(const QJsonObject& report, const char* name)
{
    return report.value(QStringLiteral("frames")).toObject().value(QLatin1String(name)).toInt();
}

/// Uploads `mission` with `tolerance` and checks the CLI's result and the peer's report.
void uploadAndCompare(Peer& peer, const QString& mission, double tolerance)
{
    const ProcessRun r = runCli({QStringLiteral("upload"), QStringLiteral("--mission"), mission, QStringLiteral("--port"),
                          peer.port(), QStringLiteral("--tolerance"), QString::number(tolerance, 'g', 17),
                          QStringLiteral("--json")});
    EXPECT_EQ(r.exitCode, 0) << r.err.toStdString();
    const auto result = parseObject(r.out);
    ASSERT_TRUE(result.has_value()) << r.out.toStdString() << r.err.toStdString();
    EXPECT_EQ(result->value(QStringLiteral("result")).toString(), QStringLiteral("verified"))
        << result->value(QStringLiteral("reason")).toString().toStdString();
    EXPECT_EQ(result->value(QStringLiteral("crc_errors")).toInt(), 0);
    EXPECT_EQ(result->value(QStringLiteral("retries")).toInt(), 0) << "a pty loses nothing: every retry is a missed answer";

    const auto sent = sentItems(mission, tolerance);
    ASSERT_FALSE(sent.empty());
    EXPECT_EQ(result->value(QStringLiteral("items")).toInt(), static_cast<int>(sent.size()));

    const auto report = peer.stop();
    ASSERT_TRUE(report.has_value()) << "the peer wrote no report: " << peer.stderrText().toStdString();
    const int n = static_cast<int>(sent.size());
    // Every frame StripPilot sent passed node-mavlink's CRC check with node-mavlink's CRC_EXTRA.
    EXPECT_EQ(report->value(QStringLiteral("crc_failures")).toInt(), 0);
    EXPECT_EQ(report->value(QStringLiteral("splitter")).toObject().value(QStringLiteral("invalid")).toInt(), 0);
    EXPECT_EQ(report->value(QStringLiteral("unknown_messages")).toInt(), 0);
    EXPECT_EQ(report->value(QStringLiteral("splitter")).toObject().value(QStringLiteral("unknown")).toInt(), 0);
    EXPECT_EQ(report->value(QStringLiteral("not_v2")).toInt(), 0);
    EXPECT_EQ(report->value(QStringLiteral("signed")).toInt(), 0);
    EXPECT_EQ(report->value(QStringLiteral("seq_gaps")).toInt(), 0) << "frames were lost between StripPilot and the peer";
    EXPECT_EQ(report->value(QStringLiteral("not_addressed")).toInt(), 0);
    EXPECT_EQ(report->value(QStringLiteral("duplicate_items")).toInt(), 0);
    EXPECT_EQ(report->value(QStringLiteral("senders")).toArray(), (QJsonArray{QStringLiteral("255/190")}));
    EXPECT_EQ(report->value(QStringLiteral("protocol_errors")).toArray(), QJsonArray{})
        << QJsonDocument(report->value(QStringLiteral("protocol_errors")).toArray()).toJson().toStdString();
    // The sequence of the mission protocol: one COUNT, every item once, one read-back of every
    // item, our ACCEPTED, and StripPilot's ACK ending the read-back.
    EXPECT_EQ(frames(*report, "MISSION_COUNT"), 1);
    EXPECT_EQ(frames(*report, "MISSION_ITEM_INT"), n);
    EXPECT_EQ(frames(*report, "MISSION_REQUEST_LIST"), 1);
    EXPECT_EQ(frames(*report, "MISSION_REQUEST_INT"), n);
    EXPECT_EQ(report->value(QStringLiteral("acks_sent")).toArray(), (QJsonArray{QStringLiteral("ACCEPTED")}));
    // StripPilot's ACK that ends the read-back, exactly once: strippilot-cli flushes the port
    // before it closes it (MavlinkLink::flush).
    const QJsonArray acks = report->value(QStringLiteral("acks_received")).toArray();
    EXPECT_EQ(acks, (QJsonArray{QStringLiteral("ACCEPTED")}));
    EXPECT_EQ(frames(*report, "MISSION_ACK"), 1);
    EXPECT_EQ(report->value(QStringLiteral("read_backs")).toInt(), 1);

    // The stored mission, as node-mavlink decoded it, field for field.
    const QJsonArray items = report->value(QStringLiteral("items")).toArray();
    ASSERT_EQ(items.size(), n);
    int different = 0;
    for (int i = 0; i < n; ++i) {
        const QJsonObject want = fields(sent[static_cast<std::size_t>(i)]);
        const QJsonObject got = items[i].toObject();
        if (got != want && ++different <= 3)
            ADD_FAILURE() << "item " << i << ": the peer stored " << QJsonDocument(got).toJson(QJsonDocument::Compact).toStdString()
                          << ", StripPilot computed " << QJsonDocument(want).toJson(QJsonDocument::Compact).toStdString();
    }
    EXPECT_EQ(different, 0);
}

TEST(PeerUpload, demoMissionVerifiedByNodeMavlink)
{
    Peer peer;
    ASSERT_TRUE(peer.waitReady()) << peer.stderrText().toStdString();
    uploadAndCompare(peer, demoFile(peer), 0.02);
}

/// A mission of `rows` rows of the demo field's size (4.4 m long, 3.6 m apart, driven in
/// alternate directions), planned by strippilot-cli with the demo's settings.
QString rowsFile(const Peer& peer, int rows)
{
    QByteArray csv("name,lat,lon,alt_m,fix,hdop\n");
    for (int k = 0; k < rows; ++k) {
        const double lon = 120.606151819 + 0.000035 * k;
        const double south = 22.646492796;
        const double north = 22.646532795;
        const double first = k % 2 == 0 ? south : north;
        const double second = k % 2 == 0 ? north : south;
        for (const auto& [suffix, lat] : {std::pair{"a", first}, std::pair{"b", second}})
            csv += QStringLiteral("r%1%2,%3,%4,23.5,rtk-fixed,0.6\n")
                       .arg(k)
                       .arg(QLatin1String(suffix))
                       .arg(lat, 0, 'f', 9)
                       .arg(lon, 0, 'f', 9)
                       .toLatin1();
    }
    const QString anchors = peer.path(QStringLiteral("rows.csv"));
    QFile f(anchors);
    EXPECT_TRUE(f.open(QIODevice::WriteOnly) && f.write(csv) == csv.size());
    f.close();
    const QString mission = peer.path(QStringLiteral("rows.json"));
    const ProcessRun r = runCli({QStringLiteral("plan"), QStringLiteral("--anchors"), anchors, QStringLiteral("--field"),
                                 QStringLiteral(STRIPPILOT_SOURCE_DIR "/resources/demo/pingtung-demo-settings.json"),
                                 QStringLiteral("--path-style"), QStringLiteral("paper-spline"), QStringLiteral("--out"), mission});
    EXPECT_EQ(r.exitCode, 0) << r.err.toStdString();
    return mission;
}

TEST(PeerUpload, sixHundredItemsVerifiedByNodeMavlink)
{
    Peer peer;
    ASSERT_TRUE(peer.waitReady()) << peer.stderrText().toStdString();
    // 29 rows sample into about 600 items at the default 2 cm (a finer tolerance on the demo
    // would too, but its sampling takes seconds).
    const QString mission = rowsFile(peer, 29);
    const auto n = sentItems(mission, 0.02).size();
    ASSERT_GE(n, 580U);
    ASSERT_LE(n, 700U);
    uploadAndCompare(peer, mission, 0.02);
}

// The peer's CRC check is real: frames with a flipped payload bit or checksummed with a wrong
// CRC_EXTRA are rejected and counted, and the good frames around them still get through.
TEST(PeerUpload, corruptedFramesAreRejectedByThePeer)
{
    Peer peer;
    ASSERT_TRUE(peer.waitReady()) << peer.stderrText().toStdString();
    MavlinkLink link;
    ASSERT_TRUE(link.open(peer.port(), 115200).has_value());
    int counts = 0;
    QObject::connect(&link, &MavlinkLink::messageReceived, [&](const Message& m, std::uint8_t, std::uint8_t) {
        if (std::holds_alternative<MissionCount>(m))
            ++counts;
    });

    Heartbeat hb;
    hb.customMode = 0x11223344;
    Bytes flipped = link.frame(hb);
    flipped[kHeaderLen + 1] ^= 0x01;  // one bit of custom_mode
    const Bytes payload = encodePayload(hb);
    const Bytes wrongExtra = encodeFrame(7, link.systemId(), link.componentId(), Heartbeat::kId,
                                         static_cast<std::uint8_t>(Heartbeat::kCrcExtra + 1), payload);
    link.send(hb);
    link.writeBytes(flipped);
    link.writeBytes(wrongExtra);
    link.send(hb);
    MissionRequestList list;
    list.targetSystem = 1;
    list.targetComponent = 1;
    link.send(list);
    // The peer answers the request after it has read everything before it.
    ASSERT_TRUE(spinUntil([&] { return counts > 0; }, 5000)) << peer.stderrText().toStdString();
    link.close();

    const auto report = peer.stop();
    ASSERT_TRUE(report.has_value()) << peer.stderrText().toStdString();
    EXPECT_EQ(report->value(QStringLiteral("crc_failures")).toInt(), 2);
    EXPECT_EQ(report->value(QStringLiteral("splitter")).toObject().value(QStringLiteral("invalid")).toInt(), 2);
    EXPECT_GE(frames(*report, "HEARTBEAT"), 2);
    EXPECT_EQ(frames(*report, "MISSION_REQUEST_LIST"), 1);
    EXPECT_EQ(report->value(QStringLiteral("read_backs")).toInt(), 1);
}

}  // namespace
}  // namespace sp::peertest
