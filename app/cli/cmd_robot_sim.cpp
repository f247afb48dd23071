// strippilot-cli robot-sim: a MAVLink 2 rover on a serial port, for trying uploads without a robot
// and for the fault tests (docs/robot-link.md, "The robot emulator").

#include "cli_common.h"
#include "stop_on_signal.h"

#include "geo/crs.h"
#include "link/mavlink_ftp.h"
#include "link/mission_server.h"
#include "mission/mission_file.h"
#include "serial/mavlink_link.h"
#include "sim/simulator.h"

#include <QCoreApplication>
#include <QElapsedTimer>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QSaveFile>
#include <QTimer>

#include <cmath>
#include <numbers>
#include <random>

namespace sp::cli {

namespace {

using namespace sp::mavlink;

/// MISSION_STATE (common.xml), what MISSION_CURRENT reports.
constexpr std::uint8_t kMissionStateNotStarted = 2;
constexpr std::uint8_t kMissionStateActive = 3;
constexpr std::uint8_t kMissionStateComplete = 5;

constexpr double kEarthRadiusM = 6378137.0;  // WGS-84 semi-major axis
constexpr double kDefaultSpeedMps = 0.5;      // the paper's row speed, until a DO_CHANGE_SPEED says otherwise

/// A point of the drive: time from the start, s, and WGS-84 position with heading (rad, from north).
struct DrivePoint {
    double t = 0.0;
    double latDeg = 0.0;
    double lonDeg = 0.0;
    double headingRad = 0.0;
    double speedMps = 0.0;  ///< along the heading: negative while backing up
};

/// East/north metres of `latDeg, lonDeg` from `lat0, lon0` (equirectangular: the emulator's
/// fields are a few hundred metres across, where this is within millimetres).
Eigen::Vector2d toEn(double lat0, double lon0, double latDeg, double lonDeg)
{
    const double k = std::numbers::pi / 180.0 * kEarthRadiusM;
    return {(lonDeg - lon0) * k * std::cos(lat0 * std::numbers::pi / 180.0), (latDeg - lat0) * k};
}

struct Waypoint {
    int seq = 0;
    double latDeg = 0.0;
    double lonDeg = 0.0;
    double speedMps = kDefaultSpeedMps;  ///< commanded for the leg that ends here
    bool reverse = false;                ///< the leg that ends here is driven backwards (DO_SET_REVERSE 1)
};

std::vector<Waypoint> waypointsOf(const std::vector<MissionItemInt>& items)
{
    std::vector<Waypoint> wps;
    double speed = kDefaultSpeedMps;
    for (const MissionItemInt& it : items) {
        if (it.command == MavCmd::DoChangeSpeed && it.param2 > 0.0F)
            speed = it.param2;
        else if (it.command == MavCmd::NavWaypoint)
            wps.push_back({it.seq, it.x / 1e7, it.y / 1e7, speed});
    }
    // A DO_CHANGE_SPEED after a waypoint sets the speed of the leg that starts there, and a
    // DO_SET_REVERSE its direction (param1 1 = reverse, 0 = forward; common.xml), which holds
    // until the next one.
    std::vector<Waypoint> out = wps;
    speed = kDefaultSpeedMps;
    bool reverse = false;
    std::size_t w = 0;
    for (const MissionItemInt& it : items) {
        if (it.command == MavCmd::NavWaypoint) {
            if (w < out.size()) {
                out[w].speedMps = speed;
                out[w].reverse = reverse;
            }
            ++w;
        } else if (it.command == MavCmd::DoChangeSpeed && it.param2 > 0.0F) {
            speed = it.param2;
        } else if (it.command == MavCmd::DoSetReverse) {
            reverse = it.param1 >= 0.5F;
        }
    }
    return out;
}

/// The items' waypoints driven at their commanded speeds, straight legs: item 0 (home) is the start.
/// On a leg after DO_SET_REVERSE 1 the robot backs up: it heads against its direction of travel.
std::vector<DrivePoint> kinematicDrive(const std::vector<Waypoint>& wps)
{
    std::vector<DrivePoint> out;
    if (wps.empty())
        return out;
    const double lat0 = wps.front().latDeg;
    const double lon0 = wps.front().lonDeg;
    double t = 0.0;
    out.push_back({0.0, wps[0].latDeg, wps[0].lonDeg, 0.0, 0.0});
    for (std::size_t i = 1; i < wps.size(); ++i) {
        const Eigen::Vector2d a = toEn(lat0, lon0, wps[i - 1].latDeg, wps[i - 1].lonDeg);
        const Eigen::Vector2d b = toEn(lat0, lon0, wps[i].latDeg, wps[i].lonDeg);
        const double len = (b - a).norm();
        const double v = std::max(0.05, wps[i].speedMps);
        const double travel = std::atan2(b.x() - a.x(), b.y() - a.y());
        const double heading = wps[i].reverse ? std::remainder(travel + std::numbers::pi, 2.0 * std::numbers::pi)
                                              : travel;
        out.back().headingRad = heading;
        out.back().speedMps = wps[i].reverse ? -v : v;
        t += len / v;
        out.push_back({t, wps[i].latDeg, wps[i].lonDeg, heading, 0.0});
    }
    return out;
}

/// The uploaded mission file closed-loop with the project's simulator (BSMC, default disturbances).
Expected<std::vector<DrivePoint>> simulatedDrive(const QByteArray& json, const QString& source)
{
    auto mission = missionFromJson(json, source);
    if (!mission)
        return std::unexpected(mission.error());
    SimConfig config;
    config.applyFootprint(mission->settings.vehicle);
    auto result = simulate(mission->path, mission->field, mission->settings.vehicle, config, ControllerKind::Bsmc,
                           ControllerParams{});
    if (!result)
        return std::unexpected(result.error());
    auto crs = CrsTransformer::forEpsg(*mission->settings.epsg);
    if (!crs)
        return std::unexpected(crs.error());
    const LocalFrame frame = mission->frame();
    std::vector<DrivePoint> out;
    // Every 100 ms of the run is enough for a 10 Hz stream.
    double nextT = 0.0;
    for (const SimSample& s : result->samples) {
        if (s.t + 1e-9 < nextT)
            continue;
        nextT = s.t + 0.1;
        auto g = crs->inverse(frame.toProjected(s.pose.head<2>()));
        if (!g)
            return std::unexpected(g.error());
        // psi is from the local x (east) axis, counter-clockwise; a heading is from north, clockwise.
        out.push_back({s.t, g->latDeg, g->lonDeg, std::numbers::pi / 2.0 - s.pose.z(), s.nu.x()});
    }
    return out;
}

class RobotSim : public QObject {
public:
    struct Options {
        QString port;
        std::int32_t baud = 115200;
        std::uint8_t sysid = 1;
        std::uint8_t compid = 1;
        double drop = 0.0;
        double corrupt = 0.0;
        int delayMs = 0;
        std::optional<int> rebootAfterItems;
        std::optional<MavMissionResult> rejectWith;
        std::uint64_t seed = 1;
        QString dumpPath;
    };

