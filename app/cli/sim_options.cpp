#include "sim_options.h"

#include "cli_common.h"

#include "mission/demo.h"
#include "mission/mission_file.h"

#include <QFileInfo>

#include <cmath>
#include <limits>
#include <numbers>
#include <tuple>

namespace sp::cli {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kDeg = std::numbers::pi / 180.0;

QString number(double v) { return QString::number(v, 'g', 6); }

/// An interval of allowed values; open ends exclude the bound.
struct Range {
    double lo = -kInf;
    bool loOpen = false;
    double hi = kInf;
    bool hiOpen = false;

    [[nodiscard]] bool contains(double v) const
    {
        return (loOpen ? v > lo : v >= lo) && (hiOpen ? v < hi : v <= hi);
    }
    [[nodiscard]] QString describe(const QString& unit) const
    {
        const QString u = unit.isEmpty() ? QString() : QStringLiteral(" ") + unit;
        if (std::isinf(hi))
            return QStringLiteral("%1 %2%3").arg(loOpen ? QStringLiteral("greater than") : QStringLiteral("at least"),
                                                 number(lo), u);
        if (loOpen && hiOpen)
            return QStringLiteral("strictly between %1 and %2%3").arg(number(lo), number(hi), u);
        return QStringLiteral("between %1 and %2%3").arg(number(lo), number(hi), u);
    }
};

constexpr Range kPositive{0.0, true};
constexpr Range kNonNegative{0.0, false};

/// The flag's number, checked against its range. The message names the flag, what it is and its unit.
Expected<double> rangedNumber(const QCommandLineParser& p, const QString& name, const QString& unit,
                              const QString& what, const Range& range)
{
    auto v = parseNumber(name, p.value(name), unit);
    if (!v)
        return v;
    if (!range.contains(*v))
        return fail(Error::Kind::Invalid, QStringLiteral("--%1 (%2) must be %3; got %4.")
                                              .arg(name, what, range.describe(unit), p.value(name).trimmed()));
    return v;
}

struct EstimatorName {
    EstimatorKind kind;
    const char* name;
};
constexpr EstimatorName kEstimators[] = {
    {EstimatorKind::Exact, "exact"},
    {EstimatorKind::HoldFix, "hold-fix"},
    {EstimatorKind::PropagatedFix, "propagated"},
    {EstimatorKind::Kalman, "kalman"},
};

/// A gain flag of the controller: its name, what it sets, unit and range.
struct GainFlag {
    const char* name;
    double ControllerParams::*target;
    const char* unit;
    const char* what;
    const char* unitNote;  ///< for --help only
    Range range;
};
const GainFlag kGainFlags[] = {
    {"C1", &ControllerParams::C1, "1/s", "BSMC gain C1 of e2 = e1' + C1 e1, eq. (21)", "", kPositive},
    {"h", &ControllerParams::h, "1/s", "BSMC reaching gain h of S' = -h S - rho sat(S/Phi)", "", kPositive},
    {"k", &ControllerParams::k, "1/s", "BSMC gain k of S = k e1 + e2, eq. (25)", "", kPositive},
    {"rho", &ControllerParams::rhoBar, "m/s^2", "BSMC switching gain rho_bar", " (rad/s^2 for the heading)", kNonNegative},
    {"phi", &ControllerParams::phi, "m/s", "BSMC boundary layer Phi of sat(S/Phi)", " (rad/s for the heading)", kPositive},
};

/// Reports an error and turns it into the exit code.
template <typename T>
OrExit<T> failed(const Error& e)
{
    return std::unexpected(reportError(e));
}

}  // namespace

void setUpSimulationParser(QCommandLineParser& parser, const QString& synopsis, const QString& description)
{
    parser.setApplicationDescription(QStringLiteral("Usage: strippilot-cli %1\n\n%2").arg(synopsis, description));
    parser.addOption({{QStringLiteral("help"), QStringLiteral("?")},
                      QStringLiteral("Displays this help. (-h is the BSMC gain h here, not help.)")});
    parser.setSingleDashWordOptionMode(QCommandLineParser::ParseAsLongOptions);
}

