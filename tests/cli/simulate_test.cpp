// End-to-end tests of `strippilot-cli simulate` and `compare`: the binary is run as a script would
// run it, and its JSON, CSV, PNG and markdown outputs are read back.

#include "cli_run.h"

#include <gtest/gtest.h>

#include <QByteArray>
#include <QColor>
#include <QDir>
#include <QFile>
#include <QImage>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QProcessEnvironment>
#include <QTemporaryDir>

#include <algorithm>
#include <cmath>
#include <optional>

namespace {

using sp::clitest::CliRun;
using sp::clitest::cli;

CliRun simulate(QStringList args)
{
    args.prepend(QStringLiteral("simulate"));
    return cli(args);
}

double number(const QJsonObject& j, const char* key)
{
    const QJsonValue v = j.value(QLatin1String(key));
    EXPECT_TRUE(v.isDouble()) << key << " is not a number";
    return v.toDouble(std::nan(""));
}

// The keys issue 3 asks for, and the ones docs/simulate-cli.md documents on top.
constexpr const char* kRequiredKeys[] = {
    "cross_track_rms_m", "cross_track_max_m", "cross_track_p95_m", "heading_rms_rad", "min_lane_margin_m",
    "wheel_on_bed_m", "outside_headland_m", "steer_tv_rad_per_s", "steer_hf_share", "converge_time_s",
    "sim_wall_time_s",
};
constexpr const char* kFurtherKeys[] = {
    "along_track_rms_m", "along_track_max_m", "heading_max_rad", "min_lane_margin_left_m", "min_lane_margin_right_m",
    "min_lane_margin_t_s", "wheel_on_bed_left_m", "wheel_on_bed_right_m", "headland_worst_clearance_m",
    "steer_tv_front_rad_per_s", "steer_tv_rear_rad_per_s", "steer_tv_actual_rad_per_s", "steer_hf_share_front",
    "steer_hf_share_rear", "control_effort_steer_rate_rms_rad_per_s", "control_effort_ax_rms_mps2", "saturated_share",
    "reaching_integral_m_s", "duration_s", "path_duration_s", "seed",
};

TEST(Simulate, HelpDocumentsEveryFlagWithUnits)
{
    const CliRun r = simulate({QStringLiteral("--help")});
    ASSERT_EQ(r.exitCode, 0) << r.err.toStdString();
    EXPECT_TRUE(r.out.contains("Usage: strippilot-cli simulate")) << r.out.toStdString();
    for (const char* flag : {"--mission", "--demo", "--controller", "--C1", "--h", "--k", "--rho", "--phi",
                             "--row-speed", "--turn-speed", "--segment-time", "--ideal", "--estimator", "--gnss-noise",
                             "--heading-noise", "--latency", "--mismatch", "--slope", "--offset", "--seed", "--json",
                             "--csv", "--plots", "--plot-prefix"})
        EXPECT_TRUE(r.out.contains(QByteArray(flag) + ' ')) << flag << " is not in --help";
    for (const char* unit : {"m/s", "seconds", "metres", "degrees", "1/s", "m/s^2"})
        EXPECT_TRUE(r.out.contains(unit)) << unit;
    // Top-level help lists the command.
    const CliRun top = cli({QStringLiteral("--help")});
    EXPECT_TRUE(top.out.contains("simulate"));
    EXPECT_TRUE(top.out.contains("compare"));
}

TEST(Simulate, DemoJsonHasEveryKeyAndSaneValues)
{
    const CliRun r = simulate({QStringLiteral("--demo"), QStringLiteral("--json")});
    ASSERT_EQ(r.exitCode, 0) << r.err.toStdString();
    const QJsonObject j = r.json();
    for (const char* key : kRequiredKeys)
        EXPECT_TRUE(j.contains(QLatin1String(key))) << key;
    for (const char* key : kFurtherKeys)
        EXPECT_TRUE(j.contains(QLatin1String(key))) << key;
    // Flat: no value is an object or an array, but for the gains, which are the mission file's
    // "controller.gains" object as it is (docs/simulate-cli.md).
    for (auto it = j.begin(); it != j.end(); ++it) {
        if (it.key() != QLatin1String("gains")) {
            EXPECT_FALSE(it->isObject() || it->isArray()) << it.key().toStdString();
        }
    }
    EXPECT_EQ(j.value(QStringLiteral("controller")).toString(), QStringLiteral("bsmc"));
    const QJsonObject gains = j.value(QStringLiteral("gains")).toObject();
    EXPECT_DOUBLE_EQ(gains.value(QStringLiteral("C1")).toDouble(), 2.0);  // Table I's
    for (auto it = gains.begin(); it != gains.end(); ++it)
        EXPECT_TRUE(it->isDouble()) << it.key().toStdString();

    const double rms = number(j, "cross_track_rms_m");
    const double p95 = number(j, "cross_track_p95_m");
    const double max = number(j, "cross_track_max_m");
    EXPECT_GT(rms, 0.0);  // disturbances are on by default
    EXPECT_LT(rms, 0.05);
    EXPECT_LE(rms, max);
    EXPECT_LE(p95, max);
    EXPECT_GT(number(j, "heading_rms_rad"), 0.0);
    EXPECT_LT(number(j, "heading_rms_rad"), 0.1);
    // Lane margins: below the 0.13 m of a robot centred on its bed, above -w_f (a wheel cannot be
    // further onto the bed than across it), and a negative margin means distance driven on a bed.
    // Whether BSMC keeps the margin positive is the simulator's claim (tests/sim), not the CLI's.
    const double margin = number(j, "min_lane_margin_m");
    EXPECT_LT(margin, 0.13 + 1e-9);
    EXPECT_GT(margin, -0.8);
    EXPECT_DOUBLE_EQ(margin, std::min(number(j, "min_lane_margin_left_m"), number(j, "min_lane_margin_right_m")));
    const double onBed = number(j, "wheel_on_bed_m");
    EXPECT_GE(onBed, 0.0);
    EXPECT_NEAR(onBed, number(j, "wheel_on_bed_left_m") + number(j, "wheel_on_bed_right_m"), 1e-9);
    if (margin < 0.0) {
        EXPECT_GT(onBed, 0.0);
    }
    EXPECT_GE(number(j, "outside_headland_m"), 0.0);
    EXPECT_GT(number(j, "steer_tv_rad_per_s"), 0.0);
    const double hf = number(j, "steer_hf_share");
    EXPECT_GE(hf, 0.0);
    EXPECT_LE(hf, 1.0);
    EXPECT_GT(number(j, "sim_wall_time_s"), 0.0);
    EXPECT_DOUBLE_EQ(number(j, "path_duration_s"), 320.0);  // eight segments of 40 s
    EXPECT_GE(number(j, "duration_s"), 320.0);
    const QJsonValue converge = j.value(QStringLiteral("converge_time_s"));
    EXPECT_TRUE(converge.isDouble() || converge.isNull());
}

// Where the command's time goes (docs/simulate-cli.md, "Timing"): the parts add up to no more
// than the total, the loop and the annotation are simulate()'s, and the ratio is total / loop.
TEST(Simulate, JsonTellsWhereTheWallTimeWent)
{
    const QTemporaryDir dir;
    ASSERT_TRUE(dir.isValid());
    const QString csv = dir.filePath(QStringLiteral("series.csv"));
    const CliRun r = simulate({QStringLiteral("--demo"), QStringLiteral("--json"), QStringLiteral("--csv"), csv});
    ASSERT_EQ(r.exitCode, 0) << r.err.toStdString();
    const QJsonObject j = r.json();
    const double load = number(j, "timing_load_s"), simulateS = number(j, "timing_simulate_s");
    const double loop = number(j, "timing_loop_s"), annotate = number(j, "timing_annotate_s");
    const double metrics = number(j, "timing_metrics_s"), output = number(j, "timing_output_s");
    const double total = number(j, "timing_total_s");
    for (const double v : {load, simulateS, loop, annotate, metrics, output})
        EXPECT_GT(v, 0.0);
    EXPECT_LE(loop + annotate, simulateS * (1.0 + 1e-9) + 1e-6);
    EXPECT_LE(load + simulateS + metrics + output, total * (1.0 + 1e-9) + 1e-6);
    EXPECT_NEAR(number(j, "timing_total_over_loop"), total / loop, 1e-9 * total / loop);
    EXPECT_NEAR(number(j, "sim_wall_time_s"), loop + annotate, 1e-3);
}

TEST(Simulate, TextReportEndsWithTheWallTimeSplit)
{
    const CliRun r = simulate({QStringLiteral("--demo")});
    ASSERT_EQ(r.exitCode, 0) << r.err.toStdString();
    EXPECT_TRUE(r.out.contains("Wall time ")) << r.out.toStdString();
    EXPECT_TRUE(r.out.contains("(loop ")) << r.out.toStdString();
}

TEST(Simulate, IdealTracksCloserThanTheDefaultDisturbances)
{
    const CliRun def = simulate({QStringLiteral("--demo"), QStringLiteral("--json")});
    const CliRun ideal = simulate({QStringLiteral("--demo"), QStringLiteral("--ideal"), QStringLiteral("--json")});
    ASSERT_EQ(def.exitCode, 0) << def.err.toStdString();
    ASSERT_EQ(ideal.exitCode, 0) << ideal.err.toStdString();
    EXPECT_LT(number(ideal.json(), "cross_track_rms_m"), number(def.json(), "cross_track_rms_m"));
    EXPECT_LT(number(ideal.json(), "cross_track_max_m"), number(def.json(), "cross_track_max_m"));

    // A single disturbance on top of --ideal has an effect (the estimator comes back for it).
    const CliRun noisy = simulate({QStringLiteral("--demo"), QStringLiteral("--ideal"), QStringLiteral("--gnss-noise"),
                                   QStringLiteral("0.02"), QStringLiteral("--json")});
    ASSERT_EQ(noisy.exitCode, 0) << noisy.err.toStdString();
    EXPECT_GT(number(noisy.json(), "cross_track_rms_m"), number(ideal.json(), "cross_track_rms_m"));
    const CliRun offset = simulate({QStringLiteral("--demo"), QStringLiteral("--ideal"), QStringLiteral("--offset"),
                                    QStringLiteral("0.2"), QStringLiteral("--json")});
    ASSERT_EQ(offset.exitCode, 0) << offset.err.toStdString();
    EXPECT_GE(number(offset.json(), "cross_track_max_m"), 0.15);
}

TEST(Simulate, SeedIsReproducibleAndMatters)
{
    const QStringList base{QStringLiteral("--demo"), QStringLiteral("--row-speed"), QStringLiteral("0.5"),
                           QStringLiteral("--turn-speed"), QStringLiteral("0.3"), QStringLiteral("--json")};
    const CliRun a = simulate(base + QStringList{QStringLiteral("--seed"), QStringLiteral("7")});
    const CliRun b = simulate(base + QStringList{QStringLiteral("--seed"), QStringLiteral("7")});
    const CliRun c = simulate(base + QStringList{QStringLiteral("--seed"), QStringLiteral("8")});
    ASSERT_EQ(a.exitCode, 0) << a.err.toStdString();
    EXPECT_EQ(number(a.json(), "cross_track_rms_m"), number(b.json(), "cross_track_rms_m"));
    EXPECT_NE(number(a.json(), "cross_track_rms_m"), number(c.json(), "cross_track_rms_m"));
    EXPECT_EQ(number(a.json(), "seed"), 7.0);
}

TEST(Simulate, TimingFlagsReplanTheMission)
{
    const CliRun r = simulate(
        {QStringLiteral("--demo"), QStringLiteral("--segment-time"), QStringLiteral("20"), QStringLiteral("--json")});
    ASSERT_EQ(r.exitCode, 0) << r.err.toStdString();
    EXPECT_DOUBLE_EQ(number(r.json(), "path_duration_s"), 160.0);
    const CliRun s = simulate({QStringLiteral("--demo"), QStringLiteral("--row-speed"), QStringLiteral("0.5"),
                               QStringLiteral("--turn-speed"), QStringLiteral("0.3"), QStringLiteral("--json")});
    ASSERT_EQ(s.exitCode, 0) << s.err.toStdString();
    const double d = number(s.json(), "path_duration_s");
    EXPECT_GT(d, 20.0);   // two 4.4 m rows at 0.5 m/s and a U-turn of about 11 m of chords at 0.3 m/s
    EXPECT_LT(d, 60.0);
}

TEST(Simulate, ReadableTableHasUnits)
{
    const CliRun r = simulate({QStringLiteral("--demo"), QStringLiteral("--controller"), QStringLiteral("stanley")});
    ASSERT_EQ(r.exitCode, 0) << r.err.toStdString();
    EXPECT_TRUE(r.out.contains("Stanley")) << r.out.toStdString();
    EXPECT_TRUE(r.out.contains("Cross-track error RMS"));
    EXPECT_TRUE(r.out.contains(" m\n"));
    EXPECT_TRUE(r.out.contains(" rad/s\n"));
    // Warnings (a path check the demo fails) may go to stderr, errors may not.
    EXPECT_FALSE(r.err.contains("error")) << r.err.toStdString();
}

TEST(Simulate, CsvHasAHeaderWithUnitsAndOneRowPerUpdate)
{
    QTemporaryDir dir;
    ASSERT_TRUE(dir.isValid());
    const QString csv = dir.filePath(QStringLiteral("run.csv"));
    const CliRun r = simulate({QStringLiteral("--demo"), QStringLiteral("--segment-time"), QStringLiteral("10"),
                               QStringLiteral("--csv"), csv, QStringLiteral("--json")});
    ASSERT_EQ(r.exitCode, 0) << r.err.toStdString();
    QFile f(csv);
    ASSERT_TRUE(f.open(QIODevice::ReadOnly));
    const QList<QByteArray> lines = f.readAll().split('\n');
    ASSERT_GT(lines.size(), 2);
    const QList<QByteArray> header = lines.front().split(',');
    EXPECT_EQ(header.front(), "t_s");
    for (const char* column : {"x_ref_m", "y_ref_m", "psi_ref_rad", "x_m", "y_m", "psi_rad", "cross_track_m",
                               "along_track_m", "heading_error_rad", "e1_x_m", "s_x_mps", "s_psi_rad_per_s",
                               "delta_f_rad", "delta_r_rad", "delta_f_cmd_rad", "fyf_n", "fyr_n", "lane_left_m",
                               "lane_right_m"})
        EXPECT_TRUE(header.contains(column)) << column;

    // One row per controller update (100 Hz) from t = 0 to the end of the run, and a final newline.
    EXPECT_TRUE(lines.back().isEmpty());
    const qsizetype rows = lines.size() - 2;
    const double duration = number(r.json(), "duration_s");
    EXPECT_NEAR(static_cast<double>(rows), duration / 0.01 + 1.0, 1.0);
    double previous = -1.0;
    for (qsizetype i = 1; i <= rows; ++i) {
        const QList<QByteArray> fields = lines[i].split(',');
        ASSERT_EQ(fields.size(), header.size()) << "row " << i;
        bool ok = false;
        const double t = fields.front().toDouble(&ok);
        ASSERT_TRUE(ok) << lines[i].toStdString();
        ASSERT_NEAR(t - previous, i == 1 ? 1.0 : 0.01, 1e-9) << "row " << i;
        previous = t;
    }
    // The lane margins are NaN in the headland (no bed under the robot), numbers on the rows.
    const qsizetype lane = header.indexOf("lane_left_m");
    int nan = 0;
    int finite = 0;
    for (qsizetype i = 1; i <= rows; ++i) {
        const QByteArray v = lines[i].split(',')[lane];
        (v == "NaN" ? nan : finite) += 1;
    }
    EXPECT_GT(nan, 0);
    EXPECT_GT(finite, 0);
}

/// Whether the image has at least `count` pixels within `tolerance` (per channel) of `colour`.
bool hasColour(const QImage& image, QRgb colour, int count, int tolerance = 24)
{
    const QColor c = QColor::fromRgb(colour);
    int found = 0;
    for (int y = 0; y < image.height(); ++y)
        for (int x = 0; x < image.width(); ++x) {
            const QColor p = image.pixelColor(x, y);
            if (std::abs(p.red() - c.red()) <= tolerance && std::abs(p.green() - c.green()) <= tolerance &&
                std::abs(p.blue() - c.blue()) <= tolerance && ++found >= count)
                return true;
        }
    return false;
}

TEST(Simulate, PlotsWriteFivePngsOfTheDocumentedSize)
{
    QTemporaryDir dir;
    ASSERT_TRUE(dir.isValid());
    const QString plots = dir.filePath(QStringLiteral("plots/nested"));  // created if missing
    // Headless without being told: strippilot-cli picks the offscreen platform itself.
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    env.remove(QStringLiteral("QT_QPA_PLATFORM"));
    env.remove(QStringLiteral("DISPLAY"));
    env.remove(QStringLiteral("WAYLAND_DISPLAY"));
    const CliRun r = cli({QStringLiteral("simulate"), QStringLiteral("--demo"), QStringLiteral("--plots"), plots,
                          QStringLiteral("--plot-prefix"), QStringLiteral("demo-")},
                         env);
    ASSERT_EQ(r.exitCode, 0) << r.err.toStdString();

    struct Expected {
        const char* name;
        int width;
        int height;
    };
    for (const Expected& e : {Expected{"demo-path.png", 1000, 1250}, Expected{"demo-heading.png", 1200, 800},
                              Expected{"demo-lane-margins.png", 1200, 800}, Expected{"demo-steering.png", 1200, 800},
                              Expected{"demo-sliding-surface.png", 1200, 800}}) {
        const QString path = QDir(plots).filePath(QLatin1String(e.name));
        EXPECT_TRUE(r.out.contains(QDir::toNativeSeparators(path).toUtf8())) << e.name << " is not reported";
        QFile f(path);
        ASSERT_TRUE(f.exists()) << e.name;
        EXPECT_GT(f.size(), 10000) << e.name;
        QImage image;
        ASSERT_TRUE(image.load(path, "PNG")) << e.name;
        EXPECT_EQ(image.width(), e.width) << e.name;
        EXPECT_EQ(image.height(), e.height) << e.name;
        // Drawn on, not blank: black text and axes and the blue of the actual signal or the limit red.
        EXPECT_TRUE(hasColour(image, 0x000000, 500)) << e.name;
    }
    QImage map(QDir(plots).filePath(QStringLiteral("demo-path.png")));
    EXPECT_TRUE(hasColour(map, 0xB0B0B0, 5000, 2)) << "no gray beds on the map";
    EXPECT_TRUE(hasColour(map, 0x0072B2, 200)) << "no blue actual path";
    EXPECT_TRUE(hasColour(map, 0xE69F00, 200)) << "no orange left wheel tracks";
    EXPECT_TRUE(hasColour(map, 0xD55E00, 200)) << "no vermillion right wheel tracks";
    QImage lanes(QDir(plots).filePath(QStringLiteral("demo-lane-margins.png")));
    EXPECT_TRUE(hasColour(lanes, 0xC00000, 200)) << "no red bed-edge limits";
    EXPECT_TRUE(hasColour(lanes, 0xE69F00, 200)) << "no orange w_dl";
}

TEST(Simulate, BadFlagsAndValuesGiveClearErrors)
{
    struct Case {
        QStringList args;
        int exitCode;
        std::vector<const char*> says;
    };
    const QString demo = QStringLiteral("--demo");
    const std::vector<Case> cases = {
        {{}, 2, {"--mission FILE or --demo"}},
        {{demo, QStringLiteral("--mission"), QStringLiteral("x.json")}, 2, {"--mission FILE or --demo"}},
        {{demo, QStringLiteral("--bogus")}, 2, {"bogus"}},
        {{demo, QStringLiteral("extra")}, 2, {"unexpected argument 'extra'"}},
        {{demo, QStringLiteral("--segment-time"), QStringLiteral("40"), QStringLiteral("--row-speed"), QStringLiteral("0.5")},
         2,
         {"--segment-time", "--row-speed"}},
        {{demo, QStringLiteral("--plot-prefix"), QStringLiteral("x-")}, 2, {"--plot-prefix needs --plots"}},
        {{demo, QStringLiteral("--controller"), QStringLiteral("lqr")}, 1, {"--controller", "lqr", "pure-pursuit"}},
        {{demo, QStringLiteral("--estimator"), QStringLiteral("oracle")}, 1, {"--estimator", "oracle", "kalman"}},
        {{demo, QStringLiteral("--gnss-noise"), QStringLiteral("abc")}, 1, {"--gnss-noise", "abc", "m"}},
        {{demo, QStringLiteral("--gnss-noise"), QStringLiteral("2")}, 1, {"--gnss-noise", "between 0 and 1 m", "got 2"}},
        {{demo, QStringLiteral("--latency"), QStringLiteral("1.5")}, 1, {"--latency", "between 0 and 1 s"}},
        {{demo, QStringLiteral("--mismatch"), QStringLiteral("1")}, 1, {"--mismatch", "strictly between -1 and 1"}},
        {{demo, QStringLiteral("--slope"), QStringLiteral("-2")}, 1, {"--slope", "grade"}},
        {{demo, QStringLiteral("--offset"), QStringLiteral("50")}, 1, {"--offset", "m"}},
        {{demo, QStringLiteral("--C1"), QStringLiteral("-1")}, 1, {"--C1", "greater than 0 1/s"}},
        {{demo, QStringLiteral("--phi"), QStringLiteral("0")}, 1, {"--phi", "m/s"}},
        {{demo, QStringLiteral("--h"), QStringLiteral("nan")}, 1, {"--h"}},
        {{demo, QStringLiteral("--row-speed"), QStringLiteral("0")}, 1, {"--row-speed", "m/s"}},
        {{demo, QStringLiteral("--seed"), QStringLiteral("-3")}, 1, {"--seed", "whole number", "-3"}},
        {{QStringLiteral("--mission"), QStringLiteral("/nonexistent/mission.json")}, 1, {"/nonexistent/mission.json"}},
    };
    for (const Case& c : cases) {
        const CliRun r = simulate(c.args);
        const std::string what = c.args.join(u' ').toStdString();
        EXPECT_EQ(r.exitCode, c.exitCode) << what << ": " << r.err.toStdString();
        EXPECT_TRUE(r.out.isEmpty()) << what;
        for (const char* s : c.says)
            EXPECT_TRUE(r.err.contains(s)) << what << " does not say '" << s << "': " << r.err.toStdString();
    }
}

TEST(Simulate, MissionFileFromPlanGivesTheSameRunAsTheDemo)
{
    QTemporaryDir dir;
    ASSERT_TRUE(dir.isValid());
    const QString mission = dir.filePath(QStringLiteral("mission.json"));
    const CliRun plan = cli({QStringLiteral("plan"), QStringLiteral("--demo"), QStringLiteral("--row-speed"),
                             QStringLiteral("0.5"), QStringLiteral("--turn-speed"), QStringLiteral("0.3"),
                             QStringLiteral("--out"), mission});
    ASSERT_EQ(plan.exitCode, 0) << plan.err.toStdString();

    const CliRun fromFile = simulate({QStringLiteral("--mission"), mission, QStringLiteral("--json")});
    const CliRun fromDemo = simulate({QStringLiteral("--demo"), QStringLiteral("--row-speed"), QStringLiteral("0.5"),
                                      QStringLiteral("--turn-speed"), QStringLiteral("0.3"), QStringLiteral("--json")});
    ASSERT_EQ(fromFile.exitCode, 0) << fromFile.err.toStdString();
    ASSERT_EQ(fromDemo.exitCode, 0) << fromDemo.err.toStdString();
    const QJsonObject a = fromFile.json();
    const QJsonObject b = fromDemo.json();
    EXPECT_NEAR(number(a, "path_duration_s"), number(b, "path_duration_s"), 1e-9);
    EXPECT_NEAR(number(a, "cross_track_rms_m"), number(b, "cross_track_rms_m"), 1e-6);
    EXPECT_NEAR(number(a, "min_lane_margin_m"), number(b, "min_lane_margin_m"), 1e-6);

    // The file's timing can be overridden too.
    const CliRun slower = simulate({QStringLiteral("--mission"), mission, QStringLiteral("--segment-time"),
                                    QStringLiteral("40"), QStringLiteral("--json")});
    ASSERT_EQ(slower.exitCode, 0) << slower.err.toStdString();
    EXPECT_DOUBLE_EQ(number(slower.json(), "path_duration_s"), 320.0);
}

// Issue 11, item 2: the mission file's controller and simulation sections are what `simulate
// --mission` runs, unless a flag overrides them; the JSON names the controller and its gains.
TEST(Simulate, TheMissionFilesControllerAndSimulationAreUsedUnlessAFlagOverrides)
{
    QTemporaryDir dir;
    ASSERT_TRUE(dir.isValid());
    const QString path = dir.filePath(QStringLiteral("mission.json"));
    const CliRun plan = cli({QStringLiteral("plan"), QStringLiteral("--demo"), QStringLiteral("--row-speed"),
                             QStringLiteral("0.5"), QStringLiteral("--turn-speed"), QStringLiteral("0.3"),
                             QStringLiteral("--out"), path});
    ASSERT_EQ(plan.exitCode, 0) << plan.err.toStdString();
    QFile f(path);
    ASSERT_TRUE(f.open(QIODevice::ReadOnly));
    QJsonObject mission = QJsonDocument::fromJson(f.readAll()).object();
    f.close();
    // plan writes the default sections.
    EXPECT_EQ(mission[QStringLiteral("controller")].toObject()[QStringLiteral("name")].toString(), QStringLiteral("bsmc"));
    QJsonObject controller = mission[QStringLiteral("controller")].toObject();
    QJsonObject gains = controller[QStringLiteral("gains")].toObject();
    gains[QStringLiteral("C1")] = 3.5;
    gains[QStringLiteral("h")] = 4.5;
    controller[QStringLiteral("gains")] = gains;
    controller[QStringLiteral("name")] = QStringLiteral("stanley");
    mission[QStringLiteral("controller")] = controller;
    QJsonObject simulation = mission[QStringLiteral("simulation")].toObject();
    QJsonObject disturbances = simulation[QStringLiteral("disturbances")].toObject();
    disturbances[QStringLiteral("seed")] = 77;
    simulation[QStringLiteral("disturbances")] = disturbances;
    mission[QStringLiteral("simulation")] = simulation;
    ASSERT_TRUE(f.open(QIODevice::WriteOnly | QIODevice::Truncate));
    f.write(QJsonDocument(mission).toJson());
    f.close();

    const CliRun fromFile = simulate({QStringLiteral("--mission"), path, QStringLiteral("--json")});
    ASSERT_EQ(fromFile.exitCode, 0) << fromFile.err.toStdString();
    const QJsonObject a = fromFile.json();
    EXPECT_EQ(a[QStringLiteral("controller")].toString(), QStringLiteral("stanley"));
    EXPECT_DOUBLE_EQ(a[QStringLiteral("gains")].toObject()[QStringLiteral("C1")].toDouble(), 3.5);
    EXPECT_DOUBLE_EQ(a[QStringLiteral("gains")].toObject()[QStringLiteral("stanley_gain")].toDouble(), 1.5);
    EXPECT_DOUBLE_EQ(number(a, "seed"), 77.0);

    const CliRun overridden = simulate({QStringLiteral("--mission"), path, QStringLiteral("--controller"),
                                        QStringLiteral("bsmc"), QStringLiteral("--C1"), QStringLiteral("5"),
                                        QStringLiteral("--seed"), QStringLiteral("3"), QStringLiteral("--json")});
    ASSERT_EQ(overridden.exitCode, 0) << overridden.err.toStdString();
    const QJsonObject b = overridden.json();
    EXPECT_EQ(b[QStringLiteral("controller")].toString(), QStringLiteral("bsmc"));
    EXPECT_DOUBLE_EQ(b[QStringLiteral("gains")].toObject()[QStringLiteral("C1")].toDouble(), 5.0);
    EXPECT_DOUBLE_EQ(b[QStringLiteral("gains")].toObject()[QStringLiteral("h")].toDouble(), 4.5);  // the file's
    EXPECT_DOUBLE_EQ(number(b, "seed"), 3.0);

    // The readable report says where the disturbances came from.
    const CliRun text = simulate({QStringLiteral("--mission"), path});
    ASSERT_EQ(text.exitCode, 0) << text.err.toStdString();
    EXPECT_TRUE(text.out.contains("the mission's disturbances")) << text.out.toStdString();
    EXPECT_TRUE(text.out.contains("seed 77")) << text.out.toStdString();
}

TEST(Compare, WritesTheTableOfAllControllersAtBothTimings)
{
    QTemporaryDir dir;
    ASSERT_TRUE(dir.isValid());
    const QString md = dir.filePath(QStringLiteral("table.md"));
    const CliRun r = cli({QStringLiteral("compare"), QStringLiteral("--demo"), QStringLiteral("--segment-time"),
                          QStringLiteral("20"), QStringLiteral("--out"), md});
    ASSERT_EQ(r.exitCode, 0) << r.err.toStdString();
    QFile f(md);
    ASSERT_TRUE(f.open(QIODevice::ReadOnly));
    const QByteArray text = f.readAll();
    // The exact command heads the file.
    EXPECT_TRUE(text.contains("strippilot-cli compare --demo --segment-time 20 --out " + md.toUtf8())) << text.toStdString();
    EXPECT_TRUE(text.contains("## T = 20 s per segment"));
    EXPECT_TRUE(text.contains("## rows 0.5 m/s, turns 0.3 m/s"));
    for (const char* kind : {"| bsmc |", "| feedforward |", "| pure-pursuit |", "| stanley |"})
        EXPECT_EQ(text.count(kind), 2) << kind;
    EXPECT_TRUE(text.contains("cross-track RMS (cm)"));
}

TEST(Simulate, PathStyleReplansWithStraightRows)
{
    const CliRun paper = simulate({QStringLiteral("--demo"), QStringLiteral("--row-speed"), QStringLiteral("0.5"),
                                   QStringLiteral("--turn-speed"), QStringLiteral("0.3"), QStringLiteral("--json")});
    const CliRun straight = simulate({QStringLiteral("--demo"), QStringLiteral("--row-speed"), QStringLiteral("0.5"),
                                      QStringLiteral("--turn-speed"), QStringLiteral("0.3"), QStringLiteral("--path-style"),
                                      QStringLiteral("straight-rows"), QStringLiteral("--json")});
    ASSERT_EQ(paper.exitCode, 0) << paper.err.toStdString();
    ASSERT_EQ(straight.exitCode, 0) << straight.err.toStdString();
    const QJsonObject p = paper.json(), s = straight.json();
    EXPECT_NE(number(p, "path_duration_s"), number(s, "path_duration_s"));
    // The straight-rows path is feasible: no path-check error is simulated, the wheels stay off.
    EXPECT_FALSE(straight.err.contains("fails a check")) << straight.err.toStdString();
    EXPECT_TRUE(paper.err.contains("fails a check")) << paper.err.toStdString();
    EXPECT_EQ(number(s, "wheel_on_bed_m"), 0.0);
    EXPECT_LT(number(s, "cross_track_max_m"), 0.03);
    // Only the style, at the demo's own timing.
    const CliRun alone = simulate({QStringLiteral("--demo"), QStringLiteral("--path-style"),
                                   QStringLiteral("straight-rows"), QStringLiteral("--json")});
    ASSERT_EQ(alone.exitCode, 0) << alone.err.toStdString();
    EXPECT_DOUBLE_EQ(number(alone.json(), "path_duration_s"), 320.0);
    const CliRun bad = simulate({QStringLiteral("--demo"), QStringLiteral("--path-style"), QStringLiteral("x")});
    EXPECT_EQ(bad.exitCode, 1);
    EXPECT_TRUE(bad.err.contains("paper-spline, straight-rows")) << bad.err.toStdString();
}

TEST(Compare, PathStyleIsStatedAndUsedAtBothTimings)
{
    QTemporaryDir dir;
    const QString md = dir.filePath(QStringLiteral("table.md"));
    const CliRun r = cli({QStringLiteral("compare"), QStringLiteral("--demo"), QStringLiteral("--path-style"),
                          QStringLiteral("straight-rows"), QStringLiteral("--out"), md});
    ASSERT_EQ(r.exitCode, 0) << r.err.toStdString();
    QFile f(md);
    ASSERT_TRUE(f.open(QIODevice::ReadOnly));
    const QByteArray text = f.readAll();
    EXPECT_TRUE(text.contains("Path style straight-rows")) << text.toStdString();
    EXPECT_FALSE(text.contains("fails these checks")) << text.toStdString();
    EXPECT_TRUE(text.contains("Path duration 320.0 s"));
    for (const char* kind : {"| bsmc |", "| feedforward |", "| pure-pursuit |", "| stanley |"})
        EXPECT_EQ(text.count(kind), 2) << kind;
}

}  // namespace
