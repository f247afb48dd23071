#include "mission/mission_file.h"

#include "geo/crs.h"

#include <QCoreApplication>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonParseError>
#include <QLocale>
#include <QSaveFile>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace sp {

namespace {

constexpr double kDegPerRad = 180.0 / std::numbers::pi;

/// Reads JSON with the key path kept for messages: "anchors[2].lat: expected a number".
class JsonReader {
public:
    explicit JsonReader(QString source) : source_(std::move(source)) {}

    [[nodiscard]] Error error(const QString& keyPath, const QString& what) const
    {
        return Error{Error::Kind::Parse, QStringLiteral("%1: %2").arg(keyPath, what), source_, -1, {}, keyPath, {}};
    }

    /// Fails if `obj` has a key outside `allowed`, so that typos do not pass silently.
    [[nodiscard]] Expected<void> onlyKeys(const QJsonObject& obj, const QString& path,
                                          std::initializer_list<const char*> allowed) const
    {
        for (auto it = obj.begin(); it != obj.end(); ++it) {
            bool known = false;
            for (const char* a : allowed)
                known = known || it.key() == QLatin1String(a);
            if (!known) {
                QStringList names;
                for (const char* a : allowed)
                    names << QString::fromLatin1(a);
                return std::unexpected(
                    error(join(path, it.key()),
                          QCoreApplication::translate("sp::MissionFile", "unknown key (expected one of %1)")
                              .arg(names.join(u", "))));
            }
        }
        return {};
    }

    [[nodiscard]] Expected<double> number(const QJsonObject& obj, const QString& path, const char* key,
                                          const QString& unit) const
    {
        const QJsonValue v = obj.value(QLatin1String(key));
        if (!v.isDouble() || !std::isfinite(v.toDouble()))
            return std::unexpected(error(
                join(path, QLatin1String(key)),
                unit.isEmpty() ? QCoreApplication::translate("sp::MissionFile", "expected a number")
                               : QCoreApplication::translate("sp::MissionFile", "expected a number of %1").arg(unit)));
        return v.toDouble();
    }

    /// Reads obj[key] into *target if present.
    [[nodiscard]] Expected<void> optionalNumber(const QJsonObject& obj, const QString& path, const char* key,
                                                const QString& unit, double* target) const
    {
        if (!obj.contains(QLatin1String(key)))
            return {};
        auto v = number(obj, path, key, unit);
        if (!v)
            return std::unexpected(v.error());
        *target = *v;
        return {};
    }

    [[nodiscard]] Expected<QJsonObject> object(const QJsonObject& obj, const QString& path, const char* key) const
    {
        const QJsonValue v = obj.value(QLatin1String(key));
        if (!v.isObject())
            return std::unexpected(error(join(path, QLatin1String(key)),
                                         QCoreApplication::translate("sp::MissionFile", "expected an object")));
        return v.toObject();
    }

    [[nodiscard]] Expected<QJsonArray> array(const QJsonObject& obj, const QString& path, const char* key) const
    {
        const QJsonValue v = obj.value(QLatin1String(key));
        if (!v.isArray())
            return std::unexpected(error(join(path, QLatin1String(key)),
                                         QCoreApplication::translate("sp::MissionFile", "expected an array")));
        return v.toArray();
    }

    [[nodiscard]] Expected<QString> string(const QJsonObject& obj, const QString& path, const char* key) const
    {
        const QJsonValue v = obj.value(QLatin1String(key));
        if (!v.isString())
            return std::unexpected(error(join(path, QLatin1String(key)),
                                         QCoreApplication::translate("sp::MissionFile", "expected a string")));
        return v.toString();
    }

    static QString join(const QString& path, const QString& key)
    {
        return path.isEmpty() ? key : path + u'.' + key;
    }

    [[nodiscard]] const QString& source() const { return source_; }

private:
    QString source_;
};

#define SP_TRY(expr)                                  \
    do {                                              \
        if (auto sp_try_result = (expr); !sp_try_result) \
            return std::unexpected(sp_try_result.error()); \
    } while (false)

QJsonArray messagesOf(const std::vector<PathFinding>& findings, PathFinding::Severity severity)
{
    QJsonArray messages;
    for (const PathFinding& f : findings)
        if (f.severity == severity)
            messages.append(f.message);
    return messages;
}

QString kindName(PathFinding::Kind k)
{
    switch (k) {
    case PathFinding::Kind::RowDeviation: return QStringLiteral("row-deviation");
    case PathFinding::Kind::RadiusBelowPhysical: return QStringLiteral("radius-below-physical");
    case PathFinding::Kind::RadiusBelowRm: return QStringLiteral("radius-below-rm");
    case PathFinding::Kind::WheelOnBed: return QStringLiteral("wheel-on-bed");
    case PathFinding::Kind::OutsideHeadland: return QStringLiteral("outside-headland");
    case PathFinding::Kind::AnchorNotFixed: return QStringLiteral("anchor-not-fixed");
    case PathFinding::Kind::SpeedAboveLimit: return QStringLiteral("speed-above-limit");
    case PathFinding::Kind::TurnTooSlow: return QStringLiteral("turn-too-slow");
    }
    return QStringLiteral("unknown");
}

QJsonObject wheelToJson(const WheelTrackReport& w)
{
    return QJsonObject{{QStringLiteral("min_margin_m"), w.minMarginM},
                       {QStringLiteral("min_margin_t_s"), w.minMarginTS},
                       {QStringLiteral("on_bed_m"), w.onBedM}};
}

Expected<Anchor> anchorFromJson(const JsonReader& r, const QJsonObject& obj, const QString& path)
{
    SP_TRY(r.onlyKeys(obj, path, {"name", "lat", "lon", "alt", "fix", "easting", "northing", "source"}));
    Anchor a;
    auto name = r.string(obj, path, "name");
    if (!name)
        return std::unexpected(name.error());
    a.name = *name;
    auto lat = r.number(obj, path, "lat", QStringLiteral("degrees"));
    if (!lat)
        return std::unexpected(lat.error());
    auto lon = r.number(obj, path, "lon", QStringLiteral("degrees"));
    if (!lon)
        return std::unexpected(lon.error());
    if (std::abs(*lat) > 90.0)
        return std::unexpected(
            r.error(path + QStringLiteral(".lat"),
                    QCoreApplication::translate("sp::MissionFile", "latitude must lie in [-90, 90] degrees")));
    if (std::abs(*lon) > 180.0)
        return std::unexpected(
            r.error(path + QStringLiteral(".lon"),
                    QCoreApplication::translate("sp::MissionFile", "longitude must lie in [-180, 180] degrees")));
    a.position = {*lat, *lon, 0.0};
    SP_TRY(r.optionalNumber(obj, path, "alt", QStringLiteral("metres"), &a.position.heightM));
    if (obj.contains(QStringLiteral("fix"))) {
        auto fixText = r.string(obj, path, "fix");
        if (!fixText)
            return std::unexpected(fixText.error());
        auto fix = parseFixQuality(*fixText);
        if (!fix)
            return std::unexpected(
                r.error(path + QStringLiteral(".fix"),
                        QCoreApplication::translate(
                            "sp::MissionFile",
                            "'%1' is not a fix quality (expected rtk-fixed, rtk-float, dgps, single or unknown)")
                            .arg(*fixText)));
        a.fix = *fix;
    }
    a.source = obj.value(QStringLiteral("source")).toString(QStringLiteral("%1: %2").arg(r.source(), path));
    return a;
}


// --- format version 2: columns ------------------------------------------------------------

/// Path numbers are written to 1 nm, 1 nm/s and 1 ns (9 decimals): far below what the planner or
/// the robot resolve, and what keeps a 300-row file small (docs/mission-format.md, "Numbers").
constexpr double kPathScale = 1e9;

/// The shortest decimal that reads back as `v`, as QJsonDocument writes it; null if not finite.
void appendNumber(QByteArray& out, double v)
{
    if (!std::isfinite(v)) {
        out += "null";
        return;
    }
    out += QByteArray::number(v + 0.0, 'g', QLocale::FloatingPointShortest);  // + 0.0: no "-0"
}

/// `v` rounded to 9 decimals: the double nearest to k / 10^9 (an exact integer divided by an exact
/// power of ten, correctly rounded), whose shortest decimal is those digits. Values too large for
/// that (|v| >= 10^6, beyond 15 significant digits) are kept as they are.
double quantized(double v)
{
    if (!std::isfinite(v) || std::abs(v) >= 1e6)
        return v;
    return std::round(v * kPathScale) / kPathScale;
}

/// A JSON array of one value per item of `range`, each written by `append(out, item)`.
template <typename Range, typename Append>
QByteArray column(const Range& range, Append append)
{
    QByteArray out = "[";
    bool first = true;
    for (const auto& item : range) {
        if (!first)
            out += ',';
        first = false;
        append(out, item);
    }
    out += ']';
    return out;
}

template <typename Range, typename Get>
QByteArray numberColumn(const Range& range, Get get)
{
    return column(range, [&](QByteArray& out, const auto& item) { appendNumber(out, get(item)); });
}

template <typename Range, typename Get>
QByteArray intColumn(const Range& range, Get get)
{
    return column(range, [&](QByteArray& out, const auto& item) { out += QByteArray::number(static_cast<qlonglong>(get(item))); });
}

template <typename Range, typename Get>
QByteArray boolColumn(const Range& range, Get get)
{
    return column(range, [&](QByteArray& out, const auto& item) { out += get(item) ? "true" : "false"; });
}

QByteArray compact(const QJsonValue& v)
{
    // QJsonDocument writes only objects and arrays: wrap, then strip the brackets.
    const QByteArray inArray = QJsonDocument(QJsonArray{v}).toJson(QJsonDocument::Compact);
    return inArray.mid(1, inArray.size() - 2);
}

QByteArray stringColumn(const QStringList& strings)
{
    return QJsonDocument(QJsonArray::fromStringList(strings)).toJson(QJsonDocument::Compact);
}

/// A JSON object with one key per line; a value that is itself an object of columns gets one
/// column per line. Keeps a mission file readable in a text editor and diffable.
class JsonLines {
public:
    void add(const char* key, const QByteArray& json) { entries_.push_back({key, json, {}}); }
    void add(const char* key, const QJsonValue& value) { add(key, compact(value)); }
    void addColumns(const char* key, std::vector<std::pair<const char*, QByteArray>> columns)
    {
        entries_.push_back({key, {}, std::move(columns)});
    }

