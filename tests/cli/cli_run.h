#pragma once

// Runs strippilot-cli as a script would: for the CLI test files of cli_tests.

#include <gtest/gtest.h>

#include <QByteArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QProcessEnvironment>
#include <QStringList>

#include <optional>

namespace sp::clitest {

struct CliRun {
    int exitCode = -1;
    QByteArray out;
    QByteArray err;

    /// stdout parsed as one JSON object; a failed expectation if it is not.
    [[nodiscard]] QJsonObject json() const
    {
        QJsonParseError e{};
        const QJsonDocument doc = QJsonDocument::fromJson(out, &e);
        EXPECT_EQ(e.error, QJsonParseError::NoError) << out.toStdString() << err.toStdString();
        EXPECT_TRUE(doc.isObject());
        return doc.object();
    }
};

/// Runs the CLI (STRIPPILOT_CLI) with `args`, optionally in `env`, and waits up to 3 minutes.
inline CliRun cli(const QStringList& args, const std::optional<QProcessEnvironment>& env = std::nullopt)
{
    QProcess p;
    if (env)
        p.setProcessEnvironment(*env);
    p.start(QStringLiteral(STRIPPILOT_CLI), args);
    EXPECT_TRUE(p.waitForFinished(180000)) << "strippilot-cli did not finish";
    CliRun r;
    r.exitCode = p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -1;
    r.out = p.readAllStandardOutput();
    r.err = p.readAllStandardError();
    return r;
}

}  // namespace sp::clitest