    explicit RobotSim(Options o)
        : options_(std::move(o)), rng_(options_.seed),
          server_(MissionServerConfig{options_.sysid, options_.compid, 700, options_.rejectWith, std::nullopt,
                                      options_.rebootAfterItems},
                  [this](const Message& m) { send(m); }),
          ftp_(ftp::FtpServer::Config{options_.sysid, options_.compid, 4}, [this](const Message& m) { send(m); })
    {
        link_.setSystemId(options_.sysid);
        link_.setComponentId(options_.compid);
        link_.setInboundFilter([this](QByteArray& chunk) { tamper(chunk); });
        connect(&link_, &MavlinkLink::messageReceived, this, &RobotSim::onMessage);
        connect(&link_, &MavlinkLink::portLost, this, [this](const QString& reason) {
            printWarning(QStringLiteral("robot-sim: %1").arg(reason));
            exitCode_ = kExitFailure;
            QCoreApplication::quit();
        });
        heartbeat_.setInterval(1000);
        connect(&heartbeat_, &QTimer::timeout, this, &RobotSim::sendHeartbeat);
        drive_.setInterval(100);  // GLOBAL_POSITION_INT at 10 Hz
        connect(&drive_, &QTimer::timeout, this, &RobotSim::onDriveTick);
    }

