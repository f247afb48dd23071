// strippilot-cli import: read surveyed anchors and project them into the plane CRS.

#include "cli_common.h"

#include "geo/anchor_import.h"
#include "geo/crs.h"

#include <QJsonArray>

namespace sp::cli {

int runImport(const QStringList& args)
{
    QCommandLineParser parser;
    setUpParser(parser, QStringLiteral("import FILE [--crs EPSG:N] [--json]"),
                QStringLiteral("Reads surveyed anchor points from a CSV, GeoJSON, GPX (waypoints) or KML (placemarks)\n"
                               "file and projects them into a plane CRS: TWD97 / TM2 zone 121 (EPSG:3826) when they\n"
                               "lie in Taiwan, otherwise the UTM zone of their centroid, unless --crs says otherwise.\n"
                               "CSV columns are found by header: lat/latitude, lon/lng/long/longitude, alt/height/h,\n"
                               "name/id, fix/quality; or easting/northing, whose CRS --crs must then give."));
    parser.addPositionalArgument(QStringLiteral("FILE"), QStringLiteral("Anchor file (.csv, .geojson, .gpx, .kml)."));
    parser.addOption({QStringLiteral("crs"), QStringLiteral("Plane CRS, e.g. EPSG:3826 (also the CRS of easting/northing CSV columns)."),
                      QStringLiteral("EPSG:N")});
    parser.addOption({QStringLiteral("json"), QStringLiteral("Print JSON: crs, anchors (name, lat, lon, alt, fix, easting, northing), warnings.")});
    if (auto exit = parseOrExit(parser, args))
        return *exit;

    const QStringList files = parser.positionalArguments();
    if (files.size() != 1)
        return reportUsage(args[0], QStringLiteral("expected exactly one anchor FILE"));

    auto crsOption = optionalEpsg(parser);
    if (!crsOption)
        return reportError(crsOption.error());
    std::optional<int> epsg = *crsOption;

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
        printJson(QJsonObject{{QStringLiteral("crs"), crs->authorityCode()},
                              {QStringLiteral("anchors"), anchors},
                              {QStringLiteral("warnings"), QJsonArray::fromStringList(set->warnings)}});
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
    for (const QString& w : set->warnings)
        printWarning(w);
    return kExitOk;
}

}  // namespace sp::cli
