#pragma once

#include "common/error.h"
#include "mission/mission.h"

#include <QByteArray>
#include <QJsonObject>
#include <QString>

namespace sp {

/// Identifies a StripPilot mission file ("format" key).
inline constexpr const char* kMissionFormatName = "strippilot-mission";
/// Version of the mission file format written by this build; see docs/mission-format.md.
inline constexpr int kMissionFormatVersion = 1;

/// The path-check report as JSON: row_deviation_max_m, min_radius_m, min_radius_t_s,
/// vehicle_min_radius_m, min_lane_margin_m, wheel_on_bed_m, headland_ok, errors, warnings, and
/// the details (per row, per wheel). Keys and units: docs/mission-format.md.
[[nodiscard]] QJsonObject reportToJson(const PathReport& report);

/// Settings as JSON: {"crs", "origin", "field", "vehicle", "timing"} (docs/mission-format.md).
[[nodiscard]] QJsonObject settingsToJson(const MissionSettings& settings);

/// Reads the keys present in `json` over `base` (keys left out keep base's value). Unknown keys are
/// errors, so typos are caught. `source` names the file in messages, with the key path
/// ("field.w_f_m: expected a number of metres").
[[nodiscard]] Expected<MissionSettings> settingsFromJson(const QJsonObject& json, const MissionSettings& base,
                                                         const QString& source);

/// Reads a settings file (the "field" file of `strippilot-cli plan --field`).
[[nodiscard]] Expected<MissionSettings> loadSettings(const QString& path, const MissionSettings& base = {});

/// The whole mission as a versioned JSON document: format, version, CRS, origin, anchors, the
/// generated points and their origin, segment roles and times, spline coefficients (local frame),
/// field and vehicle parameters, timing and the check report.
[[nodiscard]] QByteArray missionToJson(const Mission& mission);

/// Writes the mission atomically (QSaveFile): a failed write leaves an existing file untouched.
[[nodiscard]] Expected<void> saveMission(const Mission& mission, const QString& path);

/// Reads a mission file: checks format and version, reads anchors and settings, and re-plans with
/// buildMission. If the stored spline differs from the re-planned one by more than 1 um, a warning
/// says so and the re-planned path is used. Errors name the file and the JSON key.
[[nodiscard]] Expected<Mission> loadMission(const QString& path);
/// As loadMission, from bytes; `source` names them in messages.
[[nodiscard]] Expected<Mission> missionFromJson(const QByteArray& json, const QString& source);

}  // namespace sp
