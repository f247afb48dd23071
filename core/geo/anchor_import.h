#pragma once

#include "common/error.h"
#include "geo/anchor.h"

#include <QByteArray>
#include <QString>

#include <optional>

namespace sp {

struct AnchorImportOptions {
    /// CRS of easting/northing columns in a CSV file. Required when the CSV has easting and
    /// northing instead of lat and lon; ignored otherwise.
    std::optional<int> csvEpsg;
};

/// Imports anchors from a CSV, GeoJSON, GPX (waypoints and routes) or KML (placemarks) file through
/// GDAL/OGR. The format is chosen from the file content and extension.
///
/// CSV columns are found by header name, case-insensitively: lat/latitude, lon/lng/long/longitude,
/// alt/alt_m/height/h/ele/elevation, name/id, fix/quality; or easting/e/x and northing/n/y with
/// `options.csvEpsg`. Other formats take name, elevation and a fix/quality property (GPX <fix>)
/// where present. A feature is a Point (one anchor) or a LineString, a row drawn as a line (GPX: a
/// route): two anchors, its first and last vertex, named "<name> start" and "<name> end" and
/// sharing Anchor::rowFeature (docs/geodesy.md).
///
/// The anchors are returned in file order; which make which row is the row pairing's business
/// (field/row_pairing.h), which also names an anchor without a partner. A file must hold at least
/// two anchors.
///
/// All or nothing: on any error nothing is returned, and the Error names the file, the line
/// (CSV) or feature, the column, and what was expected. Errors: unreadable file, unknown format,
/// missing column, not a number, latitude outside [-90, 90] or longitude outside [-180, 180],
/// a feature neither Point nor LineString, a line without two distinct ends, a point duplicating
/// an earlier one (same position within 1 mm or same name), too few anchors. Anchors that are not
/// rtk-fixed are imported with a warning. Time and memory are linear in the file.
[[nodiscard]] Expected<AnchorSet> importAnchors(const QString& path, const AnchorImportOptions& options = {});

/// As importAnchors, but from bytes in memory (e.g. an embedded resource). `displayName` is used
/// in messages and its extension picks the format (".csv", ".geojson"/".json", ".gpx", ".kml").
[[nodiscard]] Expected<AnchorSet> importAnchorsFromBytes(const QByteArray& data, const QString& displayName,
                                                         const AnchorImportOptions& options = {});

/// The GDAL library's version at run time, e.g. "3.6.2" (for About and problem reports).
[[nodiscard]] QString gdalVersion();

}  // namespace sp
