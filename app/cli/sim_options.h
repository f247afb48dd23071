#pragma once

// The options that `simulate` and `compare` share: where the mission comes from, its timing, the
// disturbances, the controller and its gains, and the seed. docs/simulate-cli.md documents them.

#include "control/controller.h"
#include "mission/mission.h"
#include "sim/sim_config.h"

#include <QCommandLineParser>
#include <QString>

#include <expected>
#include <optional>
#include <utility>

namespace sp::cli {

/// A failed read: the message is already on stderr; the value is the exit code (1 or 2).
using ExitCode = int;
template <typename T>
using OrExit = std::expected<T, ExitCode>;

/// Like setUpParser, but with --help and -? only: `-h` is the BSMC gain h here, and with
/// single-dash long options `-h X` reads as `--h X`.
void setUpSimulationParser(QCommandLineParser& parser, const QString& synopsis, const QString& description);

/// --mission FILE | --demo.
void addMissionOptions(QCommandLineParser& parser);
/// --segment-time T | --row-speed V --turn-speed V, and --path-style STYLE.
void addTimingOptions(QCommandLineParser& parser);
/// --controller NAME (if withController) and --C1, --h, --k, --rho, --phi.
void addControllerOptions(QCommandLineParser& parser, bool withController);
/// --ideal, --estimator, --gnss-noise, --heading-noise, --latency, --mismatch, --slope, --offset, --seed.
void addDisturbanceOptions(QCommandLineParser& parser);

/// A mission to simulate and what to call it in titles ("demo" or the file's name).
struct MissionSource {
    Mission mission;
    QString name;
};

/// Loads the mission file (loadMission) or the embedded demo.
OrExit<MissionSource> readMission(const QCommandLineParser& parser, const QString& command);

/// The timing the flags ask for on top of `base`, or nullopt if no timing flag is given. As
/// `plan`: --segment-time sets one time for every segment; --row-speed and --turn-speed switch to
/// speeds, a speed not given keeping base's.
OrExit<std::optional<Timing>> readTiming(const QCommandLineParser& parser, const QString& command, const Timing& base);

/// The two timings `compare` runs: the paper's, one time for every segment (--segment-time,
/// default 40 s), and by speeds (--row-speed, --turn-speed, default 0.5 and 0.3 m/s).
OrExit<std::pair<Timing, Timing>> readComparisonTimings(const QCommandLineParser& parser);

/// Plans `mission` again with another timing (and path style, if given): its anchors and settings,
/// with `timing` and `style`.
OrExit<Mission> replan(const Mission& mission, const Timing& timing, std::optional<PathStyle> style = {});

/// --path-style, if given (an unknown name is reported: exit code 1).
OrExit<std::optional<PathStyle>> readPathStyleOption(const QCommandLineParser& parser);

/// The controller (--controller, else `base`: the mission file's) and its gains (`base`, the
/// mission file's or Table I's, then the flags).
OrExit<ControllerKind> readControllerKind(const QCommandLineParser& parser, ControllerKind base = ControllerKind::Bsmc);
OrExit<ControllerParams> readControllerParams(const QCommandLineParser& parser, const ControllerParams& base = {});

/// The simulation config: the mission's simulation section (mission.tuning.simulation: the
/// default disturbance set unless its file says otherwise), all disturbances off with --ideal,
/// then each disturbance flag; the mission's footprint applied (SimConfig::applyFootprint).
OrExit<SimConfig> readSimConfig(const QCommandLineParser& parser, const Mission& mission);

/// "default disturbances", "no disturbances (--ideal)", "the mission's disturbances", or one of
/// them with the flags that changed it, e.g. "default disturbances, GNSS noise 0 m, latency 0.1 s".
[[nodiscard]] QString disturbanceSummary(const QCommandLineParser& parser, const Tuning& base = {});

/// "T = 40 s per segment" or "rows 0.5 m/s, turns 0.3 m/s".
[[nodiscard]] QString timingSummary(const Timing& timing);

/// "BSMC (C1 = 2, h = 3, k = 1, rho = 0.05, Phi = 0.05)", "pure pursuit", ...
[[nodiscard]] QString controllerSummary(ControllerKind kind, const ControllerParams& params);

}  // namespace sp::cli