    [[nodiscard]] QByteArray finish() const
    {
        QByteArray out = "{\n";
        for (std::size_t i = 0; i < entries_.size(); ++i) {
            const Entry& e = entries_[i];
            out += "  \"";
            out += e.key;
            out += "\": ";
            if (e.columns.empty() && !e.json.isNull()) {
                out += e.json;
            } else {
                out += "{";
                for (std::size_t k = 0; k < e.columns.size(); ++k) {
                    out += k == 0 ? "\n    \"" : ",\n    \"";
                    out += e.columns[k].first;
                    out += "\": ";
                    out += e.columns[k].second;
                }
                out += e.columns.empty() ? "}" : "\n  }";
            }
            out += i + 1 < entries_.size() ? ",\n" : "\n";
        }
        out += "}\n";
        return out;
    }

private:
    struct Entry {
        const char* key;
        QByteArray json;
        std::vector<std::pair<const char*, QByteArray>> columns;
    };
    std::vector<Entry> entries_;
};

/// One letter per knot origin / segment role (docs/mission-format.md).
char originCode(PointOrigin o)
{
    switch (o) {
    case PointOrigin::Anchor:
        return 'a';
    case PointOrigin::RowMidpoint:
        return 'm';
    case PointOrigin::UTurn:
        return 'u';
    }
    return 'a';
}

/// Velocity at each knot: the start of each segment, and the end of the last. The spline is C1
/// (C2 within a fit, C1 where the straight-rows style joins its pieces), so segment i ends with
/// the velocity segment i + 1 starts with, and knots, velocities and times fix every cubic:
/// a_i = p_i, b_i = v_i, c_i and d_i by eqs. (7)-(8).
std::vector<Eigen::Vector2d> knotVelocities(const CubicSpline& spline)
{
    const auto& segs = spline.segments();
    std::vector<Eigen::Vector2d> v;
    v.reserve(segs.size() + 1);
    for (const SplineSegment& g : segs)
        v.emplace_back(g.x[1], g.y[1]);
    if (!segs.empty()) {
        const SplineSegment& g = segs.back();
        const double T = g.T;
        v.emplace_back(g.x[1] + 2.0 * g.x[2] * T + 3.0 * g.x[3] * T * T, g.y[1] + 2.0 * g.y[2] * T + 3.0 * g.y[3] * T * T);
    }
    return v;
}

/// Knot positions: each segment's start, and the end of the last.
std::vector<Eigen::Vector2d> knotPositions(const CubicSpline& spline)
{
    const auto& segs = spline.segments();
    std::vector<Eigen::Vector2d> p;
    p.reserve(segs.size() + 1);
    for (const SplineSegment& g : segs)
        p.emplace_back(g.x[0], g.y[0]);
    if (!segs.empty())
        p.push_back(spline.position(spline.duration()));
    return p;
}

/// Reads a column of a version-2 object: an array of `size` entries (any size if -1).
Expected<QJsonArray> columnOf(const JsonReader& r, const QJsonObject& obj, const QString& path, const char* key,
                              qsizetype size)
{
    auto a = r.array(obj, path, key);
    if (!a)
        return std::unexpected(a.error());
    if (size >= 0 && a->size() != size)
        return std::unexpected(r.error(JsonReader::join(path, QLatin1String(key)),
                                       QCoreApplication::translate("sp::MissionFile", "expected %1 entries, found %2")
                                           .arg(size)
                                           .arg(a->size())));
    return a;
}

Expected<std::vector<double>> numbersOf(const JsonReader& r, const QJsonObject& obj, const QString& path,
                                        const char* key, qsizetype size, const QString& unit)
{
    auto a = columnOf(r, obj, path, key, size);
    if (!a)
        return std::unexpected(a.error());
    std::vector<double> out;
    out.reserve(static_cast<std::size_t>(a->size()));
    for (qsizetype i = 0; i < a->size(); ++i) {
        const QJsonValue v = a->at(i);
        if (!v.isDouble() || !std::isfinite(v.toDouble()))
            return std::unexpected(
                r.error(QStringLiteral("%1[%2]").arg(JsonReader::join(path, QLatin1String(key))).arg(i),
                        unit.isEmpty() ? QCoreApplication::translate("sp::MissionFile", "expected a number")
                                       : QCoreApplication::translate("sp::MissionFile", "expected a number of %1").arg(unit)));
        out.push_back(v.toDouble());
    }
    return out;
}

Expected<QStringList> stringsOf(const JsonReader& r, const QJsonObject& obj, const QString& path, const char* key,
                                qsizetype size)
{
    auto a = columnOf(r, obj, path, key, size);
    if (!a)
        return std::unexpected(a.error());
    QStringList out;
    out.reserve(a->size());
    for (qsizetype i = 0; i < a->size(); ++i) {
        if (!a->at(i).isString())
            return std::unexpected(r.error(QStringLiteral("%1[%2]").arg(JsonReader::join(path, QLatin1String(key))).arg(i),
                                           QCoreApplication::translate("sp::MissionFile", "expected a string")));
        out << a->at(i).toString();
    }
    return out;
}

/// The anchors of a version-2 file: columns name, lat, lon, alt, fix, source (and row_feature).
Expected<AnchorSet> anchorsFromColumns(const JsonReader& r, const QJsonObject& json)
{
    auto obj = r.object(json, {}, "anchors");
    if (!obj)
        return std::unexpected(obj.error());
    const QString p = QStringLiteral("anchors");
    SP_TRY(r.onlyKeys(*obj, p, {"name", "lat", "lon", "alt", "fix", "easting", "northing", "source", "row_feature"}));
    auto names = stringsOf(r, *obj, p, "name", -1);
    if (!names)
        return std::unexpected(names.error());
    const qsizetype n = names->size();
    const QString degrees = QStringLiteral("degrees");
    auto lat = numbersOf(r, *obj, p, "lat", n, degrees);
    if (!lat)
        return std::unexpected(lat.error());
    auto lon = numbersOf(r, *obj, p, "lon", n, degrees);
    if (!lon)
        return std::unexpected(lon.error());
    auto alt = numbersOf(r, *obj, p, "alt", n, QStringLiteral("metres"));
    if (!alt)
        return std::unexpected(alt.error());
    auto fix = stringsOf(r, *obj, p, "fix", n);
    if (!fix)
        return std::unexpected(fix.error());
    auto source = stringsOf(r, *obj, p, "source", n);
    if (!source)
        return std::unexpected(source.error());
    std::vector<double> rowFeature(static_cast<std::size_t>(n), -1.0);
    if (obj->contains(QStringLiteral("row_feature"))) {
        auto rf = numbersOf(r, *obj, p, "row_feature", n, {});
        if (!rf)
            return std::unexpected(rf.error());
        for (std::size_t k = 0; k < rf->size(); ++k)
            if ((*rf)[k] < -1.0 || (*rf)[k] != std::floor((*rf)[k]) || (*rf)[k] > 1e9)
                return std::unexpected(r.error(
                    QStringLiteral("anchors.row_feature[%1]").arg(k),
                    QCoreApplication::translate("sp::MissionFile",
                                                "expected a line feature's number (0, 1, ...) or -1 for a point")));
        rowFeature = std::move(*rf);
    }
    AnchorSet set;
    set.anchors.reserve(static_cast<std::size_t>(n));
    for (qsizetype i = 0; i < n; ++i) {
        const auto k = static_cast<std::size_t>(i);
        if (std::abs((*lat)[k]) > 90.0)
            return std::unexpected(r.error(QStringLiteral("anchors.lat[%1]").arg(i),
                                           QCoreApplication::translate("sp::MissionFile",
                                                                       "latitude must lie in [-90, 90] degrees")));
        if (std::abs((*lon)[k]) > 180.0)
            return std::unexpected(r.error(QStringLiteral("anchors.lon[%1]").arg(i),
                                           QCoreApplication::translate("sp::MissionFile",
                                                                       "longitude must lie in [-180, 180] degrees")));
        const auto q = parseFixQuality(fix->at(i));
        if (!q)
            return std::unexpected(
                r.error(QStringLiteral("anchors.fix[%1]").arg(i),
                        QCoreApplication::translate(
                            "sp::MissionFile",
                            "'%1' is not a fix quality (expected rtk-fixed, rtk-float, dgps, single or unknown)")
                            .arg(fix->at(i))));
        Anchor a;
        a.name = names->at(i);
        a.position = {(*lat)[k], (*lon)[k], (*alt)[k]};
        a.fix = *q;
        a.source = source->at(i);
        a.rowFeature = static_cast<int>(rowFeature[k]);
        set.anchors.push_back(std::move(a));
    }
    return set;
}

/// The stored path of a version-2 file, leniently: anything missing or malformed leaves it
/// unreadable, which the comparison reports as a difference.
StoredPath storedPathV2(const QJsonObject& json)
{
    StoredPath out;
    const QJsonObject knots = json.value(QStringLiteral("knots")).toObject();
    const QJsonObject segments = json.value(QStringLiteral("segments")).toObject();
    const QJsonArray x = knots.value(QStringLiteral("x_m")).toArray();
    const QJsonArray y = knots.value(QStringLiteral("y_m")).toArray();
    const QJsonArray vx = knots.value(QStringLiteral("vx_mps")).toArray();
    const QJsonArray vy = knots.value(QStringLiteral("vy_mps")).toArray();
    const QJsonArray T = segments.value(QStringLiteral("T_s")).toArray();
    const qsizetype n = x.size();
    if (n < 2 || y.size() != n || vx.size() != n || vy.size() != n || T.size() != n - 1)
        return out;
    out.knots.reserve(static_cast<std::size_t>(n));
    out.velocities.reserve(static_cast<std::size_t>(n));
    for (qsizetype i = 0; i < n; ++i) {
        out.knots.emplace_back(x.at(i).toDouble(NAN), y.at(i).toDouble(NAN));
        out.velocities.emplace_back(vx.at(i).toDouble(NAN), vy.at(i).toDouble(NAN));
    }
    for (qsizetype i = 0; i + 1 < n; ++i)
        out.times.push_back(T.at(i).toDouble(NAN));
    const QJsonObject rows = json.value(QStringLiteral("rows")).toObject();
    const QJsonArray start = rows.value(QStringLiteral("start")).toArray();
    const QJsonArray end = rows.value(QStringLiteral("end")).toArray();
    for (qsizetype i = 0; i < start.size() && i < end.size(); ++i)
        out.rows.push_back({start.at(i).toInt(-1), end.at(i).toInt(-1)});
    if (start.size() != end.size())
        out.rows.push_back({-1, -1});  // cannot match any pairing
    out.readable = true;
    return out;
}

/// The stored segments of a version-1 file, leniently as above.
StoredPath storedPathV1(const QJsonObject& json)
{
    StoredPath out;
    const QJsonArray stored = json.value(QStringLiteral("segments")).toArray();
    for (qsizetype i = 0; i < stored.size(); ++i) {
        const QJsonObject s = stored.at(i).toObject();
        const QJsonArray x = s.value(QStringLiteral("x")).toArray();
        const QJsonArray y = s.value(QStringLiteral("y")).toArray();
        if (x.size() != 4 || y.size() != 4)
            return StoredPath{};
        SplineSegment g;
        g.T = s.value(QStringLiteral("T")).toDouble();
        for (int k = 0; k < 4; ++k) {
            g.x[k] = x.at(k).toDouble();
            g.y[k] = y.at(k).toDouble();
        }
        out.segments.push_back(g);
    }
    out.readable = true;
    return out;
}

/// The largest difference between the stored path and the re-planned one (INFINITY if their
/// shapes differ): positions m, velocities m/s, times s, coefficients in their units.
double pathDifference(const StoredPath& stored, const PlannedPath& path)
{
    if (!stored.readable)
        return INFINITY;
    const auto& segs = path.spline.segments();
    double worst = 0.0;
    if (!stored.segments.empty() || stored.knots.empty()) {  // version 1: the coefficients
        if (stored.segments.size() != segs.size())
            return INFINITY;
        for (std::size_t i = 0; i < segs.size(); ++i) {
            worst = std::max(worst, std::abs(stored.segments[i].T - segs[i].T));
            for (int k = 0; k < 4; ++k)
                worst = std::max({worst, std::abs(stored.segments[i].x[k] - segs[i].x[k]),
                                  std::abs(stored.segments[i].y[k] - segs[i].y[k])});
        }
        return std::isnan(worst) ? INFINITY : worst;
    }
    if (stored.times.size() != segs.size())
        return INFINITY;
    const std::vector<Eigen::Vector2d> knots = knotPositions(path.spline);
    const std::vector<Eigen::Vector2d> velocities = knotVelocities(path.spline);
    for (std::size_t i = 0; i < knots.size(); ++i)
        worst = std::max({worst, (stored.knots[i] - knots[i]).cwiseAbs().maxCoeff(),
                          (stored.velocities[i] - velocities[i]).cwiseAbs().maxCoeff()});
    for (std::size_t i = 0; i < segs.size(); ++i)
        worst = std::max(worst, std::abs(stored.times[i] - segs[i].T));
    return std::isnan(worst) ? INFINITY : worst;
}

/// A number of the controller and simulation sections: its key, the member of `T` it is, its unit.
template <typename T>
struct NumberKey {
    const char* key;
    double T::*member;
    const char* unit;
};

/// The mission file's names of ControllerParams (docs/mission-format.md, "controller").
constexpr NumberKey<ControllerParams> kGainKeys[] = {
    {"C1", &ControllerParams::C1, "1/s"},
    {"h", &ControllerParams::h, "1/s"},
    {"k", &ControllerParams::k, "1/s"},
    {"rho_bar", &ControllerParams::rhoBar, "m/s^2"},
    {"phi", &ControllerParams::phi, "m/s"},
    {"low_speed_start_mps", &ControllerParams::lowSpeedStartMps, "m/s"},
    {"low_speed_end_mps", &ControllerParams::lowSpeedEndMps, "m/s"},
    {"control_period_s", &ControllerParams::controlPeriodS, "s"},
    {"look_ahead_min_m", &ControllerParams::lookAheadMinM, "m"},
    {"look_ahead_time_s", &ControllerParams::lookAheadTimeS, "s"},
    {"stanley_gain", &ControllerParams::stanleyGain, "1/s"},
    {"stanley_softening_mps", &ControllerParams::stanleySofteningMps, "m/s"},
    {"along_track_gain", &ControllerParams::alongTrackGain, "1/s"},
    {"speed_gain", &ControllerParams::speedGain, "1/s"},
};

/// The simulation section's model and disturbance keys (docs/mission-format.md, "simulation").
constexpr NumberKey<VehicleDynamics> kModelKeys[] = {
    {"mass_kg", &VehicleDynamics::massKg, "kg"},
    {"iz_kg_m2", &VehicleDynamics::izKgM2, "kg m^2"},
    {"c_alpha_f_n_per_rad", &VehicleDynamics::cAlphaF, "N/rad"},
    {"c_alpha_r_n_per_rad", &VehicleDynamics::cAlphaR, "N/rad"},
    {"mu", &VehicleDynamics::mu, ""},
};
constexpr NumberKey<DisturbanceSettings> kDisturbanceKeys[] = {
    {"gnss_noise_m", &DisturbanceSettings::gnssNoiseM, "metres"},
    {"latency_s", &DisturbanceSettings::latencyS, "seconds"},
    {"mismatch", &DisturbanceSettings::mismatch, ""},
    {"slope_grade", &DisturbanceSettings::slopeGrade, ""},
    {"offset_m", &DisturbanceSettings::offsetM, "metres"},
};
constexpr int kControllerSectionVersion = 1;
constexpr int kSimulationSectionVersion = 1;
/// The seed is a JSON number: whole numbers up to 2^53 survive the round trip through a double.
constexpr double kMaxJsonSeed = 9007199254740992.0;

/// The section's "version": present, a whole number, and one this build reads.
Expected<void> checkSectionVersion(const JsonReader& r, const QJsonObject& section, const char* name, int supported)
{
    const QString path = QLatin1String(name);
    const QJsonValue v = section.value(QStringLiteral("version"));
    if (!v.isDouble() || v.toDouble() != std::floor(v.toDouble()))
        return std::unexpected(r.error(JsonReader::join(path, QStringLiteral("version")),
                                       QCoreApplication::translate("sp::MissionFile", "expected the section's version number")));
    if (v.toInt() < 1 || v.toInt() > supported)
        return fail(Error::Kind::Format,
                    QCoreApplication::translate("sp::MissionFile",
                                                "the \"%1\" section has version %2, which this StripPilot does not read "
                                                "(it reads version %3)")
                        .arg(path)
                        .arg(v.toInt())
                        .arg(supported),
                    r.source());
    return {};
}

Expected<void> controllerFromJson(const JsonReader& r, const QJsonObject& section, Tuning& tuning)
{
    const QString p = QStringLiteral("controller");
    SP_TRY(r.onlyKeys(section, p, {"version", "name", "gains"}));
    SP_TRY(checkSectionVersion(r, section, "controller", kControllerSectionVersion));
    if (section.contains(QStringLiteral("name"))) {
        auto name = r.string(section, p, "name");
        if (!name)
            return std::unexpected(name.error());
        auto kind = parseControllerKind(*name);
        if (!kind)
            return std::unexpected(r.error(JsonReader::join(p, QStringLiteral("name")), kind.error().message));
        tuning.controller = *kind;
    }
    if (section.contains(QStringLiteral("gains"))) {
        auto gains = r.object(section, p, "gains");
        if (!gains)
            return std::unexpected(gains.error());
        const QString gp = JsonReader::join(p, QStringLiteral("gains"));
        for (auto it = gains->begin(); it != gains->end(); ++it) {
            const auto known = std::find_if(std::begin(kGainKeys), std::end(kGainKeys),
                                            [&](const auto& g) { return it.key() == QLatin1String(g.key); });
            if (known == std::end(kGainKeys)) {
                QStringList names;
                for (const auto& g : kGainKeys)
                    names << QString::fromLatin1(g.key);
                return std::unexpected(r.error(JsonReader::join(gp, it.key()),
                                               QCoreApplication::translate("sp::MissionFile", "unknown key (expected one of %1)")
                                                   .arg(names.join(u", "))));
            }
            SP_TRY(r.optionalNumber(*gains, gp, known->key, QString::fromLatin1(known->unit), &(tuning.gains.*known->member)));
        }
        if (auto ok = validate(tuning.gains); !ok)
            return std::unexpected(r.error(gp, ok.error().message));
    }
    return {};
}

Expected<void> simulationFromJson(const JsonReader& r, const QJsonObject& section, Tuning& tuning)
{
    const QString p = QStringLiteral("simulation");
    SP_TRY(r.onlyKeys(section, p, {"version", "model", "disturbances"}));
    SP_TRY(checkSectionVersion(r, section, "simulation", kSimulationSectionVersion));
    DisturbanceSettings& d = tuning.simulation;
    if (section.contains(QStringLiteral("model"))) {
        auto model = r.object(section, p, "model");
        if (!model)
            return std::unexpected(model.error());
        const QString mp = JsonReader::join(p, QStringLiteral("model"));
        SP_TRY(r.onlyKeys(*model, mp, {"mass_kg", "iz_kg_m2", "c_alpha_f_n_per_rad", "c_alpha_r_n_per_rad", "mu"}));
        for (const auto& k : kModelKeys)
            SP_TRY(r.optionalNumber(*model, mp, k.key, QString::fromLatin1(k.unit), &(d.vehicle.*k.member)));
    }
    if (section.contains(QStringLiteral("disturbances"))) {
        auto dist = r.object(section, p, "disturbances");
        if (!dist)
            return std::unexpected(dist.error());
        const QString dp = JsonReader::join(p, QStringLiteral("disturbances"));
        SP_TRY(r.onlyKeys(*dist, dp, {"ideal", "gnss_noise_m", "latency_s", "mismatch", "slope_grade", "offset_m", "seed"}));
        if (dist->contains(QStringLiteral("ideal"))) {
            const QJsonValue b = dist->value(QStringLiteral("ideal"));
            if (!b.isBool())
                return std::unexpected(r.error(JsonReader::join(dp, QStringLiteral("ideal")),
                                               QCoreApplication::translate("sp::MissionFile", "expected true or false")));
            d.ideal = b.toBool();
        }
        for (const auto& k : kDisturbanceKeys)
            SP_TRY(r.optionalNumber(*dist, dp, k.key, QString::fromLatin1(k.unit), &(d.*k.member)));
        if (dist->contains(QStringLiteral("seed"))) {
            const QJsonValue v = dist->value(QStringLiteral("seed"));
            const double seed = v.toDouble(-1.0);
            if (!v.isDouble() || seed < 0.0 || seed > kMaxJsonSeed || seed != std::floor(seed))
                return std::unexpected(r.error(JsonReader::join(dp, QStringLiteral("seed")),
                                               QCoreApplication::translate("sp::MissionFile",
                                                                           "expected a whole number from 0 to 2^53")));
            d.seed = static_cast<std::uint64_t>(seed);
        }
    }
    if (auto ok = validate(simConfigOf(d)); !ok)
        return std::unexpected(r.error(p, ok.error().message));
    return {};
}

}  // namespace

