#pragma once

#include "common/error.h"
#include "mission/mission.h"

#include <QByteArray>
#include <QJsonObject>
#include <QString>

#include <array>
#include <vector>

namespace sp {

/// Identifies a StripPilot mission file ("format" key).
inline constexpr const char* kMissionFormatName = "strippilot-mission";
/// Version of the mission file format written by this build; see docs/mission-format.md. Version 2
/// holds the path in columns (knots, velocities, segment times) and adds the rows' pairing, the
/// route, the turns and the reverse legs; version 1 files (an object per knot and per segment)
/// are still read. The "controller" and "simulation" sections carry their own version numbers;
/// a file without them (written before they existed) reads with Tuning's defaults.
inline constexpr int kMissionFormatVersion = 2;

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

/// The gains as the mission file's "controller.gains" object (and `simulate --json`'s "gains"):
/// C1, h, k (1/s), rho_bar (m/s^2), phi (m/s), and the baselines' and low-speed keys with their
/// units in the name (docs/mission-format.md).
[[nodiscard]] QJsonObject gainsToJson(const ControllerParams& gains);
/// The "controller" section: {"version": 1, "name": "bsmc", "gains": {...}}.
[[nodiscard]] QJsonObject controllerSectionToJson(const Tuning& tuning);
/// The "simulation" section: {"version": 1, "model": {mass_kg, ...}, "disturbances": {ideal, ...}}.
[[nodiscard]] QJsonObject simulationSectionToJson(const Tuning& tuning);
/// Reads the "controller" and "simulation" sections of a mission file's top-level object over
/// Tuning's defaults (a section or key left out keeps its default, as in files written before
/// the sections existed). Unknown keys, values out of range and a section version newer than this
/// build reads are errors naming `source` and the key.
[[nodiscard]] Expected<Tuning> tuningFromJson(const QJsonObject& json, const QString& source);

/// The whole mission as a versioned JSON document (format version 2, docs/mission-format.md):
/// format, version, CRS, origin, settings, the anchors and their pairing into rows, the route, the
/// turns, the knots (position and velocity, local frame), the segments (time, role, row, reverse
/// legs) and the check report, all as columns.
[[nodiscard]] QByteArray missionToJson(const Mission& mission);
/// The same with `tuning` in place of mission.tuning (the desktop app's document keeps its tuning
/// apart from the plan, since a gain change does not re-plan).
[[nodiscard]] QByteArray missionToJson(const Mission& mission, const Tuning& tuning);

/// The path a mission file stored, to compare with the one re-planned from its anchors and
/// settings. Local frame, SI units.
struct StoredPath {
    /// Version 2: the knots' positions and velocities (N+1) and the segment times (N).
    std::vector<Eigen::Vector2d> knots, velocities;
    std::vector<double> times;
    /// Version 1: the segments' coefficients as stored.
    std::vector<SplineSegment> segments;
    /// Version 2: the anchors of each row (start, end), as paired when the file was written.
    std::vector<std::array<int, 2>> rows;
    /// False if the stored path is missing or malformed (it is then reported as differing).
    bool readable = false;
};

/// A mission file as read, before re-planning.
struct MissionFileContents {
    int version = 0;
    AnchorSet anchors;
    MissionSettings settings;  ///< over legacyMissionSettings(): what a key left out meant in version 1
    Tuning tuning;             ///< the "controller" and "simulation" sections (defaults where left out)
    StoredPath path;
};

/// The first half of loading: parses the JSON, checks format and version, reads anchors and
/// settings (strictly: errors name the file and the key) and the stored path (leniently: a broken
/// path only makes it "differ").
[[nodiscard]] Expected<MissionFileContents> readMissionFile(const QByteArray& json, const QString& source);

/// The second half: plans the contents again with buildMission and compares: if the stored path
/// differs from the re-planned one by more than 1 um (positions), 1 um/s (velocities) or 1 us
/// (times), or the stored rows from the re-paired ones, a warning says so (naming `source`) and the
/// re-planned mission is used.
[[nodiscard]] Expected<Mission> replanMission(MissionFileContents contents, const QString& source);

/// Writes the mission atomically (QSaveFile): a failed write leaves an existing file untouched.
[[nodiscard]] Expected<void> saveMission(const Mission& mission, const QString& path);
/// The same with `tuning` in place of mission.tuning.
[[nodiscard]] Expected<void> saveMission(const Mission& mission, const Tuning& tuning, const QString& path);

/// Reads a mission file of version 1 or 2: readMissionFile, then replanMission. Errors name the file
/// and the JSON key; a newer version than kMissionFormatVersion is refused.
[[nodiscard]] Expected<Mission> loadMission(const QString& path);
/// As loadMission, from bytes; `source` names them in messages.
[[nodiscard]] Expected<Mission> missionFromJson(const QByteArray& json, const QString& source);

}  // namespace sp
