#include "geo/anchor_import.h"

#include "geo/crs.h"

#include <cpl_conv.h>
#include <cpl_error.h>
#include <cpl_vsi.h>
#include <gdal.h>
#include <ogr_api.h>
#include <ogr_srs_api.h>

#include <QCoreApplication>
#include <QRegularExpression>
#include <QFile>
#include <QFileInfo>
#include <QHash>

#include <array>
#include <atomic>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <map>
#include <memory>
#include <mutex>
#include <numbers>
#include <string>
#include <string_view>
#include <vector>

namespace sp {

namespace {

// ---------------------------------------------------------------------------------------------
// GDAL plumbing: registration, quiet error capture, in-memory files, handles.

void registerGdalOnce()
{
    static std::once_flag once;
    std::call_once(once, [] { GDALAllRegister(); });
}

/// Captures GDAL's messages for the calling thread (GDAL's handler stack is per thread) instead
/// of letting them reach stderr; the first failure message goes into the Error.
class GdalMessages {
public:
    GdalMessages() { CPLPushErrorHandlerEx(&GdalMessages::handle, this); }
    ~GdalMessages() { CPLPopErrorHandler(); }
    GdalMessages(const GdalMessages&) = delete;
    GdalMessages& operator=(const GdalMessages&) = delete;

    [[nodiscard]] bool hasFailure() const { return !failures_.isEmpty(); }
    [[nodiscard]] QString firstFailure() const { return failures_.isEmpty() ? QString() : failures_.front(); }

private:
    static void CPL_STDCALL handle(CPLErr level, CPLErrorNum, const char* message)
    {
        auto* self = static_cast<GdalMessages*>(CPLGetErrorHandlerUserData());
        if (self != nullptr && level >= CE_Failure && message != nullptr)
            self->failures_ << QString::fromUtf8(message).trimmed();
    }
    QStringList failures_;
};

/// A GDAL message as the user should read it: without the path of the in-memory copy GDAL was
/// given (the file is named by the error itself), and the line it names, if any.
struct GdalDetail {
    QString text;
    int line = -1;
};
GdalDetail userFacing(QString message, const QString& memPath)
{
    for (const QString& quoted : {QLatin1Char('\'') + memPath + QLatin1Char('\''), QLatin1Char('"') + memPath + QLatin1Char('"'), memPath})
        message.replace(quoted, QString());
    message.replace(QRegularExpression(QStringLiteral("\\s+:\\s*")), QStringLiteral(": "));
    message = message.simplified();
    if (message.startsWith(QLatin1String("ERROR ")))
        message.remove(0, 6);
    GdalDetail d{message, -1};
    if (const QRegularExpressionMatch m = QRegularExpression(QStringLiteral("\\bline (\\d+)")).match(message); m.hasMatch())
        d.line = m.captured(1).toInt();
    return d;
}

/// The bytes of a file, mounted under a unique /vsimem/ directory for the lifetime of this
/// object and always removed afterwards (GDAL drivers may look for side-car files next to it,
/// hence a directory of its own).
class MemFile {
public:
    MemFile(QByteArray data, const QString& fileName) : data_(std::move(data))
    {
        static std::atomic<unsigned long long> counter{0};
        dir_ = "/vsimem/strippilot-anchors-" + std::to_string(++counter);
        path_ = dir_ + "/" + fileName.toStdString();
        VSILFILE* f = VSIFileFromMemBuffer(path_.c_str(), reinterpret_cast<GByte*>(data_.data()),
                                           static_cast<vsi_l_offset>(data_.size()), FALSE);
        if (f != nullptr)
            VSIFCloseL(f);  // the in-memory file lives on until unlinked
        ok_ = f != nullptr;
    }
    ~MemFile() { VSIRmdirRecursive(dir_.c_str()); }
    MemFile(const MemFile&) = delete;
    MemFile& operator=(const MemFile&) = delete;

    [[nodiscard]] bool ok() const { return ok_; }
    [[nodiscard]] const char* path() const { return path_.c_str(); }

private:
    QByteArray data_;  // must outlive the /vsimem/ file, which does not own it
    std::string dir_;
    std::string path_;
    bool ok_ = false;
};

/// Sets a GDAL configuration option for the calling thread and restores it on destruction; a null
/// key does nothing.
class ThreadConfigOption {
public:
    ThreadConfigOption(const char* key, const char* value) : key_(key)
    {
        if (key_ == nullptr)
            return;
        if (const char* old = CPLGetThreadLocalConfigOption(key_, nullptr))
            old_ = old;
        CPLSetThreadLocalConfigOption(key_, value);
    }
    ~ThreadConfigOption()
    {
        if (key_ != nullptr)
            CPLSetThreadLocalConfigOption(key_, old_ ? old_->c_str() : nullptr);
    }
    ThreadConfigOption(const ThreadConfigOption&) = delete;
    ThreadConfigOption& operator=(const ThreadConfigOption&) = delete;

private:
    const char* key_;
    std::optional<std::string> old_;
};

struct DatasetDeleter {
    void operator()(void* ds) const noexcept { GDALClose(ds); }
};
struct FeatureDeleter {
    void operator()(OGRFeatureH f) const noexcept { OGR_F_Destroy(f); }
};
using DatasetPtr = std::unique_ptr<void, DatasetDeleter>;
using FeaturePtr = std::unique_ptr<std::remove_pointer_t<OGRFeatureH>, FeatureDeleter>;

// ---------------------------------------------------------------------------------------------
// Formats and fields.

enum class Format { Csv, GeoJson, Gpx, Kml };

QString formatName(Format f)
{
    switch (f) {
    case Format::Csv:
        return QStringLiteral("CSV");
    case Format::GeoJson:
        return QStringLiteral("GeoJSON");
    case Format::Gpx:
        return QStringLiteral("GPX");
    case Format::Kml:
        return QStringLiteral("KML");
    }
    return {};
}

QString canonicalExtension(Format f)
{
    switch (f) {
    case Format::Csv:
        return QStringLiteral("csv");
    case Format::GeoJson:
        return QStringLiteral("geojson");
    case Format::Gpx:
        return QStringLiteral("gpx");
    case Format::Kml:
        return QStringLiteral("kml");
    }
    return {};
}

std::optional<Format> formatFromExtension(const QString& suffix)
{
    const QString s = suffix.toLower();
    if (s == u"csv")
        return Format::Csv;
    if (s == u"geojson" || s == u"json")
        return Format::GeoJson;
    if (s == u"gpx")
        return Format::Gpx;
    if (s == u"kml")
        return Format::Kml;
    return std::nullopt;
}

/// For names without a known extension: JSON starts with '{', GPX and KML are XML with a
/// telling root element. CSV has no signature, so it needs its extension.
std::optional<Format> formatFromContent(const QByteArray& data)
{
    const QByteArray head = data.left(4096).trimmed();
    const QByteArray start = head.startsWith("\xEF\xBB\xBF") ? head.mid(3).trimmed() : head;
    if (start.startsWith('{'))
        return Format::GeoJson;
    if (start.startsWith('<')) {
        if (start.contains("<gpx"))
            return Format::Gpx;
        if (start.contains("<kml"))
            return Format::Kml;
    }
    return std::nullopt;
}

/// What a column or property means. The accepted names, in order of preference.
enum class Role { Latitude, Longitude, Altitude, Name, Fix, Easting, Northing };

struct RoleSpec {
    Role role;
    const char* label;  // as used in messages
    std::vector<const char*> names;
};

const std::vector<RoleSpec>& roleSpecs()
{
    static const std::vector<RoleSpec> specs = {
        {Role::Latitude, "latitude", {"lat", "latitude"}},
        {Role::Longitude, "longitude", {"lon", "lng", "long", "longitude"}},
        {Role::Altitude, "altitude", {"alt", "alt_m", "height", "h", "ele", "elevation"}},
        {Role::Name, "name", {"name", "id"}},
        {Role::Fix, "fix quality", {"fix", "quality"}},
        {Role::Easting, "easting", {"easting", "e", "x"}},
        {Role::Northing, "northing", {"northing", "n", "y"}},
    };
    return specs;
}

const RoleSpec& specOf(Role role)
{
    for (const RoleSpec& s : roleSpecs())
        if (s.role == role)
            return s;
    return roleSpecs().front();
}

/// "lon, lng, long or longitude".
QString acceptedNames(Role role)
{
    const auto& names = specOf(role).names;
    QString text;
    for (std::size_t i = 0; i < names.size(); ++i) {
        if (i > 0)
            text += i + 1 == names.size() ? QStringLiteral(" or ") : QStringLiteral(", ");
        text += QString::fromLatin1(names[i]);
    }
    return text;
}

struct FieldRef {
    int index = -1;
    QString column;  // as spelled in the file
    int rank = 0;    // position of the matched name in the role's list
    [[nodiscard]] bool found() const { return index >= 0; }
};

struct FieldMap {
    FieldRef lat, lon, alt, name, fix, east, north;

