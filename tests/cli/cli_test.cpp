// End-to-end tests of strippilot-cli: the binary is run as a script would run it.

#include "cli_run.h"

#include <gtest/gtest.h>

#include <QByteArray>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QTemporaryDir>

#include <array>

namespace {

const QString kDataDir = QStringLiteral(STRIPPILOT_TEST_DATA_DIR "/cli");

using sp::clitest::CliRun;
using sp::clitest::cli;

QString data(const char* name) { return kDataDir + u'/' + QLatin1String(name); }

void expectXY(const QJsonValue& v, double x, double y, double tol)
{
    const QJsonArray a = v.toArray();
    ASSERT_EQ(a.size(), 2);
    EXPECT_NEAR(a[0].toDouble(), x, tol);
    EXPECT_NEAR(a[1].toDouble(), y, tol);
}

TEST(Cli, EveryCommandHasHelp)
{
    for (const char* command : {"import", "uturn", "spline", "plan"}) {
        const CliRun r = cli({QLatin1String(command), QStringLiteral("--help")});
        EXPECT_EQ(r.exitCode, 0) << command;
        EXPECT_TRUE(r.out.contains(QByteArray("Usage: strippilot-cli ") + command)) << r.out.toStdString();
        EXPECT_TRUE(r.out.contains("--json")) << command;
    }
    const CliRun top = cli({QStringLiteral("--help")});
    EXPECT_EQ(top.exitCode, 0);
    EXPECT_TRUE(top.out.contains("plan"));
}

TEST(Cli, UnknownCommandAndOptionAreUsageErrors)
{
    const CliRun r = cli({QStringLiteral("fly")});
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_TRUE(r.err.contains("unknown command 'fly'"));
    const CliRun o = cli({QStringLiteral("uturn"), QStringLiteral("--bogus")});
    EXPECT_EQ(o.exitCode, 2);
    EXPECT_TRUE(o.err.contains("bogus"));
}

// READING-NOTES §2: Table III with Table II values, relative to p3.
TEST(Cli, UTurnGoldenTableIII)
{
    const CliRun r = cli({QStringLiteral("uturn"), QStringLiteral("--p3"), QStringLiteral("0,0"), QStringLiteral("--p7"),
                       QStringLiteral("3.597,0"), QStringLiteral("--wf"), QStringLiteral("0.8"), QStringLiteral("--wp"),
                       QStringLiteral("2.797"), QStringLiteral("--rm"), QStringLiteral("2.5"), QStringLiteral("--json")});
    ASSERT_EQ(r.exitCode, 0) << r.err.toStdString();
    const QJsonObject j = r.json();
    expectXY(j[QStringLiteral("pc")], 1.7985, 1.7365, 1e-4);
    expectXY(j[QStringLiteral("p4")], -0.5027, 2.7134, 1e-4);
    expectXY(j[QStringLiteral("p5")], 1.7985, 4.2365, 1e-4);
    expectXY(j[QStringLiteral("p6")], 4.0997, 2.7134, 1e-4);
}

TEST(Cli, UTurnRotatedFrameAndOffset)
{
    // Rows along +x (heading 0), next row to the right (-y): the golden turn rotated by -90 deg.
    const CliRun r = cli({QStringLiteral("uturn"), QStringLiteral("--p3"), QStringLiteral("10,20"), QStringLiteral("--p7"),
                       QStringLiteral("10,16.403"), QStringLiteral("--row-heading"), QStringLiteral("0"),
                       QStringLiteral("--json")});
    ASSERT_EQ(r.exitCode, 0) << r.err.toStdString();
    const QJsonObject j = r.json();
    expectXY(j[QStringLiteral("pc")], 10 + 1.7365, 20 - 1.7985, 1e-4);
    expectXY(j[QStringLiteral("p5")], 10 + 4.2365, 20 - 1.7985, 1e-4);
}

TEST(Cli, UTurnWithoutSolutionSaysWhy)
{
    const CliRun r = cli({QStringLiteral("uturn"), QStringLiteral("--p3"), QStringLiteral("0,0"), QStringLiteral("--p7"),
                       QStringLiteral("6,0"), QStringLiteral("--wp"), QStringLiteral("5.2"), QStringLiteral("--json")});
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_TRUE(r.out.isEmpty());
    EXPECT_TRUE(r.err.contains("r_m")) << r.err.toStdString();
}

TEST(Cli, UTurnBadNumberNamesTheOption)
{
    const CliRun r = cli({QStringLiteral("uturn"), QStringLiteral("--p3"), QStringLiteral("0,zero"), QStringLiteral("--p7"),
                       QStringLiteral("3.597,0")});
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_TRUE(r.err.contains("--p3")) << r.err.toStdString();
    EXPECT_TRUE(r.err.contains("zero"));
}

// READING-NOTES §1: Tables IV/V from the nine points with T_i = 1 and zero end velocities.
TEST(Cli, SplineGoldenTablesIVandV)
{
    const CliRun r = cli({QStringLiteral("spline"), QStringLiteral("--points"), data("paper-nine-points.csv"),
                       QStringLiteral("--segment-time"), QStringLiteral("1"), QStringLiteral("--json")});
    ASSERT_EQ(r.exitCode, 0) << r.err.toStdString();
    const QJsonArray segments = r.json()[QStringLiteral("segments")].toArray();
    ASSERT_EQ(segments.size(), 8);
    const std::array<double, 8> bx{0, 0.1304, -0.5218, 0.7233, 3.0246, 0.7453, -0.6099, 0.1525};
    const std::array<double, 8> cx{-0.1304, 0.2609, -0.9131, 2.1582, 0.1431, -2.4224, 1.0673, -0.3049};
    const std::array<double, 8> dx{0.1304, -0.3913, 1.0238, -0.6717, -0.8552, 1.1632, -0.4574, 0.1525};
    const std::array<double, 8> by{0, 2.7876, 2.1368, 1.9556, -0.0080, -1.9595, -2.1339, -2.7884};
    const std::array<double, 8> cy{3.8559, -1.0683, 0.4175, -0.5988, -1.3648, -0.5867, 0.4124, -1.0669};
    const std::array<double, 8> dy{-1.6414, 0.4953, -0.3388, -0.2554, 0.2594, 0.3330, -0.4931, 1.6408};
    for (qsizetype i = 0; i < 8; ++i) {
        const QJsonObject s = segments[i].toObject();
        const std::size_t k = static_cast<std::size_t>(i);
        EXPECT_DOUBLE_EQ(s[QStringLiteral("T")].toDouble(), 1.0);
        const QJsonArray x = s[QStringLiteral("x")].toArray();
        const QJsonArray y = s[QStringLiteral("y")].toArray();
        EXPECT_NEAR(x[1].toDouble(), bx[k], 5e-4) << "segment " << i + 1;
        EXPECT_NEAR(x[2].toDouble(), cx[k], 5e-4) << "segment " << i + 1;
        EXPECT_NEAR(x[3].toDouble(), dx[k], 5e-4) << "segment " << i + 1;
        EXPECT_NEAR(y[1].toDouble(), by[k], 5e-4) << "segment " << i + 1;
        EXPECT_NEAR(y[2].toDouble(), cy[k], 5e-4) << "segment " << i + 1;
        EXPECT_NEAR(y[3].toDouble(), dy[k], 5e-4) << "segment " << i + 1;
    }
}

TEST(Cli, SplineTimesMustMatchSegments)
{
    const CliRun r = cli({QStringLiteral("spline"), QStringLiteral("--points"), data("paper-nine-points.csv"),
                       QStringLiteral("--times"), QStringLiteral("1,1,1"), QStringLiteral("--json")});
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_TRUE(r.err.contains("8 segments")) << r.err.toStdString();
}

TEST(Cli, SplineBadPointNamesLine)
{
    const CliRun r = cli({QStringLiteral("spline"), QStringLiteral("--points"), data("bad-points.csv"),
                       QStringLiteral("--segment-time"), QStringLiteral("1")});
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_TRUE(r.err.contains("bad-points.csv:3")) << r.err.toStdString();
    EXPECT_TRUE(r.err.contains("abc"));
}

TEST(Cli, ImportProjectsDemoAnchorsToTwd97)
{
    const CliRun r = cli({QStringLiteral("import"), data("demo-anchors.csv"), QStringLiteral("--json")});
    ASSERT_EQ(r.exitCode, 0) << r.err.toStdString();
    const QJsonObject j = r.json();
    EXPECT_EQ(j[QStringLiteral("crs")].toString(), QStringLiteral("EPSG:3826"));
    const QJsonArray anchors = j[QStringLiteral("anchors")].toArray();
    ASSERT_EQ(anchors.size(), 4);
    const QJsonObject p1 = anchors[0].toObject();
    EXPECT_EQ(p1[QStringLiteral("name")].toString(), QStringLiteral("p1"));
    EXPECT_EQ(p1[QStringLiteral("fix")].toString(), QStringLiteral("rtk-fixed"));
    EXPECT_NEAR(p1[QStringLiteral("lat")].toDouble(), 22.646492796, 1e-9);
    EXPECT_NEAR(p1[QStringLiteral("alt")].toDouble(), 23.51, 1e-9);
    // The paper's p1 (Tables IV/V) shifted by the site's TWD97 coordinates (shared/data/README.md).
    EXPECT_NEAR(p1[QStringLiteral("easting")].toDouble(), 209516.828 + 4.2990, 2e-3);
    EXPECT_NEAR(p1[QStringLiteral("northing")].toDouble(), 2505192.376 + 0.2982, 2e-3);
    EXPECT_TRUE(j[QStringLiteral("warnings")].toArray().isEmpty());
}

TEST(Cli, ImportShowsTheRowPairing)
{
    const CliRun r = cli({QStringLiteral("import"), data("demo-anchors.csv")});
    ASSERT_EQ(r.exitCode, 0) << r.err.toStdString();
    // By geometry, row 2's start on the headland of row 1's start; in driving order, as listed.
    EXPECT_TRUE(r.out.contains("2 rows (geometry pairing):\n  row 1: p1 -> p3\n  row 2: p9 -> p7")) << r.out.toStdString();
    const CliRun driving = cli({QStringLiteral("import"), data("demo-anchors.csv"), QStringLiteral("--anchor-order"),
                                QStringLiteral("driving"), QStringLiteral("--json")});
    ASSERT_EQ(driving.exitCode, 0) << driving.err.toStdString();
    const QJsonArray rows = driving.json()[QStringLiteral("rows")].toArray();
    ASSERT_EQ(rows.size(), 2);
    EXPECT_EQ(rows[1].toObject()[QStringLiteral("start")].toString(), QStringLiteral("p7"));
    EXPECT_EQ(rows[1].toObject()[QStringLiteral("end")].toString(), QStringLiteral("p9"));
    EXPECT_EQ(cli({QStringLiteral("import"), data("demo-anchors.csv"), QStringLiteral("--anchor-order"),
                   QStringLiteral("zigzag")})
                  .exitCode,
              2);
}

TEST(Cli, ImportWithStatedUtmCrs)
{
    const CliRun r = cli({QStringLiteral("import"), data("demo-anchors.csv"), QStringLiteral("--crs"),
                       QStringLiteral("EPSG:32651"), QStringLiteral("--json")});
    ASSERT_EQ(r.exitCode, 0) << r.err.toStdString();
    EXPECT_EQ(r.json()[QStringLiteral("crs")].toString(), QStringLiteral("EPSG:32651"));
}

TEST(Cli, ImportBadLatitudeNamesFileAndLine)
{
    const CliRun r = cli({QStringLiteral("import"), data("bad-latitude.csv"), QStringLiteral("--json")});
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_TRUE(r.out.isEmpty());
    EXPECT_TRUE(r.err.contains("bad-latitude.csv:3")) << r.err.toStdString();
    EXPECT_TRUE(r.err.toLower().contains("latitude")) << r.err.toStdString();
}

TEST(Cli, ImportMissingFile)
{
    const CliRun r = cli({QStringLiteral("import"), data("no-such-file.csv")});
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_TRUE(r.err.contains("no-such-file.csv")) << r.err.toStdString();
}

TEST(Cli, PlanDemoWritesMissionAndReport)
{
    QTemporaryDir dir;
    ASSERT_TRUE(dir.isValid());
    const QString out = dir.filePath(QStringLiteral("demo.json"));
    const CliRun r = cli({QStringLiteral("plan"), QStringLiteral("--demo"), QStringLiteral("--out"), out, QStringLiteral("--json")});
    ASSERT_EQ(r.exitCode, 0) << r.err.toStdString();
    const QJsonObject j = r.json();
    for (const char* key : {"row_deviation_max_m", "min_radius_m", "min_radius_t_s", "vehicle_min_radius_m",
                            "min_lane_margin_m", "wheel_on_bed_m", "headland_ok", "errors", "warnings"})
        EXPECT_TRUE(j.contains(QLatin1String(key))) << key;
    EXPECT_TRUE(j[QStringLiteral("headland_ok")].isBool());
    EXPECT_NEAR(j[QStringLiteral("vehicle_min_radius_m")].toDouble(), 1.386, 1e-3);
    // READING-NOTES §3: the demo turn's tightest radius is about 1.48 m: below r_m, above the
    // physical minimum.
    EXPECT_NEAR(j[QStringLiteral("min_radius_m")].toDouble(), 1.48, 0.02);
    // Two wheels cut onto the beds where the global spline bends the row ends (an error), and
    // the turn is tighter than r_m (a warning); the mission file is written all the same.
    EXPECT_LT(j[QStringLiteral("min_lane_margin_m")].toDouble(), 0.0);
    EXPECT_GT(j[QStringLiteral("wheel_on_bed_m")].toDouble(), 0.0);
    EXPECT_FALSE(j[QStringLiteral("errors")].toArray().isEmpty()) << r.out.toStdString();
    EXPECT_FALSE(j[QStringLiteral("warnings")].toArray().isEmpty());
    EXPECT_TRUE(j[QStringLiteral("wheels")].toObject().contains(QStringLiteral("rear_left")));

    QFile f(out);
    ASSERT_TRUE(f.open(QIODevice::ReadOnly));
    const QJsonObject mission = QJsonDocument::fromJson(f.readAll()).object();
    EXPECT_EQ(mission[QStringLiteral("format")].toString(), QStringLiteral("strippilot-mission"));
    EXPECT_EQ(mission[QStringLiteral("version")].toInt(), 2);
    EXPECT_EQ(mission[QStringLiteral("crs")].toObject()[QStringLiteral("id")].toString(), QStringLiteral("EPSG:3826"));
    EXPECT_EQ(mission[QStringLiteral("anchors")].toObject()[QStringLiteral("name")].toArray().size(), 4);
    EXPECT_EQ(mission[QStringLiteral("knots")].toObject()[QStringLiteral("x_m")].toArray().size(), 9);
    const QJsonArray times = mission[QStringLiteral("segments")].toObject()[QStringLiteral("T_s")].toArray();
    ASSERT_EQ(times.size(), 8);
    for (const QJsonValue& T : times)
        EXPECT_DOUBLE_EQ(T.toDouble(), 40.0);
}

TEST(Cli, PlanHumanReportSaysWhereTheMissionIs)
{
    QTemporaryDir dir;
    const QString out = dir.filePath(QStringLiteral("m.json"));
    const CliRun r = cli({QStringLiteral("plan"), QStringLiteral("--demo"), QStringLiteral("--out"), out});
    ASSERT_EQ(r.exitCode, 0) << r.err.toStdString();
    EXPECT_TRUE(r.out.contains("Minimum radius of curvature"));
    EXPECT_TRUE(r.out.contains(out.toUtf8())) << r.out.toStdString();
    // Which anchors make which row (the demo pairs in driving order).
    EXPECT_TRUE(r.out.contains("Rows (anchors paired in driving order):\n  row 1: p1 -> p3\n  row 2: p7 -> p9\n"))
        << r.out.toStdString();
}

TEST(Cli, PlanFromAnchorFileWithSpeeds)
{
    QTemporaryDir dir;
    const QString out = dir.filePath(QStringLiteral("m.json"));
    // The paper's style (an imported field is planned with straight rows by default).
    const CliRun r = cli({QStringLiteral("plan"), QStringLiteral("--anchors"), data("demo-anchors.csv"), QStringLiteral("--row-speed"),
                       QStringLiteral("0.5"), QStringLiteral("--turn-speed"), QStringLiteral("0.3"), QStringLiteral("--out"), out,
                       QStringLiteral("--path-style"), QStringLiteral("paper-spline"), QStringLiteral("--json")});
    ASSERT_EQ(r.exitCode, 0) << r.err.toStdString();
    QFile f(out);
    ASSERT_TRUE(f.open(QIODevice::ReadOnly));
    const QJsonObject mission = QJsonDocument::fromJson(f.readAll()).object();
    const QJsonArray times = mission[QStringLiteral("segments")].toObject()[QStringLiteral("T_s")].toArray();
    ASSERT_EQ(times.size(), 8);
    // Row 1 halves are 2.2146 m long at 0.5 m/s.
    EXPECT_NEAR(times[0].toDouble(), 2.21455 / 0.5, 1e-2);
}

TEST(Cli, PlanImpossibleTurnFailsWithoutWritingAMission)
{
    QTemporaryDir dir;
    const QString out = dir.filePath(QStringLiteral("m.json"));
    const CliRun r = cli({QStringLiteral("plan"), QStringLiteral("--demo"), QStringLiteral("--rm"), QStringLiteral("1.0"),
                       QStringLiteral("--out"), out});
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_TRUE(r.err.contains("r_m")) << r.err.toStdString();
    EXPECT_FALSE(QFile::exists(out));
}

TEST(Cli, PlanUsageErrors)
{
    EXPECT_EQ(cli({QStringLiteral("plan"), QStringLiteral("--demo")}).exitCode, 2);  // no --out
    EXPECT_EQ(cli({QStringLiteral("plan"), QStringLiteral("--out"), QStringLiteral("x.json")}).exitCode, 2);
    EXPECT_EQ(cli({QStringLiteral("plan"), QStringLiteral("--demo"), QStringLiteral("--segment-time"), QStringLiteral("4"),
                   QStringLiteral("--row-speed"), QStringLiteral("1"), QStringLiteral("--out"), QStringLiteral("x.json")})
                  .exitCode,
              2);
}

TEST(Cli, PlanStrictFailsOnCheckErrors)
{
    QTemporaryDir dir;
    const QString out = dir.filePath(QStringLiteral("m.json"));
    // A 17.7 deg steering limit makes the demo turn infeasible (READING-NOTES §3).
    const CliRun r = cli({QStringLiteral("plan"), QStringLiteral("--demo"), QStringLiteral("--steer-limit"), QStringLiteral("17.7"),
                       QStringLiteral("--out"), out, QStringLiteral("--json"), QStringLiteral("--strict")});
    EXPECT_EQ(r.exitCode, 3) << r.err.toStdString();
    EXPECT_FALSE(r.json()[QStringLiteral("errors")].toArray().isEmpty());
}

TEST(Cli, PlanStraightRowsPassesItsChecksAndIsSaved)
{
    QTemporaryDir dir;
    const QString out = dir.filePath(QStringLiteral("m.json"));
    const CliRun r = cli({QStringLiteral("plan"), QStringLiteral("--demo"), QStringLiteral("--path-style"),
                          QStringLiteral("straight-rows"), QStringLiteral("--out"), out, QStringLiteral("--json"),
                          QStringLiteral("--strict")});
    ASSERT_EQ(r.exitCode, 0) << r.err.toStdString();
    const QJsonObject j = r.json();
    EXPECT_TRUE(j[QStringLiteral("errors")].toArray().isEmpty()) << r.out.toStdString();
    EXPECT_LT(j[QStringLiteral("row_deviation_max_m")].toDouble(), 1e-3);
    EXPECT_GT(j[QStringLiteral("min_radius_m")].toDouble(), 1.15 * 1.3856);
    EXPECT_EQ(j[QStringLiteral("wheel_on_bed_m")].toDouble(), 0.0);
    EXPECT_TRUE(j[QStringLiteral("headland_ok")].toBool());
    QFile f(out);
    ASSERT_TRUE(f.open(QIODevice::ReadOnly));
    const QJsonObject mission = QJsonDocument::fromJson(f.readAll()).object();
    EXPECT_EQ(mission[QStringLiteral("path_style")].toString(), QStringLiteral("straight-rows"));
    EXPECT_GT(mission[QStringLiteral("segments")].toObject()[QStringLiteral("T_s")].toArray().size(), 8);
    // The paper's style stays the default, and says so in the file.
    const QString paper = dir.filePath(QStringLiteral("p.json"));
    ASSERT_EQ(cli({QStringLiteral("plan"), QStringLiteral("--demo"), QStringLiteral("--out"), paper}).exitCode, 0);
    QFile g(paper);
    ASSERT_TRUE(g.open(QIODevice::ReadOnly));
    EXPECT_EQ(QJsonDocument::fromJson(g.readAll()).object()[QStringLiteral("path_style")].toString(),
              QStringLiteral("paper-spline"));
}

TEST(Cli, PlanStraightRowsInAShallowHeadlandSaysWhatIsMissing)
{
    QTemporaryDir dir;
    const QString out = dir.filePath(QStringLiteral("m.json"));
    const CliRun r = cli({QStringLiteral("plan"), QStringLiteral("--demo"), QStringLiteral("--path-style"),
                          QStringLiteral("straight-rows"), QStringLiteral("--wb"), QStringLiteral("2.5"),
                          QStringLiteral("--out"), out});
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_TRUE(r.err.contains("w_b = 2.500 m")) << r.err.toStdString();
    EXPECT_TRUE(r.err.contains("1.593 m")) << r.err.toStdString();
    EXPECT_TRUE(r.err.contains("a five-point turn needs a headland of")) << r.err.toStdString();
    EXPECT_FALSE(QFile::exists(out));
    // At 3 m it plans, with K-turns.
    const CliRun k = cli({QStringLiteral("plan"), QStringLiteral("--demo"), QStringLiteral("--path-style"),
                          QStringLiteral("straight-rows"), QStringLiteral("--wb"), QStringLiteral("3"),
                          QStringLiteral("--out"), out});
    EXPECT_EQ(k.exitCode, 0) << k.err.toStdString();
    EXPECT_TRUE(k.out.contains("K-turn")) << k.out.toStdString();
}

TEST(Cli, PlanUnknownPathStyleNamesTheChoices)
{
    QTemporaryDir dir;
    const CliRun r = cli({QStringLiteral("plan"), QStringLiteral("--demo"), QStringLiteral("--path-style"),
                          QStringLiteral("straight"), QStringLiteral("--out"), dir.filePath(QStringLiteral("m.json"))});
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_TRUE(r.err.contains("--path-style expects one of paper-spline, straight-rows, got 'straight'"))
        << r.err.toStdString();
    const CliRun help = cli({QStringLiteral("plan"), QStringLiteral("--help")});
    EXPECT_TRUE(help.out.contains("--path-style")) << help.out.toStdString();
}

}  // namespace
