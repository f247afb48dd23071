#pragma once

// The node-mavlink peer (robot_peer.mjs) behind a socat pty, and node and strippilot-cli runs.

#include "../serial/serial_harness.h"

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
#include <QProcessEnvironment>
#include <QStringList>
#include <QTemporaryDir>
#include <QThread>

#include <functional>
#include <optional>
#include <ostream>

// Readable gtest messages for Qt values (found by ADL in Qt's namespace, the global one).
inline void PrintTo(const QString& s, std::ostream* os)
{
    *os << '"' << s.toStdString() << '"';
}
inline void PrintTo(const QJsonArray& a, std::ostream* os)
{
    *os << QJsonDocument(a).toJson(QJsonDocument::Compact).toStdString();
}
inline void PrintTo(const QJsonObject& o, std::ostream* os)
{
    *os << QJsonDocument(o).toJson(QJsonDocument::Compact).toStdString();
}
inline void PrintTo(const QJsonValue& v, std::ostream* os)
{
    *os << QJsonDocument(QJsonArray{v}).toJson(QJsonDocument::Compact).toStdString();
}

namespace sp::peertest {

using serialtest::spinUntil;  // the serial tests' event-loop wait

using serialtest::ProcessRun;
using serialtest::runProcess;

/// `node SCRIPT args...` in the build tree's peer directory, where node_modules is.
inline ProcessRun runNode(const QString& script, const QStringList& args)
{
    return runProcess(QStringLiteral(STRIPPILOT_NODE), QStringList{script} + args, QStringLiteral(STRIPPILOT_PEER_DIR));
}

inline ProcessRun runCli(const QStringList& args)
{
    return runProcess(QStringLiteral(STRIPPILOT_CLI), args, {}, 120000);
}

inline std::optional<QJsonObject> parseObject(const QByteArray& bytes)
{
    QJsonParseError e{};
    const QJsonDocument doc = QJsonDocument::fromJson(bytes, &e);
    if (e.error != QJsonParseError::NoError || !doc.isObject())
        return std::nullopt;
    return doc.object();
}

/// robot_peer.mjs on the far end of a pty: socat makes the pty `port()` and joins it to node's
/// stdin and stdout.
class Peer {
public:
    Peer()
    {
        port_ = dir_.filePath(QStringLiteral("robot"));
        report_ = dir_.filePath(QStringLiteral("report.json"));
        QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
        env.insert(QStringLiteral("STRIPPILOT_PEER_REPORT"), report_);
        socat_.setProcessEnvironment(env);
        socat_.setWorkingDirectory(QStringLiteral(STRIPPILOT_PEER_DIR));
        socat_.start(QStringLiteral("socat"),
                     {QStringLiteral("pty,raw,echo=0,link=") + port_,
                      QStringLiteral("EXEC:%1 robot_peer.mjs").arg(QStringLiteral(STRIPPILOT_NODE))});
    }
    ~Peer()
    {
        if (socat_.state() != QProcess::NotRunning) {
            socat_.kill();
            socat_.waitForFinished(3000);
        }
    }
    Peer(const Peer&) = delete;
    Peer& operator=(const Peer&) = delete;

    /// The pty exists and node listens, within 15 s.
    [[nodiscard]] bool waitReady()
    {
        return spinUntil(
                   [&] {
                       return (QFileInfo::exists(port_) && QFileInfo::exists(report_ + QStringLiteral(".ready")))
                              || socat_.state() == QProcess::NotRunning;
                   },
                   15000)
               && socat_.state() == QProcess::Running;
    }
    /// Ends socat (node sees the end of its input) and returns the peer's report, or nullopt if
    /// none was written within 10 s.
    [[nodiscard]] std::optional<QJsonObject> stop()
    {
        socat_.terminate();
        spinUntil([&] { return QFileInfo::exists(report_); }, 10000);
        socat_.waitForFinished(3000);
        QFile f(report_);
        if (!f.open(QIODevice::ReadOnly))
            return std::nullopt;
        return parseObject(f.readAll());
    }
    [[nodiscard]] const QString& port() const { return port_; }
    [[nodiscard]] QString path(const QString& name) const { return dir_.filePath(name); }
    /// What socat and node wrote on stderr so far.
    [[nodiscard]] QByteArray stderrText() { return socat_.readAllStandardError(); }

private:
    QTemporaryDir dir_;
    QProcess socat_;
    QString port_;
    QString report_;
};

}  // namespace sp::peertest