void addMissionOptions(QCommandLineParser& parser)
{
    parser.addOption({QStringLiteral("mission"), QStringLiteral("Mission file to simulate (written by 'plan --out')."),
                      QStringLiteral("FILE")});
    parser.addOption({QStringLiteral("demo"),
                      QStringLiteral("Simulate the embedded demo mission (the paper's two rows and U-turn, T = 40 s).")});
}

void addTimingOptions(QCommandLineParser& parser)
{
    parser.addOption({QStringLiteral("segment-time"),
                      QStringLiteral("Re-plan with this time for every segment, seconds (the paper: 40)."), QStringLiteral("T")});
    parser.addOption({QStringLiteral("row-speed"), QStringLiteral("Re-plan with this speed along rows, m/s."), QStringLiteral("V")});
    parser.addOption({QStringLiteral("turn-speed"), QStringLiteral("Re-plan with this speed in U-turns, m/s."), QStringLiteral("V")});
    addPathStyleOption(parser,
                       QStringLiteral("Re-plan in this path style: paper-spline (the paper's global spline through the\n"
                                      "Table III points) or straight-rows (rows exactly straight, curvature-continuous\n"
                                      "turns that keep r_m where the headland allows; docs/uturn.md)."));
}

void addControllerOptions(QCommandLineParser& parser, bool withController)
{
    if (withController)
        parser.addOption({QStringLiteral("controller"),
                          QStringLiteral("Path-tracking controller: bsmc, feedforward (no feedback, the paper's "
                                         "\"without BSMC\"), pure-pursuit or stanley. Default: the mission file's "
                                         "(its \"controller\" section), else bsmc."),
                          QStringLiteral("NAME")});
    for (const GainFlag& g : kGainFlags) {
        const double def = ControllerParams{}.*g.target;
        parser.addOption({QLatin1String(g.name),
                          QStringLiteral("%1, %2%3 (default %4).")
                              .arg(QLatin1String(g.what), QLatin1String(g.unit), QLatin1String(g.unitNote), number(def))
                              + QStringLiteral(" A mission file's gains take the default's place."),
                          QStringLiteral("X")});
    }
}

void addDisturbanceOptions(QCommandLineParser& parser)
{
    const SimConfig d;
    parser.addOption({QStringLiteral("ideal"),
                      QStringLiteral("Turn every disturbance off: exact state, no noise, bias, latency, mismatch, slope or "
                                     "offset. The flags below then set single disturbances again.")});
    parser.addOption({QStringLiteral("estimator"),
                      QStringLiteral("What the controller sees: exact (the true state), hold-fix, propagated (the last fix "
                                     "moved on by odometry) or kalman (default)."),
                      QStringLiteral("NAME")});
    parser.addOption({QStringLiteral("gnss-noise"),
                      QStringLiteral("1-sigma GNSS position noise per axis, metres (default %1; 0.01 = 1 cm). The heading "
                                     "noise scales with it (%2 deg per cm) unless --heading-noise is given.")
                          .arg(number(d.gnss.positionSigmaM), number(d.gnss.headingSigmaRad / kDeg / (d.gnss.positionSigmaM * 100.0))),
                      QStringLiteral("M")});
    parser.addOption({QStringLiteral("heading-noise"),
                      QStringLiteral("1-sigma GNSS heading noise, degrees (default %1).").arg(number(d.gnss.headingSigmaRad / kDeg)),
                      QStringLiteral("DEG")});
    parser.addOption({QStringLiteral("latency"),
                      QStringLiteral("GNSS latency from measurement to delivery, seconds (default %1).").arg(number(d.gnss.latencyS)),
                      QStringLiteral("S")});
    parser.addOption({QStringLiteral("mismatch"),
                      QStringLiteral("Plant-model mismatch as a fraction: the plant's mass and yaw inertia are (1 + F) "
                                     "times the controller's model, its cornering stiffness and friction (1 - F) times "
                                     "(default %1).")
                          .arg(number(d.mismatch.massFraction)),
                      QStringLiteral("F")});
    parser.addOption({QStringLiteral("slope"),
                      QStringLiteral("Constant side slope as a grade, rise over run (0.05 = 5 %), pushing towards +x "
                                     "(default %1).")
                          .arg(number(d.slope.grade)),
                      QStringLiteral("G")});
    parser.addOption({QStringLiteral("offset"),
                      QStringLiteral("Initial lateral offset from the path's start, metres, positive to the left (default %1).")
                          .arg(number(d.initialOffsetM)),
                      QStringLiteral("M")});
    parser.addOption({QStringLiteral("seed"),
                      QStringLiteral("Seed of every random stream (GNSS and odometry noise), a whole number (default %1).")
                          .arg(d.seed),
                      QStringLiteral("N")});
}