QJsonObject gainsToJson(const ControllerParams& gains)
{
    QJsonObject json;
    for (const auto& g : kGainKeys)
        json.insert(QLatin1String(g.key), gains.*g.member);
    return json;
}

QJsonObject controllerSectionToJson(const Tuning& tuning)
{
    return QJsonObject{{QStringLiteral("version"), kControllerSectionVersion},
                       {QStringLiteral("name"), toString(tuning.controller)},
                       {QStringLiteral("gains"), gainsToJson(tuning.gains)}};
}

QJsonObject simulationSectionToJson(const Tuning& tuning)
{
    const DisturbanceSettings& d = tuning.simulation;
    QJsonObject model;
    for (const auto& k : kModelKeys)
        model.insert(QLatin1String(k.key), d.vehicle.*k.member);
    QJsonObject disturbances{{QStringLiteral("ideal"), d.ideal}};
    for (const auto& k : kDisturbanceKeys)
        disturbances.insert(QLatin1String(k.key), d.*k.member);
    disturbances.insert(QStringLiteral("seed"), static_cast<double>(std::min<std::uint64_t>(d.seed, 1ull << 53)));
    return QJsonObject{{QStringLiteral("version"), kSimulationSectionVersion},
                       {QStringLiteral("model"), model},
                       {QStringLiteral("disturbances"), disturbances}};
}

