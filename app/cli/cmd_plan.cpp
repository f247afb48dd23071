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

#include <algorithm>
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
    {"max-row-speed", "m/s", "Fastest the robot may drive along a row (default 1); a faster row fails the checks."},
    {"max-turn-speed", "m/s", "Fastest the robot may drive in a turn (default 0.6); a faster turn fails the checks."},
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
    if (n == QLatin1String("max-row-speed")) return &s.vehicle.maxRowSpeedMps;
    if (n == QLatin1String("max-turn-speed")) return &s.vehicle.maxTurnSpeedMps;
    return nullptr;  // steer-limit is converted from degrees by the caller
}

/// "1.234 m"; checks with nothing to measure (a straight path's radius, margins without rows) are
/// infinite and print as "none".
QString metres(double v, int decimals = 3)
{
    return std::isfinite(v) ? QStringLiteral("%1 m").arg(v, 0, 'f', decimals) : QStringLiteral("none");
}

QString turnTypeName(TurnType t, int count)
{
    switch (t) {
    case TurnType::U:
        return count == 1 ? QStringLiteral("U-turn") : QStringLiteral("U-turns");
    case TurnType::Omega:
        return count == 1 ? QStringLiteral("omega turn") : QStringLiteral("omega turns");
    case TurnType::KTurn:
        return count == 1 ? QStringLiteral("K-turn (with reverse legs)") : QStringLiteral("K-turns (with reverse legs)");
    }
    return {};
}

/// "serpentine (chosen by auto: the quickest order whose turns all fit)".
QString orderText(const Mission& m)
{
    const QString chosen = toString(m.path.order);
    if (m.settings.rowOrder.kind == RowOrder::Kind::Auto)
        return QStringLiteral("%1 (chosen by auto: the quickest order whose turns all fit the headland)").arg(chosen);
    return chosen;
}

/// One line per turn type: count, radii and time.
QStringList turnLines(const PlannedPath& path)
{
    QStringList lines;
    for (TurnType type : {TurnType::U, TurnType::Omega, TurnType::KTurn}) {
        int count = 0;
        double rMin = INFINITY, rMax = 0.0, time = 0.0;
        for (const TurnSummary& t : path.turns)
            if (t.type == type) {
                ++count;
                rMin = std::min(rMin, t.radiusM);
                rMax = std::max(rMax, t.radiusM);
                time += t.durationS;
            }
        if (count == 0)
            continue;
        const QString radius = rMax - rMin < 5e-4 ? metres(rMin) : QStringLiteral("%1 to %2").arg(metres(rMin), metres(rMax));
        lines << QStringLiteral("%1 %2, radius %3, %4 s in all").arg(count).arg(turnTypeName(type, count), radius)
                     .arg(time, 0, 'f', 1);
    }
    return lines;
}

QJsonObject routeToJson(const Mission& m)
{
    const auto& rows = m.field.rows();
    QJsonArray route;
    for (const RouteStep& s : m.path.route) {
        const Row& r = rows[static_cast<std::size_t>(s.row)];
        route.append(QJsonObject{{QStringLiteral("row"), s.row + 1},
                                 {QStringLiteral("direction"), s.forward ? QStringLiteral("forward") : QStringLiteral("backward")},
                                 {QStringLiteral("from"), s.forward ? r.startName : r.endName},
                                 {QStringLiteral("to"), s.forward ? r.endName : r.startName}});
    }
    QJsonArray turns;
    for (const TurnSummary& t : m.path.turns)
        turns.append(QJsonObject{{QStringLiteral("from_row"), t.fromRow + 1},
                                 {QStringLiteral("to_row"), t.toRow + 1},
                                 {QStringLiteral("type"), toString(t.type)},
                                 {QStringLiteral("radius_m"), t.radiusM},
                                 {QStringLiteral("length_m"), t.lengthM},
                                 {QStringLiteral("duration_s"), t.durationS},
                                 {QStringLiteral("depth_m"), t.depthM},
                                 {QStringLiteral("turns_left"), t.turnsLeft}});
    return QJsonObject{{QStringLiteral("pairing"), QJsonArray::fromStringList(m.pairing.lines)},
                       {QStringLiteral("anchor_order"), toString(m.settings.anchorOrder)},
                       {QStringLiteral("row_order"), toString(m.path.order)},
                       {QStringLiteral("row_order_requested"), toString(m.settings.rowOrder)},
                       {QStringLiteral("route"), route},
                       {QStringLiteral("turns"), turns}};
}

