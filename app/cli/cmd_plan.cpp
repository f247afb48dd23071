// strippilot-cli plan: the whole planning pipeline, from anchors to a checked mission file.

#include "cli_common.h"

#include "geo/anchor_import.h"
#include "geo/crs.h"
#include "mission/demo.h"
#include "mission/mission.h"
#include "mission/mission_file.h"

#include <QDir>
#include <QFileInfo>
#include <QJsonArray>

#include <cmath>
#include <numbers>

namespace sp::cli {

namespace {

constexpr int kExitChecksFailed = 3;

struct NumberOption {
    const char* name;
    const char* unit;
    const char* help;
};

constexpr NumberOption kFieldOptions[] = {
    {"wf", "metres", "Bed width w_f."},
    {"wp", "metres", "Furrow width w_p."},
    {"ww", "metres", "Wheel clearance w_w of Table II."},
    {"wb", "metres", "Headland depth w_b."},
    {"rm", "metres", "Planning turn radius r_m."},
    {"track", "metres", "Vehicle track w (between wheel centre lines)."},
    {"body-length", "metres", "Vehicle body length l."},
    {"wheelbase", "metres", "Wheelbase L = l_f + l_r."},
    {"tyre-width", "metres", "Tyre width (a wheel is on the bed within w_f/2 + half of it)."},
    {"steer-limit", "degrees", "Steering angle limit per axle."},
};

double* targetFor(const char* name, MissionSettings& s)
{
    const QLatin1String n(name);
    if (n == QLatin1String("wf")) return &s.field.wf;
    if (n == QLatin1String("wp")) return &s.field.wp;
    if (n == QLatin1String("ww")) return &s.field.ww;
    if (n == QLatin1String("wb")) return &s.field.wb;
    if (n == QLatin1String("rm")) return &s.field.rm;
    if (n == QLatin1String("track")) return &s.vehicle.track;
    if (n == QLatin1String("body-length")) return &s.vehicle.bodyLength;
    if (n == QLatin1String("wheelbase")) return &s.vehicle.wheelbase;
    if (n == QLatin1String("tyre-width")) return &s.vehicle.tyreWidth;
    return nullptr;  // steer-limit is converted from degrees by the caller
}

/// "1.234 m"; checks with nothing to measure (a straight path's radius, margins without rows) are
/// infinite and print as "none".
QString metres(double v, int decimals = 3)
{
    return std::isfinite(v) ? QStringLiteral("%1 m").arg(v, 0, 'f', decimals) : QStringLiteral("none");
}

void printReport(const Mission& m, const QString& outPath)
{
    const PathReport& r = m.report;
    const std::size_t rows = m.field.rows().size();
    printLine(QStringLiteral("Planned %1 row(s) and %2 U-turn(s): %3 points, %4 segments, %5 s in all.")
                  .arg(rows)
                  .arg(rows - 1)
                  .arg(m.path.points.size())
                  .arg(m.path.spline.segmentCount())
                  .arg(m.path.spline.duration(), 0, 'f', 1));
    printLine(QStringLiteral("CRS: EPSG:%1 (%2); local origin E %3 m, N %4 m.")
                  .arg(*m.settings.epsg)
                  .arg(m.crsName)
                  .arg(m.settings.origin->easting, 0, 'f', 3)
                  .arg(m.settings.origin->northing, 0, 'f', 3));
    printLine(QString());
    printLine(QStringLiteral("Path checks"));
    QStringList perRow;
    for (const RowDeviation& d : r.rows)
        perRow << QStringLiteral("row %1: %2").arg(d.row + 1).arg(metres(d.maxM));
    printLine(QStringLiteral("  Row deviation from centre line  %1 (max %2)").arg(perRow.join(u", "), metres(r.rowDeviationMaxM)));
    printLine(QStringLiteral("  Minimum radius of curvature     %1 at t = %2 s (vehicle minimum %3, planning radius r_m %4)")
                  .arg(metres(r.minRadiusM, 2))
                  .arg(r.minRadiusTS, 0, 'f', 1)
                  .arg(metres(r.vehicleMinRadiusM, 2), metres(r.rmM, 2)));
    printLine(QStringLiteral("  Lane margin, +/-w/2 tracks      left %1, right %2")
                  .arg(metres(r.left.minMarginM), metres(r.right.minMarginM)));
    printLine(QStringLiteral("  Lane margin of the wheels       front-left %1, front-right %2, rear-left %3, rear-right %4")
                  .arg(metres(r.frontLeft.minMarginM), metres(r.frontRight.minMarginM), metres(r.rearLeft.minMarginM),
                       metres(r.rearRight.minMarginM)));
    printLine(QStringLiteral("  Smallest lane margin            %1 (negative: on the bed)").arg(metres(r.minLaneMarginM)));
    printLine(QStringLiteral("  Wheels over a bed               %1 (wheel-metres, all four wheels)").arg(metres(r.wheelOnBedM)));
    printLine(QStringLiteral("  Footprint inside headland       %1 (closest corner %2 %3 the field boundary)")
                  .arg(r.headlandOk ? QStringLiteral("yes") : QStringLiteral("NO"))
                  .arg(metres(std::abs(r.headlandWorstM)))
                  .arg(r.headlandWorstM >= 0 ? QStringLiteral("inside") : QStringLiteral("outside")));
    printLine(QString());

    QStringList errors;
    for (const PathFinding& f : r.findings)
        if (f.severity == PathFinding::Severity::Error)
            errors << f.message;
    const QStringList warnings = m.allWarnings();
    printLine(errors.isEmpty() ? QStringLiteral("Errors: none") : QStringLiteral("Errors (%1):").arg(errors.size()));
    for (const QString& e : errors)
        printLine(QStringLiteral("  - ") + e);
    printLine(warnings.isEmpty() ? QStringLiteral("Warnings: none") : QStringLiteral("Warnings (%1):").arg(warnings.size()));
    for (const QString& w : warnings)
        printLine(QStringLiteral("  - ") + w);
    printLine(QString());
    printLine(QStringLiteral("Mission file written to %1").arg(outPath));
}

}  // namespace

int runPlan(const QStringList& args)
{
    QCommandLineParser parser;
    setUpParser(parser,
                QStringLiteral("plan (--anchors FILE | --demo) [--crs EPSG:N] [--field FILE.json] [--wf M --wp M --rm M --track M ...]\n"
                               "       [--segment-time T | --row-speed V --turn-speed V] [--path-style paper-spline|straight-rows]\n"
                               "       --out mission.json [--json] [--strict]"),
                QStringLiteral("Plans a mission: projects the anchors, forms rows from consecutive pairs in driving order,\n"
                               "adds the row mid-points and the Table III U-turn points (or, with --path-style straight-rows,\n"
                               "keeps the rows straight and plans curvature-continuous headland turns), fits the spline,\n"
                               "checks the path (row straightness, turning radius, wheel tracks, headland) and writes the\n"
                               "versioned mission file. Settings come from the demo or Table I/II, then --field, then the\n"
                               "flags. Exit status: 0 planned, 1 bad input, 2 bad usage, 3 checks failed with --strict."));
    parser.addOption({QStringLiteral("anchors"), QStringLiteral("Anchor file (.csv, .geojson, .gpx, .kml)."), QStringLiteral("FILE")});
    parser.addOption({QStringLiteral("demo"), QStringLiteral("Use the embedded demo field (the paper's experiment site, T = 40 s).")});
    parser.addOption({QStringLiteral("crs"), QStringLiteral("Mission CRS, e.g. EPSG:3826 (also the CRS of easting/northing CSV columns)."), QStringLiteral("EPSG:N")});
    parser.addOption({QStringLiteral("field"), QStringLiteral("Settings file (JSON with field, vehicle, timing; see docs/mission-format.md)."), QStringLiteral("FILE.json")});
    for (const NumberOption& o : kFieldOptions)
        parser.addOption({QLatin1String(o.name), QStringLiteral("%1 In %2.").arg(QLatin1String(o.help), QLatin1String(o.unit)),
                          QStringLiteral("X")});
    parser.addOption({QStringLiteral("segment-time"), QStringLiteral("The same time for every segment, seconds."), QStringLiteral("T")});
    parser.addOption({QStringLiteral("row-speed"), QStringLiteral("Speed along rows, m/s (T_i = chord / speed)."), QStringLiteral("V")});
    parser.addOption({QStringLiteral("turn-speed"), QStringLiteral("Speed in U-turns, m/s."), QStringLiteral("V")});
    addPathStyleOption(parser,
                       QStringLiteral("Path style: paper-spline (the paper's global spline through the Table III points;\n"
                                      "the default) or straight-rows (rows exactly straight, curvature-continuous turns\n"
                                      "with the largest radius up to r_m that fits the headland; docs/uturn.md)."));
    parser.addOption({QStringLiteral("out"), QStringLiteral("Mission file to write (JSON)."), QStringLiteral("mission.json")});
    parser.addOption({QStringLiteral("json"), QStringLiteral("Print the path-check report as JSON.")});
    parser.addOption({QStringLiteral("strict"), QStringLiteral("Exit with status 3 if a path check reports an error.")});
    if (auto exit = parseOrExit(parser, args))
        return *exit;
    if (!parser.positionalArguments().isEmpty())
        return reportUsage(args[0], QStringLiteral("unexpected argument '%1'").arg(parser.positionalArguments().first()));

    const bool demo = parser.isSet(QStringLiteral("demo"));
    if (demo == parser.isSet(QStringLiteral("anchors")))
        return reportUsage(args[0], QStringLiteral("give either --anchors FILE or --demo"));
    if (!parser.isSet(QStringLiteral("out")))
        return reportUsage(args[0], QStringLiteral("--out mission.json is required"));
    const bool hasTime = parser.isSet(QStringLiteral("segment-time"));
    const bool hasSpeed = parser.isSet(QStringLiteral("row-speed")) || parser.isSet(QStringLiteral("turn-speed"));
    if (hasTime && hasSpeed)
        return reportUsage(args[0], QStringLiteral("give either --segment-time or --row-speed and --turn-speed, not both"));

    auto crsOption = optionalEpsg(parser);
    if (!crsOption)
        return reportError(crsOption.error());
    std::optional<int> epsg = *crsOption;

    // Settings: demo or defaults, then the settings file, then the flags.
    MissionSettings settings;
    if (demo) {
        auto d = demoSettings();
        if (!d)
            return reportError(d.error());
        settings = *d;
    }
    if (parser.isSet(QStringLiteral("field"))) {
        auto s = loadSettings(parser.value(QStringLiteral("field")), settings);
        if (!s)
            return reportError(s.error());
        settings = *s;
    }
    for (const NumberOption& o : kFieldOptions) {
        const QString name = QLatin1String(o.name);
        if (!parser.isSet(name))
            continue;
        auto v = parseNumber(name, parser.value(name), QLatin1String(o.unit));
        if (!v)
            return reportError(v.error());
        if (double* target = targetFor(o.name, settings))
            *target = *v;
        else
            settings.vehicle.steerLimitRad = *v * std::numbers::pi / 180.0;
    }
    if (hasTime) {
        auto T = parseNumber(QStringLiteral("segment-time"), parser.value(QStringLiteral("segment-time")), QStringLiteral("seconds"));
        if (!T)
            return reportError(T.error());
        settings.timing.segmentTimeS = *T;
    }
    if (hasSpeed) {
        settings.timing.segmentTimeS.reset();
        for (const auto& [name, target] : {std::pair{QStringLiteral("row-speed"), &settings.timing.rowSpeedMps},
                                           std::pair{QStringLiteral("turn-speed"), &settings.timing.turnSpeedMps}}) {
            if (!parser.isSet(name))
                continue;
            auto v = parseNumber(name, parser.value(name), QStringLiteral("m/s"));
            if (!v)
                return reportError(v.error());
            *target = *v;
        }
    }
    auto style = readPathStyle(parser);
    if (!style)
        return reportError(style.error());
    if (*style)
        settings.pathStyle = **style;
    if (epsg && epsg != settings.epsg) {
        settings.epsg = epsg;
        settings.origin.reset();  // an origin is only meaningful in its own CRS
    }

    auto anchors = demo ? demoAnchors() : importAnchors(parser.value(QStringLiteral("anchors")), AnchorImportOptions{epsg});
    if (!anchors)
        return reportError(anchors.error());

    auto mission = buildMission(std::move(*anchors), settings);
    if (!mission)
        return reportError(mission.error());

    const QString outPath = QFileInfo(parser.value(QStringLiteral("out"))).absoluteFilePath();
    if (auto saved = saveMission(*mission, outPath); !saved)
        return reportError(saved.error());

    if (parser.isSet(QStringLiteral("json"))) {
        QJsonObject json = reportToJson(mission->report);
        json.insert(QStringLiteral("mission_file"), outPath);
        QJsonArray warnings = json.value(QStringLiteral("warnings")).toArray();
        for (const QString& w : mission->anchors.warnings + mission->path.warnings)
            warnings.append(w);
        json.insert(QStringLiteral("warnings"), warnings);
        printJson(json);
    } else {
        printReport(*mission, QDir::toNativeSeparators(outPath));
    }
    if (parser.isSet(QStringLiteral("strict")) && mission->report.hasErrors())
        return kExitChecksFailed;
    return kExitOk;
}

}  // namespace sp::cli