OrExit<MissionSource> readMission(const QCommandLineParser& parser, const QString& command)
{
    const bool demo = parser.isSet(QStringLiteral("demo"));
    if (demo == parser.isSet(QStringLiteral("mission")))
        return std::unexpected(reportUsage(command, QStringLiteral("give either --mission FILE or --demo")));
    if (demo) {
        auto m = demoMission();
        if (!m)
            return failed<MissionSource>(m.error());
        return MissionSource{std::move(*m), QStringLiteral("demo")};
    }
    const QString path = parser.value(QStringLiteral("mission"));
    auto m = loadMission(path);
    if (!m)
        return failed<MissionSource>(m.error());
    return MissionSource{std::move(*m), QFileInfo(path).fileName()};
}

OrExit<std::optional<Timing>> readTiming(const QCommandLineParser& parser, const QString& command, const Timing& base)
{
    const bool hasTime = parser.isSet(QStringLiteral("segment-time"));
    const bool hasSpeed = parser.isSet(QStringLiteral("row-speed")) || parser.isSet(QStringLiteral("turn-speed"));
    if (hasTime && hasSpeed)
        return std::unexpected(reportUsage(
            command, QStringLiteral("give either --segment-time or --row-speed and --turn-speed, not both")));
    if (!hasTime && !hasSpeed)
        return std::optional<Timing>{};
    Timing timing = base;
    if (hasTime) {
        auto T = rangedNumber(parser, QStringLiteral("segment-time"), QStringLiteral("s"),
                              QStringLiteral("the time of every segment"), kPositive);
        if (!T)
            return failed<std::optional<Timing>>(T.error());
        timing.segmentTimeS = *T;
        return std::optional<Timing>{timing};
    }
    timing.segmentTimeS.reset();
    for (const auto& [name, target, what] :
         {std::tuple{QStringLiteral("row-speed"), &timing.rowSpeedMps, QStringLiteral("the speed along rows")},
          std::tuple{QStringLiteral("turn-speed"), &timing.turnSpeedMps, QStringLiteral("the speed in U-turns")}}) {
        if (!parser.isSet(name))
            continue;
        auto v = rangedNumber(parser, name, QStringLiteral("m/s"), what, kPositive);
        if (!v)
            return failed<std::optional<Timing>>(v.error());
        *target = *v;
    }
    return std::optional<Timing>{timing};
}

OrExit<std::optional<PathStyle>> readPathStyleOption(const QCommandLineParser& parser)
{
    auto style = readPathStyle(parser);
    if (!style)
        return failed<std::optional<PathStyle>>(style.error());
    return *style;
}

OrExit<Mission> replan(const Mission& mission, const Timing& timing, std::optional<PathStyle> style)
{
    MissionSettings settings = mission.settings;
    settings.timing = timing;
    if (style)
        settings.pathStyle = *style;
    auto m = buildMission(mission.anchors, settings);
    if (!m)
        return failed<Mission>(m.error());
    m->tuning = mission.tuning;  // planning does not touch what the mission is simulated with
    return std::move(*m);
}

OrExit<ControllerKind> readControllerKind(const QCommandLineParser& parser, ControllerKind base)
{
    if (!parser.isSet(QStringLiteral("controller")))
        return base;
    auto kind = parseControllerKind(parser.value(QStringLiteral("controller")));
    if (!kind) {
        Error e = kind.error();
        e.message = QStringLiteral("--controller: ") + e.message;
        return failed<ControllerKind>(e);
    }
    return *kind;
}

OrExit<ControllerParams> readControllerParams(const QCommandLineParser& parser, const ControllerParams& base)
{
    ControllerParams params = base;
    for (const GainFlag& g : kGainFlags) {
        const QString name = QLatin1String(g.name);
        if (!parser.isSet(name))
            continue;
        auto v = rangedNumber(parser, name, QLatin1String(g.unit), QLatin1String(g.what), g.range);
        if (!v)
            return failed<ControllerParams>(v.error());
        params.*g.target = *v;
    }
    if (auto ok = validate(params); !ok)
        return failed<ControllerParams>(ok.error());
    return params;
}

