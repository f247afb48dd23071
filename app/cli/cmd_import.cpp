// strippilot-cli import: read surveyed anchors, project them into the plane CRS, and show which
// anchors make which row.

#include "cli_common.h"

#include "field/row_pairing.h"
#include "geo/anchor_import.h"
#include "geo/crs.h"

#include <QJsonArray>

#include <cmath>

namespace sp::cli {

int runImport(const QStringList& args)
{
    QCommandLineParser parser;
    setUpParser(parser, QStringLiteral("import FILE [--crs EPSG:N] [--anchor-order geometry|driving] [--json]"),
                QStringLiteral("Reads surveyed anchor points from a CSV, GeoJSON, GPX (waypoints) or KML (placemarks)\n"
                               "file and projects them into a plane CRS: TWD97 / TM2 zone 121 (EPSG:3826) when they\n"
                               "lie in Taiwan, otherwise the UTM zone of their centroid, unless --crs says otherwise.\n"
                               "CSV columns are found by header: lat/latitude, lon/lng/long/longitude, alt/height/h,\n"
                               "name/id, fix/quality; or easting/northing, whose CRS --crs must then give. A row may\n"
                               "be drawn as a line (GeoJSON or KML LineString, GPX route): its first and last vertex.\n"
                               "Then shows the rows the anchors make (\"row 3: r3s -> r3e\"): paired by their line,\n"
                               "their names and their geometry in any survey order, or as consecutive pairs in\n"
                               "driving order with --anchor-order driving (docs/row-pairing.md)."));
    parser.addPositionalArgument(QStringLiteral("FILE"), QStringLiteral("Anchor file (.csv, .geojson, .gpx, .kml)."));
    parser.addOption({QStringLiteral("crs"), QStringLiteral("Plane CRS, e.g. EPSG:3826 (also the CRS of easting/northing CSV columns)."),
                      QStringLiteral("EPSG:N")});
    parser.addOption({QStringLiteral("anchor-order"),
                      QStringLiteral("How anchors pair into rows: geometry (any survey order, the default) or driving "
                                     "(consecutive pairs as listed)."),
                      QStringLiteral("ORDER"), QStringLiteral("geometry")});
    parser.addOption({QStringLiteral("json"), QStringLiteral("Print JSON: crs, anchors (name, lat, lon, alt, fix, easting, "
                                                             "northing), rows (row, start, end) or rows_error, warnings.")});
    if (auto exit = parseOrExit(parser, args))
        return *exit;

    const QStringList files = parser.positionalArguments();
    if (files.size() != 1)
        return reportUsage(args[0], QStringLiteral("expected exactly one anchor FILE"));

    auto crsOption = optionalEpsg(parser);
    if (!crsOption)
        return reportError(crsOption.error());
    std::optional<int> epsg = *crsOption;
    const auto anchorOrder = anchorOrderFromString(parser.value(QStringLiteral("anchor-order")));
    if (!anchorOrder)
        return reportUsage(args[0], QStringLiteral("--anchor-order must be geometry or driving, not '%1'")
                                        .arg(parser.value(QStringLiteral("anchor-order"))));

    auto set = importAnchors(files[0], AnchorImportOptions{epsg});
    if (!set)
        return reportError(set.error());

    std::vector<Geodetic> geodetic;
    for (const Anchor& a : set->anchors)
        geodetic.push_back(a.position);
    if (!epsg)
        epsg = defaultEpsgFor(geodetic);
    auto crs = CrsTransformer::forEpsg(*epsg);
    if (!crs)
        return reportError(crs.error());
    std::vector<Projected> projected(geodetic.size());
    if (auto ok = crs->forward(geodetic, projected); !ok)
        return reportError(ok.error());

    // The rows, in a local frame at the anchors' centroid (as plan uses); an anchor set that does
    // not pair into rows is still imported, and the reason is shown.
    Projected centroid{0.0, 0.0};
    for (const Projected& p : projected) {
        centroid.easting += p.easting / static_cast<double>(projected.size());
        centroid.northing += p.northing / static_cast<double>(projected.size());
    }
    const LocalFrame frame{Projected{std::round(centroid.easting), std::round(centroid.northing)}};
    std::vector<LocalAnchor> local;
    local.reserve(set->anchors.size());
    for (std::size_t i = 0; i < set->anchors.size(); ++i)
        local.push_back({frame.toLocal(projected[i]), set->anchors[i].name, set->anchors[i].source,
                         set->anchors[i].rowFeature});
    const auto pairing = pairRows(local, *anchorOrder);

    if (parser.isSet(QStringLiteral("json"))) {
        QJsonArray anchors;
        for (std::size_t i = 0; i < set->anchors.size(); ++i) {
            const Anchor& a = set->anchors[i];
            anchors.append(QJsonObject{{QStringLiteral("name"), a.name},
                                       {QStringLiteral("lat"), a.position.latDeg},
                                       {QStringLiteral("lon"), a.position.lonDeg},
                                       {QStringLiteral("alt"), a.position.heightM},
                                       {QStringLiteral("fix"), toString(a.fix)},
                                       {QStringLiteral("easting"), projected[i].easting},
                                       {QStringLiteral("northing"), projected[i].northing}});
        }
        QJsonObject json{{QStringLiteral("crs"), crs->authorityCode()},
                         {QStringLiteral("anchors"), anchors},
                         {QStringLiteral("anchor_order"), toString(*anchorOrder)},
                         {QStringLiteral("warnings"), QJsonArray::fromStringList(set->warnings + set->fixNotes)}};
        if (pairing) {
            QJsonArray rows;
            for (std::size_t k = 0; k < pairing->rows.size(); ++k)
                rows.append(QJsonObject{{QStringLiteral("row"), static_cast<int>(k + 1)},
                                        {QStringLiteral("start"), pairing->rows[k].startName},
                                        {QStringLiteral("end"), pairing->rows[k].endName},
                                        {QStringLiteral("length_m"), pairing->rows[k].length()}});
            json.insert(QStringLiteral("rows"), rows);
        } else {
            json.insert(QStringLiteral("rows_error"), pairing.error().toString());
        }
        printJson(json);
        return kExitOk;
    }

    printLine(QStringLiteral("%1: %2 anchors, projected to %3 (%4)")
                  .arg(files[0])
                  .arg(set->anchors.size())
                  .arg(crs->authorityCode(), crs->name()));
    printLine(QStringLiteral("%1 %2 %3 %4 %5 %6 %7")
                  .arg(QStringLiteral("name"), -10)
                  .arg(QStringLiteral("lat (deg)"), 14)
                  .arg(QStringLiteral("lon (deg)"), 15)
                  .arg(QStringLiteral("alt (m)"), 8)
                  .arg(QStringLiteral("E (m)"), 14)
                  .arg(QStringLiteral("N (m)"), 14)
                  .arg(QStringLiteral("fix")));
    for (std::size_t i = 0; i < set->anchors.size(); ++i) {
        const Anchor& a = set->anchors[i];
        printLine(QStringLiteral("%1 %2 %3 %4 %5 %6 %7")
                      .arg(a.name, -10)
                      .arg(a.position.latDeg, 14, 'f', 9)
                      .arg(a.position.lonDeg, 15, 'f', 9)
                      .arg(a.position.heightM, 8, 'f', 3)
                      .arg(projected[i].easting, 14, 'f', 3)
                      .arg(projected[i].northing, 14, 'f', 3)
                      .arg(toString(a.fix)));
    }
    if (pairing) {
        printLine(QStringLiteral("%1 rows (%2 pairing):").arg(pairing->rows.size()).arg(toString(*anchorOrder)));
        for (const QString& line : pairing->lines)
            printLine(QStringLiteral("  ") + line);
    }
    for (const QString& w : set->warnings + set->fixNotes)
        printWarning(w);
    if (!pairing)
        printWarning(QStringLiteral("the anchors do not pair into rows: %1").arg(pairing.error().toString()));
    return kExitOk;
}

}  // namespace sp::cli
