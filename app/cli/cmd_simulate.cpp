// strippilot-cli simulate: one closed-loop run of a controller on a mission, its metrics, its time
// series (CSV) and its plots (PNG). docs/simulate-cli.md documents every flag and key.

#include "cli_common.h"
#include "sim_options.h"

#include "mission/mission_file.h"
#include "sim/sim_metrics.h"
#include "sim/simulator.h"
#include "sim_plots.h"

#include <QCoreApplication>
#include <QDir>
#include <QFileInfo>
#include <QJsonObject>
#include <QJsonValue>
#include <QSaveFile>

#include <charconv>
#include <chrono>
#include <cmath>
#include <map>

namespace sp::cli {

namespace {

/// How the readable report shows one metric: its JSON key, a label and the unit of the key. A row
/// without a key starts a group, its label the group's title.
struct MetricRow {
    const char* key;
    const char* label;
    const char* unit;
    int decimals;
};

constexpr MetricRow kRows[] = {
    {nullptr, "Tracking (cross-track to the closest point of the path)", "", 0},
    {"cross_track_rms_m", "Cross-track error RMS", "m", 4},
    {"cross_track_max_m", "Cross-track error max", "m", 4},
    {"cross_track_p95_m", "Cross-track error 95th percentile", "m", 4},
    {"cross_track_row_rms_m", "  on rows RMS", "m", 4},
    {"cross_track_row_max_m", "  on rows max", "m", 4},
    {"cross_track_turn_rms_m", "  in U-turns RMS", "m", 4},
    {"cross_track_turn_max_m", "  in U-turns max", "m", 4},
    {"along_track_rms_m", "Along-track error RMS", "m", 4},
    {"along_track_max_m", "Along-track error max", "m", 4},
    {"heading_rms_rad", "Heading error RMS", "rad", 5},
    {"heading_max_rad", "Heading error max", "rad", 5},
    {nullptr, "Beds and headland", "", 0},
    {"min_lane_margin_m", "Minimum lane margin to the bed edge", "m", 4},
    {"min_lane_margin_left_m", "  left wheels", "m", 4},
    {"min_lane_margin_right_m", "  right wheels", "m", 4},
    {"min_lane_margin_t_s", "  at time", "s", 2},
    {"wheel_on_bed_m", "Wheel track over a bed", "m", 3},
    {"wheel_on_bed_left_m", "  left wheels", "m", 3},
    {"wheel_on_bed_right_m", "  right wheels", "m", 3},
    {"outside_headland_m", "Driven with the footprint outside the headland", "m", 3},
    {"headland_worst_clearance_m", "Closest footprint corner to the field boundary", "m", 4},
    {nullptr, "Chattering and effort (commanded steering angles)", "", 0},
    {"steer_tv_rad_per_s", "Steering total variation, front + rear", "rad/s", 5},
    {"steer_tv_front_rad_per_s", "  front", "rad/s", 5},
    {"steer_tv_rear_rad_per_s", "  rear", "rad/s", 5},
    {"steer_tv_actual_rad_per_s", "  of the actual angles, front + rear", "rad/s", 5},
    {"steer_hf_share", "Steering power above 2 Hz, share", "", 5},
    {"steer_hf_share_front", "  front", "", 5},
    {"steer_hf_share_rear", "  rear", "", 5},
    {"control_effort_steer_rate_rms_rad_per_s", "Steering rate RMS", "rad/s", 5},
    {"control_effort_ax_rms_mps2", "Longitudinal acceleration RMS", "m/s^2", 5},
    {"saturated_share", "Share of updates cut by a limit", "", 4},
    {nullptr, "Convergence and run", "", 0},
    {"converge_time_s", "Converged (|cross-track| < 2 cm for 2 s) from", "s", 2},
    {"reaching_integral_m_s", "Integral of |cross-track| until then", "m s", 5},
    {"duration_s", "Run length", "s", 2},
    {"sim_wall_time_s", "Wall time of the simulation", "s", 4},
};

QString formatValue(double v, const char* unit, int decimals)
{
    if (!std::isfinite(v))
        return QStringLiteral("none");
    const QString u = QLatin1String(unit);
    return QString::number(v, 'f', decimals) + (u.isEmpty() ? QString() : QStringLiteral(" ") + u);
}

/// The unit a key's suffix names, for keys the table does not know (added to SimMetrics later).
QString unitOfKey(const QString& key)
{
    struct Suffix {
        const char* suffix;
        const char* unit;
    };
    constexpr Suffix kSuffixes[] = {{"_rad_per_s", "rad/s"}, {"_mps2", "m/s^2"}, {"_m_s", "m s"}, {"_mps", "m/s"},
                                    {"_rad", "rad"},         {"_m", "m"},        {"_s", "s"}};
    for (const Suffix& s : kSuffixes)
        if (key.endsWith(QLatin1String(s.suffix)))
            return QLatin1String(s.unit);
    return {};
}

void printTable(const SimMetrics& metrics, const QString& heading, const QStringList& files)
{
    std::map<QString, double> values;
    for (const auto& [key, value] : toKeyValues(metrics))
        values.emplace(key, value);
    printLine(heading);
    constexpr int kLabelWidth = 50;
    for (const MetricRow& r : kRows) {
        if (r.key == nullptr) {
            printLine(QString());
            printLine(QLatin1String(r.label));
            continue;
        }
        const auto it = values.find(QLatin1String(r.key));
        if (it == values.end())
            continue;
        printLine(QStringLiteral("  %1 %2").arg(QString::fromLatin1(r.label).leftJustified(kLabelWidth),
                                                formatValue(it->second, r.unit, r.decimals)));
        values.erase(it);
    }
    if (!values.empty()) {
        printLine(QString());
        printLine(QStringLiteral("Other"));
        for (const auto& [key, value] : values)
            printLine(QStringLiteral("  %1 %2").arg(key.leftJustified(kLabelWidth),
                                                    formatValue(value, unitOfKey(key).toLatin1().constData(), 5)));
    }
    if (!files.isEmpty()) {
        printLine(QString());
        for (const QString& f : files)
            printLine(QStringLiteral("Wrote %1").arg(QDir::toNativeSeparators(f)));
    }
}

void appendNumber(QByteArray& out, double v)
{
    if (std::isnan(v)) {
        out += "NaN";
        return;
    }
    if (std::isinf(v)) {
        out += v > 0 ? "Inf" : "-Inf";
        return;
    }
    char buf[32];
    const auto r = std::to_chars(buf, buf + sizeof buf, v);  // shortest text that reads back to v
    out.append(buf, r.ptr - buf);
}

/// The time series as CSV: a header of seriesColumns() names (each with its unit as suffix), then
/// one row per sample. Non-finite values (lane margins in the headland) are written as NaN. The
/// text goes to the file in blocks of about 1 MiB: a whole farm's run (millions of rows, gigabytes
/// of text) is never held in memory at once.
Expected<void> writeCsv(const SimResult& result, const QString& path)
{
    const auto columns = seriesColumns();
    QSaveFile file(path);
    if (!file.open(QIODevice::WriteOnly))
        return fail(Error::Kind::Io, QStringLiteral("Cannot write the time series: %1.").arg(file.errorString()), path);
    constexpr qsizetype kBlock = 1 << 20;
    QByteArray out;
    out.reserve(kBlock + static_cast<qsizetype>(columns.size()) * 32);
    const auto flush = [&] {
        const bool ok = file.write(out) == out.size();
        out.clear();  // keeps the capacity
        return ok;
    };
    for (std::size_t c = 0; c < columns.size(); ++c) {
        if (c > 0)
            out += ',';
        out += columns[c].name;
    }
    out += '\n';
    for (const SimSample& s : result.samples) {
        for (std::size_t c = 0; c < columns.size(); ++c) {
            if (c > 0)
                out += ',';
            appendNumber(out, columns[c].value(s));
        }
        out += '\n';
        if (out.size() >= kBlock && !flush())
            return fail(Error::Kind::Io, QStringLiteral("Cannot write the time series: %1.").arg(file.errorString()),
                        path);
    }
    if (!flush() || !file.commit())
        return fail(Error::Kind::Io, QStringLiteral("Cannot write the time series: %1.").arg(file.errorString()), path);
    return {};
}

/// Where the command's wall time went, s (docs/simulate-cli.md, "Timing").
struct CommandTiming {
    double load = 0.0;      ///< reading the mission (which plans it) or the demo, and re-planning
    double simulate = 0.0;  ///< simulate(): loop and annotation
    double loop = 0.0;      ///< of which the closed loop
    double annotate = 0.0;  ///< of which annotateSeries()
    double metrics = 0.0;   ///< computeMetrics()
    double output = 0.0;    ///< the CSV and the plots
    double total = 0.0;     ///< from the start of the command to the report

