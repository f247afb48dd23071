#pragma once

// Real serial semantics for the link tests: pty pairs made by socat, the emulator
// (strippilot-cli robot-sim) on one end, UploadSession or the upload command on the other.

#include "link/mavlink_messages.h"
#include "link/mission_items.h"
#include "link/mission_transfer.h"
#include "serial/mavlink_link.h"
#include "serial/upload_session.h"
#include "mission/demo.h"
#include "mission/mission_file.h"

#include <gtest/gtest.h>

#include <QByteArray>
#include <QCoreApplication>
#include <QDeadlineTimer>
#include <QFile>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QStringList>
#include <QTemporaryDir>
#include <QThread>

#include <functional>
#include <memory>
#include <optional>
#include <vector>

namespace sp::serialtest {

/// Runs the event loop until `done()` or `timeoutMs`; returns done().
inline bool spinUntil(const std::function<bool()>& done, int timeoutMs)
{
    QDeadlineTimer deadline(timeoutMs);
    while (!done() && !deadline.hasExpired()) {
        QCoreApplication::processEvents(QEventLoop::AllEvents, 5);
        QThread::usleep(500);
    }
    return done();
}

/// A program's exit code (-1 if it crashed or never finished) and output.
struct ProcessRun {
    int exitCode = -1;
    QByteArray out;
    QByteArray err;
};

/// Runs `program` to its end (at most `timeoutMs`), keeping the event loop going, so that a
/// robot side in this process keeps being served.
inline ProcessRun runProcess(const QString& program, const QStringList& args, const QString& workDir = {},
                             int timeoutMs = 60000)
{
    QProcess p;
    if (!workDir.isEmpty())
        p.setWorkingDirectory(workDir);
    p.start(program, args);
    const bool started = p.waitForStarted(10000);
    EXPECT_TRUE(started) << program.toStdString() << " did not start: " << p.errorString().toStdString();
    spinUntil([&] { return p.state() == QProcess::NotRunning; }, timeoutMs);
    EXPECT_EQ(p.state(), QProcess::NotRunning) << program.toStdString() << " did not finish in " << timeoutMs << " ms";
    if (p.state() != QProcess::NotRunning) {
        p.kill();
        p.waitForFinished(3000);
    }
    ProcessRun r;
    r.exitCode = p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -1;
    r.out = p.readAllStandardOutput();
    r.err = p.readAllStandardError();
    return r;
}

/// Writes the embedded demo mission to `path`; returns `path`.
inline QString writeDemoMission(const QString& path)
{
    const auto mission = demoMission();
    EXPECT_TRUE(mission.has_value());
    EXPECT_TRUE(saveMission(*mission, path).has_value());
    return path;
}

/// The items missionToItems makes of the mission file `path` at `tolerance`, m.
inline std::vector<mavlink::MissionItemInt> missionItemsOfFile(const QString& path, double tolerance)
{
    const auto mission = loadMission(path);
    EXPECT_TRUE(mission.has_value());
    if (!mission)
        return {};
    mavlink::MissionItemsOptions o;
    o.chordToleranceM = tolerance;
    const auto items = missionToItems(*mission, o);
    EXPECT_TRUE(items.has_value()) << (items ? "" : items.error().message.toStdString());
    return items ? items->items : std::vector<mavlink::MissionItemInt>{};
}

/// A socat pty pair: ends `a()` and `b()` (symlinks in a temporary directory).
class PtyPair {
public:
    PtyPair()
    {
        a_ = dir_.filePath(QStringLiteral("a"));
        b_ = dir_.filePath(QStringLiteral("b"));
        socat_.setStandardErrorFile(QProcess::nullDevice());
        socat_.start(QStringLiteral("socat"),
                     {QStringLiteral("-d"), QStringLiteral("-d"), QStringLiteral("pty,raw,echo=0,link=") + a_,
                      QStringLiteral("pty,raw,echo=0,link=") + b_});
    }
    ~PtyPair() { kill(); }
    PtyPair(const PtyPair&) = delete;
    PtyPair& operator=(const PtyPair&) = delete;

