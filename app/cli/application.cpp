// The application object of strippilot-cli: a QCoreApplication, or a QApplication on the offscreen
// platform when `simulate --plots` draws with QCustomPlot (a widget needs one before it exists).

#include "cli_common.h"

#include <QApplication>
#include <QByteArrayView>
#include <QCoreApplication>

namespace sp::cli {

namespace {

QtMessageHandler previousHandler = nullptr;

/// Drops the one warning every headless run would print: the offscreen platform asks for the
/// runtime directory, which a session without a desktop lacks, and Qt falls back to
/// /tmp/runtime-$USER (which is fine for writing PNGs) but says so each time.
void quietHandler(QtMsgType type, const QMessageLogContext& context, const QString& message)
{
    if (type == QtWarningMsg && message.startsWith(QLatin1String("QStandardPaths: XDG_RUNTIME_DIR not set")))
        return;
    previousHandler(type, context, message);
}

bool wantsPlots(int argc, char** argv)
{
    if (argc < 2 || QByteArrayView(argv[1]) != "simulate")
        return false;
    for (int i = 2; i < argc; ++i) {
        const QByteArrayView arg(argv[i]);
        if (arg == "--")
            break;
        // Single-dash long options are accepted too (QCommandLineParser::ParseAsLongOptions).
        if (arg == "--plots" || arg == "-plots" || arg.startsWith("--plots=") || arg.startsWith("-plots="))
            return true;
    }
    return false;
}

}  // namespace

std::unique_ptr<QCoreApplication> makeApplication(int& argc, char** argv)
{
    if (!wantsPlots(argc, argv))
        return std::make_unique<QCoreApplication>(argc, argv);
    // Headless by default: the plots are only rendered into images, never shown. A platform the
    // caller chose explicitly is kept.
    if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM"))
        qputenv("QT_QPA_PLATFORM", "offscreen");
    previousHandler = qInstallMessageHandler(quietHandler);
    return std::make_unique<QApplication>(argc, argv);
}

}  // namespace sp::cli
