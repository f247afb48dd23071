#include "main_window.h"
#include "map_view.h"
#include "mission_document.h"
#include "simulation_view.h"

#include <QAction>
#include <QApplication>
#include <QDockWidget>
#include <QDropEvent>
#include <QImage>
#include <QMenuBar>
#include <QMimeData>
#include <QProcess>
#include <QSettings>
#include <QStandardPaths>
#include <QTest>
#include <QTemporaryDir>
#include <QUrl>

#include <gtest/gtest.h>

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
    EXPECT_TRUE(undo->isEnabled());
    EXPECT_TRUE(w.isWindowModified());
    undo->trigger();
    EXPECT_FALSE(w.isWindowModified());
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
    EXPECT_NE(doc.mission(), nullptr);
    EXPECT_EQ(w.map()->itemCount(MapView::Layer::Anchors), 4);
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

}  // namespace
}  // namespace sp