    /// Into the report as flat keys (the JSON stays one flat object): timing_load_s, ...
    void insertInto(QJsonObject& o) const
    {
        o.insert(QStringLiteral("timing_load_s"), load);
        o.insert(QStringLiteral("timing_simulate_s"), simulate);
        o.insert(QStringLiteral("timing_loop_s"), loop);
        o.insert(QStringLiteral("timing_annotate_s"), annotate);
        o.insert(QStringLiteral("timing_metrics_s"), metrics);
        o.insert(QStringLiteral("timing_output_s"), output);
        o.insert(QStringLiteral("timing_total_s"), total);
        o.insert(QStringLiteral("timing_total_over_loop"), loop > 0.0 ? QJsonValue(total / loop) : QJsonValue());
    }
};

class Stopwatch {
public:
    /// Seconds since the last lap (or the start).
    double lap()
    {
        const auto now = std::chrono::steady_clock::now();
        const double s = std::chrono::duration<double>(now - last_).count();
        last_ = now;
        return s;
    }
    [[nodiscard]] double sinceStart() const
    {
        return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    }

private:
    std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
    std::chrono::steady_clock::time_point last_ = start_;
};

}  // namespace

int runSimulate(const QStringList& args)
{
    Stopwatch clock;
    CommandTiming timingS;
    QCommandLineParser parser;
    setUpSimulationParser(
        parser,
        QStringLiteral("simulate (--mission FILE | --demo) [--controller bsmc|feedforward|pure-pursuit|stanley]\n"
                       "       [--C1 X --h X --k X --rho X --phi X] [--row-speed V --turn-speed V | --segment-time T]\n"
                       "       [--path-style paper-spline|straight-rows]\n"
                       "       [--ideal] [--estimator NAME] [--gnss-noise M --heading-noise DEG --latency S --mismatch F\n"
                       "       --slope G --offset M] [--seed N] [--json] [--csv FILE] [--plots DIR [--plot-prefix TEXT]]"),
        QStringLiteral("Simulates the robot tracking the mission's path in closed loop: the planar vehicle model with\n"
                       "the brush tyre (RK4 at 1 kHz), the controller at 100 Hz on a pose estimate, and the default\n"
                       "disturbance set (GNSS noise and latency, odometry errors, a 20 % heavier and less gripping\n"
                       "plant than the controller's model; docs/simulator.md). Prints the run's metrics; writes the time\n"
                       "series and the plots on request. Timing and path-style flags re-plan the mission first.\n"
                       "Exit status: 0 simulated, 1 bad input or a failed write, 2 bad usage."));
    addMissionOptions(parser);
    addControllerOptions(parser, true);
    addTimingOptions(parser);
    addDisturbanceOptions(parser);
    parser.addOption({QStringLiteral("json"), QStringLiteral("Print the metrics as one flat JSON object (keys in docs/simulate-cli.md), with\n"
                                                            "where the wall time went (timing_load_s, timing_loop_s, ...).")});
    parser.addOption({QStringLiteral("csv"),
                      QStringLiteral("Write the time series (one row per controller update, units in the column names) to FILE."),
                      QStringLiteral("FILE")});
    parser.addOption({QStringLiteral("plots"),
                      QStringLiteral("Write the five plots as PNG into DIR (created if missing): path.png, heading.png,\n"
                                     "lane-margins.png, steering.png, sliding-surface.png. Needs no display."),
                      QStringLiteral("DIR")});
    parser.addOption({QStringLiteral("plot-prefix"),
                      QStringLiteral("Put TEXT in front of every plot's file name, e.g. demo-bsmc-."), QStringLiteral("TEXT")});
    if (auto exit = parseOrExit(parser, args))
        return *exit;
    const QString& command = args[0];
    if (!parser.positionalArguments().isEmpty())
        return reportUsage(command, QStringLiteral("unexpected argument '%1'").arg(parser.positionalArguments().first()));
    const bool plots = parser.isSet(QStringLiteral("plots"));
    if (parser.isSet(QStringLiteral("plot-prefix")) && !plots)
        return reportUsage(command, QStringLiteral("--plot-prefix needs --plots DIR"));
    const QString prefix = parser.value(QStringLiteral("plot-prefix"));
    if (prefix.contains(u'/') || prefix.contains(u'\\'))
        return reportError(fail(Error::Kind::Invalid,
                                 QStringLiteral("--plot-prefix is put in front of file names and may not contain a "
                                                "directory separator; got '%1'.")
                                     .arg(prefix)).error());
    if (plots && (QCoreApplication::instance() == nullptr || !QCoreApplication::instance()->inherits("QApplication")))
        return reportError(fail(Error::Kind::Invalid,
                                 QStringLiteral("--plots needs the GUI application object, which strippilot-cli creates "
                                                "only when 'simulate' is its first argument.")).error());

    clock.lap();  // parsing the flags is not loading
    auto source = readMission(parser, command);
    if (!source)
        return source.error();
    auto timing = readTiming(parser, command, source->mission.settings.timing);
    if (!timing)
        return timing.error();
    auto style = readPathStyleOption(parser);
    if (!style)
        return style.error();
    if (*timing || *style) {
        auto replanned = replan(source->mission, timing->value_or(source->mission.settings.timing), *style);
        if (!replanned)
            return replanned.error();
        source->mission = std::move(*replanned);
    }
    // The mission file's controller and gains unless a flag overrides them.
    const Tuning& tuning = source->mission.tuning;
    auto kind = readControllerKind(parser, tuning.controller);
    if (!kind)
        return kind.error();
    auto params = readControllerParams(parser, tuning.gains);
    if (!params)
        return params.error();
    auto config = readSimConfig(parser, source->mission);
    if (!config)
        return config.error();

    timingS.load = clock.lap();
    const Mission& mission = source->mission;
    // A path that fails its checks is still simulated: how the robot copes with it is the point.
    for (const PathFinding& f : mission.report.findings)
        if (f.severity == PathFinding::Severity::Error)
            printWarning(QStringLiteral("simulating a path that fails a check: ") + f.message);

    clock.lap();
    auto result = simulate(mission.path, mission.field, mission.settings.vehicle, *config, *kind, *params);
    if (!result)
        return reportError(result.error());
    timingS.simulate = clock.lap();
    timingS.loop = result->loopWallTimeS;
    timingS.annotate = result->annotateWallTimeS;
    const SimMetrics metrics = computeMetrics(*result, mission.field, mission.settings.vehicle);
    timingS.metrics = clock.lap();

    QStringList written;
    if (parser.isSet(QStringLiteral("csv"))) {
        const QString path = QFileInfo(parser.value(QStringLiteral("csv"))).absoluteFilePath();
        if (auto ok = writeCsv(*result, path); !ok)
            return reportError(ok.error());
        written << path;
    }
    const QString context = QStringLiteral("%1 mission, %2, %3; %4")
                                .arg(source->name, controllerSummary(*kind, *params),
                                     timingSummary(mission.settings.timing), disturbanceSummary(parser, mission.tuning));
    if (plots) {
        plots::SimPlotOptions options;
        options.filePrefix = prefix;
        options.context = context;
        const QString dir = QFileInfo(parser.value(QStringLiteral("plots"))).absoluteFilePath();
        auto files = plots::writeSimPlots(*result, mission.path, mission.field, mission.settings.vehicle, dir, options);
        if (!files)
            return reportError(files.error());
        written << *files;
    }

    timingS.output = clock.lap();
    timingS.total = clock.sinceStart();
    if (parser.isSet(QStringLiteral("json"))) {
        QJsonObject json = toJson(metrics);
        json.insert(QStringLiteral("controller"), toString(*kind));
        json.insert(QStringLiteral("gains"), gainsToJson(*params));
        json.insert(QStringLiteral("seed"), static_cast<double>(config->seed));
        json.insert(QStringLiteral("path_duration_s"), result->pathDurationS);
        timingS.insertInto(json);
        printJson(json);
    } else {
        printTable(metrics,
                   QStringLiteral("Simulated the %1: %2 s of robot time (path %3 s) at %4 Hz, controller every %5 s.")
                       .arg(context)
                       .arg(metrics.durationS, 0, 'f', 2)
                       .arg(result->pathDurationS, 0, 'f', 2)
                       .arg(config->plantRateHz, 0, 'g', 6)
                       .arg(result->controlPeriodS, 0, 'g', 6),
                   written);
        printLine(QString());
        printLine(QStringLiteral("Wall time %1 s: loading %2 s, simulation %3 s (loop %4 s, annotation %5 s), "
                                 "metrics %6 s, output %7 s.")
                      .arg(timingS.total, 0, 'f', 3)
                      .arg(timingS.load, 0, 'f', 3)
                      .arg(timingS.simulate, 0, 'f', 3)
                      .arg(timingS.loop, 0, 'f', 3)
                      .arg(timingS.annotate, 0, 'f', 3)
                      .arg(timingS.metrics, 0, 'f', 3)
                      .arg(timingS.output, 0, 'f', 3));
    }
    return kExitOk;
}

}  // namespace sp::cli
