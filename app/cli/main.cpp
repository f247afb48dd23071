// strippilot-cli: the headless front end of StripPilot's planning core.

#include "cli_common.h"

#include <QCoreApplication>
#include <QTextStream>

#include <cstdio>

namespace sp::cli {
int runRobotSim(const QStringList& args);  // cmd_robot_sim.cpp
int runUpload(const QStringList& args);    // cmd_upload.cpp
}  // namespace sp::cli

namespace {

struct Command {
    const char* name;
    int (*run)(const QStringList&);
    const char* summary;
};

constexpr Command kCommands[] = {
    {"import", sp::cli::runImport, "read surveyed anchors (CSV, GeoJSON, GPX, KML) and project them"},
    {"uturn", sp::cli::runUTurn, "the Table III U-turn points between two rows"},
    {"spline", sp::cli::runSpline, "the clamped time-parameterized cubic spline through points"},
    {"plan", sp::cli::runPlan, "plan a mission from anchors, check it and write the mission file"},
    {"simulate", sp::cli::runSimulate, "simulate a controller on a mission: metrics, time series, plots"},
    {"compare", sp::cli::runCompare, "all four controllers on a mission at two timings, as a markdown table"},
    {"upload", sp::cli::runUpload, "send a mission to a robot over a serial port (MAVLink), read back, verify"},
    {"robot-sim", sp::cli::runRobotSim, "a MAVLink rover emulator on a serial port, with seeded faults"},
};

void printUsage(QTextStream& s)
{
    s << "Usage: strippilot-cli COMMAND [options]\n\n"
         "StripPilot plans missions for a four-wheel-steered strip-farming robot.\n\n"
         "Commands:\n";
    for (const Command& c : kCommands)
        s << "  " << QString::fromLatin1(c.name).leftJustified(8) << " " << c.summary << '\n';
    s << "\nRun 'strippilot-cli COMMAND --help' for a command's options.\n";
}

}  // namespace

int main(int argc, char** argv)
{
    const auto app = sp::cli::makeApplication(argc, argv);
    QCoreApplication::setApplicationName(QStringLiteral("strippilot-cli"));
    QCoreApplication::setApplicationVersion(QStringLiteral(STRIPPILOT_VERSION));

    QStringList args = QCoreApplication::arguments();
    args.removeFirst();
    QTextStream out(stdout);
    QTextStream err(stderr);
    if (args.isEmpty()) {
        printUsage(err);
        return sp::cli::kExitUsage;
    }
    const QString name = args.first();
    if (name == QLatin1String("--help") || name == QLatin1String("-h") || name == QLatin1String("help")) {
        printUsage(out);
        return sp::cli::kExitOk;
    }
    if (name == QLatin1String("--version")) {
        out << "strippilot-cli " << QCoreApplication::applicationVersion() << '\n';
        return sp::cli::kExitOk;
    }
    for (const Command& c : kCommands)
        if (name == QLatin1String(c.name))
            return c.run(args);
    err << "strippilot-cli: unknown command '" << name << "'.\n\n";
    printUsage(err);
    return sp::cli::kExitUsage;
}