Expected<Tuning> tuningFromJson(const QJsonObject& json, const QString& source)
{
    const JsonReader r(source);
    Tuning tuning;
    if (json.contains(QStringLiteral("controller"))) {
        auto section = r.object(json, {}, "controller");
        if (!section)
            return std::unexpected(section.error());
        SP_TRY(controllerFromJson(r, *section, tuning));
    }
    if (json.contains(QStringLiteral("simulation"))) {
        auto section = r.object(json, {}, "simulation");
        if (!section)
            return std::unexpected(section.error());
        SP_TRY(simulationFromJson(r, *section, tuning));
    }
    return tuning;
}


QJsonObject reportToJson(const PathReport& report)
{
    const QJsonArray errors = messagesOf(report.findings, PathFinding::Severity::Error);
    const QJsonArray warnings = messagesOf(report.findings, PathFinding::Severity::Warning);

    QJsonArray rows;
    for (const RowDeviation& r : report.rows)
        rows.append(QJsonObject{{QStringLiteral("row"), r.row + 1},
                                {QStringLiteral("deviation_max_m"), r.maxM},
                                {QStringLiteral("t_s"), r.tS}});
    QJsonArray findings;
    for (const PathFinding& f : report.findings)
        findings.append(QJsonObject{
            {QStringLiteral("severity"), f.severity == PathFinding::Severity::Error ? QStringLiteral("error")
                                                                                    : QStringLiteral("warning")},
            {QStringLiteral("kind"), kindName(f.kind)},
            {QStringLiteral("message"), f.message},
            {QStringLiteral("t_s"), f.tS},
            {QStringLiteral("x_m"), f.position.x()},
            {QStringLiteral("y_m"), f.position.y()}});

    return QJsonObject{{QStringLiteral("row_deviation_max_m"), report.rowDeviationMaxM},
                       {QStringLiteral("rows"), rows},
                       {QStringLiteral("min_radius_m"), report.minRadiusM},
                       {QStringLiteral("min_radius_t_s"), report.minRadiusTS},
                       {QStringLiteral("vehicle_min_radius_m"), report.vehicleMinRadiusM},
                       {QStringLiteral("r_m_m"), report.rmM},
                       {QStringLiteral("min_lane_margin_m"), report.minLaneMarginM},
                       {QStringLiteral("left_wheel"), wheelToJson(report.left)},
                       {QStringLiteral("right_wheel"), wheelToJson(report.right)},
                       {QStringLiteral("wheels"), QJsonObject{{QStringLiteral("front_left"), wheelToJson(report.frontLeft)},
                                                              {QStringLiteral("front_right"), wheelToJson(report.frontRight)},
                                                              {QStringLiteral("rear_left"), wheelToJson(report.rearLeft)},
                                                              {QStringLiteral("rear_right"), wheelToJson(report.rearRight)}}},
                       {QStringLiteral("wheel_on_bed_m"), report.wheelOnBedM},
                       {QStringLiteral("headland_ok"), report.headlandOk},
                       {QStringLiteral("headland_worst_clearance_m"), report.headlandWorstM},
                       {QStringLiteral("row_speed_max_mps"), report.rowSpeedMaxMps},
                       {QStringLiteral("turn_speed_max_mps"), report.turnSpeedMaxMps},
                       {QStringLiteral("slowest_turn_speed_ratio"), report.slowestTurnSpeedRatio},
                       {QStringLiteral("errors"), errors},
                       {QStringLiteral("warnings"), warnings},
                       {QStringLiteral("findings"), findings}};
}

