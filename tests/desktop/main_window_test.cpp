#include "autosave.h"
#include "export_dialog.h"
#include "main_window.h"
#include "map_view.h"
#include "mission_document.h"
#include "plan_wait.h"
#include "simulation_view.h"

#include <QAction>
#include <QApplication>
#include <QDialogButtonBox>
#include <QDockWidget>
#include <QFile>
#include <QPushButton>
#include <QTimer>
#include <QDropEvent>
#include <QGuiApplication>
#include <QImage>
#include <QMenuBar>
#include <QMessageBox>
#include <QMimeData>
#include <QProcess>
#include <QScreen>
#include <QSettings>
#include <QStandardPaths>
#include <QTest>
#include <QTemporaryDir>
#include <QUndoCommand>
#include <QUndoStack>
#include <QUrl>

#include <gtest/gtest.h>

#include <map>

namespace sp {
namespace {

QAction* findAction(QWidget* w, const QString& text)
{
    for (QAction* a : w->findChildren<QAction*>()) {
        QString t = a->text();
        t.remove(QLatin1Char('&'));
        if (t == text)
            return a;
    }
    return nullptr;
}

TEST(MainWindow, menusCarryStandardShortcutsAndUndoFollowsTheStack)
{
    QStandardPaths::setTestModeEnabled(true);  // QSettings stay out of the user's files
    MissionDocument doc;
    ASSERT_TRUE(doc.loadDemo().has_value());
    ASSERT_TRUE(testing::waitForPlan(doc));
    MainWindow w(&doc);
    QAction* open = findAction(&w, QStringLiteral("Open..."));
    ASSERT_NE(open, nullptr);
    EXPECT_EQ(open->shortcut(), QKeySequence(QKeySequence::Open));
    QAction* save = findAction(&w, QStringLiteral("Save"));
    ASSERT_NE(save, nullptr);
    EXPECT_EQ(save->shortcut(), QKeySequence(QKeySequence::Save));
    QAction* undo = nullptr;
    for (QAction* a : w.findChildren<QAction*>())
        if (a->shortcut() == QKeySequence(QKeySequence::Undo))
            undo = a;
    ASSERT_NE(undo, nullptr);
    EXPECT_FALSE(undo->isEnabled());
    w.map()->dragAnchorTo(0, QPointF(0.0, 0.0));
    EXPECT_TRUE(undo->isEnabled());  // at once: the plan follows
    EXPECT_TRUE(w.isWindowModified());
    undo->trigger();
    EXPECT_FALSE(w.isWindowModified());
}

// Issue 11: Ctrl+Shift+Z did nothing ("Ambiguous shortcut overload"): no key may belong twice
// to the window's actions, and redo answers Ctrl+Shift+Z and Ctrl+Y.
TEST(MainWindow, noShortcutIsAmbiguousAndRedoAnswersItsKeys)
{
    QStandardPaths::setTestModeEnabled(true);
    MissionDocument doc;
    MainWindow w(&doc);
    w.resize(1000, 700);
    w.show();
    QApplication::setActiveWindow(&w);
    ASSERT_TRUE(QTest::qWaitForWindowActive(&w));
    std::map<QString, QStringList> owners;
    for (QAction* a : w.findChildren<QAction*>()) {
        if (a->shortcutContext() == Qt::WidgetShortcut)
            continue;  // bound to one widget, not to the window
        for (const QKeySequence& k : a->shortcuts())
            if (!k.isEmpty())
                owners[k.toString(QKeySequence::PortableText)] << a->text();
    }
    EXPECT_GT(owners.size(), 10u);
    for (const auto& [key, names] : owners)
        EXPECT_EQ(names.size(), 1) << key.toStdString() << " belongs to " << names.join(QStringLiteral(", ")).toStdString();

    // Redo holds every key the platform has for it (QKeySequence::Redo converted to one key sequence
    // is only the first of them), as well as the two the README names.
    const QKeySequence shiftZ(Qt::CTRL | Qt::SHIFT | Qt::Key_Z);
    QAction* redo = nullptr;
    for (QAction* a : w.findChildren<QAction*>())
        if (a->shortcuts().contains(shiftZ))
            redo = a;
    ASSERT_NE(redo, nullptr);
    for (const QKeySequence& k : QKeySequence::keyBindings(QKeySequence::Redo))
        EXPECT_TRUE(redo->shortcuts().contains(k)) << k.toString().toStdString();
    for (const QKeySequence& key : {shiftZ, QKeySequence(Qt::CTRL | Qt::Key_Y)}) {
        doc.undoStack()->push(new QUndoCommand(QStringLiteral("an edit")));
        doc.undoStack()->undo();
        ASSERT_TRUE(doc.undoStack()->canRedo());
        const int before = doc.undoStack()->index();
        QTest::keySequence(&w, key);
        EXPECT_EQ(doc.undoStack()->index(), before + 1) << key.toString().toStdString() << " did not redo";
    }
}

// Issue 11: a window saved at 1600 x 1000 and restored on a 1280 x 800 screen kept its size, with
// the checks dock and the status bar off-screen. It is fitted into the screen, frame included.
TEST(MainWindow, aWindowFromALargerScreenIsFittedIntoTheScreen)
{
    const QRect screen(0, 0, 1280, 800);
    const QMargins frame(8, 32, 8, 8);
    const QRect fitted = MainWindow::fitIntoScreen(QRect(40, 60, 1600, 1000), screen, frame);
    EXPECT_EQ(fitted, QRect(8, 32, 1264, 760));
    EXPECT_TRUE(screen.contains(fitted.marginsAdded(frame)));
    // A window that fits stays where it is; one hanging off an edge is moved back, not shrunk.
    EXPECT_EQ(MainWindow::fitIntoScreen(QRect(100, 100, 800, 500), screen, frame), QRect(100, 100, 800, 500));
    EXPECT_EQ(MainWindow::fitIntoScreen(QRect(900, 500, 800, 500), screen, frame), QRect(472, 292, 800, 500));
    EXPECT_EQ(MainWindow::fitIntoScreen(QRect(-300, -50, 800, 500), screen, frame), QRect(8, 32, 800, 500));

    // Restored from the settings: saved far larger than the (offscreen) screen, opened inside it.
    QStandardPaths::setTestModeEnabled(true);
    QSettings().remove(QStringLiteral("window"));
    QByteArray saved;
    {
        MissionDocument doc;
        MainWindow big(&doc);
        big.setGeometry(QRect(50, 50, 3000, 2000));
        saved = big.saveGeometry();
    }
    QSettings().setValue(QStringLiteral("window/geometry"), saved);
    MissionDocument doc;
    MainWindow w(&doc);
    w.restoreLayout();
    const QRect available = QGuiApplication::primaryScreen()->availableGeometry();
    EXPECT_TRUE(available.contains(w.geometry())) << w.geometry().width() << " x " << w.geometry().height();
    QSettings().remove(QStringLiteral("window"));
}

TEST(MainWindow, droppingAnAnchorFileImportsIt)
{
    QStandardPaths::setTestModeEnabled(true);
    MissionDocument doc;
    MainWindow w(&doc);
    EXPECT_TRUE(doc.anchors().anchors.empty());
    QMimeData mime;
    mime.setUrls({QUrl::fromLocalFile(QStringLiteral(STRIPPILOT_SOURCE_DIR "/resources/demo/pingtung-demo-anchors.csv"))});
    w.resize(1000, 700);
    w.show();
    QDragEnterEvent enter(QPoint(100, 100), Qt::CopyAction, &mime, Qt::LeftButton, Qt::NoModifier);
    QApplication::sendEvent(&w, &enter);
    EXPECT_TRUE(enter.isAccepted());
    QDropEvent drop(QPointF(100, 100), Qt::CopyAction, &mime, Qt::LeftButton, Qt::NoModifier);
    QApplication::sendEvent(&w, &drop);
    EXPECT_EQ(doc.anchors().anchors.size(), 4u);
    ASSERT_TRUE(testing::waitForPlan(doc));
    EXPECT_NE(doc.mission(), nullptr);
    EXPECT_EQ(w.map()->featureCount(MapView::Layer::Anchors), 4);
}

TEST(MainWindow, openPathOpensASavedMission)
{
    QStandardPaths::setTestModeEnabled(true);
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("demo.strippilot.json"));
    {
        MissionDocument doc;
        ASSERT_TRUE(doc.loadDemo().has_value());
        ASSERT_TRUE(doc.saveAs(path).has_value());
    }
    MissionDocument doc;
    MainWindow w(&doc);
    ASSERT_TRUE(w.openPath(path, true));
    EXPECT_EQ(doc.filePath(), path);
    EXPECT_FALSE(doc.isDirty());
    EXPECT_TRUE(w.windowTitle().contains(QStringLiteral("demo.strippilot.json")));
    EXPECT_FALSE(w.openPath(dir.filePath(QStringLiteral("missing.csv")), true));
    EXPECT_EQ(doc.filePath(), path);  // a failed open leaves the mission alone
}

TEST(Strippilot, screenshotRendersTheDemoAtTheRequestedSize)
{
    QTemporaryDir dir;
    const QString png = dir.filePath(QStringLiteral("plan.png"));
    QProcess p;
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    env.insert(QStringLiteral("QT_QPA_PLATFORM"), QStringLiteral("offscreen"));
    env.insert(QStringLiteral("HOME"), dir.path());
    p.setProcessEnvironment(env);
    p.start(QStringLiteral(STRIPPILOT_DESKTOP), {QStringLiteral("--screenshot"), png, QStringLiteral("--size"), QStringLiteral("1200x800")});
    ASSERT_TRUE(p.waitForFinished(60000));
    EXPECT_EQ(p.exitCode(), 0) << p.readAllStandardError().toStdString();
    const QImage image(png);
    EXPECT_EQ(image.size(), QSize(1200, 800));

    QProcess bad;
    bad.setProcessEnvironment(env);
    bad.start(QStringLiteral(STRIPPILOT_DESKTOP), {QStringLiteral("--screenshot"), png, QStringLiteral("--view"), QStringLiteral("orbit")});
    ASSERT_TRUE(bad.waitForFinished(60000));
    EXPECT_EQ(bad.exitCode(), 2);
    EXPECT_TRUE(QString::fromUtf8(bad.readAllStandardError()).contains(QStringLiteral("orbit")));
}

TEST(MainWindow, ctrl1AndCtrl2SwitchViewsAndThePlanDocksComeBack)
{
    QStandardPaths::setTestModeEnabled(true);
    MissionDocument doc;
    ASSERT_TRUE(doc.loadDemo().has_value());
    ASSERT_TRUE(testing::waitForPlan(doc));
    MainWindow w(&doc);
    w.resize(1280, 800);
    w.show();
    QAction* plan = nullptr;
    QAction* sim = nullptr;
    QAction* play = nullptr;
    for (QAction* a : w.findChildren<QAction*>()) {
        if (a->shortcut() == QKeySequence(Qt::CTRL | Qt::Key_1))
            plan = a;
        if (a->shortcut() == QKeySequence(Qt::CTRL | Qt::Key_2))
            sim = a;
        if (a->shortcut() == QKeySequence(Qt::Key_Space))
            play = a;
    }
    ASSERT_NE(plan, nullptr);
    ASSERT_NE(sim, nullptr);
    ASSERT_NE(play, nullptr);
    EXPECT_EQ(w.currentView(), MainWindow::View::Plan);
    EXPECT_FALSE(play->isEnabled());  // Space stays free in the plan view
    const auto docks = w.findChildren<QDockWidget*>();
    ASSERT_FALSE(docks.isEmpty());
    for (QDockWidget* d : docks)
        EXPECT_TRUE(d->isVisible());

    sim->trigger();
    EXPECT_EQ(w.currentView(), MainWindow::View::Simulation);
    EXPECT_TRUE(w.simulation()->isVisible());
    EXPECT_TRUE(play->isEnabled());
    for (QDockWidget* d : docks)
        EXPECT_FALSE(d->isVisible()) << d->windowTitle().toStdString();
    ASSERT_TRUE(QTest::qWaitFor([&] { return w.simulation()->currentRun() != nullptr; }, 120000));
    play->trigger();
    EXPECT_TRUE(w.simulation()->isPlaying());
    play->trigger();
    EXPECT_FALSE(w.simulation()->isPlaying());

    plan->trigger();
    EXPECT_EQ(w.currentView(), MainWindow::View::Plan);
    for (QDockWidget* d : docks)
        EXPECT_TRUE(d->isVisible()) << d->windowTitle().toStdString();
    EXPECT_FALSE(play->isEnabled());
}

TEST(Strippilot, screenshotOfTheSimulationViewHasTheRequestedSize)
{
    QTemporaryDir dir;
    const QString png = dir.filePath(QStringLiteral("simulation.png"));
    QProcess p;
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    env.insert(QStringLiteral("QT_QPA_PLATFORM"), QStringLiteral("offscreen"));
    env.insert(QStringLiteral("HOME"), dir.path());
    p.setProcessEnvironment(env);
    p.start(QStringLiteral(STRIPPILOT_DESKTOP), {QStringLiteral("--screenshot"), png, QStringLiteral("--view"), QStringLiteral("simulation"),
                                                 QStringLiteral("--size"), QStringLiteral("1280x800")});
    ASSERT_TRUE(p.waitForFinished(180000));
    EXPECT_EQ(p.exitCode(), 0) << p.readAllStandardError().toStdString();
    const QImage image(png);
    EXPECT_EQ(image.size(), QSize(1280, 800));
}

// File > Export (Ctrl+E) opens the export dialog; on the paper's demo its checks fail, so its
// Export button is disabled until the override is ticked.
TEST(MainWindow, exportActionOpensTheDialogWithExportDisabledOnFailedChecks)
{
    QStandardPaths::setTestModeEnabled(true);
    MissionDocument doc;
    ASSERT_TRUE(doc.loadDemo().has_value());
    ASSERT_TRUE(testing::waitForPlan(doc));
    MainWindow w(&doc);
    QAction* exportAct = findAction(&w, QStringLiteral("Export Robot Mission..."));
    ASSERT_NE(exportAct, nullptr);
    EXPECT_EQ(exportAct->shortcut(), QKeySequence(Qt::CTRL | Qt::Key_E));

    bool seen = false, exportEnabled = true;
    QTimer::singleShot(0, [&] {
        auto* dialog = qobject_cast<ExportDialog*>(QApplication::activeModalWidget());
        if (!dialog)
            return;
        seen = true;
        exportEnabled = dialog->exportEnabled();
        for (QPushButton* b : dialog->findChildren<QPushButton*>())
            if (b->text() == QStringLiteral("Export"))
                exportEnabled = exportEnabled || b->isEnabled();
        dialog->reject();
    });
    exportAct->trigger();
    EXPECT_TRUE(seen);
    EXPECT_FALSE(exportEnabled);
}

// Autosave writes unsaved edits for recovery, and closing the window on purpose removes them.
TEST(MainWindow, autosaveWritesEditsAndAPurposefulCloseRemovesThem)
{
    QStandardPaths::setTestModeEnabled(true);
    QTemporaryDir dir;
    MissionDocument doc;
    ASSERT_TRUE(doc.loadDemo().has_value());
    ASSERT_TRUE(testing::waitForPlan(doc));
    MainWindow w(&doc);
    w.enableAutosave(dir.path());
    ASSERT_NE(w.autosave(), nullptr);
    w.map()->dragAnchorTo(0, QPointF(0.5, 0.0));
    ASSERT_TRUE(testing::waitForPlan(doc));
    ASSERT_TRUE(w.autosave()->saveNow());
    EXPECT_TRUE(QFile::exists(w.autosave()->recoveryFilePath()));
    // Close, and answer "Discard" to the unsaved-changes question: a purposeful close.
    bool asked = false;
    QTimer::singleShot(0, [&] {
        auto* box = qobject_cast<QMessageBox*>(QApplication::activeModalWidget());
        if (!box)
            return;
        asked = true;
        box->button(QMessageBox::Discard)->click();
    });
    EXPECT_TRUE(w.close());
    EXPECT_TRUE(asked);
    EXPECT_FALSE(QFile::exists(w.autosave()->recoveryFilePath()));
}

}  // namespace
}  // namespace sp
