// The fault matrix of issue 5 over real ptys, with fixed seeds: every run ends verified or failed
// with a reason within its budget, and a verified run means the robot keeps exactly what was sent.
// Runs per row: the counts below (the test suite must stay fast on a 2-core machine); with
// STRIPPILOT_FAULT_MATRIX_FULL=1 every row runs 100 times (docs/generate-fault-matrix.sh).
// Each row prints one markdown table line; with STRIPPILOT_FAULT_MATRIX_OUT=FILE it is appended there.

#include "serial_harness.h"

#include <QElapsedTimer>
#include <QTextStream>

namespace sp::serialtest {
namespace {

using namespace sp::mavlink;

/// The small mission of the fault rows (home, a speed change, 10 waypoints).
constexpr int kSmallMission = 12;

struct Row {
    QString name;
    int runs = 0;           ///< in the test suite
    int items = kSmallMission;
    int parallel = 10;      ///< runs at once, each on its own pty pair and emulator
    bool robot = true;      ///< false: nothing answers on the other end
    int killAfterItems = -1;  ///< end socat once this many items are sent
    std::function<QStringList(int run)> robotArgs = [](int) { return QStringList{}; };
    /// Extra checks of one run's result.
    std::function<void(int run, const TransferResult&)> check = [](int, const TransferResult&) {};
};

struct RowStats {
    int runs = 0;
    int verified = 0;
    int failedWithReason = 0;
    int violations = 0;  ///< unended, over budget, reasonless, or verified with a different mission
    double longestS = 0.0;
    double budgetS = 0.0;
    int retries = 0;
    int crcErrors = 0;
};

bool fullMatrix()
{
    return qEnvironmentVariable("STRIPPILOT_FAULT_MATRIX_FULL") == QLatin1String("1");
}

struct Run {
    std::unique_ptr<PtyPair> pty;
    std::unique_ptr<RobotSim> robot;
    std::unique_ptr<MavlinkLink> link;
    std::unique_ptr<UploadSession> session;
    bool killed = false;
};

RowStats runRow(const Row& row)
{
    RowStats stats;
    const int total = fullMatrix() ? 100 : row.runs;
    const auto items = makeItems(row.items);
    for (int first = 0; first < total; first += row.parallel) {
        std::vector<std::unique_ptr<Run>> batch;
        for (int i = first; i < std::min(total, first + row.parallel); ++i) {
            auto run = std::make_unique<Run>();
            run->pty = std::make_unique<PtyPair>();
            EXPECT_TRUE(run->pty->waitReady()) << "socat did not make its ptys";
            if (row.robot) {
                run->robot = std::make_unique<RobotSim>(run->pty->a(), run->pty->path(QStringLiteral("kept.json")),
                                                        row.robotArgs(i));
                EXPECT_TRUE(run->robot->waitReady()) << run->robot->stderrText().toStdString();
            }
            run->link = std::make_unique<MavlinkLink>();
            EXPECT_TRUE(run->link->open(run->pty->b(), 115200).has_value());
            run->session = std::make_unique<UploadSession>(*run->link, items, TransferConfig{});
            if (row.killAfterItems >= 0) {
                Run* r = run.get();
                QObject::connect(r->session.get(), &UploadSession::progress, [r, &row](const TransferProgress& p) {
                    if (!r->killed && p.done >= row.killAfterItems) {
                        r->killed = true;
                        r->pty->kill();
                    }
                });
            }
            batch.push_back(std::move(run));
        }
        double budget = 0.0;
        for (auto& r : batch) {
            budget = std::max(budget, r->session->budgetSeconds());
            r->session->start();
        }
        stats.budgetS = budget;
        const bool ended = spinUntil(
            [&] {
                return std::all_of(batch.begin(), batch.end(), [](const auto& r) { return r->session->isFinished(); });
            },
            static_cast<int>(budget * 1000.0) + 10000);
        EXPECT_TRUE(ended) << row.name.toStdString() << ": a run did not end within its budget of " << budget << " s";
        for (std::size_t k = 0; k < batch.size(); ++k) {
            Run& r = *batch[k];
            const int runIndex = first + static_cast<int>(k);
            ++stats.runs;
            if (!r.session->isFinished()) {
                ++stats.violations;
                continue;
            }
            const TransferResult& res = *r.session->result();
            stats.longestS = std::max(stats.longestS, res.seconds);
            stats.retries += res.retries;
            stats.crcErrors += res.crcErrors;
            bool ok = !res.reason.isEmpty() && res.seconds <= r.session->budgetSeconds() + 0.5;
            EXPECT_FALSE(res.reason.isEmpty()) << row.name.toStdString() << " run " << runIndex;
            EXPECT_LE(res.seconds, r.session->budgetSeconds() + 0.5) << row.name.toStdString() << " run " << runIndex;
            if (res.verified) {
                const auto kept = r.robot ? r.robot->keptMission() : std::nullopt;
                const bool same = kept && sameMission(*kept, items);
                EXPECT_TRUE(same) << row.name.toStdString() << " run " << runIndex
                                  << ": verified, but the robot keeps another mission";
                ok = ok && same;
                if (ok)
                    ++stats.verified;
            } else if (ok) {
                ++stats.failedWithReason;
            }
            if (!ok)
                ++stats.violations;
            row.check(runIndex, res);
        }
    }
    const QString line = QStringLiteral("| %1 | %2 | %3 | %4 | %5 | %6 | %7 | %8 | %9 |")
                             .arg(row.name)
                             .arg(stats.runs)
                             .arg(stats.verified)
                             .arg(stats.failedWithReason)
                             .arg(stats.violations)
                             .arg(stats.retries)
                             .arg(stats.crcErrors)
                             .arg(stats.longestS, 0, 'f', 1)
                             .arg(stats.budgetS, 0, 'f', 1);
    QTextStream(stdout) << line << '\n';
    const QString out = qEnvironmentVariable("STRIPPILOT_FAULT_MATRIX_OUT");
    if (!out.isEmpty()) {
        QFile f(out);
        if (f.open(QIODevice::Append | QIODevice::Text))
            QTextStream(&f) << line << '\n';
    }
    EXPECT_EQ(stats.violations, 0) << row.name.toStdString();
    EXPECT_EQ(stats.runs, total);
    return stats;
}

QStringList seeded(int run, QStringList args)
{
    return args << QStringLiteral("--seed") << QString::number(1000 + run);
}

TEST(FaultMatrix, clean)
{
    Row row{QStringLiteral("no faults"), 100};
    const RowStats s = runRow(row);
    EXPECT_EQ(s.verified, s.runs);
}

TEST(FaultMatrix, drops5Percent)
{
    Row row{QStringLiteral("5 % of frames dropped"), 40};
    row.robotArgs = [](int run) { return seeded(run, {QStringLiteral("--drop"), QStringLiteral("0.05")}); };
    const RowStats s = runRow(row);
    EXPECT_GT(s.retries, 0);       // the faults happened
    EXPECT_GT(s.verified, s.runs / 2);  // and the retries mostly carried the uploads through
}

TEST(FaultMatrix, corrupt1PercentOfBytes)
{
    Row row{QStringLiteral("1 % of bytes corrupted"), 30};
    row.robotArgs = [](int run) { return seeded(run, {QStringLiteral("--corrupt"), QStringLiteral("0.01")}); };
    const RowStats s = runRow(row);
    EXPECT_GT(s.crcErrors, 0);
    EXPECT_GT(s.verified, 0);
}

TEST(FaultMatrix, delay300ms)
{
    Row row{QStringLiteral("every reply 300 ms late"), 10};
    row.robotArgs = [](int run) { return seeded(run, {QStringLiteral("--delay-ms"), QStringLiteral("300")}); };
    const RowStats s = runRow(row);
    EXPECT_GT(s.retries, 0);
}

TEST(FaultMatrix, rebootAfter50Items)
{
    Row row{QStringLiteral("reboot after 50 items (60-item mission)"), 20};
    row.items = 60;
    row.robotArgs = [](int run) { return seeded(run, {QStringLiteral("--reboot-after-items"), QStringLiteral("50")}); };
    row.check = [](int, const TransferResult& res) {
        // The robot lost the upload once; the uploader starts again from MISSION_COUNT, once.
        EXPECT_EQ(res.restarts, 1) << res.reason.toStdString();
    };
    const RowStats s = runRow(row);
    EXPECT_EQ(s.verified, s.runs);
}

TEST(FaultMatrix, everyErrorAck)
{
    // Every MAV_MISSION_RESULT but ACCEPTED, in turn.
    constexpr int kErrors = kMavMissionResultCount - 1;
    Row row{QStringLiteral("error ACK, each MAV_MISSION_RESULT in turn"), kErrors * 4};
    row.robotArgs = [](int run) {
        const auto r = static_cast<MavMissionResult>(1 + run % kErrors);
        return seeded(run, {QStringLiteral("--reject-with"), toString(r)});
    };
    row.check = [](int run, const TransferResult& res) {
        const auto r = static_cast<MavMissionResult>(1 + run % kErrors);
        EXPECT_FALSE(res.verified);
        ASSERT_TRUE(res.rejection.has_value()) << res.reason.toStdString();
        EXPECT_EQ(*res.rejection, r);
        EXPECT_TRUE(res.reason.contains(toString(r))) << res.reason.toStdString();
    };
    const RowStats s = runRow(row);
    EXPECT_EQ(s.verified, 0);
}

TEST(FaultMatrix, noAnswer)
{
    Row row{QStringLiteral("nothing on the other end"), 5};
    row.robot = false;
    row.check = [](int, const TransferResult& res) { EXPECT_FALSE(res.verified); };
    const RowStats s = runRow(row);
    EXPECT_EQ(s.verified, 0);
}

TEST(FaultMatrix, portVanishesMidUpload)
{
    Row row{QStringLiteral("port vanishes (socat killed) after 20 of 60 items"), 20};
    row.items = 60;
    row.killAfterItems = 20;
    row.check = [](int, const TransferResult& res) {
        EXPECT_FALSE(res.verified);
        EXPECT_TRUE(res.reason.contains(QLatin1String("serial port"))) << res.reason.toStdString();
    };
    const RowStats s = runRow(row);
    EXPECT_EQ(s.verified, 0);
}

}  // namespace
}  // namespace sp::serialtest