QJsonObject settingsToJson(const MissionSettings& s)
{
    QJsonObject json;
    if (s.epsg)
        json.insert(QStringLiteral("crs"), QJsonObject{{QStringLiteral("epsg"), *s.epsg}});
    if (s.origin)
        json.insert(QStringLiteral("origin"), QJsonObject{{QStringLiteral("easting_m"), s.origin->easting},
                                                          {QStringLiteral("northing_m"), s.origin->northing}});
    json.insert(QStringLiteral("field"), QJsonObject{{QStringLiteral("w_f_m"), s.field.wf},
                                                     {QStringLiteral("w_p_m"), s.field.wp},
                                                     {QStringLiteral("w_w_m"), s.field.ww},
                                                     {QStringLiteral("w_b_m"), s.field.wb},
                                                     {QStringLiteral("r_m_m"), s.field.rm}});
    json.insert(QStringLiteral("vehicle"),
                QJsonObject{{QStringLiteral("track_m"), s.vehicle.track},
                            {QStringLiteral("body_length_m"), s.vehicle.bodyLength},
                            {QStringLiteral("wheelbase_m"), s.vehicle.wheelbase},
                            {QStringLiteral("tyre_width_m"), s.vehicle.tyreWidth},
                            {QStringLiteral("steer_limit_deg"), s.vehicle.steerLimitRad * kDegPerRad},
                            {QStringLiteral("can_reverse"), s.vehicle.canReverse},
                            {QStringLiteral("max_row_speed_mps"), s.vehicle.maxRowSpeedMps},
                            {QStringLiteral("max_turn_speed_mps"), s.vehicle.maxTurnSpeedMps}});
    QJsonObject timing;
    if (s.timing.segmentTimeS)
        timing.insert(QStringLiteral("segment_time_s"), *s.timing.segmentTimeS);
    else
        timing = QJsonObject{{QStringLiteral("row_speed_mps"), s.timing.rowSpeedMps},
                             {QStringLiteral("turn_speed_mps"), s.timing.turnSpeedMps}};
    json.insert(QStringLiteral("timing"), timing);
    json.insert(QStringLiteral("path_style"), toString(s.pathStyle));
    json.insert(QStringLiteral("anchor_order"), toString(s.anchorOrder));
    json.insert(QStringLiteral("row_order"), toString(s.rowOrder));
    return json;
}

