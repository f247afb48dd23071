// strippilot-cli compare: all four controllers on one mission, at the paper's segment time and at
// row/turn speeds, as a markdown table (docs/controller-comparison.md is its output).

#include "cli_common.h"
#include "sim_options.h"

#include "sim/sim_metrics.h"
#include "sim/simulator.h"

#include <QFileInfo>
#include <QSaveFile>
#include <QTextStream>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <numbers>

namespace sp::cli {

namespace {

constexpr std::array kKinds = {ControllerKind::Bsmc, ControllerKind::FeedForward, ControllerKind::PurePursuit,
                               ControllerKind::Stanley};

QString cell(double v, double scale, int decimals)
{
    return std::isfinite(v) ? QString::number(v * scale, 'f', decimals) : QStringLiteral("none");
}

/// The command line as one could type it again: arguments with spaces or shell characters quoted.
QString commandLine(const QStringList& args)
{
    QStringList quoted{QStringLiteral("strippilot-cli")};
    for (const QString& a : args) {
        static const QString kSafe = QStringLiteral("-_./=:,+%@");
        const bool safe = !a.isEmpty() && std::all_of(a.begin(), a.end(), [](QChar c) {
            return c.isLetterOrNumber() || kSafe.contains(c);
        });
        quoted << (safe ? a : QStringLiteral("'") + QString(a).replace(u'\'', QStringLiteral("'\\''")) + u'\'');
    }
    return quoted.join(u' ');
}

struct Run {
    ControllerKind kind;
    SimMetrics metrics;
};

QString section(const QString& heading, const Mission& mission, const std::vector<Run>& runs)
{
    QString md;
    QTextStream s(&md);
    s << "## " << heading << "\n\n";
    s << "Path duration " << QString::number(mission.path.spline.duration(), 'f', 1) << " s, run "
      << QString::number(runs.front().metrics.durationS, 'f', 1) << " s (the path plus the settle time).\n\n";
    bool first = true;
    for (const PathFinding& f : mission.report.findings) {
        if (f.severity != PathFinding::Severity::Error)
            continue;
        if (first)
            s << "The planned path fails these checks and is simulated anyway:\n\n";
        s << "- " << f.message << '\n';
        first = false;
    }
    if (!first)
        s << '\n';
    s << "| controller | cross-track RMS (cm) | cross-track max (cm) | cross-track p95 (cm) | heading RMS (deg) "
         "| min lane margin (cm) | wheel on bed (m) | outside headland (m) | steering TV (rad/s) "
         "| steering power > 2 Hz (%) | saturated (%) | converged at (s) |\n";
    s << "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n";
    constexpr double kDeg = 180.0 / std::numbers::pi;
    for (const Run& r : runs) {
        const SimMetrics& m = r.metrics;
        s << "| " << toString(r.kind) << " | " << cell(m.crossTrackRmsM, 100.0, 2) << " | "
          << cell(m.crossTrackMaxM, 100.0, 2) << " | " << cell(m.crossTrackP95M, 100.0, 2) << " | "
          << cell(m.headingRmsRad, kDeg, 3) << " | " << cell(m.minLaneMarginM, 100.0, 2) << " | "
          << cell(m.wheelOnBedM, 1.0, 3) << " | " << cell(m.outsideHeadlandM, 1.0, 3) << " | "
          << cell(m.steerTvRadPerS, 1.0, 4) << " | " << cell(m.steerHfShare, 100.0, 2) << " | "
          << cell(m.saturatedShare, 100.0, 2) << " | " << cell(m.convergeTimeS, 1.0, 2) << " |\n";
    }
    const double bsmc = runs.front().metrics.crossTrackRmsM;
    QStringList ratios;
    for (std::size_t i = 1; i < runs.size(); ++i)
        ratios << QStringLiteral("%1 %2").arg(toString(runs[i].kind), cell(runs[i].metrics.crossTrackRmsM / bsmc, 1.0, 1));
    s << "\nCross-track RMS as a multiple of BSMC's: " << ratios.join(QStringLiteral(", ")) << ".\n\n";
    return md;
}

}  // namespace

int runCompare(const QStringList& args)
{
    QCommandLineParser parser;
    setUpSimulationParser(
        parser,
        QStringLiteral("compare (--mission FILE | --demo) [--segment-time T] [--row-speed V] [--turn-speed V]\n"
                       "       [--path-style paper-spline|straight-rows]\n"
                       "       [--C1 X --h X --k X --rho X --phi X] [--ideal] [--estimator NAME] [--gnss-noise M ...]\n"
                       "       [--seed N] [--out FILE.md]"),
        QStringLiteral("Simulates all four controllers (bsmc, feedforward, pure-pursuit, stanley) on the mission twice:\n"
                       "with one time for every segment (--segment-time, default the paper's 40 s) and with speeds\n"
                       "(--row-speed, default 0.5 m/s, and --turn-speed, default 0.3 m/s). Writes the main metrics\n"
                       "as a markdown table headed by this command line. The disturbance and gain flags are those\n"
                       "of 'simulate' and apply to every run. Exit status: 0 done, 1 bad input, 2 bad usage."));
    addMissionOptions(parser);
    addTimingOptions(parser);
    addControllerOptions(parser, false);
    addDisturbanceOptions(parser);
    parser.addOption({QStringLiteral("out"), QStringLiteral("Markdown file to write (default: print it)."),
                      QStringLiteral("FILE.md")});
    if (auto exit = parseOrExit(parser, args))
        return *exit;
    const QString& command = args[0];
    if (!parser.positionalArguments().isEmpty())
        return reportUsage(command, QStringLiteral("unexpected argument '%1'").arg(parser.positionalArguments().first()));

    auto source = readMission(parser, command);
    if (!source)
        return source.error();
    auto timings = readComparisonTimings(parser);
    if (!timings)
        return timings.error();
    auto params = readControllerParams(parser, source->mission.tuning.gains);
    if (!params)
        return params.error();
    auto style = readPathStyleOption(parser);
    if (!style)
        return style.error();
    const PathStyle pathStyle = style->value_or(source->mission.settings.pathStyle);

    QString md;
    QTextStream s(&md);
    s << "# Controller comparison: " << source->name << " mission\n\n"
      << "Generated, not typed: this command wrote the file (`docs/generate-controller-table.sh` builds the CLI and "
         "runs it).\n\n"
      << "```sh\n" << commandLine(args) << "\n```\n\n"
      << "Path style " << toString(pathStyle) << " (docs/uturn.md). "
      << "Every run: " << disturbanceSummary(parser, source->mission.tuning) << " (docs/simulator.md lists the default disturbance set); "
      << controllerSummary(ControllerKind::Bsmc, *params)
      << " and the documented tuning of the other controllers (docs/controllers.md). "
         "Cross-track errors are to the closest point of the path; a lane margin is the smallest distance of a "
         "wheel track to the edge of the bed it straddles, negative on the bed. docs/simulate-cli.md defines every "
         "column (JSON keys `cross_track_rms_m`, `cross_track_max_m`, `cross_track_p95_m`, `heading_rms_rad`, "
         "`min_lane_margin_m`, `wheel_on_bed_m`, `outside_headland_m`, `steer_tv_rad_per_s`, `steer_hf_share`, "
         "`saturated_share`, `converge_time_s`).\n\n";

    for (const Timing& timing : {timings->first, timings->second}) {
        auto mission = replan(source->mission, timing, pathStyle);
        if (!mission)
            return mission.error();
        auto config = readSimConfig(parser, *mission);
        if (!config)
            return config.error();
        std::vector<Run> runs;
        for (ControllerKind kind : kKinds) {
            auto result = simulate(mission->path, mission->field, mission->settings.vehicle, *config, kind, *params);
            if (!result)
                return reportError(result.error());
            runs.push_back({kind, computeMetrics(*result, mission->field, mission->settings.vehicle)});
        }
        s << section(timingSummary(timing), *mission, runs);
    }
    s.flush();

    if (!parser.isSet(QStringLiteral("out"))) {
        std::fputs(md.toUtf8().constData(), stdout);
        return kExitOk;
    }
    const QString path = QFileInfo(parser.value(QStringLiteral("out"))).absoluteFilePath();
    QSaveFile file(path);
    const QByteArray bytes = md.toUtf8();
    if (!file.open(QIODevice::WriteOnly) || file.write(bytes) != bytes.size() || !file.commit())
        return reportError(fail(Error::Kind::Io, QStringLiteral("Cannot write the table: %1.").arg(file.errorString()), path).error());
    printLine(QStringLiteral("Wrote %1").arg(path));
    return kExitOk;
}

}  // namespace sp::cli
