#include "mission/mission_file.h"

#include "geo/crs.h"

#include <QCoreApplication>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonParseError>
#include <QSaveFile>

#include <cmath>
#include <numbers>

namespace sp {

namespace {

constexpr double kDegPerRad = 180.0 / std::numbers::pi;

QJsonArray toArray(const Eigen::Vector4d& v) { return QJsonArray{v[0], v[1], v[2], v[3]}; }

QString toString(SegmentRole role) { return role == SegmentRole::Row ? QStringLiteral("row") : QStringLiteral("turn"); }

/// Reads JSON with the key path kept for messages: "anchors[2].lat: expected a number".
class JsonReader {
public:
    explicit JsonReader(QString source) : source_(std::move(source)) {}

    [[nodiscard]] Error error(const QString& keyPath, const QString& what) const
    {
        return Error{Error::Kind::Parse, QStringLiteral("%1: %2").arg(keyPath, what), source_, -1, {}, keyPath};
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
    }
    return QStringLiteral("unknown");
}

QJsonObject wheelToJson(const WheelTrackReport& w)
{
    return QJsonObject{{QStringLiteral("min_margin_m"), w.minMarginM},
                       {QStringLiteral("min_margin_t_s"), w.minMarginTS},
                       {QStringLiteral("on_bed_m"), w.onBedM}};
}

QJsonObject anchorToJson(const Anchor& a, const Projected& p)
{
    return QJsonObject{{QStringLiteral("name"), a.name},
                       {QStringLiteral("lat"), a.position.latDeg},
                       {QStringLiteral("lon"), a.position.lonDeg},
                       {QStringLiteral("alt"), a.position.heightM},
                       {QStringLiteral("fix"), toString(a.fix)},
                       {QStringLiteral("easting"), p.easting},
                       {QStringLiteral("northing"), p.northing},
                       {QStringLiteral("source"), a.source}};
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

}  // namespace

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
                            {QStringLiteral("can_reverse"), s.vehicle.canReverse}});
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
        SP_TRY(r.onlyKeys(*v, p, {"track_m", "body_length_m", "wheelbase_m", "tyre_width_m", "steer_limit_deg", "can_reverse"}));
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
    const LocalFrame frame = m.frame();

    QJsonObject json = settingsToJson(m.settings);
    json.insert(QStringLiteral("format"), QString::fromLatin1(kMissionFormatName));
    json.insert(QStringLiteral("version"), kMissionFormatVersion);
    json.insert(QStringLiteral("generator"),
                QStringLiteral("StripPilot %1").arg(QCoreApplication::applicationVersion().isEmpty()
                                                        ? QStringLiteral("core")
                                                        : QCoreApplication::applicationVersion()));
    json.insert(QStringLiteral("crs"), QJsonObject{{QStringLiteral("epsg"), *m.settings.epsg},
                                                   {QStringLiteral("id"), QStringLiteral("EPSG:%1").arg(*m.settings.epsg)},
                                                   {QStringLiteral("name"), m.crsName}});
    json.insert(QStringLiteral("frame"),
                QStringLiteral("local: x = easting - origin.easting_m, y = northing - origin.northing_m, metres"));

    QJsonArray anchors;
    for (std::size_t i = 0; i < m.anchors.anchors.size(); ++i)
        anchors.append(anchorToJson(m.anchors.anchors[i], m.projected[i]));
    json.insert(QStringLiteral("anchors"), anchors);
    json.insert(QStringLiteral("import_warnings"), QJsonArray::fromStringList(m.anchors.warnings));

    QJsonArray points;
    for (const PathPoint& p : m.path.points) {
        const Projected en = frame.toProjected(p.position);
        QJsonObject o{{QStringLiteral("label"), p.label},
                      {QStringLiteral("origin"), toString(p.origin)},
                      {QStringLiteral("row"), p.row + 1},
                      {QStringLiteral("x_m"), p.position.x()},
                      {QStringLiteral("y_m"), p.position.y()},
                      {QStringLiteral("easting"), en.easting},
                      {QStringLiteral("northing"), en.northing}};
        if (!p.name.isEmpty())
            o.insert(QStringLiteral("name"), p.name);
        points.append(o);
    }
    json.insert(QStringLiteral("points"), points);

    QJsonArray segments;
    const auto& segs = m.path.spline.segments();
    for (std::size_t i = 0; i < segs.size(); ++i)
        segments.append(QJsonObject{{QStringLiteral("T"), segs[i].T},
                                    {QStringLiteral("role"), toString(m.path.roles[i])},
                                    {QStringLiteral("row"), m.path.segmentRow[i] + 1},
                                    {QStringLiteral("x"), toArray(segs[i].x)},
                                    {QStringLiteral("y"), toArray(segs[i].y)}});
    json.insert(QStringLiteral("segments"), segments);
    json.insert(QStringLiteral("planning_warnings"), QJsonArray::fromStringList(m.path.warnings));
    json.insert(QStringLiteral("checks"), reportToJson(m.report));
    return QJsonDocument(json).toJson(QJsonDocument::Indented);
}