OrExit<SimConfig> readSimConfig(const QCommandLineParser& parser, const Mission& mission)
{
    const SimConfig defaults;
    const bool ideal = parser.isSet(QStringLiteral("ideal"));
    // The mission's simulation section (its defaults for a file without one, and for the demo);
    // --ideal turns its disturbances off and keeps its vehicle model.
    DisturbanceSettings base = mission.tuning.simulation;
    base.ideal = base.ideal || ideal;
    SimConfig c = simConfigOf(base);

    const bool sensorFlags = parser.isSet(QStringLiteral("gnss-noise")) || parser.isSet(QStringLiteral("heading-noise")) ||
                             parser.isSet(QStringLiteral("latency"));
    if (parser.isSet(QStringLiteral("estimator"))) {
        const QString name = parser.value(QStringLiteral("estimator")).trimmed();
        bool found = false;
        for (const EstimatorName& e : kEstimators)
            if (name.compare(QLatin1String(e.name), Qt::CaseInsensitive) == 0) {
                c.estimator.kind = e.kind;
                found = true;
            }
        if (!found)
            return failed<SimConfig>(fail(Error::Kind::Parse,
                                           QStringLiteral("--estimator: unknown estimator \"%1\"; expected one of exact, "
                                                          "hold-fix, propagated, kalman.")
                                               .arg(name)).error());
        if (c.estimator.kind == EstimatorKind::Exact && sensorFlags)
            printWarning(QStringLiteral("--estimator exact gives the controller the true state, so --gnss-noise, "
                                        "--heading-noise and --latency have no effect."));
    } else if (ideal && sensorFlags) {
        // The exact state of --ideal has no sensors; a sensor flag on top of it brings the default
        // estimator back, or the flag would do nothing.
        c.estimator.kind = defaults.estimator.kind;
    }

    struct Flag {
        const char* name;
        const char* unit;
        const char* what;
        Range range;
    };
    const auto ranged = [&](const Flag& f) {
        return rangedNumber(parser, QLatin1String(f.name), QLatin1String(f.unit), QLatin1String(f.what), f.range);
    };
    if (parser.isSet(QStringLiteral("gnss-noise"))) {
        auto v = ranged({"gnss-noise", "m", "1-sigma GNSS position noise per axis; 0.01 m is 1 cm", {0.0, false, 1.0, false}});
        if (!v)
            return failed<SimConfig>(v.error());
        c.gnss.positionSigmaM = *v;
        c.gnss.headingSigmaRad = *v * (defaults.gnss.headingSigmaRad / defaults.gnss.positionSigmaM);
    }
    if (parser.isSet(QStringLiteral("heading-noise"))) {
        auto v = ranged({"heading-noise", "deg", "1-sigma GNSS heading noise", {0.0, false, 10.0, false}});
        if (!v)
            return failed<SimConfig>(v.error());
        c.gnss.headingSigmaRad = *v * kDeg;
    }
    if (parser.isSet(QStringLiteral("latency"))) {
        auto v = ranged({"latency", "s", "GNSS latency", {0.0, false, 1.0, false}});
        if (!v)
            return failed<SimConfig>(v.error());
        c.gnss.latencyS = *v;
    }
    if (parser.isSet(QStringLiteral("mismatch"))) {
        auto v = ranged({"mismatch", "", "plant-model mismatch fraction", {-1.0, true, 1.0, true}});
        if (!v)
            return failed<SimConfig>(v.error());
        c.mismatch = MismatchConfig::uniform(*v);
    }
    if (parser.isSet(QStringLiteral("slope"))) {
        auto v = ranged({"slope", "", "slope grade, rise over run", {-1.0, true, 1.0, true}});
        if (!v)
            return failed<SimConfig>(v.error());
        c.slope.grade = *v;
    }
    if (parser.isSet(QStringLiteral("offset"))) {
        auto v = ranged({"offset", "m", "initial lateral offset", {-10.0, false, 10.0, false}});
        if (!v)
            return failed<SimConfig>(v.error());
        c.initialOffsetM = *v;
    }
    if (parser.isSet(QStringLiteral("seed"))) {
        const QString text = parser.value(QStringLiteral("seed")).trimmed();
        bool ok = false;
        const qulonglong seed = text.toULongLong(&ok);
        if (!ok)
            return failed<SimConfig>(fail(Error::Kind::Parse,
                                           QStringLiteral("--seed expects a whole number from 0 to 18446744073709551615, "
                                                          "got '%1'.")
                                               .arg(text)).error());
        c.seed = seed;
    }

    c.applyFootprint(mission.settings.vehicle);
    if (auto ok = validate(c); !ok)
        return failed<SimConfig>(ok.error());
    return c;
}