    Expected<void> start()
    {
        if (auto opened = link_.open(options_.port, options_.baud); !opened)
            return opened;
        heartbeat_.start();
        sendHeartbeat();
        writeDump();
        return {};
    }

    [[nodiscard]] int exitCode() const { return exitCode_; }

private:
    double uniform() { return std::uniform_real_distribution<double>(0.0, 1.0)(rng_); }

    /// Inbound faults on the raw bytes: each byte corrupted with probability `corrupt`.
    void tamper(QByteArray& chunk)
    {
        if (options_.corrupt <= 0.0)
            return;
        for (char& c : chunk)
            if (uniform() < options_.corrupt)
                c = static_cast<char>(c ^ static_cast<char>(1 + rng_() % 255));
    }

    /// Outbound faults: the frame dropped, its bytes corrupted, then written after the delay.
    void send(const Message& m)
    {
        Bytes bytes = link_.frame(m);
        if (options_.drop > 0.0 && uniform() < options_.drop)
            return;
        if (options_.corrupt > 0.0)
            for (std::uint8_t& b : bytes)
                if (uniform() < options_.corrupt)
                    b = static_cast<std::uint8_t>(b ^ (1 + rng_() % 255));
        if (options_.delayMs > 0)
            QTimer::singleShot(options_.delayMs, this, [this, bytes] { link_.writeBytes(bytes); });
        else
            link_.writeBytes(bytes);
    }

    void sendHeartbeat()
    {
        Heartbeat h;
        h.type = MavType::GroundRover;
        h.autopilot = MavAutopilot::Generic;
        h.baseMode = mode_flag::kCustomModeEnabled | (driving_ ? mode_flag::kAutoEnabled | mode_flag::kSafetyArmed : 0);
        h.systemStatus = driving_ ? MavState::Active : MavState::Standby;
        send(h);
        if (driving_ || !server_.mission().empty())
            sendMissionCurrent();
    }

    void onMessage(const Message& m, std::uint8_t sysid, std::uint8_t compid)
    {
        // Inbound drops: a message lost on the way in.
        if (options_.drop > 0.0 && uniform() < options_.drop)
            return;
        const int rebootsBefore = server_.reboots();
        if (server_.handle(m, sysid, compid)) {
            if (server_.reboots() != rebootsBefore) {
                printWarning(QStringLiteral("robot-sim: rebooted after %1 items received (--reboot-after-items); "
                                            "the mission is lost.")
                                 .arg(server_.itemsReceived()));
                ftp_.reboot();
                stopDrive();
            }
            if (server_.mission() != dumped_)
                writeDump();
            return;
        }
        if (ftp_.handle(m, sysid, compid))
            return;
        if (const auto* c = std::get_if<CommandLong>(&m))
            onCommand(*c, sysid, compid);
    }

    void onCommand(const CommandLong& c, std::uint8_t sysid, std::uint8_t compid)
    {
        if (c.targetSystem != options_.sysid || (c.targetComponent != options_.compid && c.targetComponent != 0))
            return;
        CommandAck ack;
        ack.command = c.command;
        ack.targetSystem = sysid;
        ack.targetComponent = compid;
        if (c.command != MavCmd::MissionStart) {
            ack.result = MavResult::Unsupported;
            send(ack);
            return;
        }
        const QString problem = startDrive();
        ack.result = problem.isEmpty() ? MavResult::Accepted : MavResult::Denied;
        send(ack);
        if (!problem.isEmpty()) {
            StatusText st;
            st.severity = MavSeverity::Error;
            st.setText(problem);
            send(st);
            printProgress(QStringLiteral("robot-sim: MISSION_START denied: %1").arg(problem));
        }
    }

