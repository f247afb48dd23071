#pragma once

#include "common/error.h"
#include "mission/mission.h"

#include <QByteArray>
#include <QString>

namespace sp {

/// The robot's trajectory: the planned spline sampled every `periodS` seconds from t = 0 to its
/// end (the end always included), one row per sample, as CSV with a header line.
///
/// Columns (docs/desktop-app.md, "Trajectory CSV"): t_s, x_m, y_m (local frame), easting_m,
/// northing_m (mission CRS), lat_deg, lon_deg (WGS-84), heading_rad (counter-clockwise from grid
/// east), speed_mps, curvature_1pm (left positive), segment (0-based), role (row|turn), row
/// (0-based row the segment lies on or leaves). Numbers use '.' whatever the locale.
///
/// Fails (Error::Kind::Invalid) if `periodS` is not finite and positive or the path is empty, and
/// (Error::Kind::Crs) if a point does not transform back to WGS-84.
[[nodiscard]] Expected<QByteArray> trajectoryCsv(const Mission& mission, double periodS = 0.1);

/// trajectoryCsv written through QSaveFile: a failed write leaves an existing file as it was.
/// Error::Kind::Io names the file.
[[nodiscard]] Expected<void> writeTrajectoryCsv(const Mission& mission, const QString& path, double periodS = 0.1);

}  // namespace sp