Expected<MissionSettings> settingsFromJson(const QJsonObject& json, const MissionSettings& base, const QString& source)
{
    const JsonReader r(source);
    MissionSettings s = base;
    SP_TRY(r.onlyKeys(json, {}, {"crs", "origin", "field", "vehicle", "timing", "path_style", "anchor_order", "row_order"}));

    if (json.contains(QStringLiteral("crs"))) {
        auto crs = r.object(json, {}, "crs");
        if (!crs)
            return std::unexpected(crs.error());
        SP_TRY(r.onlyKeys(*crs, QStringLiteral("crs"), {"epsg", "id", "name"}));
        auto epsg = r.number(*crs, QStringLiteral("crs"), "epsg", {});
        if (!epsg)
            return std::unexpected(epsg.error());
        if (*epsg != std::floor(*epsg) || *epsg <= 0)
            return std::unexpected(
                r.error(QStringLiteral("crs.epsg"),
                        QCoreApplication::translate("sp::MissionFile", "expected a positive whole EPSG code")));
        s.epsg = static_cast<int>(*epsg);
    }
    if (json.contains(QStringLiteral("origin"))) {
        auto origin = r.object(json, {}, "origin");
        if (!origin)
            return std::unexpected(origin.error());
        SP_TRY(r.onlyKeys(*origin, QStringLiteral("origin"), {"easting_m", "northing_m"}));
        auto e = r.number(*origin, QStringLiteral("origin"), "easting_m", QStringLiteral("metres"));
        if (!e)
            return std::unexpected(e.error());
        auto n = r.number(*origin, QStringLiteral("origin"), "northing_m", QStringLiteral("metres"));
        if (!n)
            return std::unexpected(n.error());
        s.origin = Projected{*e, *n};
    }
    if (json.contains(QStringLiteral("field"))) {
        auto f = r.object(json, {}, "field");
        if (!f)
            return std::unexpected(f.error());
        const QString p = QStringLiteral("field");
        const QString m = QStringLiteral("metres");
        SP_TRY(r.onlyKeys(*f, p, {"w_f_m", "w_p_m", "w_w_m", "w_b_m", "r_m_m"}));
        SP_TRY(r.optionalNumber(*f, p, "w_f_m", m, &s.field.wf));
        SP_TRY(r.optionalNumber(*f, p, "w_p_m", m, &s.field.wp));
        SP_TRY(r.optionalNumber(*f, p, "w_w_m", m, &s.field.ww));
        SP_TRY(r.optionalNumber(*f, p, "w_b_m", m, &s.field.wb));
        SP_TRY(r.optionalNumber(*f, p, "r_m_m", m, &s.field.rm));
    }
    if (json.contains(QStringLiteral("vehicle"))) {
        auto v = r.object(json, {}, "vehicle");
        if (!v)
            return std::unexpected(v.error());
        const QString p = QStringLiteral("vehicle");
        const QString m = QStringLiteral("metres");
        SP_TRY(r.onlyKeys(*v, p, {"track_m", "body_length_m", "wheelbase_m", "tyre_width_m", "steer_limit_deg", "can_reverse",
                                   "max_row_speed_mps", "max_turn_speed_mps"}));
        if (v->contains(QStringLiteral("can_reverse"))) {
            const QJsonValue b = v->value(QStringLiteral("can_reverse"));
            if (!b.isBool())
                return std::unexpected(r.error(QStringLiteral("vehicle.can_reverse"),
                                               QCoreApplication::translate("sp::MissionFile", "expected true or false")));
            s.vehicle.canReverse = b.toBool();
        }
        SP_TRY(r.optionalNumber(*v, p, "track_m", m, &s.vehicle.track));
        SP_TRY(r.optionalNumber(*v, p, "body_length_m", m, &s.vehicle.bodyLength));
        SP_TRY(r.optionalNumber(*v, p, "wheelbase_m", m, &s.vehicle.wheelbase));
        SP_TRY(r.optionalNumber(*v, p, "tyre_width_m", m, &s.vehicle.tyreWidth));
        double steerDeg = s.vehicle.steerLimitRad * kDegPerRad;
        SP_TRY(r.optionalNumber(*v, p, "steer_limit_deg", QStringLiteral("degrees"), &steerDeg));
        s.vehicle.steerLimitRad = steerDeg / kDegPerRad;
        SP_TRY(r.optionalNumber(*v, p, "max_row_speed_mps", QStringLiteral("m/s"), &s.vehicle.maxRowSpeedMps));
        SP_TRY(r.optionalNumber(*v, p, "max_turn_speed_mps", QStringLiteral("m/s"), &s.vehicle.maxTurnSpeedMps));
    }
    if (json.contains(QStringLiteral("timing"))) {
        auto t = r.object(json, {}, "timing");
        if (!t)
            return std::unexpected(t.error());
        const QString p = QStringLiteral("timing");
        SP_TRY(r.onlyKeys(*t, p, {"segment_time_s", "row_speed_mps", "turn_speed_mps"}));
        const bool hasTime = t->contains(QStringLiteral("segment_time_s"));
        const bool hasSpeed = t->contains(QStringLiteral("row_speed_mps")) || t->contains(QStringLiteral("turn_speed_mps"));
        if (hasTime && hasSpeed)
            return std::unexpected(r.error(
                p, QCoreApplication::translate(
                       "sp::MissionFile", "give either segment_time_s or row_speed_mps and turn_speed_mps, not both")));
        if (hasTime) {
            auto T = r.number(*t, p, "segment_time_s", QStringLiteral("seconds"));
            if (!T)
                return std::unexpected(T.error());
            s.timing.segmentTimeS = *T;
        }
        if (hasSpeed) {
            s.timing.segmentTimeS.reset();
            SP_TRY(r.optionalNumber(*t, p, "row_speed_mps", QStringLiteral("m/s"), &s.timing.rowSpeedMps));
            SP_TRY(r.optionalNumber(*t, p, "turn_speed_mps", QStringLiteral("m/s"), &s.timing.turnSpeedMps));
        }
    }
    if (json.contains(QStringLiteral("path_style"))) {
        // Absent: the base's style (the paper's for files written before the key existed).
        const QJsonValue v = json.value(QStringLiteral("path_style"));
        const std::optional<PathStyle> style = v.isString() ? pathStyleFromString(v.toString()) : std::nullopt;
        if (!style)
            return std::unexpected(r.error(
                QStringLiteral("path_style"),
                QCoreApplication::translate("sp::MissionFile", "expected one of %1, got %2")
                    .arg(pathStyleNames(), v.isString() ? QStringLiteral("\"%1\"").arg(v.toString())
                                                        : QCoreApplication::translate(
                                                              "sp::MissionFile", "a value that is not a string"))));
        s.pathStyle = *style;
    }
    if (json.contains(QStringLiteral("anchor_order"))) {
        const QJsonValue v = json.value(QStringLiteral("anchor_order"));
        const std::optional<AnchorOrder> order = v.isString() ? anchorOrderFromString(v.toString()) : std::nullopt;
        if (!order)
            return std::unexpected(r.error(
                QStringLiteral("anchor_order"),
                QCoreApplication::translate("sp::MissionFile", "expected \"geometry\" or \"driving\", got %1")
                    .arg(v.isString() ? QStringLiteral("\"%1\"").arg(v.toString())
                                      : QCoreApplication::translate("sp::MissionFile", "a value that is not a string"))));
        s.anchorOrder = *order;
    }
    if (json.contains(QStringLiteral("row_order"))) {
        const QJsonValue v = json.value(QStringLiteral("row_order"));
        const std::optional<RowOrder> order = v.isString() ? rowOrderFromString(v.toString()) : std::nullopt;
        if (!order)
            return std::unexpected(r.error(
                QStringLiteral("row_order"),
                QCoreApplication::translate("sp::MissionFile", "expected one of %1, got %2")
                    .arg(rowOrderNames(), v.isString() ? QStringLiteral("\"%1\"").arg(v.toString())
                                                       : QCoreApplication::translate(
                                                             "sp::MissionFile", "a value that is not a string"))));
        s.rowOrder = *order;
    }
    return s;
}

