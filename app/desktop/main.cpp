// strippilot: the desktop mission planner. With no file it opens the embedded demo field.
//   strippilot [FILE] [--crs EPSG:N]        open a mission file or import an anchor file (easting/northing in EPSG:N)
//   strippilot --screenshot PNG [MISSION-OR-ANCHORS] [--view plan|simulation] [--lang zh_TW]
//                                           render the main window on the demo (or the file) to a PNG and exit
//   strippilot --resume FILE [--resume-original PATH] [--resume-dirty] [--view V]
//                                           what File > Language > Restart Now starts (restart_session.h)

#include "commands.h"
#include "language.h"
#include "main_window.h"
#include "map_view.h"
#include "mission_document.h"
#include "autosave.h"
#include "geo/crs.h"
#include "help.h"
#include "plan_wait.h"
#include "recovery_prompt.h"
#include "restart_session.h"
#include "simulation_view.h"

#include <QApplication>
#include <QCommandLineParser>
#include <QDir>
#include <QElapsedTimer>
#include <QFile>
#include <QFileInfo>
#include <QLocale>
#include <QMessageBox>
#include <QProcess>
#include <QStatusBar>
#include <QTextStream>
#include <QTimer>

#include <optional>

int main(int argc, char** argv)
{
    QApplication app(argc, argv);
    sp::help::installLogCapture();  // the last log lines for Help > Report a Problem
    QCoreApplication::setOrganizationName(QStringLiteral("StripPilot"));
    QCoreApplication::setApplicationName(QStringLiteral("StripPilot"));
    QCoreApplication::setApplicationVersion(QStringLiteral(STRIPPILOT_VERSION));
    QGuiApplication::setApplicationDisplayName(QStringLiteral("StripPilot"));

    QCommandLineParser parser;
    parser.setApplicationDescription(QCoreApplication::translate("main", "Mission planner for a four-wheel-steered strip-farming robot."));
    parser.addHelpOption();
    parser.addVersionOption();
    const QCommandLineOption screenshot(QStringLiteral("screenshot"),
                                        QCoreApplication::translate("main", "Render the main window on the demo (or on the file given) to the PNG <file> and exit."),
                                        QStringLiteral("file"));
    const QCommandLineOption view(QStringLiteral("view"), QCoreApplication::translate("main", "View to show: plan or simulation."),
                                  QStringLiteral("view"), QStringLiteral("plan"));
    const QCommandLineOption lang(QStringLiteral("lang"), QCoreApplication::translate("main", "Interface language, e.g. zh_TW."),
                                  QStringLiteral("lang"));
    const QCommandLineOption size(QStringLiteral("size"), QCoreApplication::translate("main", "Screenshot size in pixels, WIDTHxHEIGHT."),
                                  QStringLiteral("size"), QStringLiteral("1600x1000"));
    const QCommandLineOption style(QStringLiteral("path-style"),
                                   QCoreApplication::translate("main", "Path style of the demo: paper-spline or straight-rows."),
                                   QStringLiteral("style"));
    const QCommandLineOption crs(QStringLiteral("crs"),
                                 QCoreApplication::translate("main", "CRS of the easting/northing columns of an anchor CSV file, e.g. EPSG:3826."),
                                 QStringLiteral("crs"));
    // Written by a restart (File > Language > Restart Now), not by people: hidden from --help.
    QCommandLineOption resume(QStringLiteral("resume"), QCoreApplication::translate("main", "Reopen the mission a restart left in <file>, then delete it."),
                              QStringLiteral("file"));
    QCommandLineOption resumeOriginal(QStringLiteral("resume-original"),
                                      QCoreApplication::translate("main", "The file the resumed mission belongs to."),
                                      QStringLiteral("path"));
    QCommandLineOption resumeDirty(QStringLiteral("resume-dirty"),
                                   QCoreApplication::translate("main", "The resumed mission has unsaved changes."));
    for (QCommandLineOption* o : {&resume, &resumeOriginal, &resumeDirty})
        o->setFlags(QCommandLineOption::HiddenFromHelp);
    parser.addOptions({screenshot, view, lang, size, style, crs, resume, resumeOriginal, resumeDirty});
    parser.addPositionalArgument(QStringLiteral("file"), QCoreApplication::translate("main", "Mission or anchor file to open."));
    parser.process(app);

    QTextStream err(stderr);
    const QString language = sp::startupLanguage(parser.value(lang));
    if (!sp::installTranslation(app, language) && parser.isSet(lang))
        err << QCoreApplication::translate("main", "No %1 translation is installed; the interface stays in English.\n").arg(language);

    const QString viewName = parser.value(view);
    if (viewName != QLatin1String("plan") && viewName != QLatin1String("simulation")) {
        err << QCoreApplication::translate("main", "Unknown view \"%1\"; use plan or simulation.\n").arg(viewName);
        return 2;
    }

    sp::AnchorImportOptions importOptions;
    if (parser.isSet(crs)) {
        auto code = sp::parseEpsg(parser.value(crs));
        if (!code) {
            err << code.error().toString() << '\n';
            return 2;
        }
        importOptions.csvEpsg = *code;
    }

    sp::MissionDocument doc;
    const QStringList files = parser.positionalArguments();
    const bool shot = parser.isSet(screenshot);
    bool resumed = false;
    if (parser.isSet(resume)) {
        if (auto ok = sp::resumeSession(doc, parser.value(resume), parser.value(resumeOriginal), parser.isSet(resumeDirty)); ok)
            resumed = true;
        else
            err << QCoreApplication::translate("main", "The mission of the restart could not be reopened: %1\n").arg(ok.error().toString());
    }
    if (!resumed && files.isEmpty()) {
        if (auto ok = doc.loadDemo(); !ok) {
            err << QCoreApplication::translate("main", "The embedded demo could not be planned: %1\n").arg(ok.error().toString());
            return 1;
        }
    }

    std::optional<sp::PathStyle> chosenStyle;
    if (parser.isSet(style)) {
        chosenStyle = sp::pathStyleFromString(parser.value(style));
        if (!chosenStyle) {
            err << QCoreApplication::translate("main", "Unknown path style \"%1\"; use %2.\n")
                       .arg(parser.value(style), sp::pathStyleNames());
            return 2;
        }
    }
    // The style applies to what is shown: the demo, or the file opened.
    auto applyStyle = [&doc, &chosenStyle] {
        if (chosenStyle)
            (void)sp::commands::setPathStyle(doc, *chosenStyle);
    };

    sp::MainWindow window(&doc);
    window.setImportOptions(importOptions);
    if (!shot) {
        window.restoreLayout();
        window.show();
        if (!files.isEmpty() && !window.openPath(files.first(), true) && doc.anchors().anchors.empty()) {
            // Nothing to show: fall back to the demo so the window is not empty.
            (void)doc.loadDemo();
        }
        applyStyle();
        window.enableAutosave();
        if (viewName == QLatin1String("simulation"))
            window.showView(sp::MainWindow::View::Simulation);
        sp::setLanguageRestartHandler([&window, &doc] {
            // The restarted StripPilot gets the plan of the current edits, not an earlier one.
            if (!sp::waitForCurrentPlan(doc, &window, QCoreApplication::translate("main", "restarting")))
                return;
            auto args = sp::restartArguments(doc, sp::Autosave::defaultDirectory());
            if (!args) {
                QMessageBox::warning(&window, QCoreApplication::translate("main", "Restart"), args.error().toString());
                return;
            }
            if (window.currentView() == sp::MainWindow::View::Simulation)
                *args << QStringLiteral("--view") << QStringLiteral("simulation");
            if (!QProcess::startDetached(QCoreApplication::applicationFilePath(), *args)) {
                if (const qsizetype i = args->indexOf(QStringLiteral("--resume")); i >= 0)
                    QFile::remove(args->at(i + 1));
                QMessageBox::warning(&window, QCoreApplication::translate("main", "Restart"),
                                     QCoreApplication::translate("main", "StripPilot could not be started again (%1); the "
                                                                         "language applies at the next start.")
                                         .arg(QCoreApplication::applicationFilePath()));
                return;
            }
            // The new StripPilot has the document: nothing here is left to recover or to ask about.
            if (window.autosave())
                window.autosave()->discard();
            QCoreApplication::exit(0);
        });
        // Once the window is up: changes a crashed session had autosaved, if any.
        QTimer::singleShot(0, &window, [&window, &doc] {
            if (sp::offerRecovery(doc, &window))
                window.map()->fitToField();
        });
        return app.exec();
    }

    const QStringList wh = parser.value(size).split(QLatin1Char('x'));
    const int w = wh.size() == 2 ? wh[0].toInt() : 0;
    const int h = wh.size() == 2 ? wh[1].toInt() : 0;
    if (w < 200 || h < 200) {
        err << QCoreApplication::translate("main", "The screenshot size \"%1\" is not WIDTHxHEIGHT of at least 200x200 pixels.\n")
                   .arg(parser.value(size));
        return 2;
    }
    window.resize(w, h);
    if (!resumed && !files.isEmpty() && !window.openPath(files.first(), true)) {
        err << QCoreApplication::translate("main", "Could not open %1 for the screenshot: %2\n")
                   .arg(files.first(), window.statusBar()->currentMessage());
        return 1;
    }
    applyStyle();
    const bool simulation = viewName == QLatin1String("simulation");
    if (simulation)
        window.showView(sp::MainWindow::View::Simulation);
    window.show();
    doc.waitForPlan();  // a screenshot shows the plan, not the moment before it is in
    for (int i = 0; i < 5; ++i)
        QCoreApplication::processEvents();
    window.map()->fitToField();
    if (simulation) {
        // A finished run: wait for the current and the baseline runs and their metrics, then put
        // the robot mid-run.
        sp::SimulationView* sim = window.simulation();
        QElapsedTimer waited;
        waited.start();
        while ((sim->isBusy() || !sim->currentRun()) && waited.elapsed() < 120000 && sim->bannerText().isEmpty())
            QCoreApplication::processEvents(QEventLoop::AllEvents, 20);
        if (!sim->currentRun()) {
            err << QCoreApplication::translate("main", "The demo could not be simulated: %1\n").arg(sim->bannerText());
            return 1;
        }
        sim->map()->fitToField();
        sim->setTime(120.0);
        window.statusBar()->showMessage(QCoreApplication::translate("main", "Demo field: %1 s simulated in %2 ms.")
                                            .arg(sim->currentRun()->result->samples.back().t, 0, 'f', 1)
                                            .arg(sim->currentRun()->result->wallTimeS * 1000.0, 0, 'f', 0));
    } else {
        const int points = doc.mission() ? static_cast<int>(doc.mission()->path.points.size()) : 0;
        window.statusBar()->showMessage(files.isEmpty() ? QCoreApplication::translate("main", "Demo field: %1 anchors, %2 path points.")
                                                              .arg(doc.anchors().anchors.size())
                                                              .arg(points)
                                                        : QCoreApplication::translate("main", "%1: %2 anchors, %3 path points.")
                                                              .arg(QFileInfo(files.first()).fileName())
                                                              .arg(doc.anchors().anchors.size())
                                                              .arg(points));
    }
    for (int i = 0; i < 5; ++i)
        QCoreApplication::processEvents();
    const QString out = parser.value(screenshot);
    if (!window.grab().save(out, "PNG")) {
        err << QCoreApplication::translate("main", "Could not write the screenshot to %1.\n").arg(out);
        return 1;
    }
    return 0;
}