void printReport(const Mission& m, const QString& outPath)
{
    const PathReport& r = m.report;
    const std::size_t rows = m.field.rows().size();
    printLine(QStringLiteral("Planned %1 row(s) and %2 turn(s): %3 points, %4 segments, %5 s in all.")
                  .arg(rows)
                  .arg(m.path.route.empty() ? rows - 1 : m.path.route.size() - 1)
                  .arg(m.path.points.size())
                  .arg(m.path.spline.segmentCount())
                  .arg(m.path.spline.duration(), 0, 'f', 1));
    // Which anchors make which row: all of them on a small field, the first and last on a farm.
    const QStringList& pairing = m.pairing.lines;
    printLine(QStringLiteral("Rows (anchors paired %1):")
                  .arg(m.settings.anchorOrder == AnchorOrder::Driving ? QStringLiteral("in driving order")
                                                                      : QStringLiteral("by their places and names")));
    constexpr qsizetype kPairingShown = 12;
    for (qsizetype i = 0; i < pairing.size(); ++i) {
        if (pairing.size() > kPairingShown && i == kPairingShown / 2) {
            printLine(QStringLiteral("  ... %1 more (plan --json lists every row under \"pairing\")")
                          .arg(pairing.size() - kPairingShown));
            i = pairing.size() - kPairingShown / 2 - 1;
            continue;
        }
        printLine(QStringLiteral("  ") + pairing[i]);
    }
    printLine(QStringLiteral("Path style: %1; row order: %2.").arg(toString(m.settings.pathStyle), orderText(m)));
    for (const QString& line : turnLines(m.path))
        printLine(QStringLiteral("  ") + line);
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
    printLine(QStringLiteral("  Fastest on rows, in turns       %1 m/s, %2 m/s (robot's maximum %3 m/s, %4 m/s)")
                  .arg(r.rowSpeedMaxMps, 0, 'f', 2)
                  .arg(r.turnSpeedMaxMps, 0, 'f', 2)
                  .arg(m.settings.vehicle.maxRowSpeedMps, 0, 'f', 2)
                  .arg(m.settings.vehicle.maxTurnSpeedMps, 0, 'f', 2));
    printLine(QStringLiteral("  Slowest turn over its row       %1 of the row's speed (flagged below 0.1)")
                  .arg(r.slowestTurnSpeedRatio, 0, 'f', 2));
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
                               "       [--segment-time T | --row-speed V --turn-speed V] [--path-style straight-rows|paper-spline]\n"
                               "       [--anchor-order geometry|driving] [--row-order auto|serpentine|skip:K|survey] [--no-reverse]\n"
                               "       --out mission.json [--json] [--strict]"),
                QStringLiteral("Plans a mission: projects the anchors, pairs them into rows (from their positions and\n"
                               "names, in any survey order), chooses the order the rows are driven in, keeps every row on\n"
                               "its straight centre line and plans curvature-continuous headland turns that fit (U, omega,\n"
                               "or three- and five-point turns with reverse legs), fits the spline, checks the path (row\n"
                               "straightness, turning radius, wheel tracks, headland) and writes the versioned mission file.\n"
                               "With --path-style paper-spline it plans the paper's way instead: row mid-points and the\n"
                               "Table III U-turn points under one global spline (the embedded demo's default). Settings\n"
                               "come from the demo or the defaults, then --field, then the flags. Exit status: 0 planned,\n"
                               "1 bad input, 2 bad usage, 3 checks failed with --strict."));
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
                       QStringLiteral("Path style: straight-rows (the default for anchor files: rows exactly straight,\n"
                                      "curvature-continuous turns with the largest radius up to r_m that fits the\n"
                                      "headland; docs/uturn.md) or paper-spline (the paper's global spline through the\n"
                                      "Table III points; the default of --demo)."));
    addRouteOptions(parser);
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
    if (auto ok = applyRouteOptions(parser, settings); !ok)
        return reportError(ok.error());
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
        const QJsonObject route = routeToJson(*mission);
        for (auto it = route.begin(); it != route.end(); ++it)
            json.insert(it.key(), it.value());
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
