// strippilot-cli upload: sends a mission to a robot over a serial port with the MAVLink mission
// protocol, reads it back and compares it (docs/robot-link.md, "Uploading from the command line").

#include "cli_common.h"
#include "stop_on_signal.h"

#include "link/mission_items.h"
#include "mission/mission_file.h"
#include "serial/mavlink_link.h"
#include "serial/upload_session.h"

#include <QEventLoop>
#include <QFile>
#include <QFileInfo>
#include <QJsonObject>

#include <cmath>
#include <functional>
#include <memory>

namespace sp::cli {

namespace {

int printResult(const mavlink::TransferResult& r, bool json)
{
    if (json) {
        QJsonObject o;
        o.insert(QStringLiteral("result"), r.resultName());
        o.insert(QStringLiteral("reason"), r.reason);
        o.insert(QStringLiteral("items"), r.items);
        o.insert(QStringLiteral("retries"), r.retries);
        o.insert(QStringLiteral("crc_errors"), r.crcErrors);
        o.insert(QStringLiteral("seconds"), std::round(r.seconds * 1000.0) / 1000.0);
        o.insert(QStringLiteral("restarts"), r.restarts);
        printJson(o);
    } else {
        printLine(QStringLiteral("%1: %2").arg(r.verified ? QStringLiteral("Verified") : QStringLiteral("Failed"), r.reason));
        printLine(QStringLiteral("%1 items, %2 retries, %3 CRC errors, %4 restarts, %5 s")
                      .arg(r.items)
                      .arg(r.retries)
                      .arg(r.crcErrors)
                      .arg(r.restarts)
                      .arg(r.seconds, 0, 'f', 2));
    }
    return r.verified ? kExitOk : kExitFailure;
}

/// A failure before any transfer (unreadable file, too many items, port not opened).
int failBefore(const Error& e, bool json, int items = 0)
{
    if (!json)
        return reportError(e);
    mavlink::TransferResult r;
    r.reason = e.toString();
    r.items = items;
    printProgress(QStringLiteral("error: %1").arg(r.reason));
    return printResult(r, true);
}

}  // namespace

int runUpload(const QStringList& args)
{
    QCommandLineParser parser;
    setUpParser(parser, QStringLiteral("upload --mission FILE --port DEVICE [options]"),
                QStringLiteral("Uploads the mission's path as MAVLink mission items (NAV_WAYPOINT and DO_CHANGE_SPEED)\n"
                               "over a serial port, reads the robot's copy back and compares it item by item.\n"
                               "Progress goes to stderr. Exit code 0 only when the read-back matched\n"
                               "(\"verified\"); 1 when the upload failed or could not start; 2 on bad usage;\n"
                               "130 (SIGINT, Ctrl+C) or 143 (SIGTERM) when it was cancelled, the robot told so."));
    parser.addOption({QStringLiteral("mission"), QStringLiteral("Mission file to upload (strippilot-cli plan --out)."),
                      QStringLiteral("FILE")});
    parser.addOption({QStringLiteral("port"), QStringLiteral("Serial device, e.g. /dev/ttyUSB0 or a pty."),
                      QStringLiteral("DEVICE")});
    parser.addOption({QStringLiteral("baud"), QStringLiteral("Baud rate (default 115200; SiK radios use 57600)."),
                      QStringLiteral("N"), QStringLiteral("115200")});
    parser.addOption({QStringLiteral("tolerance"),
                      QStringLiteral("Chord tolerance of the waypoints to the spline, m (default 0.02)."),
                      QStringLiteral("M"), QStringLiteral("0.02")});
    parser.addOption({QStringLiteral("item-limit"),
                      QStringLiteral("Most items the robot takes, home included (default 700)."), QStringLiteral("N"),
                      QStringLiteral("700")});
    parser.addOption({QStringLiteral("sysid"), QStringLiteral("Our MAVLink system id (default 255)."),
                      QStringLiteral("N"), QStringLiteral("255")});
    parser.addOption({QStringLiteral("target-system"), QStringLiteral("The robot's system id (default 1)."),
                      QStringLiteral("N"), QStringLiteral("1")});
    parser.addOption({QStringLiteral("target-component"), QStringLiteral("The robot's component id (default 1)."),
                      QStringLiteral("N"), QStringLiteral("1")});
    parser.addOption({QStringLiteral("ftp"),
                      QStringLiteral("Also write the mission file to the robot by MAVLink FTP (%1) and check its CRC32.")
                          .arg(QLatin1String(mavlink::kMissionFtpPath))});
    parser.addOption({QStringLiteral("ignore-home"),
                      QStringLiteral("Do not compare item 0's position on read-back (ArduPilot returns its own home there).")});
    parser.addOption({QStringLiteral("json"), QStringLiteral("Print the result as one JSON object on stdout.")});
    if (const auto exit = parseOrExit(parser, args))
        return *exit;
    const QString command = QStringLiteral("upload");
    if (!parser.isSet(QStringLiteral("mission")))
        return reportUsage(command, QStringLiteral("--mission FILE is required."));
    if (!parser.isSet(QStringLiteral("port")))
        return reportUsage(command, QStringLiteral("--port DEVICE is required."));
    const bool json = parser.isSet(QStringLiteral("json"));

    bool ok = false;
    const int baud = parser.value(QStringLiteral("baud")).toInt(&ok);
    if (!ok || baud <= 0)
        return reportUsage(command, QStringLiteral("--baud must be a positive whole number of bits per second, not '%1'.")
                                        .arg(parser.value(QStringLiteral("baud"))));
    const auto tolerance = parseNumber(QStringLiteral("--tolerance"), parser.value(QStringLiteral("tolerance")), QStringLiteral("m"));
    if (!tolerance)
        return reportUsage(command, tolerance.error().message);
    const auto limit = parseWholeNumber(parser, QStringLiteral("item-limit"), 2, 65535);
    const auto sysid = parseWholeNumber(parser, QStringLiteral("sysid"), 1, 255);
    const auto target = parseWholeNumber(parser, QStringLiteral("target-system"), 1, 255);
    const auto targetComp = parseWholeNumber(parser, QStringLiteral("target-component"), 0, 255);
    for (const auto* e : {&limit, &sysid, &target, &targetComp})
        if (!*e)
            return reportUsage(command, e->error().message);

    const QString missionPath = parser.value(QStringLiteral("mission"));
    const auto mission = loadMission(missionPath);
    if (!mission)
        return failBefore(mission.error(), json);
    mavlink::MissionItemsOptions itemOptions;
    itemOptions.chordToleranceM = *tolerance;
    itemOptions.itemLimit = static_cast<int>(*limit);
    auto items = mavlink::missionToItems(*mission, itemOptions);
    if (!items)
        return failBefore(items.error(), json);
    const int count = static_cast<int>(items->items.size());

    std::optional<mavlink::FtpUpload> ftp;
    if (parser.isSet(QStringLiteral("ftp"))) {
        QFile f(missionPath);
        if (!f.open(QIODevice::ReadOnly))
            return failBefore(fail(Error::Kind::Io, QStringLiteral("Could not read the mission file for FTP: %1.").arg(f.errorString()),
                                   missionPath)
                                  .error(),
                              json, count);
        const QByteArray bytes = f.readAll();
        ftp = mavlink::FtpUpload{QLatin1String(mavlink::kMissionFtpPath), mavlink::Bytes(bytes.begin(), bytes.end()), {}};
    }

    mavlink::MavlinkLink link;
    link.setSystemId(static_cast<std::uint8_t>(*sysid));
    const QString port = parser.value(QStringLiteral("port"));
    if (auto opened = link.open(port, baud); !opened)
        return failBefore(opened.error(), json, count);

    mavlink::TransferConfig config;
    config.targetSystem = static_cast<std::uint8_t>(*target);
    config.targetComponent = static_cast<std::uint8_t>(*targetComp);
    config.compareHomePosition = !parser.isSet(QStringLiteral("ignore-home"));
    mavlink::UploadSession session(link, std::move(items->items), config, std::move(ftp));
    printProgress(QStringLiteral("Uploading %1 items (%2 waypoints, %3 speed changes, tolerance %4 m) to %5 at %6 baud; "
                                "at most %7 s.")
                     .arg(count)
                     .arg(items->waypoints)
                     .arg(items->speedChanges)
                     .arg(*tolerance)
                     .arg(port)
                     .arg(baud)
                     .arg(session.budgetSeconds(), 0, 'f', 0));
    // About ten progress lines per phase.
    mavlink::TransferPhase lastPhase = mavlink::TransferPhase::NotStarted;
    int lastShown = -1;
    int lastRestarts = 0;
    QObject::connect(&session, &mavlink::UploadSession::progress, [&](const mavlink::TransferProgress& p) {
        if (p.restarts != lastRestarts) {
            lastRestarts = p.restarts;
            lastPhase = mavlink::TransferPhase::NotStarted;  // show the new attempt from its start
            printProgress(QStringLiteral("  the robot lost the upload (it appears to have rebooted); "
                                         "starting again from MISSION_COUNT (restart %1 of at most %2)")
                             .arg(p.restarts)
                             .arg(config.maxRestarts));
        }
        if (p.phase != mavlink::TransferPhase::Uploading && p.phase != mavlink::TransferPhase::ReadingBack)
            return;
        const bool newPhase = p.phase != lastPhase;
        if (!newPhase && p.done - lastShown < std::max(1, p.total / 10) && p.done != p.total)
            return;
        if (!newPhase && p.done == lastShown)
            return;
        lastPhase = p.phase;
        lastShown = p.done;
        printProgress(QStringLiteral("  %1: %2/%3 items")
                         .arg(p.phase == mavlink::TransferPhase::Uploading ? QStringLiteral("uploading")
                                                                          : QStringLiteral("reading back"))
                         .arg(p.done)
                         .arg(p.total));
    });
    int lastBytes = -1;
    QObject::connect(&session, &mavlink::UploadSession::fileProgress, [&](int done, int total) {
        if (lastBytes >= 0 && done - lastBytes < std::max(1, total / 10) && done != total)
            return;
        lastBytes = done;
        printProgress(QStringLiteral("  mission file by FTP: %1/%2 bytes").arg(done).arg(total));
    });
    QEventLoop loop;
    QObject::connect(&session, &mavlink::UploadSession::finished, &loop, &QEventLoop::quit);
    int cancelledBy = 0;
    const StopOnSignal cancelOnSignal([&] {
        if (session.isFinished())
            return;
        cancelledBy = StopOnSignal::signal();
        printProgress(QStringLiteral("  cancelled by %1; telling the robot")
                         .arg(StopOnSignal::signal() == SIGTERM ? QStringLiteral("SIGTERM") : QStringLiteral("SIGINT")));
        session.cancel();
    });
    session.start();
    if (!session.isFinished())
        loop.exec();
    // The last message (the read-back's ACK, or a cancel's) must leave before the port closes.
    link.flush();
    link.close();
    const int exit = printResult(*session.result(), json);
    if (cancelledBy != 0)
        return 128 + cancelledBy;  // the shell's convention: 130 for SIGINT, 143 for SIGTERM
    return exit;
}

}  // namespace sp::cli