    FieldRef& of(Role r)
    {
        switch (r) {
        case Role::Latitude:
            return lat;
        case Role::Longitude:
            return lon;
        case Role::Altitude:
            return alt;
        case Role::Name:
            return name;
        case Role::Fix:
            return fix;
        case Role::Easting:
            return east;
        case Role::Northing:
            return north;
        }
        return lat;
    }
};

// ---------------------------------------------------------------------------------------------
// The import.

/// One anchor as read, before the checks that need the whole file.
struct Candidate {
    Anchor anchor;
    bool named = false;
    bool hasFix = false;       // the file stated a fix quality for this anchor
    bool gpxFixNone = false;   // GPX <fix>none</fix>: the receiver had no fix at all
    int line = -1;             // CSV line of the record
    int lineEnd = -1;          // of a row drawn as a line: 0 its first vertex, 1 its last; -1 a point
    QString feature;           // other formats: "waypoint 2 (p3)"
    Projected planar;          // CSV easting/northing, before conversion
};

struct ImportContext {
    QString errorFile;  // as given: the path or display name
    QString shortName;  // file name without directory, for Anchor::source and warnings
    Format format = Format::Csv;
};

std::unexpected<Error> failAt(Error::Kind kind, const ImportContext& ctx, const QString& message, int line = -1,
                              const QString& feature = {}, const QString& field = {})
{
    return fail(kind, message, ctx.errorFile, line, feature, field);
}

QString number(double v)
{
    return QString::number(v, 'g', 12);
}

/// Maps the layer's fields to roles by name, case-insensitively.
Expected<FieldMap> mapFields(OGRFeatureDefnH defn, const ImportContext& ctx, int headerLine)
{
    FieldMap map;
    const int count = OGR_FD_GetFieldCount(defn);
    for (int i = 0; i < count; ++i) {
        const QString column = QString::fromUtf8(OGR_Fld_GetNameRef(OGR_FD_GetFieldDefn(defn, i)));
        const QString key = column.trimmed().toLower();
        for (const RoleSpec& spec : roleSpecs()) {
            for (std::size_t rank = 0; rank < spec.names.size(); ++rank) {
                if (key != QLatin1String(spec.names[rank]))
                    continue;
                FieldRef& ref = map.of(spec.role);
                const FieldRef candidate{i, column, static_cast<int>(rank)};
                if (!ref.found()) {
                    ref = candidate;
                } else if (spec.role == Role::Name) {
                    if (candidate.rank < ref.rank)  // "name" beats "id"
                        ref = candidate;
                } else {
                    return failAt(Error::Kind::Format, ctx,
                                  QCoreApplication::translate(
                                      "sp::AnchorImport", "columns \"%1\" and \"%2\" both give the %3; keep only one")
                                      .arg(ref.column, column, QLatin1String(spec.label)),
                                  headerLine, {}, column);
                }
            }
        }
    }
    return map;
}

/// The field's text as GDAL holds it (UTF-8), or nullptr when unset or null.
const char* rawField(OGRFeatureH f, const FieldRef& ref)
{
    if (!ref.found() || OGR_F_IsFieldSetAndNotNull(f, ref.index) == 0)
        return nullptr;
    return OGR_F_GetFieldAsString(f, ref.index);
}

QString fieldText(OGRFeatureH f, const FieldRef& ref)
{
    const char* raw = rawField(f, ref);
    return raw == nullptr ? QString() : QString::fromUtf8(raw);
}

bool isAsciiSpace(char c)
{
    return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\v' || c == '\f';
}

/// True if `raw` is empty or white space only (QString::trimmed's notion, also for non-ASCII).
bool isBlank(const char* raw)
{
    for (const char* p = raw; *p != '\0'; ++p) {
        if (static_cast<unsigned char>(*p) >= 0x80)
            return QString::fromUtf8(raw).trimmed().isEmpty();
        if (!isAsciiSpace(*p))
            return false;
    }
    return true;
}

/// A finite decimal number in the C locale with optional white space around it, read without a
/// QString (the per-point cost of a large CSV); nullopt for anything else, which parseNumber then
/// reads the slow way to say exactly what is wrong.
std::optional<double> fastDecimal(const char* raw)
{
    std::string_view t(raw);
    while (!t.empty() && isAsciiSpace(t.front()))
        t.remove_prefix(1);
    while (!t.empty() && isAsciiSpace(t.back()))
        t.remove_suffix(1);
    if (t.size() > 1 && t.front() == '+' && t[1] != '-' && t[1] != '+')
        t.remove_prefix(1);
    double v = 0.0;
    const auto [end, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
    if (t.empty() || ec != std::errc{} || end != t.data() + t.size() || !std::isfinite(v))
        return std::nullopt;
    return v;
}

/// Parses a decimal number the way the file wrote it (C locale, no thousands separators).
/// `what` is untranslated (QT_TRANSLATE_NOOP), translated only for a message.
Expected<double> parseNumber(const char* raw, const char* what, const QString& column, const QString& expected,
                             const ImportContext& ctx, int line, const QString& feature)
{
    if (raw != nullptr)
        if (const auto v = fastDecimal(raw))
            return *v;
    const QString whatText = QCoreApplication::translate("sp::AnchorImport", what);
    const QString t = raw == nullptr ? QString() : QString::fromUtf8(raw).trimmed();
    if (t.isEmpty())
        return failAt(Error::Kind::Parse, ctx,
                      QCoreApplication::translate("sp::AnchorImport", "%1 in column \"%2\" is empty; expected %3")
                          .arg(whatText, column, expected),
                      line, feature, column);
    bool ok = false;
    const double v = t.toDouble(&ok);
    if (!ok || !std::isfinite(v))
        return failAt(
            Error::Kind::Parse, ctx,
            QCoreApplication::translate("sp::AnchorImport", "%1 \"%2\" in column \"%3\" is not a number; expected %4")
                .arg(whatText, t, column, expected),
            line, feature, column);
    return v;
}

/// Fix-quality cells of one file are nearly always the same few words: each distinct text is
/// parsed once.
class FixCache {
public:
    template <typename Parse>
    std::optional<FixQuality> get(const char* raw, Parse parse)
    {
        if (raw != lastRaw_) {
            lastRaw_ = raw;
            last_ = parse(QString::fromUtf8(raw));
        }
        return last_;
    }

private:
    std::string lastRaw_ = std::string(1, '\0');  // never equal to a cell's text
    std::optional<FixQuality> last_;
};

Expected<void> checkRange(const Geodetic& g, const ImportContext& ctx, int line, const QString& feature,
                          const QString& latField, const QString& lonField, const QString& latSuffix = {},
                          const QString& lonSuffix = {})
{
    if (g.latDeg < -90.0 || g.latDeg > 90.0)
        return failAt(Error::Kind::Parse, ctx,
                      QCoreApplication::translate("sp::AnchorImport", "latitude %1%2 is outside [-90, 90] degrees")
                          .arg(number(g.latDeg), latSuffix),
                      line, feature, latField);
    if (g.lonDeg < -180.0 || g.lonDeg > 180.0)
        return failAt(Error::Kind::Parse, ctx,
                      QCoreApplication::translate("sp::AnchorImport", "longitude %1%2 is outside [-180, 180] degrees")
                          .arg(number(g.lonDeg), lonSuffix),
                      line, feature, lonField);
    return {};
}

/// Horizontal distance in metres between two nearby positions, on the WGS-84 ellipsoid's local
/// radii of curvature (exact enough at the 1 mm scale it is used for).
double nearbyDistanceM(const Geodetic& a, const Geodetic& b)
{
    constexpr double kA = 6378137.0;
    constexpr double kE2 = 6.69437999014e-3;
    const double phi = 0.5 * (a.latDeg + b.latDeg) * std::numbers::pi / 180.0;
    const double s2 = std::sin(phi) * std::sin(phi);
    const double w = std::sqrt(1.0 - kE2 * s2);
    const double meridian = kA * (1.0 - kE2) / (w * w * w);
    const double primeVertical = kA / w;
    double dLon = b.lonDeg - a.lonDeg;
    if (dLon > 180.0)
        dLon -= 360.0;
    if (dLon < -180.0)
        dLon += 360.0;
    const double dn = (b.latDeg - a.latDeg) * std::numbers::pi / 180.0 * meridian;
    const double de = dLon * std::numbers::pi / 180.0 * primeVertical * std::cos(phi);
    return std::hypot(dn, de);
}

/// Start line (1-based) of every CSV record, header first, following the GDAL CSV reader:
/// empty lines are skipped, and a quoted field may span lines (any odd count of '"' on a line
/// leaves the record open).
std::vector<int> csvRecordLines(const QByteArray& data)
{
    std::vector<int> starts;
    bool inQuotes = false;
    int lineNo = 0;
    qsizetype pos = 0;
    while (pos < data.size()) {
        ++lineNo;
        qsizetype end = data.indexOf('\n', pos);
        if (end < 0)
            end = data.size();
        QByteArrayView line(data.constData() + pos, end - pos);
        if (line.endsWith('\r'))
            line.chop(1);
        if (!inQuotes && !line.isEmpty())
            starts.push_back(lineNo);
        if (line.count('"') % 2 == 1)
            inQuotes = !inQuotes;
        pos = end + 1;
    }
    return starts;
}

Expected<std::vector<Candidate>> readCsv(GDALDatasetH ds, const QByteArray& data, const ImportContext& ctx,
                                         const AnchorImportOptions& options, std::optional<int>& sourceEpsg)
{
    OGRLayerH layer = GDALDatasetGetLayer(ds, 0);
    if (layer == nullptr)
        return failAt(Error::Kind::Format, ctx,
                      QCoreApplication::translate("sp::AnchorImport", "could not be read as CSV; it has no table"));
    auto mapped = mapFields(OGR_L_GetLayerDefn(layer), ctx, 1);
    if (!mapped)
        return std::unexpected(mapped.error());
    const FieldMap& map = *mapped;

    const bool geodetic = map.lat.found() || map.lon.found() || !(map.east.found() || map.north.found());
    if (geodetic) {
        if (!map.lat.found())
            return failAt(
                Error::Kind::Format, ctx,
                QCoreApplication::translate("sp::AnchorImport",
                                            "has no latitude column; expected a column named %1 (any case)%2")
                    .arg(acceptedNames(Role::Latitude),
                         map.lon.found() ? QString()
                                         : QCoreApplication::translate("sp::AnchorImport",
                                                                       ", or easting (%1) and northing (%2) columns "
                                                                       "with --crs EPSG:N")
                                               .arg(acceptedNames(Role::Easting), acceptedNames(Role::Northing))),
                1, {}, QStringLiteral("latitude"));
        if (!map.lon.found())
            return failAt(Error::Kind::Format, ctx,
                          QCoreApplication::translate("sp::AnchorImport",
                                                      "has no longitude column; expected a column named %1 (any case)")
                              .arg(acceptedNames(Role::Longitude)),
                          1, {}, QStringLiteral("longitude"));
    } else {
        if (!map.east.found())
            return failAt(
                Error::Kind::Format, ctx,
                QCoreApplication::translate("sp::AnchorImport",
                                            "has a northing column \"%1\" but no easting column; expected a column "
                                            "named %2 (any case)")
                    .arg(map.north.column, acceptedNames(Role::Easting)),
                1, {}, QStringLiteral("easting"));
        if (!map.north.found())
            return failAt(
                Error::Kind::Format, ctx,
                QCoreApplication::translate("sp::AnchorImport",
                                            "has an easting column \"%1\" but no northing column; expected a column "
                                            "named %2 (any case)")
                    .arg(map.east.column, acceptedNames(Role::Northing)),
                1, {}, QStringLiteral("northing"));
        if (!options.csvEpsg)
            return failAt(
                Error::Kind::Invalid, ctx,
                QCoreApplication::translate("sp::AnchorImport",
                                            "holds easting and northing (columns \"%1\", \"%2\") but no CRS was given; "
                                            "pass --crs EPSG:N with the EPSG code of the projected CRS they are in "
                                            "(e.g. --crs EPSG:3826)")
                    .arg(map.east.column, map.north.column),
                1, {}, map.east.column);
    }

    std::optional<CrsTransformer> crs;
    if (!geodetic) {
        auto t = CrsTransformer::forEpsg(*options.csvEpsg);
        if (!t)
            return failAt(Error::Kind::Crs, ctx, t.error().message, 1, {}, map.east.column);
        crs = *t;
        sourceEpsg = *options.csvEpsg;
    }
    const QString crsCode = crs ? crs->authorityCode() : QString();

    const std::vector<int> lines = csvRecordLines(data);
    const auto featureCount = OGR_L_GetFeatureCount(layer, TRUE);
    // Line numbers come from our own record scan; if it ever disagrees with GDAL's count, name
    // records by number rather than quote a wrong line.
    const bool linesKnown = featureCount >= 0 && static_cast<std::size_t>(featureCount) + 1 == lines.size();

    std::vector<Candidate> out;
    if (linesKnown)
        out.reserve(lines.size() - 1);
    OGR_L_ResetReading(layer);
    long long record = 0;
    const QString latExpect = QCoreApplication::translate("sp::AnchorImport", "decimal degrees between -90 and 90");
    const QString lonExpect = QCoreApplication::translate("sp::AnchorImport", "decimal degrees between -180 and 180");
    const QString altExpect = QCoreApplication::translate("sp::AnchorImport", "a height in metres");
    const QString planeExpect = QCoreApplication::translate("sp::AnchorImport", "metres in %1").arg(crsCode);
    const QString latSuffix = QCoreApplication::translate("sp::AnchorImport", " in column \"%1\"").arg(map.lat.column);
    const QString lonSuffix = QCoreApplication::translate("sp::AnchorImport", " in column \"%1\"").arg(map.lon.column);
    FixCache fixes;
    while (FeaturePtr f{OGR_L_GetNextFeature(layer)}) {
        ++record;
        const int line = linesKnown ? lines[static_cast<std::size_t>(record)] : -1;
        const int fieldCount = OGR_F_GetFieldCount(f.get());
        bool blank = true;
        for (int i = 0; i < fieldCount && blank; ++i)
            blank = OGR_F_IsFieldSetAndNotNull(f.get(), i) == 0 || isBlank(OGR_F_GetFieldAsString(f.get(), i));
        if (blank)
            continue;  // a row of empty cells, as spreadsheets leave behind

        Candidate c;
        c.line = line;
        c.anchor.name = fieldText(f.get(), map.name).trimmed();
        c.named = !c.anchor.name.isEmpty();
        const QString feature =
            linesKnown ? c.anchor.name : QCoreApplication::translate("sp::AnchorImport", "record %1").arg(record);
        c.anchor.source =
            linesKnown ? ctx.shortName + u':' + QString::number(line)
                       : QCoreApplication::translate("sp::AnchorImport", "%1: record %2").arg(ctx.shortName).arg(record);

        if (geodetic) {
            auto lat = parseNumber(rawField(f.get(), map.lat), QT_TRANSLATE_NOOP("sp::AnchorImport", "latitude"),
                                   map.lat.column, latExpect, ctx, line, feature);
            if (!lat)
                return std::unexpected(lat.error());
            auto lon = parseNumber(rawField(f.get(), map.lon), QT_TRANSLATE_NOOP("sp::AnchorImport", "longitude"),
                                   map.lon.column, lonExpect, ctx, line, feature);
            if (!lon)
                return std::unexpected(lon.error());
            c.anchor.position.latDeg = *lat;
            c.anchor.position.lonDeg = *lon;
            if (auto r = checkRange(c.anchor.position, ctx, line, feature, map.lat.column, map.lon.column, latSuffix,
                                    lonSuffix);
                !r)
                return std::unexpected(r.error());
        } else {
            auto e = parseNumber(rawField(f.get(), map.east), QT_TRANSLATE_NOOP("sp::AnchorImport", "easting"),
                                 map.east.column, planeExpect, ctx, line, feature);
            if (!e)
                return std::unexpected(e.error());
            auto n = parseNumber(rawField(f.get(), map.north), QT_TRANSLATE_NOOP("sp::AnchorImport", "northing"),
                                 map.north.column, planeExpect, ctx, line, feature);
            if (!n)
                return std::unexpected(n.error());
            c.planar = {*e, *n};
        }
        if (map.alt.found()) {
            auto h = parseNumber(rawField(f.get(), map.alt), QT_TRANSLATE_NOOP("sp::AnchorImport", "altitude"),
                                 map.alt.column, altExpect, ctx, line, feature);
            if (!h)
                return std::unexpected(h.error());
            c.anchor.position.heightM = *h;
        }
        if (const char* fixRaw = rawField(f.get(), map.fix); fixRaw != nullptr && !isBlank(fixRaw)) {
            const auto q = fixes.get(fixRaw, [](const QString& t) { return parseFixQuality(t); });
            if (!q)
                return failAt(Error::Kind::Parse, ctx,
                              QCoreApplication::translate(
                                  "sp::AnchorImport",
                                  "fix quality \"%1\" in column \"%2\" is not recognised; expected rtk-fixed, "
                                  "rtk-float, dgps or single (or the NMEA GGA numbers 4, 5, 2, 1)")
                                  .arg(QString::fromUtf8(fixRaw).trimmed(), map.fix.column),
                              line, feature, map.fix.column);
            c.anchor.fix = *q;
            c.hasFix = true;
        }
        out.push_back(std::move(c));
    }

    if (crs) {
        // One batch through PROJ, then the range check of each converted point.
        std::vector<Projected> planar;
        std::vector<double> heights;
        planar.reserve(out.size());
        heights.reserve(out.size());
        for (const Candidate& c : out) {
            planar.push_back(c.planar);
            heights.push_back(c.anchor.position.heightM);
        }
        std::vector<Geodetic> geodeticOut(out.size());
        if (auto ok = crs->inverse(planar, geodeticOut, heights); !ok) {
            // Name the first point that does not convert.
            for (const Candidate& c : out)
                if (auto g = crs->inverse(c.planar, c.anchor.position.heightM); !g)
                    return failAt(Error::Kind::Crs, ctx, g.error().message, c.line,
                                  c.named ? c.anchor.name : QString(), map.east.column);
            return failAt(Error::Kind::Crs, ctx, ok.error().message, -1, {}, map.east.column);
        }
        const QString converted = QCoreApplication::translate("sp::AnchorImport", " (converted from %1)").arg(crsCode);
        for (std::size_t k = 0; k < out.size(); ++k) {
            Candidate& c = out[k];
            c.anchor.position = geodeticOut[k];
            if (auto r = checkRange(geodeticOut[k], ctx, c.line, c.named ? c.anchor.name : QString(), map.north.column,
                                    map.east.column, converted, converted);
                !r)
                return std::unexpected(r.error());
        }
    }
    return out;
}

QString geometryName(OGRGeometryH g)
{
    switch (wkbFlatten(OGR_G_GetGeometryType(g))) {
    case wkbPoint:
        return QStringLiteral("Point");
    case wkbLineString:
        return QStringLiteral("LineString");
    case wkbPolygon:
        return QStringLiteral("Polygon");
    case wkbMultiPoint:
        return QStringLiteral("MultiPoint");
    case wkbMultiLineString:
        return QStringLiteral("MultiLineString");
    case wkbMultiPolygon:
        return QStringLiteral("MultiPolygon");
    case wkbGeometryCollection:
        return QStringLiteral("GeometryCollection");
    default:
        return QString::fromUtf8(OGR_G_GetGeometryName(g));
    }
}

/// GPX 1.1 <fix> is one of none, 2d, 3d, dgps, pps; it cannot say RTK.
std::optional<FixQuality> gpxFix(const QString& text, bool& none)
{
    const QString t = text.trimmed().toLower();
    none = t == u"none";
    if (none)
        return FixQuality::Unknown;
    if (t == u"2d" || t == u"3d")
        return FixQuality::Single;
    if (t == u"dgps" || t == u"pps")  // PPS: military precise positioning, no better than DGPS here
        return FixQuality::Dgps;
    return parseFixQuality(t);
}

/// Where a feature's height comes from: the geometry's Z, else the altitude property.
Expected<double> featureHeight(OGRFeatureH f, OGRLayerH layer, OGRGeometryH g, int vertex, const FieldMap& map,
                               const ImportContext& ctx, const QString& feature)
{
    double h = 0.0;
    if (OGR_G_Is3D(g) != 0) {
        h = OGR_G_GetZ(g, vertex);
    } else if (map.alt.found() && OGR_F_IsFieldSetAndNotNull(f, map.alt.index) != 0) {
        const OGRFieldType type = OGR_Fld_GetType(OGR_FD_GetFieldDefn(OGR_L_GetLayerDefn(layer), map.alt.index));
        if (type == OFTReal || type == OFTInteger || type == OFTInteger64) {
            h = OGR_F_GetFieldAsDouble(f, map.alt.index);
        } else {
            auto parsed = parseNumber(rawField(f, map.alt), QT_TRANSLATE_NOOP("sp::AnchorImport", "altitude"),
                                      map.alt.column,
                                      QCoreApplication::translate("sp::AnchorImport", "a height in metres"), ctx, -1,
                                      feature);
            if (!parsed)
                return std::unexpected(parsed.error());
            h = *parsed;
        }
    }
    if (!std::isfinite(h))
        return failAt(Error::Kind::Parse, ctx,
                      QCoreApplication::translate("sp::AnchorImport", "has an altitude that is not a number"), -1,
                      feature, map.alt.found() ? map.alt.column : QStringLiteral("geometry"));
    return h;
}

/// Vertex `i` of a geometry as a WGS-84 position (OGR keeps these formats' coordinates in file
/// order: x is longitude, y latitude), checked.
Expected<Geodetic> vertexPosition(OGRGeometryH g, int i, const ImportContext& ctx, const QString& feature)
{
    const Geodetic p{OGR_G_GetY(g, i), OGR_G_GetX(g, i), 0.0};
    if (!std::isfinite(p.latDeg) || !std::isfinite(p.lonDeg))
        return failAt(Error::Kind::Parse, ctx,
                      QCoreApplication::translate("sp::AnchorImport", "has coordinates that are not numbers"), -1,
                      feature, QStringLiteral("geometry"));
    if (auto r = checkRange(p, ctx, -1, feature, QStringLiteral("latitude"), QStringLiteral("longitude")); !r)
        return std::unexpected(r.error());
    return p;
}

/// GeoJSON features, KML placemarks, GPX waypoints and routes: a Point is one anchor; a
/// LineString (a row drawn as a line) is two, its first and last vertex, sharing a rowFeature.
Expected<std::vector<Candidate>> readFeatures(GDALDatasetH ds, const ImportContext& ctx)
{
    struct Source {
        OGRLayerH layer;
        QString noun;
    };
    std::vector<Source> sources;
    if (ctx.format == Format::Gpx) {
        // GPX anchors are waypoints, and rows drawn as routes; a track is a recorded walk, not a
        // surveyed mark (and the points of routes and tracks are no anchors either).
        if (OGRLayerH l = GDALDatasetGetLayerByName(ds, "waypoints"))
            sources.push_back({l, QCoreApplication::translate("sp::AnchorImport", "waypoint")});
        if (OGRLayerH l = GDALDatasetGetLayerByName(ds, "routes"))
            sources.push_back({l, QCoreApplication::translate("sp::AnchorImport", "route")});
    } else {
        const QString noun = ctx.format == Format::Kml ? QCoreApplication::translate("sp::AnchorImport", "placemark")
                                                       : QCoreApplication::translate("sp::AnchorImport", "feature");
        for (int i = 0; i < GDALDatasetGetLayerCount(ds); ++i)
            sources.push_back({GDALDatasetGetLayer(ds, i), noun});
    }

    std::vector<Candidate> out;
    std::map<QString, int> ordinals;  // per noun: GPX numbers waypoints and routes apart
    int lineFeatures = 0;
    for (const auto& [layer, noun] : sources) {
        if (OGRSpatialReferenceH srs = OGR_L_GetSpatialRef(layer); srs != nullptr && OSRIsProjected(srs) != 0)
            return failAt(Error::Kind::Format, ctx,
                          QCoreApplication::translate("sp::AnchorImport",
                                                      "layer \"%1\" holds projected coordinates (%2); expected WGS-84 "
                                                      "longitude and latitude in degrees")
                              .arg(QString::fromUtf8(OGR_L_GetName(layer)), QString::fromUtf8(OSRGetName(srs))));
        auto mapped = mapFields(OGR_L_GetLayerDefn(layer), ctx, -1);
        if (!mapped)
            return std::unexpected(mapped.error());
        const FieldMap& map = *mapped;
        int& ordinal = ordinals[noun];
        OGR_L_ResetReading(layer);
        while (FeaturePtr f{OGR_L_GetNextFeature(layer)}) {
            ++ordinal;
            Candidate c;
            c.anchor.name = fieldText(f.get(), map.name).trimmed();
            c.named = !c.anchor.name.isEmpty();
            c.feature = c.named ? noun + u' ' + QString::number(ordinal) + QStringLiteral(" (") + c.anchor.name + u')'
                                : noun + u' ' + QString::number(ordinal);
            c.anchor.source = ctx.shortName + QStringLiteral(": ") + c.feature;

            const QString fixText = fieldText(f.get(), map.fix).trimmed();
            if (!fixText.isEmpty()) {
                std::optional<FixQuality> q;
                if (ctx.format == Format::Gpx)
                    q = gpxFix(fixText, c.gpxFixNone);
                else
                    q = parseFixQuality(fixText);
                if (!q)
                    return failAt(
                        Error::Kind::Parse, ctx,
                        QCoreApplication::translate("sp::AnchorImport",
                                                    "fix quality \"%1\" in %2 is not recognised; expected %3")
                            .arg(fixText,
                                 ctx.format == Format::Gpx
                                     ? QStringLiteral("<%1>").arg(map.fix.column)
                                     : QCoreApplication::translate("sp::AnchorImport", "property \"%1\"")
                                           .arg(map.fix.column),
                                 ctx.format == Format::Gpx
                                     ? QCoreApplication::translate("sp::AnchorImport", "none, 2d, 3d, dgps or pps")
                                     : QCoreApplication::translate("sp::AnchorImport",
                                                                   "rtk-fixed, rtk-float, dgps or single")),
                        -1, c.feature, map.fix.column);
                c.anchor.fix = *q;
                c.hasFix = true;
            }

            OGRGeometryH g = OGR_F_GetGeometryRef(f.get());
            if (g == nullptr)
                return failAt(Error::Kind::Invalid, ctx,
                              QCoreApplication::translate("sp::AnchorImport",
                                                          "has no geometry; expected a Point, or a LineString for a "
                                                          "row drawn as a line"),
                              -1, c.feature, QStringLiteral("geometry"));
            const OGRwkbGeometryType type = wkbFlatten(OGR_G_GetGeometryType(g));
            if (type == wkbMultiLineString)
                return failAt(
                    Error::Kind::Invalid, ctx,
                    QCoreApplication::translate("sp::AnchorImport",
                                                "is a MultiLineString; a row drawn as a line must be one LineString "
                                                "from one end of the row to the other"),
                    -1, c.feature, QStringLiteral("geometry"));
            if (type != wkbPoint && type != wkbLineString)
                return failAt(
                    Error::Kind::Invalid, ctx,
                    QCoreApplication::translate("sp::AnchorImport",
                                                "is a %1, not a Point or a LineString; each anchor must be a single "
                                                "surveyed point, and a row drawn as a line one LineString between "
                                                "its two ends")
                        .arg(geometryName(g)),
                    -1, c.feature, QStringLiteral("geometry"));
            if (OGR_G_IsEmpty(g) != 0)
                return failAt(Error::Kind::Invalid, ctx,
                              QCoreApplication::translate("sp::AnchorImport", "has an empty %1; expected coordinates")
                                  .arg(geometryName(g)),
                              -1, c.feature, QStringLiteral("geometry"));

            if (type == wkbPoint) {
                auto p = vertexPosition(g, 0, ctx, c.feature);
                if (!p)
                    return std::unexpected(p.error());
                auto h = featureHeight(f.get(), layer, g, 0, map, ctx, c.feature);
                if (!h)
                    return std::unexpected(h.error());
                c.anchor.position = {p->latDeg, p->lonDeg, *h};
                out.push_back(std::move(c));
                continue;
            }

            // A row drawn as a line: its first and last vertex, which must be distinct.
            const int n = OGR_G_GetPointCount(g);
            std::array<Geodetic, 2> ends{};
            for (int e = 0; e < 2; ++e) {
                const int vertex = e == 0 ? 0 : n - 1;
                auto p = vertexPosition(g, vertex, ctx, c.feature);
                if (!p)
                    return std::unexpected(p.error());
                auto h = featureHeight(f.get(), layer, g, vertex, map, ctx, c.feature);
                if (!h)
                    return std::unexpected(h.error());
                ends[static_cast<std::size_t>(e)] = {p->latDeg, p->lonDeg, *h};
            }
            if (nearbyDistanceM(ends[0], ends[1]) <= 1e-3) {
                bool distinct = false;
                for (int i = 1; i < n && !distinct; ++i)
                    distinct = nearbyDistanceM(ends[0], Geodetic{OGR_G_GetY(g, i), OGR_G_GetX(g, i), 0.0}) > 1e-3;
                return failAt(
                    Error::Kind::Invalid, ctx,
                    distinct ? QCoreApplication::translate("sp::AnchorImport",
                                                           "is a closed LineString: its first and last vertices are "
                                                           "the same point; a row drawn as a line runs from one end of "
                                                           "the row to the other")
                             : QCoreApplication::translate("sp::AnchorImport",
                                                           "is a LineString with fewer than two distinct vertices; a "
                                                           "row drawn as a line needs its two ends"),
                    -1, c.feature, QStringLiteral("geometry"));
            }
            for (int e = 0; e < 2; ++e) {
                Candidate end = c;
                end.lineEnd = e;
                end.anchor.rowFeature = lineFeatures;
                end.anchor.position = ends[static_cast<std::size_t>(e)];
                end.anchor.source += e == 0 ? QCoreApplication::translate("sp::AnchorImport", ", first vertex")
                                            : QCoreApplication::translate("sp::AnchorImport", ", last vertex");
                if (end.named)
                    end.anchor.name += e == 0 ? QStringLiteral(" start") : QStringLiteral(" end");
                out.push_back(std::move(end));
            }
            ++lineFeatures;
        }
    }
    return out;
}

/// Finds, for each anchor in file order, the first earlier anchor within 1 mm (nearbyDistanceM),
/// in O(1) per anchor: a hash grid of 1 cm cells over the anchors' Earth-centred (ECEF)
/// coordinates on the ellipsoid. Two anchors within 1 mm of each other are within 1 mm (to a part
/// in 10^6) in ECEF too, so a partner lies in the anchor's own cell or, on each axis where the
/// anchor is within kReachM of a cell face, in the neighbour across that face; the exact test is
/// nearbyDistanceM. Anchors more than 1 mm apart fill a 1 cm cell with at most about a thousand,
/// so the cost stays linear whatever the file; a survey has one or none per cell. 20 bytes per
/// anchor: the positions stay where they are (`positionOf(index)`).
template <typename PositionOf>
class DuplicateGrid {
public:
    DuplicateGrid(std::size_t expected, PositionOf positionOf) : positionOf_(std::move(positionOf))
    {
        std::size_t capacity = 16;
        while (capacity < 2 * expected)
            capacity *= 2;
        slots_.assign(capacity, Slot{});
        next_.reserve(expected);
    }

    /// The first anchor added before within 1 mm of `g` (its index, distance in m), if any; then
    /// adds `g` as the next anchor (whose position positionOf must give from now on).
    std::optional<std::pair<std::size_t, double>> addAndFindEarlier(const Geodetic& g)
    {
        const std::array<double, 3> p = ecef(g);
        Key cell{};
        std::array<std::int32_t, 3> step{};  // the neighbour to look into on each axis, or 0
        for (std::size_t k = 0; k < 3; ++k) {
            const double u = p[k] / kCellM;
            const double f = std::floor(u);
            cell[k] = static_cast<std::int32_t>(f);  // |ECEF| < 6.4e6 m: < 6.4e8 cells
            const double inCellM = (u - f) * kCellM;
            step[k] = inCellM < kReachM ? -1 : inCellM > kCellM - kReachM ? 1 : 0;
        }
        std::optional<std::pair<std::size_t, double>> found;
        for (int corner = 0; corner < 8; ++corner) {
            Key key = cell;
            bool needed = true;
            for (std::size_t k = 0; k < 3; ++k) {
                if ((corner & (1 << k)) == 0)
                    continue;
                needed = needed && step[k] != 0;
                key[k] += step[k];
            }
            if (!needed)
                continue;
            for (std::uint32_t j = slots_[find(key)].head; j != kNone; j = next_[j]) {
                if (found && j >= found->first)
                    continue;
                const double d = nearbyDistanceM(positionOf_(j), g);
                if (d <= 1e-3)
                    found = std::pair{std::size_t{j}, d};
            }
        }
        const auto index = static_cast<std::uint32_t>(next_.size());
        Slot& own = slots_[find(cell)];
        if (own.head == kNone)
            own.key = cell;
        next_.push_back(own.head);
        own.head = index;
        if (++used_ * 2 > slots_.size())
            grow();
        return found;
    }

private:
    static constexpr double kCellM = 1e-2;
    static constexpr double kReachM = 1.5e-3;  // 1 mm and a wide margin for ECEF vs nearbyDistanceM
    static constexpr std::uint32_t kNone = static_cast<std::uint32_t>(-1);

    using Key = std::array<std::int32_t, 3>;
    struct Slot {
        Key key{};
        std::uint32_t head = kNone;  // the last anchor added to this cell; kNone: slot free
    };

    static std::size_t hash(const Key& k)
    {
        std::uint64_t h = static_cast<std::uint64_t>(static_cast<std::uint32_t>(k[0])) * 0x9E3779B97F4A7C15ULL;
        h = (h ^ (h >> 29) ^ static_cast<std::uint32_t>(k[1])) * 0xBF58476D1CE4E5B9ULL;
        h = (h ^ (h >> 32) ^ static_cast<std::uint32_t>(k[2])) * 0x94D049BB133111EBULL;
        return static_cast<std::size_t>(h ^ (h >> 31));
    }

    /// The slot holding `key`, or the free slot where it would go (open addressing, linear probing).
    std::size_t find(const Key& key) const
    {
        const std::size_t mask = slots_.size() - 1;
        for (std::size_t i = hash(key) & mask;; i = (i + 1) & mask)
            if (slots_[i].head == kNone || slots_[i].key == key)
                return i;
    }

    void grow()
    {
        std::vector<Slot> old(2 * slots_.size());
        old.swap(slots_);
        for (const Slot& s : old)
            if (s.head != kNone)
                slots_[find(s.key)] = s;
    }

    /// WGS-84 Earth-centred coordinates of the point on the ellipsoid below `g`, m.
    static std::array<double, 3> ecef(const Geodetic& g)
    {
        constexpr double kA = 6378137.0;
        constexpr double kE2 = 6.69437999014e-3;
        const double phi = g.latDeg * std::numbers::pi / 180.0;
        const double lambda = g.lonDeg * std::numbers::pi / 180.0;
        const double n = kA / std::sqrt(1.0 - kE2 * std::sin(phi) * std::sin(phi));
        return {n * std::cos(phi) * std::cos(lambda), n * std::cos(phi) * std::sin(lambda),
                n * (1.0 - kE2) * std::sin(phi)};
    }

    PositionOf positionOf_;
    std::vector<Slot> slots_;
    std::size_t used_ = 0;
    std::vector<std::uint32_t> next_;  // anchor -> the one added to its cell before it
};

/// "anchors.csv:4: p7" or "track.gpx: waypoint 2 (p7)", for warnings.
QString who(const Candidate& c, const ImportContext& ctx)
{
    if (ctx.format == Format::Csv || !c.named)
        return c.anchor.source + QStringLiteral(": ") + c.anchor.name;
    return c.anchor.source;
}

/// "p3 (anchors.csv:2)".
QString nameAndPlace(const Candidate& c)
{
    return QStringLiteral("%1 (%2)").arg(c.anchor.name, c.anchor.source);
}

QString errorFeature(const Candidate& c, const ImportContext& ctx)
{
    return ctx.format == Format::Csv ? c.anchor.name : c.feature;
}

/// Checks that need the whole file, then builds the result: names, duplicates, count, fixes.
Expected<AnchorSet> finish(std::vector<Candidate> candidates, const ImportContext& ctx, const QString& sourceFile,
                           std::optional<int> sourceEpsg)
{
    // The checks in a scope of their own: their hash tables are gone before the result is built.
    {
        // The first anchor of each name; firstOfName[i] says which that is for anchor i.
        QHash<QString, std::size_t> byName;
        byName.reserve(static_cast<qsizetype>(candidates.size()));
        std::vector<std::size_t> firstOfName(candidates.size());
        for (std::size_t i = 0; i < candidates.size(); ++i) {
            firstOfName[i] = i;
            if (!candidates[i].named)
                continue;
            if (const auto it = byName.constFind(candidates[i].anchor.name); it != byName.constEnd())
                firstOfName[i] = *it;
            else
                byName.insert(candidates[i].anchor.name, i);
        }
        // Unnamed anchors are called A<n> after their position in the file, unnamed rows drawn as
        // lines "line<k> start" and "line<k> end" after their place among the file's lines; skipping
        // names in use.
        for (std::size_t i = 0; i < candidates.size(); ++i) {
            Candidate& c = candidates[i];
            if (c.named)
                continue;
            const QString base = c.lineEnd < 0 ? QStringLiteral("A%1").arg(i + 1)
                                               : QStringLiteral("line%1").arg(c.anchor.rowFeature + 1);
            const QString suffix = c.lineEnd < 0 ? QString() : c.lineEnd == 0 ? QStringLiteral(" start") : QStringLiteral(" end");
            QString name = base + suffix;
            for (int k = 2; byName.contains(name); ++k)
                name = base + u'_' + QString::number(k) + suffix;
            c.anchor.name = name;
            byName.insert(name, i);
        }

        // Duplicates in file order, each against the anchors before it: names by hash, positions by
        // a hash grid (linear in the file; a pairwise scan took 24 s for 32 000 points).
        DuplicateGrid grid(candidates.size(), [&candidates](std::size_t j) -> const Geodetic& {
            return candidates[j].anchor.position;
        });
        for (std::size_t i = 0; i < candidates.size(); ++i) {
            const Candidate& c = candidates[i];
            const std::size_t first = firstOfName[i];
            if (first != i)
                return failAt(
                    Error::Kind::Invalid, ctx,
                    QCoreApplication::translate("sp::AnchorImport",
                                                "anchor name \"%1\" is used twice, here and at %2; anchor names must be "
                                                "unique")
                        .arg(c.anchor.name, candidates[first].anchor.source),
                    c.line, errorFeature(c, ctx), QStringLiteral("name"));
            if (const auto earlier = grid.addAndFindEarlier(c.anchor.position))
                return failAt(
                    Error::Kind::Invalid, ctx,
                    QCoreApplication::translate("sp::AnchorImport",
                                                "%1 lies %2 mm from %3, the same point; each anchor must be a "
                                                "separate surveyed point more than 1 mm from the others")
                        .arg(c.anchor.name, QString::number(earlier->second * 1e3, 'f', 2),
                             nameAndPlace(candidates[earlier->first])),
                    c.line, errorFeature(c, ctx), QStringLiteral("position"));
        }
    }

    const QString hint =
        ctx.format == Format::Gpx
            ? QCoreApplication::translate("sp::AnchorImport",
                                          " (GPX anchors are read from waypoints, <wpt>, and rows drawn as lines "
                                          "from routes, <rte>; tracks are ignored)")
            : QString();
    if (candidates.size() < 2)
        return failAt(
            Error::Kind::Invalid, ctx,
            QCoreApplication::translate("sp::AnchorImport",
                                        "holds %1; a field needs at least 2 anchors, the two surveyed end points of a "
                                        "row%2")
                .arg(candidates.empty() ? QCoreApplication::translate("sp::AnchorImport", "no anchors")
                                        : QCoreApplication::translate("sp::AnchorImport", "only 1 anchor"),
                     hint));
    // An odd number of anchors is left to the row pairing (field/row_pairing.h), which can say
    // which anchor has no partner; the import does not know the survey order.

    AnchorSet set;
    set.sourceFile = sourceFile;
    set.sourceEpsg = sourceEpsg;
    bool anyFix = false;
    for (const Candidate& c : candidates)
        anyFix = anyFix || c.hasFix || c.gpxFixNone;
    if (!anyFix) {
        set.warnings << QCoreApplication::translate(
                            "sp::AnchorImport",
                            "%1: no anchor carries a fix quality (a fix or quality column or property, "
                            "or GPX <fix>), so it could not be checked that they are rtk-fixed")
                            .arg(ctx.shortName);
    } else {
        for (const Candidate& c : candidates) {
            if (c.gpxFixNone)
                set.warnings << QCoreApplication::translate(
                                    "sp::AnchorImport",
                                    "%1 has GPX fix \"none\" (the receiver had no fix), not rtk-fixed")
                                    .arg(who(c, ctx));
            else if (!c.hasFix)
                set.warnings << QCoreApplication::translate(
                                    "sp::AnchorImport",
                                    "%1 has no fix quality, so it could not be checked to be rtk-fixed")
                                    .arg(who(c, ctx));
            else if (c.anchor.fix != FixQuality::RtkFixed)
                set.fixNotes << QCoreApplication::translate("sp::AnchorImport", "%1 is %2, not rtk-fixed")
                                    .arg(who(c, ctx), toString(c.anchor.fix));
        }
    }
    set.anchors.reserve(candidates.size());
    for (Candidate& c : candidates)
        set.anchors.push_back(std::move(c.anchor));
    return set;
}

Expected<AnchorSet> importImpl(const QByteArray& data, const QString& errorFile, const QString& sourceFile,
                               const AnchorImportOptions& options)
{
    ImportContext ctx;
    ctx.errorFile = errorFile;
    ctx.shortName = QFileInfo(errorFile).fileName();
    if (ctx.shortName.isEmpty())
        ctx.shortName = errorFile;

    if (data.trimmed().isEmpty())
        return failAt(
            Error::Kind::Format, ctx,
            QCoreApplication::translate("sp::AnchorImport", "is empty; expected anchors as CSV, GeoJSON, GPX or KML"));
    const QString suffix = QFileInfo(errorFile).suffix();
    std::optional<Format> format = formatFromExtension(suffix);
    if (!format)
        format = formatFromContent(data);
    if (!format)
        return failAt(
            Error::Kind::Format, ctx,
            QCoreApplication::translate("sp::AnchorImport",
                                        "has an unknown format%1; expected CSV (.csv), GeoJSON (.geojson, .json), "
                                        "GPX (.gpx) or KML (.kml)")
                .arg(suffix.isEmpty()
                         ? QString()
                         : QCoreApplication::translate("sp::AnchorImport", " (extension \".%1\")").arg(suffix)));
    ctx.format = *format;

    registerGdalOnce();
    const GdalMessages messages;
    const MemFile file(data, QStringLiteral("anchors.") + canonicalExtension(ctx.format));
    if (!file.ok())
        return failAt(
            Error::Kind::Io, ctx,
            QCoreApplication::translate("sp::AnchorImport", "could not be placed in GDAL's memory file system"));

    std::vector<const char*> drivers;
    std::vector<const char*> openOptions;
    switch (ctx.format) {
    case Format::Csv:
        drivers = {"CSV"};
        // All strings, so that "abc" is reported as not a number instead of becoming null.
        openOptions = {"AUTODETECT_TYPE=NO", "HEADERS=YES", "KEEP_GEOM_COLUMNS=YES"};
        break;
    case Format::GeoJson:
        drivers = {"GeoJSON"};
        break;
    case Format::Gpx:
        drivers = {"GPX"};
        break;
    case Format::Kml:
        drivers = {"LIBKML", "KML"};  // whichever this GDAL was built with; LIBKML reads ExtendedData
        break;
    }
    drivers.push_back(nullptr);
    openOptions.push_back(nullptr);

    // GPX route vertices carry their <ele> as Z only with this (GDAL 3.6 has it as a
    // configuration option, not an open option); set for this thread and this open only.
    const ThreadConfigOption eleAsZ(ctx.format == Format::Gpx ? "GPX_ELE_AS_25D" : nullptr, "YES");
    const DatasetPtr ds{GDALOpenEx(file.path(), GDAL_OF_VECTOR | GDAL_OF_READONLY, drivers.data(),
                                   openOptions.data(), nullptr)};
    const auto unreadable = [&] {
        const GdalDetail detail = userFacing(messages.firstFailure(), QString::fromUtf8(file.path()));
        return failAt(Error::Kind::Format, ctx,
                      QCoreApplication::translate("sp::AnchorImport", "could not be read as %1%2")
                          .arg(formatName(ctx.format), detail.text.isEmpty() ? QString() : QStringLiteral(": ") + detail.text),
                      detail.line);
    };
    if (!ds)
        return unreadable();

    std::optional<int> sourceEpsg;
    auto candidates = ctx.format == Format::Csv ? readCsv(ds.get(), data, ctx, options, sourceEpsg)
                                                : readFeatures(ds.get(), ctx);
    if (messages.hasFailure())
        return unreadable();  // a parse error part-way through: nothing is half-imported
    if (!candidates)
        return std::unexpected(candidates.error());
    return finish(std::move(*candidates), ctx, sourceFile, sourceEpsg);
}

}  // namespace

Expected<AnchorSet> importAnchors(const QString& path, const AnchorImportOptions& options)
{
    const QFileInfo info(path);
    if (!info.exists())
        return fail(Error::Kind::Io,
                    QCoreApplication::translate("sp::AnchorImport",
                                                "does not exist; expected an anchor file (CSV, GeoJSON, GPX or "
                                                "KML)"),
                    path);
    if (info.isDir())
        return fail(Error::Kind::Io,
                    QCoreApplication::translate("sp::AnchorImport", "is a directory; expected an anchor file"), path);
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly))
        return fail(Error::Kind::Io,
                    QCoreApplication::translate("sp::AnchorImport", "could not be opened: %1").arg(file.errorString()),
                    path);
    const QByteArray data = file.readAll();
    if (file.error() != QFileDevice::NoError)
        return fail(Error::Kind::Io,
                    QCoreApplication::translate("sp::AnchorImport", "could not be read: %1").arg(file.errorString()),
                    path);
    return importImpl(data, path, path, options);
}

Expected<AnchorSet> importAnchorsFromBytes(const QByteArray& data, const QString& displayName,
                                           const AnchorImportOptions& options)
{
    return importImpl(data, displayName, displayName, options);
}

QString gdalVersion()
{
    return QString::fromLatin1(GDALVersionInfo("RELEASE_NAME"));
}

}  // namespace sp