Expected<MissionSettings> loadSettings(const QString& path, const MissionSettings& base)
{
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly))
        return fail(
            Error::Kind::Io,
            QCoreApplication::translate("sp::MissionFile", "cannot open the settings file: %1").arg(f.errorString()),
            path);
    QJsonParseError parseError{};
    const QJsonDocument doc = QJsonDocument::fromJson(f.readAll(), &parseError);
    if (parseError.error != QJsonParseError::NoError)
        return fail(Error::Kind::Parse,
                    QCoreApplication::translate("sp::MissionFile", "not valid JSON at byte %1: %2")
                        .arg(parseError.offset)
                        .arg(parseError.errorString()),
                    path);
    if (!doc.isObject())
        return fail(
            Error::Kind::Parse,
            QCoreApplication::translate(
                "sp::MissionFile", "expected a JSON object with crs, origin, field, vehicle, timing, path_style, anchor_order or row_order"),
            path);
    return settingsFromJson(doc.object(), base, path);
}

QByteArray missionToJson(const Mission& m)
{
    return missionToJson(m, m.tuning);
}

QByteArray missionToJson(const Mission& m, const Tuning& tuning)
{
    JsonLines out;
    out.add("format", QJsonValue(QString::fromLatin1(kMissionFormatName)));
    out.add("version", QJsonValue(kMissionFormatVersion));
    out.add("generator", QJsonValue(QStringLiteral("StripPilot %1").arg(QCoreApplication::applicationVersion().isEmpty()
                                                                          ? QStringLiteral("core")
                                                                          : QCoreApplication::applicationVersion())));
    const QJsonObject settings = settingsToJson(m.settings);
    out.add("crs", QJsonValue(QJsonObject{{QStringLiteral("epsg"), *m.settings.epsg},
                                          {QStringLiteral("id"), QStringLiteral("EPSG:%1").arg(*m.settings.epsg)},
                                          {QStringLiteral("name"), m.crsName}}));
    out.add("origin", settings.value(QStringLiteral("origin")));
    out.add("frame", QJsonValue(QStringLiteral(
                         "local: x = easting - origin.easting_m, y = northing - origin.northing_m, metres")));
    for (const char* key : {"field", "vehicle", "timing", "path_style", "anchor_order", "row_order"})
        out.add(key, settings.value(QLatin1String(key)));
    out.add("controller", QJsonValue(controllerSectionToJson(tuning)));
    out.add("simulation", QJsonValue(simulationSectionToJson(tuning)));

    // The anchors, as imported.
    const std::vector<Anchor>& anchors = m.anchors.anchors;
    QStringList names, fixes, sources;
    for (const Anchor& a : anchors) {
        names << a.name;
        fixes << toString(a.fix);
        sources << a.source;
    }
    std::vector<std::pair<const char*, QByteArray>> anchorColumns = {
        {"name", stringColumn(names)},
        {"lat", numberColumn(anchors, [](const Anchor& a) { return a.position.latDeg; })},
        {"lon", numberColumn(anchors, [](const Anchor& a) { return a.position.lonDeg; })},
        {"alt", numberColumn(anchors, [](const Anchor& a) { return a.position.heightM; })},
        {"fix", stringColumn(fixes)},
        {"easting", numberColumn(m.projected, [](const Projected& p) { return p.easting; })},
        {"northing", numberColumn(m.projected, [](const Projected& p) { return p.northing; })},
        {"source", stringColumn(sources)},
    };
    if (std::any_of(anchors.begin(), anchors.end(), [](const Anchor& a) { return a.rowFeature >= 0; }))
        anchorColumns.emplace_back("row_feature", intColumn(anchors, [](const Anchor& a) { return a.rowFeature; }));
    out.addColumns("anchors", std::move(anchorColumns));
    out.add("import_warnings", QJsonValue(QJsonArray::fromStringList(m.anchors.warnings)));

    // Which anchors make which row (0-based anchor indices), rows in field order.
    const auto& pairs = m.pairing.anchorIndex;
    out.addColumns("rows", {{"start", intColumn(pairs, [](const std::array<int, 2>& p) { return p[0]; })},
                            {"end", intColumn(pairs, [](const std::array<int, 2>& p) { return p[1]; })}});

    // The route through the rows and the turns between them (rows 1-based).
    const PlannedPath& path = m.path;
    out.addColumns("route", {{"order", compact(QJsonValue(toString(path.order)))},
                             {"row", intColumn(path.route, [](const RouteStep& s) { return s.row + 1; })},
                             {"forward", boolColumn(path.route, [](const RouteStep& s) { return s.forward; })}});
    QStringList turnTypes;
    for (const TurnSummary& t : path.turns)
        turnTypes << toString(t.type);
    out.addColumns("turns",
                   {{"from_row", intColumn(path.turns, [](const TurnSummary& t) { return t.fromRow + 1; })},
                    {"to_row", intColumn(path.turns, [](const TurnSummary& t) { return t.toRow + 1; })},
                    {"type", stringColumn(turnTypes)},
                    {"radius_m", numberColumn(path.turns, [](const TurnSummary& t) { return t.radiusM; })},
                    {"turns_left", boolColumn(path.turns, [](const TurnSummary& t) { return t.turnsLeft; })},
                    {"depth_m", numberColumn(path.turns, [](const TurnSummary& t) { return t.depthM; })},
                    {"boundary_clearance_m",
                     numberColumn(path.turns, [](const TurnSummary& t) { return t.boundaryClearanceM; })},
                    {"length_m", numberColumn(path.turns, [](const TurnSummary& t) { return t.lengthM; })},
                    {"duration_s", numberColumn(path.turns, [](const TurnSummary& t) { return t.durationS; })}});

    // The spline: knots with their velocities, and each segment's time; a segment's coefficients
    // follow from its two knots by eqs. (7)-(8) (docs/spline.md), so they are left out.
    const std::vector<Eigen::Vector2d> knots = knotPositions(path.spline);
    const std::vector<Eigen::Vector2d> velocities = knotVelocities(path.spline);
    QByteArray origins, roles;
    origins.reserve(static_cast<qsizetype>(path.points.size()));
    std::vector<int> named;
    QStringList knotNames;
    for (std::size_t i = 0; i < path.points.size(); ++i) {
        origins += originCode(path.points[i].origin);
        if (!path.points[i].name.isEmpty()) {
            named.push_back(static_cast<int>(i));
            knotNames << path.points[i].name;
        }
    }
    for (const SegmentRole role : path.roles)
        roles += role == SegmentRole::Row ? 'r' : 't';
    out.add("spline", QJsonValue(QStringLiteral(
                          "segment i: p(tau) = a + b tau + c tau^2 + d tau^3, tau in [0, segments.T_s[i]], a and b "
                          "knot i's position and velocity, c and d from knots i and i+1 by eqs. (7)-(8) "
                          "(docs/spline.md); local frame")));
    out.addColumns(
        "knots",
        {{"x_m", numberColumn(knots, [](const Eigen::Vector2d& p) { return quantized(p.x()); })},
         {"y_m", numberColumn(knots, [](const Eigen::Vector2d& p) { return quantized(p.y()); })},
         {"vx_mps", numberColumn(velocities, [](const Eigen::Vector2d& v) { return quantized(v.x()); })},
         {"vy_mps", numberColumn(velocities, [](const Eigen::Vector2d& v) { return quantized(v.y()); })},
         {"origin", compact(QJsonValue(QString::fromLatin1(origins)))},
         {"row", intColumn(path.points, [](const PathPoint& p) { return p.row + 1; })},
         {"named", intColumn(named, [](int i) { return i; })},
         {"name", stringColumn(knotNames)}});
    std::vector<std::pair<const char*, QByteArray>> segmentColumns = {
        {"T_s", numberColumn(path.spline.segments(), [](const SplineSegment& g) { return quantized(g.T); })},
        {"role", compact(QJsonValue(QString::fromLatin1(roles)))},
        {"row", intColumn(path.segmentRow, [](int r) { return r + 1; })}};
    if (!path.reverse.empty() && std::find(path.reverse.begin(), path.reverse.end(), true) != path.reverse.end()) {
        std::vector<int> reversed;
        for (std::size_t i = 0; i < path.reverse.size(); ++i)
            if (path.reverse[i])
                reversed.push_back(static_cast<int>(i));
        segmentColumns.emplace_back("reverse", intColumn(reversed, [](int i) { return i; }));
    }
    out.addColumns("segments", std::move(segmentColumns));
    out.add("planning_warnings", QJsonValue(QJsonArray::fromStringList(path.warnings)));
    out.add("checks", QJsonValue(reportToJson(m.report)));
    return out.finish();
}

