#include "geo/crs.h"

#include <proj.h>

#include <QCoreApplication>
#include <QStringList>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <memory>
#include <numbers>
#include <stdexcept>
#include <thread>
#include <unordered_map>
#include <utility>
#include <vector>

namespace sp {

namespace {

struct PjDeleter {
    void operator()(PJ* p) const noexcept { proj_destroy(p); }
};
struct ContextDeleter {
    void operator()(PJ_CONTEXT* c) const noexcept { proj_context_destroy(c); }
};
struct OperationListDeleter {
    void operator()(PJ_OBJ_LIST* l) const noexcept { proj_list_destroy(l); }
};
struct FactoryContextDeleter {
    void operator()(PJ_OPERATION_FACTORY_CONTEXT* f) const noexcept { proj_operation_factory_context_destroy(f); }
};

using PjPtr = std::unique_ptr<PJ, PjDeleter>;
using ContextPtr = std::unique_ptr<PJ_CONTEXT, ContextDeleter>;
using OperationListPtr = std::unique_ptr<PJ_OBJ_LIST, OperationListDeleter>;
using FactoryContextPtr = std::unique_ptr<PJ_OPERATION_FACTORY_CONTEXT, FactoryContextDeleter>;

// A PROJ context with its own copy of the operation, so that a worker thread never touches
// the context of another thread (PJ_CONTEXT is not thread-safe).
struct Worker {
    ContextPtr context;  // declared first: destroyed after `operation`
    PjPtr operation;
};

/// Batches smaller than this per thread are not worth a thread: spawning one costs about as
/// much as transforming some thousands of points.
constexpr std::size_t kMinPointsPerThread = 32768;

ContextPtr makeQuietContext()
{
    ContextPtr context{proj_context_create()};
    if (context)
        proj_log_level(context.get(), PJ_LOG_NONE);  // errors travel as sp::Error, not on stderr
    return context;
}

QString epsgText(int epsg)
{
    return QStringLiteral("EPSG:%1").arg(epsg);
}

QString projErrorText(PJ_CONTEXT* context, int errnoValue)
{
    const char* text = proj_context_errno_string(context, errnoValue);
    return text != nullptr ? QString::fromUtf8(text)
                           : QCoreApplication::translate("sp::Crs", "unknown PROJ error %1").arg(errnoValue);
}

QString typeName(PJ_TYPE type)
{
    switch (type) {
    case PJ_TYPE_GEOGRAPHIC_2D_CRS:
        return QCoreApplication::translate("sp::Crs", "a geographic 2D CRS (latitude and longitude in degrees)");
    case PJ_TYPE_GEOGRAPHIC_3D_CRS:
        return QCoreApplication::translate("sp::Crs", "a geographic 3D CRS (latitude, longitude and height)");
    case PJ_TYPE_GEOCENTRIC_CRS:
        return QCoreApplication::translate("sp::Crs", "a geocentric CRS");
    case PJ_TYPE_VERTICAL_CRS:
        return QCoreApplication::translate("sp::Crs", "a vertical CRS");
    case PJ_TYPE_COMPOUND_CRS:
        return QCoreApplication::translate("sp::Crs", "a compound CRS");
    case PJ_TYPE_ENGINEERING_CRS:
        return QCoreApplication::translate("sp::Crs", "an engineering CRS");
    case PJ_TYPE_BOUND_CRS:
        return QCoreApplication::translate("sp::Crs", "a bound CRS");
    case PJ_TYPE_ELLIPSOID:
        return QCoreApplication::translate("sp::Crs", "an ellipsoid");
    case PJ_TYPE_GEODETIC_REFERENCE_FRAME:
    case PJ_TYPE_DYNAMIC_GEODETIC_REFERENCE_FRAME:
    case PJ_TYPE_VERTICAL_REFERENCE_FRAME:
    case PJ_TYPE_DYNAMIC_VERTICAL_REFERENCE_FRAME:
    case PJ_TYPE_DATUM_ENSEMBLE:
        return QCoreApplication::translate("sp::Crs", "a datum");
    case PJ_TYPE_CONVERSION:
    case PJ_TYPE_TRANSFORMATION:
    case PJ_TYPE_CONCATENATED_OPERATION:
    case PJ_TYPE_OTHER_COORDINATE_OPERATION:
        return QCoreApplication::translate("sp::Crs", "a coordinate operation");
    default:
        return QCoreApplication::translate("sp::Crs", "not a projected CRS");
    }
}

struct AxisInfo {
    QString direction;  // "east", "north", ...
    double toSi = 0.0;  // unit conversion factor to metres or radians
    QString unit;
};

std::vector<AxisInfo> axesOf(PJ_CONTEXT* context, const PJ* crs)
{
    std::vector<AxisInfo> axes;
    const PjPtr cs{proj_crs_get_coordinate_system(context, crs)};
    if (!cs)
        return axes;
    const int count = proj_cs_get_axis_count(context, cs.get());
    for (int i = 0; i < count; ++i) {
        const char* direction = nullptr;
        const char* unitName = nullptr;
        double factor = 0.0;
        if (proj_cs_get_axis_info(context, cs.get(), i, nullptr, nullptr, &direction, &factor, &unitName, nullptr,
                                  nullptr) == 0)
            return {};
        axes.push_back({QString::fromUtf8(direction).toLower(), factor, QString::fromUtf8(unitName)});
    }
    return axes;
}

QString describeAxes(const std::vector<AxisInfo>& axes)
{
    QStringList parts;
    for (const AxisInfo& a : axes)
        parts << QStringLiteral("%1 (%2)").arg(a.direction, a.unit);
    return parts.join(QStringLiteral(", "));
}

/// Index (0 or 1) of the axis pointing `first` when the two axes point `first` and `second`
/// in either order, or -1.
int indexOfAxisPair(const std::vector<AxisInfo>& axes, QStringView first, QStringView second)
{
    if (axes.size() < 2)
        return -1;
    if (axes[0].direction == first && axes[1].direction == second)
        return 0;
    if (axes[0].direction == second && axes[1].direction == first)
        return 1;
    return -1;
}

bool allFinite(double a, double b)
{
    return std::isfinite(a) && std::isfinite(b);
}

}  // namespace

struct CrsTransformer::Impl {
    int epsg = 0;
    QString name;
    ContextPtr context;  // declared before `operation`: a PJ must die before its context
    PjPtr operation;     // WGS-84 (EPSG:4326, lat/lon degrees) -> EPSG:epsg, as declared by both
    int latAxis = 0;     // position of latitude in EPSG:4326's declared axis order
    int eastAxis = 0;    // position of easting in the target's declared axis order
    std::vector<Worker> workers;  // clones for parallel batches, made on first use