QString disturbanceSummary(const QCommandLineParser& parser, const Tuning& base)
{
    const bool fromMission = base.simulation != DisturbanceSettings{};
    QStringList parts{parser.isSet(QStringLiteral("ideal")) ? QStringLiteral("no disturbances (--ideal)")
                      : base.simulation.ideal               ? QStringLiteral("no disturbances (the mission's)")
                      : fromMission                         ? QStringLiteral("the mission's disturbances")
                                                            : QStringLiteral("default disturbances")};
    struct Part {
        const char* flag;
        const char* label;
        const char* unit;
    };
    constexpr Part kParts[] = {
        {"estimator", "estimator", ""},     {"gnss-noise", "GNSS noise", " m"}, {"heading-noise", "heading noise", " deg"},
        {"latency", "latency", " s"},       {"mismatch", "mismatch", ""},      {"slope", "slope", ""},
        {"offset", "offset", " m"},
    };
    for (const Part& p : kParts)
        if (parser.isSet(QLatin1String(p.flag)))
            parts << QStringLiteral("%1 %2%3").arg(QLatin1String(p.label), parser.value(QLatin1String(p.flag)).trimmed(),
                                                   QLatin1String(p.unit));
    parts << QStringLiteral("seed %1").arg(parser.isSet(QStringLiteral("seed")) ? parser.value(QStringLiteral("seed")).trimmed()
                                                                              : QString::number(base.simulation.seed));
    return parts.join(QStringLiteral(", "));
}

OrExit<std::pair<Timing, Timing>> readComparisonTimings(const QCommandLineParser& parser)
{
    Timing paper{40.0, 0.5, 0.3};
    Timing speeds{std::nullopt, 0.5, 0.3};
    for (const auto& [name, target, unit, what] :
         {std::tuple{QStringLiteral("segment-time"), &*paper.segmentTimeS, QStringLiteral("s"),
                     QStringLiteral("the time of every segment")},
          std::tuple{QStringLiteral("row-speed"), &speeds.rowSpeedMps, QStringLiteral("m/s"), QStringLiteral("the speed along rows")},
          std::tuple{QStringLiteral("turn-speed"), &speeds.turnSpeedMps, QStringLiteral("m/s"),
                     QStringLiteral("the speed in U-turns")}}) {
        if (!parser.isSet(name))
            continue;
        auto v = rangedNumber(parser, name, unit, what, kPositive);
        if (!v)
            return failed<std::pair<Timing, Timing>>(v.error());
        *target = *v;
    }
    return std::pair{paper, speeds};
}

QString timingSummary(const Timing& timing)
{
    if (timing.segmentTimeS)
        return QStringLiteral("T = %1 s per segment").arg(number(*timing.segmentTimeS));
    return QStringLiteral("rows %1 m/s, turns %2 m/s").arg(number(timing.rowSpeedMps), number(timing.turnSpeedMps));
}

QString controllerSummary(ControllerKind kind, const ControllerParams& p)
{
    switch (kind) {
    case ControllerKind::Bsmc:
        return QStringLiteral("BSMC (C1 = %1, h = %2, k = %3, rho = %4, Phi = %5)")
            .arg(number(p.C1), number(p.h), number(p.k), number(p.rhoBar), number(p.phi));
    case ControllerKind::FeedForward: return QStringLiteral("feed-forward only");
    case ControllerKind::PurePursuit: return QStringLiteral("pure pursuit");
    case ControllerKind::Stanley: return QStringLiteral("Stanley");
    }
    return {};
}

}  // namespace sp::cli
