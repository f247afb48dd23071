#pragma once

#include "geo/coordinates.h"

#include <QString>
#include <QStringList>

#include <optional>
#include <vector>

namespace sp {

/// RTK solution quality of a surveyed point, as far as the file says.
enum class FixQuality { Unknown, RtkFixed, RtkFloat, Dgps, Single };

/// "rtk-fixed", "rtk-float", "dgps", "single" or "unknown": the token files and the CLI use.
[[nodiscard]] QString toString(FixQuality q);
/// The fix quality for people, translated: "RTK fixed", "RTK float", "DGPS", "single", "unknown".
[[nodiscard]] QString fixDisplayName(FixQuality q);
/// Accepts the names above, case-insensitively, plus common aliases: "fixed"/"rtk"/"4" for
/// rtk-fixed, "float"/"5" for rtk-float, "dgps"/"dgnss"/"2" for dgps, "single"/"gps"/"autonomous"/"1"
/// for single (the numbers are NMEA GGA fix qualities). Returns nullopt if not recognised.
[[nodiscard]] std::optional<FixQuality> parseFixQuality(const QString& text);

/// One surveyed anchor point.
struct Anchor {
    QString name;
    Geodetic position;                ///< WGS-84; degrees, ellipsoidal height in metres
    FixQuality fix = FixQuality::Unknown;
    QString source;                   ///< where it came from, for messages: "anchors.csv:3", "track.gpx: waypoint 2"
    /// Anchors made from one line feature (a row drawn as a LineString: its first and last vertex,
    /// in that order) share this number, counted from 0 in file order; -1 for a point feature.
    int rowFeature = -1;
};

/// The result of an import: every anchor of the file, in file order, or nothing.
struct AnchorSet {
    std::vector<Anchor> anchors;
    QStringList warnings;             ///< e.g. "anchors.csv: no anchor carries a fix quality, ..."
    /// One line per anchor whose fix is known and not RTK fixed, e.g. "anchors.csv:4: p7 is
    /// rtk-float, not rtk-fixed": the import's account (strippilot-cli import prints it); a
    /// planned mission reports these anchors as warnings of its checks instead (buildMission).
    QStringList fixNotes;
    QString sourceFile;               ///< the file name as given
    std::optional<int> sourceEpsg;    ///< set when the file held easting/northing in this CRS
};

}  // namespace sp
