#pragma once

// Shared plumbing of the strippilot-cli subcommands: option parsing, value parsing with clear
// messages, and output. Every subcommand is `int runX(const QStringList& args)`; it returns the
// process exit code (0 ok, 1 bad input or failed work, 2 bad usage).

#include "common/error.h"
#include "mission/mission.h"
#include "plan/path_planner.h"

#include <Eigen/Core>
#include <QCommandLineParser>
#include <QCoreApplication>
#include <QJsonObject>
#include <QString>
#include <QStringList>

#include <memory>
#include <optional>
#include <vector>

namespace sp::cli {

inline constexpr int kExitOk = 0;
inline constexpr int kExitFailure = 1;
inline constexpr int kExitUsage = 2;

int runImport(const QStringList& args);
int runUTurn(const QStringList& args);
int runSpline(const QStringList& args);
int runPlan(const QStringList& args);
int runSimulate(const QStringList& args);
int runCompare(const QStringList& args);

/// The application object: a QApplication on the offscreen platform (unless QT_QPA_PLATFORM is
/// set) for `simulate --plots`, whose plots are widgets; a QCoreApplication for everything else.
std::unique_ptr<QCoreApplication> makeApplication(int& argc, char** argv);

/// Sets up `parser` for a subcommand: its synopsis and description (shown by --help) and -h/--help.
void setUpParser(QCommandLineParser& parser, const QString& synopsis, const QString& description);

/// Parses the subcommand's arguments (args[0] is the subcommand name). Returns an exit code if the
/// command should stop now (--help printed: kExitOk; bad usage reported: kExitUsage).
std::optional<int> parseOrExit(QCommandLineParser& parser, const QStringList& args);

/// "strippilot-cli: error: <message>" on stderr. Returns kExitFailure.
int reportError(const Error& error);
/// Usage error on stderr with a hint to --help. Returns kExitUsage.
int reportUsage(const QString& command, const QString& message);

/// The value of a `--crs EPSG:N` option, if given: nullopt when the option is absent, an error
/// naming the text when it is not an EPSG code.
Expected<std::optional<int>> optionalEpsg(const QCommandLineParser& parser);

/// --path-style paper-spline|straight-rows (plan, simulate, compare).
void addPathStyleOption(QCommandLineParser& parser, const QString& help);
/// The style --path-style names, or nullopt when the option is absent; an unknown name is an error
/// naming the option, the text and the accepted names.
Expected<std::optional<PathStyle>> readPathStyle(const QCommandLineParser& parser);

/// --anchor-order geometry|driving, --row-order survey|serpentine|skip:K|auto and --no-reverse
/// (plan, and wherever a mission is planned from anchors).
void addRouteOptions(QCommandLineParser& parser);
/// Applies the route options that are set to `settings`. `--anchor-order driving` alone also makes
/// the row order "survey" (the rows driven as listed, today's meaning); with --row-order both hold.
/// Unknown names are errors naming the option, the text and the accepted names.
Expected<void> applyRouteOptions(const QCommandLineParser& parser, MissionSettings& settings);

/// "X,Y" -> vector. The message names the option and what was expected.
Expected<Eigen::Vector2d> parseVec2(const QString& option, const QString& text, const QString& unit);
/// "1.5,2,3" -> numbers.
Expected<std::vector<double>> parseNumberList(const QString& option, const QString& text, const QString& unit);
/// The value of option --`name` as a whole number in [lo, hi]; the message names the option, the
/// range and the text given.
Expected<long long> parseWholeNumber(const QCommandLineParser& parser, const QString& name, long long lo, long long hi);
/// One finite number.
Expected<double> parseNumber(const QString& option, const QString& text, const QString& unit);

/// Writes `json` to stdout, indented, with a final newline.
void printJson(const QJsonObject& json);
/// Writes a line to stdout.
void printLine(const QString& line);
/// Writes a warning to stderr: "strippilot-cli: warning: <line>".
void printWarning(const QString& line);
/// Writes progress or status to stderr: "strippilot-cli: <line>" (not a warning).
void printProgress(const QString& line);

}  // namespace sp::cli