Expected<void> saveMission(const Mission& mission, const QString& path)
{
    return saveMission(mission, mission.tuning, path);
}

Expected<void> saveMission(const Mission& mission, const Tuning& tuning, const QString& path)
{
    QSaveFile f(path);
    if (!f.open(QIODevice::WriteOnly))
        return fail(
            Error::Kind::Io,
            QCoreApplication::translate("sp::MissionFile", "cannot write the mission file: %1").arg(f.errorString()),
            path);
    const QByteArray bytes = missionToJson(mission, tuning);
    if (f.write(bytes) != bytes.size()) {
        f.cancelWriting();
        return fail(
            Error::Kind::Io,
            QCoreApplication::translate("sp::MissionFile", "writing the mission file failed: %1").arg(f.errorString()),
            path);
    }
    if (!f.commit())
        return fail(
            Error::Kind::Io,
            QCoreApplication::translate("sp::MissionFile", "saving the mission file failed: %1").arg(f.errorString()),
            path);
    return {};
}

Expected<MissionFileContents> readMissionFile(const QByteArray& bytes, const QString& source)
{
    QJsonParseError parseError{};
    const QJsonDocument doc = QJsonDocument::fromJson(bytes, &parseError);
    if (parseError.error != QJsonParseError::NoError)
        return fail(Error::Kind::Parse,
                    QCoreApplication::translate("sp::MissionFile", "not valid JSON at byte %1: %2")
                        .arg(parseError.offset)
                        .arg(parseError.errorString()),
                    source);
    if (!doc.isObject())
        return fail(
            Error::Kind::Format,
            QCoreApplication::translate("sp::MissionFile", "not a StripPilot mission file (expected a JSON object)"),
            source);
    const QJsonObject json = doc.object();
    const JsonReader r(source);

    if (json.value(QStringLiteral("format")).toString() != QLatin1String(kMissionFormatName))
        return fail(
            Error::Kind::Format,
            QCoreApplication::translate("sp::MissionFile", "not a StripPilot mission file (\"format\" is not \"%1\")")
                .arg(QLatin1String(kMissionFormatName)),
            source);
    const QJsonValue version = json.value(QStringLiteral("version"));
    if (!version.isDouble())
        return std::unexpected(
            r.error(QStringLiteral("version"),
                    QCoreApplication::translate("sp::MissionFile", "expected the format version number")));
    if (version.toInt() > kMissionFormatVersion || version.toInt() < 1)
        return fail(Error::Kind::Format,
                    QCoreApplication::translate(
                        "sp::MissionFile",
                        "mission format version %1 is not supported by this StripPilot (it reads versions 1 to %2)")
                        .arg(version.toInt())
                        .arg(kMissionFormatVersion),
                    source);

    MissionFileContents out;
    out.version = version.toInt();
    QJsonObject settingsJson;
    for (const char* key : {"crs", "origin", "field", "vehicle", "timing", "path_style", "anchor_order", "row_order"})
        if (json.contains(QLatin1String(key)))
            settingsJson.insert(QLatin1String(key), json.value(QLatin1String(key)));
    // A key left out means what it meant in version 1: the paper's spline, driving order, survey.
    auto settings = settingsFromJson(settingsJson, legacyMissionSettings(), source);
    if (!settings)
        return std::unexpected(settings.error());
    out.settings = std::move(*settings);
    auto tuning = tuningFromJson(json, source);
    if (!tuning)
        return std::unexpected(tuning.error());
    out.tuning = *tuning;

    if (out.version >= 2) {
        auto anchors = anchorsFromColumns(r, json);
        if (!anchors)
            return std::unexpected(anchors.error());
        out.anchors = std::move(*anchors);
        out.path = storedPathV2(json);
    } else {
        auto anchorArray = r.array(json, {}, "anchors");
        if (!anchorArray)
            return std::unexpected(anchorArray.error());
        for (qsizetype i = 0; i < anchorArray->size(); ++i) {
            const QString path = QStringLiteral("anchors[%1]").arg(i);
            if (!anchorArray->at(i).isObject())
                return std::unexpected(r.error(path, QCoreApplication::translate("sp::MissionFile", "expected an object")));
            auto a = anchorFromJson(r, anchorArray->at(i).toObject(), path);
            if (!a)
                return std::unexpected(a.error());
            out.anchors.anchors.push_back(std::move(*a));
        }
        out.path = storedPathV1(json);
    }
    out.anchors.sourceFile = source;
    out.anchors.warnings = json.value(QStringLiteral("import_warnings")).toVariant().toStringList();
    return out;
}

Expected<Mission> replanMission(MissionFileContents contents, const QString& source)
{
    auto mission = buildMission(std::move(contents.anchors), contents.settings);
    if (!mission)
        return std::unexpected(mission.error());
    mission->tuning = contents.tuning;

    // The stored path is the re-planned one unless the file was produced by another planner
    // version or edited; say so rather than silently replacing it.
    if (pathDifference(contents.path, mission->path) > 1e-6)
        mission->path.warnings.append(
            QCoreApplication::translate(
                "sp::MissionFile",
                "%1: the stored path differs from the one planned from its anchors and settings; "
                "the re-planned path is used.")
                .arg(source));
    if (contents.version >= 2 && contents.path.readable && contents.path.rows != mission->pairing.anchorIndex)
        mission->path.warnings.append(
            QCoreApplication::translate(
                "sp::MissionFile",
                "%1: the stored rows (which anchors make which row) differ from those paired from the anchors "
                "now; the new pairing is used.")
                .arg(source));
    return mission;
}

Expected<Mission> missionFromJson(const QByteArray& bytes, const QString& source)
{
    auto contents = readMissionFile(bytes, source);
    if (!contents)
        return std::unexpected(contents.error());
    return replanMission(std::move(*contents), source);
}

Expected<Mission> loadMission(const QString& path)
{
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly))
        return fail(
            Error::Kind::Io,
            QCoreApplication::translate("sp::MissionFile", "cannot open the mission file: %1").arg(f.errorString()),
            path);
    return missionFromJson(f.readAll(), path);
}

}  // namespace sp