Expected<void> saveMission(const Mission& mission, const QString& path)
{
    QSaveFile f(path);
    if (!f.open(QIODevice::WriteOnly))
        return fail(
            Error::Kind::Io,
            QCoreApplication::translate("sp::MissionFile", "cannot write the mission file: %1").arg(f.errorString()),
            path);
    const QByteArray bytes = missionToJson(mission);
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

Expected<Mission> missionFromJson(const QByteArray& bytes, const QString& source)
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

    QJsonObject settingsJson;
    for (const char* key : {"crs", "origin", "field", "vehicle", "timing", "path_style", "anchor_order", "row_order"})
        if (json.contains(QLatin1String(key)))
            settingsJson.insert(QLatin1String(key), json.value(QLatin1String(key)));
    auto settings = settingsFromJson(settingsJson, legacyMissionSettings(), source);
    if (!settings)
        return std::unexpected(settings.error());

    auto anchorArray = r.array(json, {}, "anchors");
    if (!anchorArray)
        return std::unexpected(anchorArray.error());
    AnchorSet anchors;
    anchors.sourceFile = source;
    for (qsizetype i = 0; i < anchorArray->size(); ++i) {
        const QString path = QStringLiteral("anchors[%1]").arg(i);
        if (!anchorArray->at(i).isObject())
            return std::unexpected(r.error(path, QCoreApplication::translate("sp::MissionFile", "expected an object")));
        auto a = anchorFromJson(r, anchorArray->at(i).toObject(), path);
        if (!a)
            return std::unexpected(a.error());
        anchors.anchors.push_back(std::move(*a));
    }
    anchors.warnings = json.value(QStringLiteral("import_warnings")).toVariant().toStringList();

    auto mission = buildMission(std::move(anchors), *settings);
    if (!mission)
        return std::unexpected(mission.error());

    // The stored path is the re-planned one unless the file was produced by another planner
    // version or edited; say so rather than silently replacing it.
    const QJsonArray stored = json.value(QStringLiteral("segments")).toArray();
    const auto& segs = mission->path.spline.segments();
    double worst = stored.size() == static_cast<qsizetype>(segs.size()) ? 0.0 : INFINITY;
    for (qsizetype i = 0; std::isfinite(worst) && i < stored.size(); ++i) {
        const QJsonObject s = stored.at(i).toObject();
        const QJsonArray x = s.value(QStringLiteral("x")).toArray();
        const QJsonArray y = s.value(QStringLiteral("y")).toArray();
        if (x.size() != 4 || y.size() != 4) {
            worst = INFINITY;
            break;
        }
        const auto& seg = segs[static_cast<std::size_t>(i)];
        worst = std::max(worst, std::abs(s.value(QStringLiteral("T")).toDouble() - seg.T));
        for (int k = 0; k < 4; ++k)
            worst = std::max({worst, std::abs(x.at(k).toDouble() - seg.x[k]), std::abs(y.at(k).toDouble() - seg.y[k])});
    }
    if (worst > 1e-6)
        mission->path.warnings.append(
            QCoreApplication::translate(
                "sp::MissionFile",
                "%1: the stored path differs from the one planned from its anchors and settings; "
                "the re-planned path is used.")
                .arg(source));
    return mission;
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
