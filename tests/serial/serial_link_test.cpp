// The link over real ptys: UploadSession and the upload command against robot-sim, the demo and a
// 600-item mission verified, MISSION_START telemetry, and the errors a user sees.

#include "serial_harness.h"

#include "link/mission_items.h"
#include "link/mission_server.h"
#include "mission/demo.h"
#include "mission/mission_file.h"

#include <QJsonObject>

#include <csignal>
#include <sys/types.h>

namespace sp::serialtest {
namespace {

using namespace sp::mavlink;

using CliRun = ProcessRun;

CliRun cli(const QStringList& args)
{
    return runProcess(QStringLiteral(STRIPPILOT_CLI), args, {}, 180000);
}

QJsonObject parseJson(const CliRun& r)
{
    QJsonParseError e{};
    const QJsonDocument doc = QJsonDocument::fromJson(r.out, &e);
    EXPECT_EQ(e.error, QJsonParseError::NoError) << r.out.toStdString() << r.err.toStdString();
    return doc.object();
}

/// The demo mission, in `pty`'s directory.
QString demoFile(const PtyPair& pty)
{
    return writeDemoMission(pty.path(QStringLiteral("demo.json")));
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

/// The upload command (--json) sending the demo mission at chord tolerance `tolerance` (m) to
/// robot-sim started with `robotArgs`, on a pty pair of its own.
struct DemoUpload {
    CliRun run;
    QJsonObject json;
    std::vector<MissionItemInt> sent;                      // the items the mission makes
    std::optional<std::vector<MissionItemInt>> kept;       // the emulator's mission afterwards
    QByteArray robotErr;
};

DemoUpload uploadDemo(const QString& tolerance, const QStringList& robotArgs = {})
{
    DemoUpload d;
    PtyPair pty;
    if (!pty.waitReady()) {
        ADD_FAILURE() << "socat did not make its ptys";
        return d;
    }
    RobotSim robot(pty.a(), pty.path(QStringLiteral("kept.json")), robotArgs);
    if (!robot.waitReady()) {
        ADD_FAILURE() << "robot-sim did not start: " << robot.stderrText().toStdString();
        return d;
    }
    const QString mission = demoFile(pty);
    d.run = cli({QStringLiteral("upload"), QStringLiteral("--mission"), mission, QStringLiteral("--port"), pty.b(),
                 QStringLiteral("--tolerance"), tolerance, QStringLiteral("--json")});
    d.json = parseJson(d.run);
    d.sent = missionItemsOfFile(mission, tolerance.toDouble());
    d.kept = robot.keptMission();
    robot.stop();
    d.robotErr = robot.stderrText();
    return d;
}

/// Exit 0, "verified", the item count, and the emulator holding exactly the items sent.
void expectVerified(const DemoUpload& d)
{
    EXPECT_EQ(d.run.exitCode, 0) << d.run.err.toStdString();
    EXPECT_EQ(d.json.value(QStringLiteral("result")).toString(), QStringLiteral("verified"))
        << d.json.value(QStringLiteral("reason")).toString().toStdString();
    EXPECT_EQ(d.json.value(QStringLiteral("items")).toInt(), static_cast<int>(d.sent.size()));
    ASSERT_TRUE(d.kept.has_value());
    EXPECT_TRUE(sameMission(*d.kept, d.sent));
}

TEST(SerialUpload, demoMissionVerifiedByTheUploadCommand)
{
    const DemoUpload d = uploadDemo(QStringLiteral("0.02"));
    expectVerified(d);
    // The fields of issue 5 exactly, and "restarts".
    EXPECT_EQ(d.json.keys(), (QStringList{QStringLiteral("crc_errors"), QStringLiteral("items"), QStringLiteral("reason"),
                                          QStringLiteral("restarts"), QStringLiteral("result"), QStringLiteral("retries"),
                                          QStringLiteral("seconds")}));
    EXPECT_EQ(d.json.value(QStringLiteral("crc_errors")).toInt(), 0);
    EXPECT_EQ(d.json.value(QStringLiteral("restarts")).toInt(), 0);
    EXPECT_TRUE(d.run.err.contains("reading back")) << d.run.err.toStdString();
}

TEST(SerialUpload, sixHundredItemsVerified)
{
    // A 30 um chord tolerance samples the demo into about 600 items.
    const DemoUpload d = uploadDemo(QStringLiteral("0.00003"));
    expectVerified(d);
    EXPECT_GE(d.sent.size(), 580U);
    EXPECT_LE(d.sent.size(), 700U);
}

TEST(SerialUpload, rebootAfter50ItemsIsRestartedAndVerified)
{
    // At 3 mm the demo needs more than 50 items; the emulator reboots after 50 of them, losing the
    // upload, and the upload starts again from MISSION_COUNT.
    const DemoUpload d = uploadDemo(QStringLiteral("0.003"), {QStringLiteral("--reboot-after-items"), QStringLiteral("50")});
    EXPECT_GT(d.sent.size(), 50U);
    expectVerified(d);
    EXPECT_EQ(d.json.value(QStringLiteral("restarts")).toInt(), 1);
    EXPECT_TRUE(d.json.value(QStringLiteral("reason")).toString().contains(QLatin1String("rebooted")))
        << d.json.value(QStringLiteral("reason")).toString().toStdString();
    EXPECT_TRUE(d.run.err.contains("starting again from MISSION_COUNT")) << d.run.err.toStdString();
    EXPECT_TRUE(d.robotErr.contains("rebooted after 50 items")) << d.robotErr.toStdString();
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
    const auto items = missionItemsOfFile(mission, 0.02);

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

/// The upload command cancelled by `sig` once it has sent a few items to a robot-sim whose
/// replies come 100 ms late: the JSON result, the exit code, and the robot keeps no mission.
void expectCancelledBySignal(const PtyPair& pty, RobotSim& robot, const QString& mission, int sig, int exitCode)
{
    QProcess p;
    p.start(QStringLiteral(STRIPPILOT_CLI),
            {QStringLiteral("upload"), QStringLiteral("--mission"), mission, QStringLiteral("--port"), pty.b(),
             QStringLiteral("--json")});
    QByteArray err;
    QObject::connect(&p, &QProcess::readyReadStandardError, [&] { err += p.readAllStandardError(); });
    // Progress shows every second item: wait until it is well into the upload.
    ASSERT_TRUE(spinUntil([&] { return err.contains("uploading: 4/"); }, 30000)) << err.toStdString();
    ASSERT_EQ(::kill(static_cast<pid_t>(p.processId()), sig), 0);
    ASSERT_TRUE(spinUntil([&] { return p.state() == QProcess::NotRunning; }, 10000)) << "the upload did not end";
    err += p.readAllStandardError();
    EXPECT_EQ(p.exitStatus(), QProcess::NormalExit) << "it died of the signal instead of handling it";
    EXPECT_EQ(p.exitCode(), exitCode) << err.toStdString();
    const CliRun r{p.exitCode(), p.readAllStandardOutput(), err};
    const QJsonObject o = parseJson(r);
    EXPECT_EQ(o.value(QStringLiteral("result")).toString(), QStringLiteral("failed"));
    EXPECT_EQ(o.value(QStringLiteral("reason")).toString(), QStringLiteral("The upload was cancelled."));
    EXPECT_GT(o.value(QStringLiteral("items")).toInt(), 4);
    EXPECT_TRUE(err.contains("cancelled by")) << err.toStdString();
    // The half-sent mission was not accepted: the emulator still holds none.
    const auto kept = robot.keptMission();
    ASSERT_TRUE(kept.has_value());
    EXPECT_TRUE(kept->empty()) << kept->size() << " items kept";
}

TEST(SerialUpload, sigintAndSigtermCancelTheUploadAndFreeThePort)
{
    PtyPair pty;
    ASSERT_TRUE(pty.waitReady());
    RobotSim robot(pty.a(), pty.path(QStringLiteral("kept.json")), {QStringLiteral("--delay-ms"), QStringLiteral("100")});
    ASSERT_TRUE(robot.waitReady()) << robot.stderrText().toStdString();
    const QString mission = demoFile(pty);
    expectCancelledBySignal(pty, robot, mission, SIGINT, 130);
    expectCancelledBySignal(pty, robot, mission, SIGTERM, 143);
    // The port was let go: the next upload on it opens it and verifies.
    const CliRun r = cli({QStringLiteral("upload"), QStringLiteral("--mission"), mission, QStringLiteral("--port"), pty.b(),
                          QStringLiteral("--json")});
    EXPECT_EQ(r.exitCode, 0) << r.err.toStdString();
    EXPECT_EQ(parseJson(r).value(QStringLiteral("result")).toString(), QStringLiteral("verified"));
}

TEST(SerialUpload, cancelEndsTheSessionOnceAndTellsTheRobot)
{
    // The robot side in this process, so that what it receives can be checked.
    PtyPair pty;
    ASSERT_TRUE(pty.waitReady());
    MavlinkLink robotLink;
    robotLink.setSystemId(1);
    robotLink.setComponentId(1);
    ASSERT_TRUE(robotLink.open(pty.a(), 115200).has_value());
    MissionServer server({}, [&](const Message& m) { robotLink.send(m); });
    std::vector<MissionAck> acks;
    // Items the robot receives after the cancel's ACK: the pty keeps order, so these were sent
    // after the cancel. (An item already on its way when cancel() ran arrives before the ACK.)
    int itemsAfterCancel = 0;
    QObject::connect(&robotLink, &MavlinkLink::messageReceived, [&](const Message& m, std::uint8_t sysid, std::uint8_t compid) {
        if (const auto* a = std::get_if<MissionAck>(&m))
            acks.push_back(*a);
        if (!acks.empty() && std::holds_alternative<MissionItemInt>(m))
            ++itemsAfterCancel;
        server.handle(m, sysid, compid);
    });

    MavlinkLink link;
    ASSERT_TRUE(link.open(pty.b(), 115200).has_value());
    UploadSession session(link, makeItems(200), TransferConfig{});
    int finishedCount = 0;
    std::optional<TransferResult> emitted;
    QObject::connect(&session, &UploadSession::finished, [&](const TransferResult& r) {
        ++finishedCount;
        emitted = r;
    });
    session.start();
    ASSERT_TRUE(spinUntil([&] { return server.itemsReceived() >= 20; }, 20000)) << server.itemsReceived();
    ASSERT_FALSE(session.isFinished());
    ASSERT_TRUE(server.uploading());
    session.cancel();
    EXPECT_EQ(finishedCount, 1);  // from inside cancel()
    ASSERT_TRUE(session.isFinished());
    EXPECT_FALSE(session.result()->verified);
    EXPECT_EQ(session.result()->resultName(), QStringLiteral("failed"));
    EXPECT_EQ(session.result()->reason, QStringLiteral("The upload was cancelled."));
    ASSERT_TRUE(emitted.has_value());
    EXPECT_EQ(emitted->reason, session.result()->reason);
    EXPECT_FALSE(emitted->verified);

    // The robot is told, as the mission protocol asks, and keeps no half mission.
    ASSERT_TRUE(spinUntil([&] { return !acks.empty(); }, 5000)) << "no MISSION_ACK reached the robot";
    EXPECT_EQ(acks.back().type, MavMissionResult::OperationCancelled);
    EXPECT_EQ(acks.back().targetSystem, 1);
    EXPECT_FALSE(server.uploading());
    EXPECT_TRUE(server.mission().empty());

    // Nothing more is sent, and neither a second cancel nor the robot's next request ends it again.
    spinUntil([] { return false; }, 600);
    session.cancel();
    EXPECT_EQ(finishedCount, 1);
    EXPECT_EQ(itemsAfterCancel, 0);
    EXPECT_EQ(acks.size(), 1U);
}

}  // namespace
}  // namespace sp::serialtest
