#include "mission/mission.h"

#include "geo/crs.h"
#include "plan/plan_cache.h"

#include <cmath>

#include <QCoreApplication>

namespace sp {

QStringList Mission::allWarnings() const
{
    QStringList all = anchors.warnings;
    all += path.warnings;
    for (const PathFinding& f : report.findings)
        if (f.severity == PathFinding::Severity::Warning)
            all += f.message;
    return all;
}

namespace {

Projected centroidRounded(const std::vector<Projected>& points)
{
    double e = 0.0;
    double n = 0.0;
    for (const Projected& p : points) {
        e += p.easting;
        n += p.northing;
    }
    const double count = static_cast<double>(points.size());
    return {std::round(e / count), std::round(n / count)};
}

}  // namespace

MissionSettings legacyMissionSettings()
{
    MissionSettings s;
    s.pathStyle = PathStyle::PaperSpline;
    s.anchorOrder = AnchorOrder::Driving;
    s.rowOrder = RowOrder{RowOrder::Kind::Survey, 1};
    return s;
}

namespace {

// An anchor surveyed without an RTK fixed solution is a warning of the plan (issue 11, item 8): a
// float or DGPS fix may lie decimetres off, more than the clearance a wheel keeps beside its bed
// (READING-NOTES §3: 13 cm with Tables I and II). Placed at the anchor, with its row.
void addFixWarnings(Mission& m, const AnchorSet& anchors, const std::vector<LocalAnchor>& local)
{
    const double clearance = wheelClearance(m.settings.field, m.settings.vehicle);
    for (std::size_t i = 0; i < anchors.anchors.size(); ++i) {
        const Anchor& a = anchors.anchors[i];
        if (a.fix != FixQuality::RtkFloat && a.fix != FixQuality::Dgps && a.fix != FixQuality::Single)
            continue;
        int row = -1;
        for (std::size_t r = 0; r < m.pairing.anchorIndex.size(); ++r)
            for (int end : m.pairing.anchorIndex[r])
                if (end == static_cast<int>(i))
                    row = static_cast<int>(r);
        PathFinding f;
        f.severity = PathFinding::Severity::Warning;
        f.kind = PathFinding::Kind::AnchorNotFixed;
        f.message = QCoreApplication::translate(
                        "sp::Mission",
                        "Anchor %1 (%2) was surveyed as %3, not RTK fixed: it may lie decimetres off, more than the "
                        "%4 cm a wheel keeps beside its bed. Survey it again with an RTK fixed solution.")
                        .arg(a.name, a.source, fixDisplayName(a.fix))
                        .arg(clearance * 100.0, 0, 'f', 0);
        f.position = local[i].position;
        f.row = row;
        m.report.findings.push_back(std::move(f));
    }
}

}  // namespace

Expected<Mission> buildMission(AnchorSet anchors, const MissionSettings& settings, PlanCache* cache)
{
    if (anchors.anchors.empty())
        return fail(Error::Kind::Invalid, QCoreApplication::translate("sp::MissionFile", "No anchors to plan with."),
                    anchors.sourceFile);
    if (auto ok = validate(settings.field); !ok)
        return std::unexpected(ok.error());
    if (auto ok = validate(settings.vehicle); !ok)
        return std::unexpected(ok.error());

    Mission m;
    m.settings = settings;

    std::vector<Geodetic> geodetic;
    geodetic.reserve(anchors.anchors.size());
    for (const Anchor& a : anchors.anchors)
        geodetic.push_back(a.position);

    if (!m.settings.epsg)
        m.settings.epsg = defaultEpsgFor(geodetic);
    auto crs = CrsTransformer::forEpsg(*m.settings.epsg);
    if (!crs)
        return std::unexpected(crs.error());
    m.crsName = crs->name();

    m.projected.resize(geodetic.size());
    if (auto ok = crs->forward(geodetic, m.projected); !ok)
        return std::unexpected(ok.error());
    if (!m.settings.origin)
        m.settings.origin = centroidRounded(m.projected);

    const LocalFrame frame{*m.settings.origin};
    std::vector<LocalAnchor> local;
    local.reserve(anchors.anchors.size());
    for (std::size_t i = 0; i < anchors.anchors.size(); ++i)
        local.push_back({frame.toLocal(m.projected[i]), anchors.anchors[i].name, anchors.anchors[i].source,
                         anchors.anchors[i].rowFeature});

    auto pairing = pairRows(local, m.settings.anchorOrder);
    if (!pairing)
        return std::unexpected(pairing.error());
    const std::vector<Row>& rows = pairing->rows;
    auto field = FieldModel::fromRows(rows, m.settings.field);
    if (!field)
        return std::unexpected(field.error());
    PlanOptions options;
    options.style = m.settings.pathStyle;
    options.vehicle = m.settings.vehicle;
    options.rowOrder = m.settings.rowOrder;
    auto path = planPath(rows, m.settings.field, m.settings.timing, options, cache);
    if (!path)
        return std::unexpected(path.error());

    m.pairing = std::move(*pairing);
    m.field = std::move(*field);
    m.path = std::move(*path);
    m.report = checkPath(m.path, m.field, m.settings.vehicle, {}, cache ? &cache->checks : nullptr);
    addFixWarnings(m, anchors, local);
    m.anchors = std::move(anchors);
    return m;
}

}  // namespace sp