    /// Starts driving the kept mission; an empty string, or why it cannot.
    QString startDrive()
    {
        waypoints_ = waypointsOf(server_.mission());
        if (waypoints_.size() < 2)
            return QStringLiteral("No mission with at least two waypoints is loaded.");
        points_.clear();
        QString how;
        for (const auto& [path, bytes] : ftp_.files()) {
            if (!path.endsWith(QLatin1String(".json")))
                continue;
            auto sim = simulatedDrive(QByteArray(reinterpret_cast<const char*>(bytes.data()), static_cast<qsizetype>(bytes.size())), path);
            if (sim) {
                points_ = std::move(*sim);
                how = QStringLiteral("the mission file %1 simulated closed-loop (BSMC, default disturbances)").arg(path);
                break;
            }
            printWarning(QStringLiteral("robot-sim: the uploaded file %1 is not a usable mission (%2); driving the items.")
                             .arg(path, sim.error().toString()));
        }
        if (points_.empty()) {
            points_ = kinematicDrive(waypoints_);
            how = QStringLiteral("the waypoints, straight legs at the commanded speeds");
        }
        lat0_ = waypoints_.front().latDeg;
        lon0_ = waypoints_.front().lonDeg;
        nextWaypoint_ = 1;
        driving_ = true;
        clock_.start();
        drive_.start();
        printProgress(QStringLiteral("robot-sim: driving %1 waypoints, %2 s: %3.")
                         .arg(waypoints_.size())
                         .arg(points_.back().t, 0, 'f', 1)
                         .arg(how));
        sendMissionCurrent();
        return {};
    }

    void stopDrive()
    {
        drive_.stop();
        driving_ = false;
    }

    void sendMissionCurrent()
    {
        MissionCurrent mc;
        const auto n = static_cast<std::uint16_t>(server_.mission().size());
        mc.total = n;
        if (driving_ && nextWaypoint_ < waypoints_.size()) {
            mc.seq = static_cast<std::uint16_t>(waypoints_[nextWaypoint_].seq);
            mc.missionState = kMissionStateActive;
        } else {
            mc.seq = finished_ && n > 0 ? static_cast<std::uint16_t>(n - 1) : 0;
            mc.missionState = finished_ ? kMissionStateComplete : kMissionStateNotStarted;
        }
        send(mc);
    }

    void onDriveTick()
    {
        const double t = static_cast<double>(clock_.elapsed()) / 1000.0;
        const DrivePoint p = pointAt(t);
        GlobalPositionInt g;
        g.timeBootMs = static_cast<std::uint32_t>(uptime_.elapsed());
        g.lat = static_cast<std::int32_t>(std::lround(p.latDeg * 1e7));
        g.lon = static_cast<std::int32_t>(std::lround(p.lonDeg * 1e7));
        g.vx = static_cast<std::int16_t>(std::lround(100.0 * p.speedMps * std::cos(p.headingRad)));
        g.vy = static_cast<std::int16_t>(std::lround(100.0 * p.speedMps * std::sin(p.headingRad)));
        double hdgDeg = std::fmod(p.headingRad * 180.0 / std::numbers::pi, 360.0);
        if (hdgDeg < 0.0)
            hdgDeg += 360.0;
        g.hdg = static_cast<std::uint16_t>(std::min(35999L, std::lround(hdgDeg * 100.0)));
        send(g);

        // A waypoint is reached when the robot is within 0.3 m of it or past it along its leg.
        const Eigen::Vector2d pos = toEn(lat0_, lon0_, p.latDeg, p.lonDeg);
        const bool last = t >= points_.back().t;
        bool changed = false;
        while (nextWaypoint_ < waypoints_.size()) {
            const Waypoint& w = waypoints_[nextWaypoint_];
            const Waypoint& prev = waypoints_[nextWaypoint_ - 1];
            const Eigen::Vector2d wp = toEn(lat0_, lon0_, w.latDeg, w.lonDeg);
            const Eigen::Vector2d dir = wp - toEn(lat0_, lon0_, prev.latDeg, prev.lonDeg);
            if (!last && (pos - wp).norm() > 0.3 && (pos - wp).dot(dir) < 0.0)
                break;
            MissionItemReached r;
            r.seq = static_cast<std::uint16_t>(w.seq);
            send(r);
            ++nextWaypoint_;
            changed = true;
        }
        if (last) {
            finished_ = true;
            stopDrive();
            printProgress(QStringLiteral("robot-sim: mission complete."));
        }
        if (changed || last)
            sendMissionCurrent();
    }

    DrivePoint pointAt(double t) const
    {
        if (t <= points_.front().t)
            return points_.front();
        if (t >= points_.back().t)
            return points_.back();
        const auto it = std::upper_bound(points_.begin(), points_.end(), t,
                                         [](double v, const DrivePoint& d) { return v < d.t; });
        const DrivePoint& b = *it;
        const DrivePoint& a = *(it - 1);
        const double s = b.t > a.t ? (t - a.t) / (b.t - a.t) : 0.0;
        return {t, a.latDeg + s * (b.latDeg - a.latDeg), a.lonDeg + s * (b.lonDeg - a.lonDeg), a.headingRad, a.speedMps};
    }

