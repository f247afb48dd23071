#include "main_window.h"
#include "map_view.h"
#include "mission_document.h"

#include <QAction>
#include <QApplication>
#include <QDropEvent>
#include <QImage>
#include <QMenuBar>
#include <QMimeData>
#include <QProcess>
#include <QSettings>
#include <QStandardPaths>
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

}  // namespace
}  // namespace sp
