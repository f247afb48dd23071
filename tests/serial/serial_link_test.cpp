// The link over real ptys: UploadSession and the upload command against robot-sim, the demo and a
// 600-item mission verified, MISSION_START telemetry, and the errors a user sees.

#include "serial_harness.h"

#include "link/mission_items.h"
#include "mission/demo.h"
#include "mission/mission_file.h"

#include <QJsonObject>

namespace sp::serialtest {
namespace {

using namespace sp::mavlink;

struct CliRun {
    int exitCode = -1;
    QByteArray out;
    QByteArray err;
};

CliRun cli(const QStringList& args)
{
    QProcess p;
    p.start(QStringLiteral(STRIPPILOT_CLI), args);
    // The event loop keeps running so that a robot-sim of this process keeps being served.
    spinUntil([&] { return p.state() == QProcess::NotRunning; }, 180000);
    EXPECT_EQ(p.state(), QProcess::NotRunning) << "strippilot-cli did not finish";
    p.waitForFinished(1000);
    CliRun r;
    r.exitCode = p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -1;
    r.out = p.readAllStandardOutput();
    r.err = p.readAllStandardError();
    return r;
}

QJsonObject parseJson(const CliRun& r)
{
    QJsonParseError e{};
    const QJsonDocument doc = QJsonDocument::fromJson(r.out, &e);
    EXPECT_EQ(e.error, QJsonParseError::NoError) << r.out.toStdString() << r.err.toStdString();
    return doc.object();
}

/// The demo mission written by the plan command, in `pty`'s directory.
QString demoFile(const PtyPair& pty)
{
    const QString path = pty.path(QStringLiteral("demo.json"));
    const auto mission = demoMission();
    EXPECT_TRUE(mission.has_value());
    EXPECT_TRUE(saveMission(*mission, path).has_value());
    return path;
}

std::vector<MissionItemInt> itemsOfFile(const QString& path, double tolerance)
{
    const auto mission = loadMission(path);
    EXPECT_TRUE(mission.has_value());
    MissionItemsOptions o;
    o.chordToleranceM = tolerance;
    const auto items = missionToItems(*mission, o);
    EXPECT_TRUE(items.has_value());
    return items ? items->items : std::vector<MissionItemInt>{};
}

TEST(SerialPorts, baudRatesAndListing)
{
    const auto rates = commonBaudRates();
    ASSERT_GE(rates.size(), 2U);
    EXPECT_EQ(rates[0], 57600);
    EXPECT_EQ(rates[1], 115200);
    for (const SerialPortInfo& p : availableSerialPorts())
        EXPECT_FALSE(p.systemLocation.isEmpty()) << p.name.toStdString();
}

TEST(SerialPorts, openingAMissingPortIsAClearError)
{
    MavlinkLink link;
    const auto r = link.open(QStringLiteral("/nonexistent/ttyNOPE"), 115200);
    ASSERT_FALSE(r.has_value());
    EXPECT_TRUE(r.error().message.contains(QLatin1String("/nonexistent/ttyNOPE"))) << r.error().message.toStdString();
    EXPECT_FALSE(link.isOpen());

    // A session on a closed link ends at once, failed, with a reason.
    UploadSession session(link, makeItems(5), TransferConfig{});
    session.start();
    ASSERT_TRUE(session.isFinished());
    EXPECT_FALSE(session.result()->verified);
    EXPECT_FALSE(session.result()->reason.isEmpty());
}

TEST(SerialUpload, demoMissionVerifiedByTheUploadCommand)
{
    PtyPair pty;
    ASSERT_TRUE(pty.waitReady());
    RobotSim robot(pty.a(), pty.path(QStringLiteral("kept.json")), {});
    ASSERT_TRUE(robot.waitReady()) << robot.stderrText().toStdString();
    const QString mission = demoFile(pty);

    const CliRun r = cli({QStringLiteral("upload"), QStringLiteral("--mission"), mission, QStringLiteral("--port"), pty.b(),
                          QStringLiteral("--json")});
    EXPECT_EQ(r.exitCode, 0) << r.err.toStdString();
    const QJsonObject o = parseJson(r);
    EXPECT_EQ(o.keys(), (QStringList{QStringLiteral("crc_errors"), QStringLiteral("items"), QStringLiteral("reason"),
                                     QStringLiteral("result"), QStringLiteral("retries"), QStringLiteral("seconds")}));
    EXPECT_EQ(o.value(QStringLiteral("result")).toString(), QStringLiteral("verified"));
    const auto sent = itemsOfFile(mission, 0.02);
    EXPECT_EQ(o.value(QStringLiteral("items")).toInt(), static_cast<int>(sent.size()));
    EXPECT_EQ(o.value(QStringLiteral("crc_errors")).toInt(), 0);
    EXPECT_TRUE(r.err.contains("reading back")) << r.err.toStdString();
    const auto kept = robot.keptMission();
    ASSERT_TRUE(kept.has_value());
    EXPECT_TRUE(sameMission(*kept, sent));
}

TEST(SerialUpload, sixHundredItemsVerified)
{
    PtyPair pty;
    ASSERT_TRUE(pty.waitReady());
    RobotSim robot(pty.a(), pty.path(QStringLiteral("kept.json")), {});
    ASSERT_TRUE(robot.waitReady());
    const QString mission = demoFile(pty);
    // A 30 um chord tolerance samples the demo into about 600 items.
    const CliRun r = cli({QStringLiteral("upload"), QStringLiteral("--mission"), mission, QStringLiteral("--port"), pty.b(),
                          QStringLiteral("--tolerance"), QStringLiteral("0.00003"), QStringLiteral("--json")});
    EXPECT_EQ(r.exitCode, 0) << r.err.toStdString();
    const QJsonObject o = parseJson(r);
    EXPECT_EQ(o.value(QStringLiteral("result")).toString(), QStringLiteral("verified"));
    const auto sent = itemsOfFile(mission, 0.00003);
    EXPECT_GE(sent.size(), 580U);
    EXPECT_LE(sent.size(), 700U);
    EXPECT_EQ(o.value(QStringLiteral("items")).toInt(), static_cast<int>(sent.size()));
    const auto kept = robot.keptMission();
    ASSERT_TRUE(kept.has_value());
    EXPECT_TRUE(sameMission(*kept, sent));
}

TEST(SerialUpload, missionFileByFtpAndTooManyItems)
{
    PtyPair pty;
    ASSERT_TRUE(pty.waitReady());
    RobotSim robot(pty.a(), pty.path(QStringLiteral("kept.json")), {});
    ASSERT_TRUE(robot.waitReady());
    const QString mission = demoFile(pty);
    CliRun r = cli({QStringLiteral("upload"), QStringLiteral("--mission"), mission, QStringLiteral("--port"), pty.b(),
                    QStringLiteral("--ftp")});
    EXPECT_EQ(r.exitCode, 0) << r.err.toStdString();
    EXPECT_TRUE(r.out.contains("CRC32 matches")) << r.out.toStdString();
    EXPECT_TRUE(r.err.contains("mission file by FTP")) << r.err.toStdString();

    // --ignore-home (for ArduPilot) still verifies against a robot that keeps item 0 as sent.
    r = cli({QStringLiteral("upload"), QStringLiteral("--mission"), mission, QStringLiteral("--port"), pty.b(),
             QStringLiteral("--ignore-home")});
    EXPECT_EQ(r.exitCode, 0) << r.err.toStdString();

    // More items than the limit: exit 1 before anything is sent, with a tolerance that would fit.
    r = cli({QStringLiteral("upload"), QStringLiteral("--mission"), mission, QStringLiteral("--port"), pty.b(),
             QStringLiteral("--item-limit"), QStringLiteral("10"), QStringLiteral("--json")});
    EXPECT_EQ(r.exitCode, 1);
    const QJsonObject o = parseJson(r);
    EXPECT_EQ(o.value(QStringLiteral("result")).toString(), QStringLiteral("failed"));
    EXPECT_EQ(o.value(QStringLiteral("items")).toInt(), 0);
    EXPECT_TRUE(o.value(QStringLiteral("reason")).toString().contains(QLatin1String("10")))
        << o.value(QStringLiteral("reason")).toString().toStdString();

    // Bad usage: exit 2.
    r = cli({QStringLiteral("upload"), QStringLiteral("--port"), pty.b()});
    EXPECT_EQ(r.exitCode, 2);
    r = cli({QStringLiteral("robot-sim"), QStringLiteral("--port"), pty.a(), QStringLiteral("--reject-with"),
             QStringLiteral("NOT_A_RESULT")});
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_TRUE(r.err.contains("NOT_A_RESULT")) << r.err.toStdString();
}

TEST(SerialUpload, missingPortFailsWithExitOne)
{
    QTemporaryDir dir;
    const auto mission = demoMission();
    ASSERT_TRUE(mission.has_value());
    const QString path = dir.filePath(QStringLiteral("demo.json"));
    ASSERT_TRUE(saveMission(*mission, path).has_value());
    const CliRun r = cli({QStringLiteral("upload"), QStringLiteral("--mission"), path, QStringLiteral("--port"),
                          dir.filePath(QStringLiteral("no-such-tty")), QStringLiteral("--json")});
    EXPECT_EQ(r.exitCode, 1);
    const QJsonObject o = parseJson(r);
    EXPECT_EQ(o.value(QStringLiteral("result")).toString(), QStringLiteral("failed"));
    EXPECT_TRUE(o.value(QStringLiteral("reason")).toString().contains(QLatin1String("no-such-tty")));
}

TEST(SerialRobot, missionStartStreamsTelemetry)
{
    PtyPair pty;
    ASSERT_TRUE(pty.waitReady());
    RobotSim robot(pty.a(), pty.path(QStringLiteral("kept.json")), {});
    ASSERT_TRUE(robot.waitReady());
    MavlinkLink link;
    ASSERT_TRUE(link.open(pty.b(), 115200).has_value());

    int heartbeats = 0;
    int positions = 0;
    int reached = 0;
    std::optional<CommandAck> ack;
    std::optional<MissionCurrent> current;
    std::optional<GlobalPositionInt> lastPosition;
    QObject::connect(&link, &MavlinkLink::messageReceived, [&](const Message& m, std::uint8_t sysid, std::uint8_t) {
        EXPECT_EQ(sysid, 1);
        if (const auto* h = std::get_if<Heartbeat>(&m)) {
            EXPECT_EQ(h->type, MavType::GroundRover);
            ++heartbeats;
        } else if (const auto* g = std::get_if<GlobalPositionInt>(&m)) {
            ++positions;
            lastPosition = *g;
        } else if (const auto* a = std::get_if<CommandAck>(&m)) {
            ack = *a;
        } else if (const auto* c = std::get_if<MissionCurrent>(&m)) {
            current = *c;
        } else if (std::holds_alternative<MissionItemReached>(m)) {
            ++reached;
        }
    });

    // MISSION_START without a mission is denied.
    CommandLong start;
    start.command = MavCmd::MissionStart;
    start.targetSystem = 1;
    start.targetComponent = 1;
    link.send(start);
    ASSERT_TRUE(spinUntil([&] { return ack.has_value(); }, 5000));
    EXPECT_EQ(ack->result, MavResult::Denied);
    ack.reset();

    // Waypoints 0.5 m apart at 0.5 m/s: one is reached every second.
    const auto items = makeItems(8);
    UploadSession session(link, items, TransferConfig{});
    session.start();
    ASSERT_TRUE(spinUntil([&] { return session.isFinished(); }, 60000));
    ASSERT_TRUE(session.result()->verified) << session.result()->reason.toStdString();

    link.send(start);
    ASSERT_TRUE(spinUntil([&] { return ack.has_value() && positions >= 12 && reached >= 1; }, 20000))
        << positions << " positions, " << reached << " reached";
    EXPECT_EQ(ack->command, MavCmd::MissionStart);
    EXPECT_EQ(ack->result, MavResult::Accepted);
    ASSERT_TRUE(current.has_value());
    EXPECT_EQ(current->total, items.size());
    EXPECT_GE(heartbeats, 1);
    // The robot is on the mission's line, between home and the last waypoint (1e-7 deg steps).
    ASSERT_TRUE(lastPosition.has_value());
    EXPECT_GE(lastPosition->lat, items.front().x - 2);
    EXPECT_LE(lastPosition->lat, items.back().x + 2);
    EXPECT_GE(lastPosition->lon, items.front().y - 2);
    EXPECT_LE(lastPosition->lon, items.back().y + 2);
}

TEST(SerialRobot, missionStartDrivesTheFtpMissionFileWithTheSimulator)
{
    PtyPair pty;
    ASSERT_TRUE(pty.waitReady());
    RobotSim robot(pty.a(), pty.path(QStringLiteral("kept.json")), {});
    ASSERT_TRUE(robot.waitReady());
    const QString mission = demoFile(pty);
    const CliRun r = cli({QStringLiteral("upload"), QStringLiteral("--mission"), mission, QStringLiteral("--port"), pty.b(),
                          QStringLiteral("--ftp")});
    ASSERT_EQ(r.exitCode, 0) << r.err.toStdString();
    const auto items = itemsOfFile(mission, 0.02);

    MavlinkLink link;
    ASSERT_TRUE(link.open(pty.b(), 115200).has_value());
    std::optional<CommandAck> ack;
    std::vector<GlobalPositionInt> positions;
    QObject::connect(&link, &MavlinkLink::messageReceived, [&](const Message& m, std::uint8_t, std::uint8_t) {
        if (const auto* a = std::get_if<CommandAck>(&m))
            ack = *a;
        else if (const auto* g = std::get_if<GlobalPositionInt>(&m))
            positions.push_back(*g);
    });
    CommandLong start;
    start.command = MavCmd::MissionStart;
    start.targetSystem = 1;
    start.targetComponent = 1;
    link.send(start);
    ASSERT_TRUE(spinUntil([&] { return ack.has_value() && positions.size() >= 10; }, 30000));
    EXPECT_EQ(ack->result, MavResult::Accepted);
    robot.stop();
    EXPECT_TRUE(robot.stderrText().contains("simulated closed-loop"));
    // The simulated robot starts at home: within 1e-5 deg (about 1 m) of item 0.
    EXPECT_NEAR(positions.front().lat, items.front().x, 100);
    EXPECT_NEAR(positions.front().lon, items.front().y, 100);
}

}  // namespace
}  // namespace sp::serialtest