    /// Operation and context for chunk `i` of a parallel batch; chunk 0 is the caller's own.
    PJ* operationFor(std::size_t i) { return i == 0 ? operation.get() : workers[i - 1].operation.get(); }

    bool ensureWorkers(std::size_t count)
    {
        while (workers.size() < count) {
            Worker w;
            w.context = makeQuietContext();
            if (!w.context)
                return false;
            w.operation.reset(proj_clone(w.context.get(), operation.get()));
            if (!w.operation)
                return false;
            workers.push_back(std::move(w));
        }
        return true;
    }

    /// How many threads a batch of `n` points gets.
    std::size_t threadsFor(std::size_t n)
    {
        const std::size_t hardware = std::max(1U, std::thread::hardware_concurrency());
        const std::size_t wanted = std::min(hardware, n / kMinPointsPerThread);
        if (wanted <= 1)
            return 1;
        return ensureWorkers(wanted - 1) ? wanted : 1;
    }

    /// Transforms `n` pairs in place in `data` (`stride` bytes apart, first value at byte 0,
    /// second at byte 8 from each pair's start) with proj_trans_generic, split over threads for
    /// large batches. Returns the index of the first pair that came out non-finite, or -1.
    std::ptrdiff_t transformInPlace(PJ_DIRECTION direction, double* x, double* y, std::size_t stride, std::size_t n)
    {
        const std::size_t threads = threadsFor(n);
        std::vector<std::ptrdiff_t> firstBad(threads, -1);
        auto run = [&](std::size_t chunk) {
            const std::size_t begin = n * chunk / threads;
            const std::size_t end = n * (chunk + 1) / threads;
            if (begin == end)
                return;
            const auto offset = static_cast<std::ptrdiff_t>(begin * stride / sizeof(double));
            double* cx = x + offset;
            double* cy = y + offset;
            proj_trans_generic(operationFor(chunk), direction, cx, stride, end - begin, cy, stride, end - begin,
                               nullptr, 0, 0, nullptr, 0, 0);
            const std::size_t step = stride / sizeof(double);
            for (std::size_t i = 0; i < end - begin; ++i) {
                if (!allFinite(cx[i * step], cy[i * step])) {
                    firstBad[chunk] = static_cast<std::ptrdiff_t>(begin + i);
                    return;
                }
            }
        };
        if (threads == 1) {
            run(0);
        } else {
            std::vector<std::jthread> pool;
            pool.reserve(threads - 1);
            for (std::size_t chunk = 1; chunk < threads; ++chunk)
                pool.emplace_back(run, chunk);
            run(0);
        }  // jthreads join here
        for (std::ptrdiff_t bad : firstBad)
            if (bad >= 0)
                return bad;  // chunks are in index order, so the first hit is the lowest index
        return -1;
    }
};

CrsTransformer::CrsTransformer(std::shared_ptr<Impl> impl) : impl_(std::move(impl)) {}

Expected<CrsTransformer> CrsTransformer::forEpsg(int epsg)
{
    // One transformation per CRS pair and thread: a PJ_CONTEXT and the PJ made with it may only
    // be used by one thread at a time, and creating them reads proj.db (milliseconds).
    thread_local std::unordered_map<int, std::shared_ptr<Impl>> cache;
    if (const auto it = cache.find(epsg); it != cache.end())
        return CrsTransformer(it->second);

    const QString code = epsgText(epsg);
    if (epsg <= 0)
        return fail(Error::Kind::Crs,
                    QCoreApplication::translate("sp::Crs",
                                                "%1 is not a valid EPSG code; expected a positive number such "
                                                "as EPSG:3826")
                        .arg(code));

    auto impl = std::make_shared<Impl>();
    impl->epsg = epsg;
    impl->context = makeQuietContext();
    PJ_CONTEXT* ctx = impl->context.get();
    if (!ctx)
        return fail(Error::Kind::Crs,
                    QCoreApplication::translate("sp::Crs", "PROJ could not create a context for %1.").arg(code));

    const PjPtr source{proj_create(ctx, "EPSG:4326")};
    if (!source)
        return fail(Error::Kind::Crs, QCoreApplication::translate("sp::Crs",
                                                                  "PROJ does not know EPSG:4326 (WGS 84); its database "
                                                                  "proj.db may be missing: %1")
                                          .arg(projErrorText(ctx, proj_context_errno(ctx))));
    const PjPtr target{proj_create(ctx, code.toUtf8().constData())};
    if (!target)
        return fail(Error::Kind::Crs,
                    QCoreApplication::translate("sp::Crs",
                                                "%1 is not a CRS that PROJ knows (%2); expected the EPSG code "
                                                "of a projected CRS such as EPSG:3826 or a UTM zone")
                        .arg(code, projErrorText(ctx, proj_context_errno(ctx))));
    const PJ_TYPE type = proj_get_type(target.get());
    const QString targetName = QString::fromUtf8(proj_get_name(target.get()));
    if (type != PJ_TYPE_PROJECTED_CRS)
        return fail(Error::Kind::Crs,
                    QCoreApplication::translate("sp::Crs",
                                                "%1 (%2) is %3, not a projected CRS; StripPilot plans in "
                                                "easting and northing in metres, e.g. EPSG:3826 or a UTM zone")
                        .arg(code, targetName, typeName(type)));

    // Axis order, explicitly: EPSG:4326 declares latitude first and PROJ honours declared
    // orders, so the operation takes (lat, lon) and yields whatever order the target declares.
    const std::vector<AxisInfo> sourceAxes = axesOf(ctx, source.get());
    impl->latAxis = indexOfAxisPair(sourceAxes, u"north", u"east");
    if (impl->latAxis < 0)
        return fail(Error::Kind::Crs,
                    QCoreApplication::translate("sp::Crs", "EPSG:4326 has unexpected axes (%1) in this PROJ database.")
                        .arg(describeAxes(sourceAxes)));
    const std::vector<AxisInfo> targetAxes = axesOf(ctx, target.get());
    const int northAxis = indexOfAxisPair(targetAxes, u"north", u"east");
    if (northAxis < 0 || targetAxes.size() != 2)
        return fail(Error::Kind::Crs,
                    QCoreApplication::translate("sp::Crs",
                                                "%1 (%2) has axes %3; StripPilot needs a projected CRS with an "
                                                "east and a north axis")
                        .arg(code, targetName, describeAxes(targetAxes)));
    impl->eastAxis = 1 - northAxis;
    for (const AxisInfo& a : targetAxes)
        if (std::abs(a.toSi - 1.0) > 1e-12)
            return fail(Error::Kind::Crs,
                        QCoreApplication::translate("sp::Crs",
                                                    "%1 (%2) measures in %3; StripPilot needs a projected CRS "
                                                    "in metres")
                            .arg(code, targetName, a.unit));

    // Operation choice: proj_create_crs_to_crs would hand back every candidate and pick one per
    // point at run time. Instead ask for the operations valid over the target CRS's area of use,
    // drop those needing grids that are not installed, and keep PROJ's first (most accurate)
    // instantiable one: one operation for every point, the same on every run. docs/geodesy.md.
    const FactoryContextPtr factory{proj_create_operation_factory_context(ctx, nullptr)};
    if (!factory)
        return fail(Error::Kind::Crs,
                    QCoreApplication::translate("sp::Crs", "PROJ could not search operations to %1.").arg(code));
    double west = 0.0, south = 0.0, east = 0.0, north = 0.0;
    if (proj_get_area_of_use(ctx, target.get(), &west, &south, &east, &north, nullptr) != 0 && west > -1000.0)
        proj_operation_factory_context_set_area_of_interest(ctx, factory.get(), west, south, east, north);
    proj_operation_factory_context_set_spatial_criterion(ctx, factory.get(),
                                                         PROJ_SPATIAL_CRITERION_PARTIAL_INTERSECTION);
    proj_operation_factory_context_set_grid_availability_use(ctx, factory.get(),
                                                             PROJ_GRID_AVAILABILITY_DISCARD_OPERATION_IF_MISSING_GRID);
    const OperationListPtr candidates{proj_create_operations(ctx, source.get(), target.get(), factory.get())};
    const int candidateCount = candidates ? proj_list_get_count(candidates.get()) : 0;
    for (int i = 0; i < candidateCount && !impl->operation; ++i) {
        PjPtr op{proj_list_get(ctx, candidates.get(), i)};
        if (op && proj_coordoperation_is_instantiable(ctx, op.get()) != 0)
            impl->operation = std::move(op);
    }
    if (!impl->operation)
        return fail(Error::Kind::Crs,
                    QCoreApplication::translate("sp::Crs",
                                                "PROJ has no usable operation from WGS 84 to %1 (%2); a "
                                                "transformation grid may be missing")
                        .arg(code, targetName));

    impl->name = targetName;
    cache.emplace(epsg, impl);
    return CrsTransformer(std::move(impl));
}

int CrsTransformer::epsg() const
{
    return impl_->epsg;
}

QString CrsTransformer::authorityCode() const
{
    return epsgText(impl_->epsg);
}

QString CrsTransformer::name() const
{
    return impl_->name;
}

Expected<Projected> CrsTransformer::forward(const Geodetic& g) const
{
    const QString where = QCoreApplication::translate("sp::Crs", "WGS-84 position (latitude %1 deg, longitude %2 deg)")
                              .arg(g.latDeg, 0, 'g', 12)
                              .arg(g.lonDeg, 0, 'g', 12);
    if (!allFinite(g.latDeg, g.lonDeg))
        return fail(Error::Kind::Crs, where + QCoreApplication::translate("sp::Crs", " is not a finite number."));
    PJ_COORD c = proj_coord(0.0, 0.0, 0.0, HUGE_VAL);
    c.v[impl_->latAxis] = g.latDeg;
    c.v[1 - impl_->latAxis] = g.lonDeg;
    proj_errno_reset(impl_->operation.get());
    const PJ_COORD r = proj_trans(impl_->operation.get(), PJ_FWD, c);
    const Projected p{r.v[impl_->eastAxis], r.v[1 - impl_->eastAxis]};
    if (!allFinite(p.easting, p.northing))
        return fail(
            Error::Kind::Crs,
            QCoreApplication::translate("sp::Crs", "%1 does not transform to %2: %3")
                .arg(where, authorityCode(), projErrorText(impl_->context.get(), proj_errno(impl_->operation.get()))));
    return p;
}

Expected<Geodetic> CrsTransformer::inverse(const Projected& p, double heightM) const
{
    const QString where = QCoreApplication::translate("sp::Crs", "%1 position (easting %2 m, northing %3 m)")
                              .arg(authorityCode())
                              .arg(p.easting, 0, 'f', 3)
                              .arg(p.northing, 0, 'f', 3);
    if (!allFinite(p.easting, p.northing))
        return fail(Error::Kind::Crs, where + QCoreApplication::translate("sp::Crs", " is not a finite number."));
    PJ_COORD c = proj_coord(0.0, 0.0, 0.0, HUGE_VAL);
    c.v[impl_->eastAxis] = p.easting;
    c.v[1 - impl_->eastAxis] = p.northing;
    proj_errno_reset(impl_->operation.get());
    const PJ_COORD r = proj_trans(impl_->operation.get(), PJ_INV, c);
    const Geodetic g{r.v[impl_->latAxis], r.v[1 - impl_->latAxis], heightM};
    if (!allFinite(g.latDeg, g.lonDeg))
        return fail(Error::Kind::Crs,
                    QCoreApplication::translate("sp::Crs", "%1 does not transform to WGS 84: %2")
                        .arg(where, projErrorText(impl_->context.get(), proj_errno(impl_->operation.get()))));
    return g;
}

Expected<void> CrsTransformer::forward(std::span<const Geodetic> in, std::span<Projected> out) const
{
    if (out.size() != in.size())
        throw std::invalid_argument("CrsTransformer::forward: out.size() must equal in.size()");
    if (in.empty())
        return {};
    // Transform in place inside `out`: each Projected's slot for the target's first axis gets
    // the value of EPSG:4326's first axis, and after the transform holds the target's first axis.
    double* first = impl_->eastAxis == 0 ? &out[0].easting : &out[0].northing;
    double* second = impl_->eastAxis == 0 ? &out[0].northing : &out[0].easting;
    const std::size_t step = sizeof(Projected) / sizeof(double);
    for (std::size_t i = 0; i < in.size(); ++i) {
        const double lat = in[i].latDeg;
        const double lon = in[i].lonDeg;
        first[i * step] = impl_->latAxis == 0 ? lat : lon;
        second[i * step] = impl_->latAxis == 0 ? lon : lat;
    }
    const std::ptrdiff_t bad = impl_->transformInPlace(PJ_FWD, first, second, sizeof(Projected), in.size());
    if (bad >= 0) {
        const auto index = static_cast<std::size_t>(bad);
        const Expected<Projected> single = forward(in[index]);  // for PROJ's reason
        const QString reason = single ? QCoreApplication::translate("sp::Crs", "PROJ returned a non-finite result")
                                      : single.error().message;
        return fail(Error::Kind::Crs,
                    QCoreApplication::translate("sp::Crs", "Point %1 of %2: %3").arg(index).arg(in.size()).arg(reason));
    }
    return {};
}

Expected<void> CrsTransformer::inverse(std::span<const Projected> in, std::span<Geodetic> out,
                                       std::span<const double> heights) const
{
    if (out.size() != in.size())
        throw std::invalid_argument("CrsTransformer::inverse: out.size() must equal in.size()");
    if (!heights.empty() && heights.size() != in.size())
        throw std::invalid_argument("CrsTransformer::inverse: heights must be empty or have in.size() entries");
    if (in.empty())
        return {};
    double* first = impl_->latAxis == 0 ? &out[0].latDeg : &out[0].lonDeg;
    double* second = impl_->latAxis == 0 ? &out[0].lonDeg : &out[0].latDeg;
    const std::size_t step = sizeof(Geodetic) / sizeof(double);
    for (std::size_t i = 0; i < in.size(); ++i) {
        const double e = in[i].easting;
        const double n = in[i].northing;
        first[i * step] = impl_->eastAxis == 0 ? e : n;
        second[i * step] = impl_->eastAxis == 0 ? n : e;
        out[i].heightM = heights.empty() ? 0.0 : heights[i];  // heights pass through
    }
    const std::ptrdiff_t bad = impl_->transformInPlace(PJ_INV, first, second, sizeof(Geodetic), in.size());
    if (bad >= 0) {
        const auto index = static_cast<std::size_t>(bad);
        const Expected<Geodetic> single = inverse(in[index]);
        const QString reason = single ? QCoreApplication::translate("sp::Crs", "PROJ returned a non-finite result")
                                      : single.error().message;
        return fail(Error::Kind::Crs,
                    QCoreApplication::translate("sp::Crs", "Point %1 of %2: %3").arg(index).arg(in.size()).arg(reason));
    }
    return {};
}

int utmEpsgFor(const Geodetic& g)
{
    // Longitude 180 belongs to zone 60, not to a zone 61.
    const double lon = std::clamp(g.lonDeg, -180.0, 180.0);
    int zone = std::min(60, static_cast<int>(std::floor((lon + 180.0) / 6.0)) + 1);
    const double lat = g.latDeg;
    // Norway: zone 32 is widened to 3..12 E between 56 and 64 N (south-west Norway).
    if (lat >= 56.0 && lat < 64.0 && lon >= 3.0 && lon < 12.0)
        zone = 32;
    // Svalbard: zones 31, 33, 35, 37 are widened and 32, 34, 36 unused between 72 and 84 N.
    if (lat >= 72.0 && lat < 84.0 && lon >= 0.0 && lon < 42.0) {
        if (lon < 9.0)
            zone = 31;
        else if (lon < 21.0)
            zone = 33;
        else if (lon < 33.0)
            zone = 35;
        else
            zone = 37;
    }
    return (lat >= 0.0 ? 32600 : 32700) + zone;
}

bool isInTaiwanZone121(const Geodetic& g)
{
    // A box around Taiwan's main island with its offshore islets (Green Island, Orchid Island,
    // Xiaoliuqiu, Guishan, Pengjia at 25.63 N 122.08 E). Its west edge, 119.9 E, lies in the
    // strait between Taiwan's west coast (about 120.03 E at its westernmost) and Penghu (119.3 to
    // 119.75 E), which uses TM2 zone 119 (EPSG:3825). Kinmen (118.2 to 118.5 E) lies west of it,
    // and Matsu (from 25.9 N) north of its north edge, 25.7 N; both use zone 119 as well.
    return g.lonDeg >= 119.9 && g.lonDeg <= 122.2 && g.latDeg >= 21.8 && g.latDeg <= 25.7;
}

int defaultEpsgFor(std::span<const Geodetic> points)
{
    if (points.empty())
        throw std::invalid_argument("defaultEpsgFor: points must not be empty");
    // Mean latitude, and circular mean longitude, so that a field on the antimeridian does not
    // average to 0 E.
    double latSum = 0.0, sinSum = 0.0, cosSum = 0.0;
    for (const Geodetic& p : points) {
        const double lon = p.lonDeg * std::numbers::pi / 180.0;
        latSum += p.latDeg;
        sinSum += std::sin(lon);
        cosSum += std::cos(lon);
    }
    const Geodetic centroid{latSum / static_cast<double>(points.size()),
                            std::atan2(sinSum, cosSum) * 180.0 / std::numbers::pi, 0.0};
    return isInTaiwanZone121(centroid) ? kEpsgTwd97Tm2 : utmEpsgFor(centroid);
}

Expected<int> parseEpsg(const QString& text)
{
    QString digits = text.trimmed();
    if (digits.startsWith(QLatin1String("EPSG:"), Qt::CaseInsensitive))
        digits = digits.mid(5).trimmed();
    bool ok = false;
    const int code = digits.toInt(&ok);
    const bool allDigits = !digits.isEmpty() && std::all_of(digits.cbegin(), digits.cend(), [](QChar c) {
        return c >= QLatin1Char('0') && c <= QLatin1Char('9');
    });
    if (!ok || !allDigits || code <= 0)
        return fail(Error::Kind::Parse,
                    QCoreApplication::translate("sp::Crs",
                                                "\"%1\" is not an EPSG code; expected \"EPSG:3826\" or "
                                                "\"3826\"")
                        .arg(text));
    return code;
}

QString projVersion()
{
    return QString::fromLatin1(proj_info().release).section(u' ', 1, 1);
}

}  // namespace sp