    /// The kept mission for the tests: each item's MISSION_ITEM_INT payload in hex, atomically.
    void writeDump()
    {
        dumped_ = server_.mission();
        if (options_.dumpPath.isEmpty())
            return;
        QJsonArray items;
        for (const MissionItemInt& it : dumped_) {
            const Bytes payload = encodePayload(it);
            items.append(QString::fromLatin1(
                QByteArray(reinterpret_cast<const char*>(payload.data()), static_cast<qsizetype>(payload.size())).toHex()));
        }
        QJsonObject o;
        o.insert(QStringLiteral("items"), items);
        o.insert(QStringLiteral("reboots"), server_.reboots());
        o.insert(QStringLiteral("items_received"), server_.itemsReceived());
        QSaveFile f(options_.dumpPath);
        if (!f.open(QIODevice::WriteOnly) || f.write(QJsonDocument(o).toJson(QJsonDocument::Compact)) < 0 || !f.commit())
            printWarning(QStringLiteral("robot-sim: could not write the mission dump %1: %2.").arg(options_.dumpPath, f.errorString()));
    }

    Options options_;
    std::mt19937_64 rng_;
    MavlinkLink link_;
    MissionServer server_;
    ftp::FtpServer ftp_;
    QTimer heartbeat_;
    QTimer drive_;
    QElapsedTimer clock_;
    QElapsedTimer uptime_ = [] {
        QElapsedTimer t;
        t.start();
        return t;
    }();
    std::vector<MissionItemInt> dumped_;
    std::vector<Waypoint> waypoints_;
    std::vector<DrivePoint> points_;
    std::size_t nextWaypoint_ = 1;
    double lat0_ = 0.0;
    double lon0_ = 0.0;
    bool driving_ = false;
    bool finished_ = false;
    int exitCode_ = kExitOk;
};

Expected<double> probability(const QCommandLineParser& parser, const QString& name)
{
    bool ok = false;
    const double p = parser.value(name).toDouble(&ok);
    if (!ok || !(p >= 0.0 && p <= 1.0))
        return fail(Error::Kind::Invalid,
                    QStringLiteral("--%1 must be a probability from 0 to 1, not '%2'.").arg(name, parser.value(name)));
    return p;
}

}  // namespace

int runRobotSim(const QStringList& args)
{
    QCommandLineParser parser;
    setUpParser(parser, QStringLiteral("robot-sim --port DEVICE [options]"),
                QStringLiteral("Behaves as a MAVLink 2 ground rover on a serial port: HEARTBEAT at 1 Hz, the mission\n"
                               "protocol and MAVLink FTP (missions and files are kept), and on COMMAND_LONG\n"
                               "MAV_CMD_MISSION_START drives the mission, streaming GLOBAL_POSITION_INT at 10 Hz,\n"
                               "MISSION_CURRENT and MISSION_ITEM_REACHED. Faults are seeded and reproducible.\n"
                               "Runs until SIGINT or SIGTERM (exit 0) or the port is lost (exit 1)."));
    parser.addOption({QStringLiteral("port"), QStringLiteral("Serial device, e.g. one end of a socat pty pair."),
                      QStringLiteral("DEVICE")});
    parser.addOption({QStringLiteral("baud"), QStringLiteral("Baud rate (default 115200)."), QStringLiteral("N"),
                      QStringLiteral("115200")});
    parser.addOption({QStringLiteral("sysid"), QStringLiteral("Our MAVLink system id (default 1)."), QStringLiteral("N"),
                      QStringLiteral("1")});
    parser.addOption({QStringLiteral("compid"), QStringLiteral("Our component id (default 1, MAV_COMP_ID_AUTOPILOT1)."),
                      QStringLiteral("N"), QStringLiteral("1")});
    parser.addOption({QStringLiteral("drop"), QStringLiteral("Probability of losing each frame, sent or received (default 0)."),
                      QStringLiteral("P"), QStringLiteral("0")});
    parser.addOption({QStringLiteral("corrupt"),
                      QStringLiteral("Probability of corrupting each byte, sent or received (default 0)."),
                      QStringLiteral("P"), QStringLiteral("0")});
    parser.addOption({QStringLiteral("delay-ms"), QStringLiteral("Delay of every frame we send, ms (default 0)."),
                      QStringLiteral("N"), QStringLiteral("0")});
    parser.addOption({QStringLiteral("reboot-after-items"),
                      QStringLiteral("Reboot once, losing the mission, after receiving this many items."),
                      QStringLiteral("N")});
    parser.addOption({QStringLiteral("reject-with"),
                      QStringLiteral("Answer every upload's MISSION_COUNT with this MAV_MISSION_RESULT, e.g. NO_SPACE."),
                      QStringLiteral("RESULT")});
    parser.addOption({QStringLiteral("seed"), QStringLiteral("Seed of the faults (default 1)."), QStringLiteral("N"),
                      QStringLiteral("1")});
    parser.addOption({QStringLiteral("dump"),
                      QStringLiteral("Write the kept mission (hex payloads, JSON) to FILE at start and whenever it changes."),
                      QStringLiteral("FILE")});
    if (const auto exit = parseOrExit(parser, args))
        return *exit;
    const QString command = QStringLiteral("robot-sim");
    if (!parser.isSet(QStringLiteral("port")))
        return reportUsage(command, QStringLiteral("--port DEVICE is required."));

    RobotSim::Options o;
    o.port = parser.value(QStringLiteral("port"));
    o.dumpPath = parser.value(QStringLiteral("dump"));
    const auto baud = parseWholeNumber(parser, QStringLiteral("baud"), 1, 100000000);
    const auto sysid = parseWholeNumber(parser, QStringLiteral("sysid"), 1, 255);
    const auto compid = parseWholeNumber(parser, QStringLiteral("compid"), 1, 255);
    const auto delay = parseWholeNumber(parser, QStringLiteral("delay-ms"), 0, 60000);
    const auto seed = parseWholeNumber(parser, QStringLiteral("seed"), 0, std::numeric_limits<long long>::max());
    for (const auto* e : {&baud, &sysid, &compid, &delay, &seed})
        if (!*e)
            return reportUsage(command, e->error().message);
    const auto drop = probability(parser, QStringLiteral("drop"));
    const auto corrupt = probability(parser, QStringLiteral("corrupt"));
    for (const auto* e : {&drop, &corrupt})
        if (!*e)
            return reportUsage(command, e->error().message);
    o.baud = static_cast<std::int32_t>(*baud);
    o.sysid = static_cast<std::uint8_t>(*sysid);
    o.compid = static_cast<std::uint8_t>(*compid);
    o.delayMs = static_cast<int>(*delay);
    o.seed = static_cast<std::uint64_t>(*seed);
    o.drop = *drop;
    o.corrupt = *corrupt;
    if (parser.isSet(QStringLiteral("reboot-after-items"))) {
        const auto n = parseWholeNumber(parser, QStringLiteral("reboot-after-items"), 1, 65535);
        if (!n)
            return reportUsage(command, n.error().message);
        o.rebootAfterItems = static_cast<int>(*n);
    }
    if (parser.isSet(QStringLiteral("reject-with"))) {
        const QString name = parser.value(QStringLiteral("reject-with"));
        o.rejectWith = missionResultFromString(name);
        if (!o.rejectWith || *o.rejectWith == MavMissionResult::Accepted)
            return reportUsage(command, QStringLiteral("--reject-with must name an error MAV_MISSION_RESULT "
                                                       "(e.g. NO_SPACE or MAV_MISSION_DENIED), not '%1'.")
                                            .arg(name));
    }

    RobotSim sim(o);
    if (auto started = sim.start(); !started)
        return reportError(started.error());
    const StopOnSignal stopOnSignal([] { QCoreApplication::quit(); });
    printProgress(QStringLiteral("robot-sim: system %1 component %2 on %3 at %4 baud.")
                     .arg(o.sysid)
                     .arg(o.compid)
                     .arg(o.port)
                     .arg(o.baud));
    QCoreApplication::exec();
    return StopOnSignal::signal() != 0 ? kExitOk : sim.exitCode();
}

}  // namespace sp::cli