    /// Both links exist (socat is up), within 10 s.
    [[nodiscard]] bool waitReady()
    {
        return spinUntil([&] { return QFileInfo::exists(a_) && QFileInfo::exists(b_); }, 10000);
    }
    /// Ends socat (SIGTERM): both ptys close, as when a cable is pulled.
    void kill()
    {
        if (socat_.state() == QProcess::NotRunning)
            return;
        socat_.terminate();
        if (!socat_.waitForFinished(3000)) {
            socat_.kill();
            socat_.waitForFinished(3000);
        }
    }
    [[nodiscard]] const QString& a() const { return a_; }
    [[nodiscard]] const QString& b() const { return b_; }
    [[nodiscard]] QString path(const QString& name) const { return dir_.filePath(name); }

private:
    QTemporaryDir dir_;
    QProcess socat_;
    QString a_;
    QString b_;
};

/// strippilot-cli robot-sim on `port` with `extra` arguments, writing its kept mission to `dump`.
class RobotSim {
public:
    RobotSim(const QString& port, const QString& dump, const QStringList& extra) : dump_(dump)
    {
        QFile::remove(dump_);
        proc_.setStandardOutputFile(QProcess::nullDevice());
        proc_.start(QStringLiteral(STRIPPILOT_CLI),
                    QStringList{QStringLiteral("robot-sim"), QStringLiteral("--port"), port, QStringLiteral("--dump"), dump}
                        + extra);
    }
    ~RobotSim() { stop(); }
    RobotSim(const RobotSim&) = delete;
    RobotSim& operator=(const RobotSim&) = delete;

    /// The emulator has opened its port (it writes the dump at start), within 10 s.
    [[nodiscard]] bool waitReady()
    {
        return spinUntil([&] { return QFileInfo::exists(dump_) || proc_.state() == QProcess::NotRunning; }, 10000)
               && proc_.state() == QProcess::Running;
    }
    void stop()
    {
        if (proc_.state() == QProcess::NotRunning)
            return;
        proc_.terminate();
        if (!proc_.waitForFinished(5000)) {
            proc_.kill();
            proc_.waitForFinished(3000);
        }
    }
    [[nodiscard]] QByteArray stderrText() { return proc_.readAllStandardError(); }
    /// The mission the emulator keeps, from its dump (nullopt if unreadable).
    [[nodiscard]] std::optional<std::vector<mavlink::MissionItemInt>> keptMission() const
    {
        QFile f(dump_);
        if (!f.open(QIODevice::ReadOnly))
            return std::nullopt;
        const QJsonDocument doc = QJsonDocument::fromJson(f.readAll());
        std::vector<mavlink::MissionItemInt> items;
        for (const QJsonValue& v : doc.object().value(QStringLiteral("items")).toArray()) {
            const QByteArray bytes = QByteArray::fromHex(v.toString().toLatin1());
            mavlink::Frame frame;
            frame.msgid = mavlink::MissionItemInt::kId;
            if (bytes.size() > static_cast<qsizetype>(frame.payload.size()))
                return std::nullopt;
            std::copy(bytes.begin(), bytes.end(), frame.payload.begin());
            frame.payloadLen = static_cast<std::uint8_t>(bytes.size());
            const auto m = mavlink::decodeMessage(frame);
            if (!m || !std::holds_alternative<mavlink::MissionItemInt>(*m))
                return std::nullopt;
            items.push_back(std::get<mavlink::MissionItemInt>(*m));
        }
        return items;
    }

private:
    QString dump_;
    QProcess proc_;
};

/// Same items as the read-back compares them.
inline bool sameMission(const std::vector<mavlink::MissionItemInt>& a, const std::vector<mavlink::MissionItemInt>& b)
{
    if (a.size() != b.size())
        return false;
    for (std::size_t i = 0; i < a.size(); ++i)
        if (!mavlink::sameMissionItem(a[i], b[i]))
            return false;
    return true;
}

/// `n` items as missionToItems makes them: home, then waypoints 0.5 m apart going north-east,
/// with a DO_CHANGE_SPEED after the first.
inline std::vector<mavlink::MissionItemInt> makeItems(int n)
{
    std::vector<mavlink::MissionItemInt> items;
    for (int i = 0; i < n; ++i) {
        mavlink::MissionItemInt it;
        it.seq = static_cast<std::uint16_t>(i);
        if (i == 2) {
            it.command = mavlink::MavCmd::DoChangeSpeed;
            it.frame = mavlink::MavFrame::Mission;
            it.param1 = 1.0F;
            it.param2 = 0.5F;
            it.param3 = -1.0F;
        } else {
            it.x = 226512345 + 45 * i;  // 22.65 N: 45e-7 deg is 0.5 m
            it.y = 1205012345 + 48 * i;
        }
        items.push_back(it);
    }
    return items;
}

}  // namespace sp::serialtest
