// Issue 11, "What a desktop tool has": the Help menu (manual with F1 sections, About, Report a
// problem), File > Export Map Image (PNG and PDF at a chosen size), distinct action icons, and a
// finding clicked in the report zooming the map to it.
#include "app_icons.h"
#include "check_report_dock.h"
#include "help.h"
#include "main_window.h"
#include "map_view.h"
#include "mission_document.h"
#include "plan_wait.h"

#include <QAction>
#include <QApplication>
#include <QDockWidget>
#include <QFile>
#include <QImage>
#include <QKeySequence>
#include <QRegularExpression>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>
#include <QTextBrowser>
#include <QTextBlock>
#include <QTreeWidget>

#include <gtest/gtest.h>

namespace sp {
namespace {

TEST(Help, theManualOpensAtTheSectionOfTheFocusedWidget)
{
    QStandardPaths::setTestModeEnabled(true);
    MissionDocument doc;
    ASSERT_TRUE(doc.loadDemo());
    MainWindow w(&doc);
    w.resize(1200, 800);
    w.show();
    QApplication::setActiveWindow(&w);
    ASSERT_TRUE(QTest::qWaitForWindowActive(&w));
    ASSERT_NE(w.helpAction(), nullptr);
    EXPECT_TRUE(w.helpAction()->shortcuts().contains(QKeySequence(QKeySequence::HelpContents)));

    // The check report's tree is inside the dock that carries the section.
    auto* report = w.findChild<CheckReportDock*>();
    ASSERT_NE(report, nullptr);
    EXPECT_EQ(help::sectionOf(report->tree()), QStringLiteral("The check report"));
    EXPECT_EQ(help::sectionOf(w.map()), QStringLiteral("The map"));
    EXPECT_TRUE(help::sectionOf(&w).isEmpty());

    report->tree()->setFocus();
    ASSERT_EQ(QApplication::focusWidget(), report->tree());
    w.helpAction()->trigger();
    help::HelpWindow* h = w.helpWindow();
    ASSERT_NE(h, nullptr);
    EXPECT_TRUE(h->isVisible());
    // The bundled manual is docs/desktop-app.md, and the cursor is on the section's heading.
    const QString text = h->browser()->toPlainText();
    EXPECT_TRUE(text.contains(QStringLiteral("Mission files"))) << text.left(200).toStdString();
    const QTextBlock at = h->browser()->textCursor().block();
    EXPECT_GT(at.blockFormat().headingLevel(), 0);
    EXPECT_EQ(at.text(), QStringLiteral("The check report"));
    // Every section the window names exists in the manual.
    for (const char* section : {"The map", "Editing a whole farm", "Planning settings", "The check report",
                                "The simulation view"})
        EXPECT_TRUE(h->showSection(QLatin1String(section))) << section;
    EXPECT_FALSE(h->showSection(QStringLiteral("No such heading")));
    // Its screenshots are bundled too.
    EXPECT_TRUE(QFile::exists(QStringLiteral(":/manual/images/farm-8-rows-1280x800-en.png")));
}

TEST(Help, aboutNamesTheVersionTheCommitAndTheLicences)
{
    const QString about = help::aboutText();
    for (const char* s : {"0.1.0", "commit", "PROJ", "GDAL", "Qt", "Eigen", "QCustomPlot", "GPL-3.0", "LGPL-3.0", "MIT"})
        EXPECT_TRUE(about.contains(QLatin1String(s))) << s << ": " << about.toStdString();
    EXPECT_FALSE(about.contains(QStringLiteral("commit unknown")));  // built from a git checkout
}

TEST(Help, aProblemReportHasTheVersionThePlatformAndTheLastLogLines)
{
    help::appendLog(QStringLiteral("status Opened farm.csv: 16 anchors."));
    const QStringList lines = help::recentLog(50);
    ASSERT_FALSE(lines.isEmpty());
    EXPECT_TRUE(lines.back().endsWith(QStringLiteral("status Opened farm.csv: 16 anchors.")));
    const QString report = help::problemReport(lines);
    for (const char* s : {"StripPilot 0.1.0", "Qt ", "PROJ ", "GDAL ", "Platform: ", "Qt platform plugin", "Language: ",
                          "Last log lines", "Opened farm.csv: 16 anchors."})
        EXPECT_TRUE(report.contains(QLatin1String(s))) << s << ": " << report.toStdString();
    // The log keeps its last lines only.
    for (int i = 0; i < 300; ++i)
        help::appendLog(QStringLiteral("line %1").arg(i));
    const QStringList last = help::recentLog(1000);
    EXPECT_EQ(last.size(), 200);
    EXPECT_TRUE(last.back().endsWith(QStringLiteral("line 299")));
}

TEST(MainWindow, theMapImageIsWrittenAsPngAndPdfAtTheSizeAskedFor)
{
    QStandardPaths::setTestModeEnabled(true);
    MissionDocument doc;
    ASSERT_TRUE(doc.loadDemo());
    ASSERT_TRUE(testing::waitForPlan(doc));
    MainWindow w(&doc);
    QTemporaryDir dir;
    const QString png = dir.filePath(QStringLiteral("plan.png"));
    ASSERT_TRUE(w.writeMapImage(png, QSize(1200, 800)));
    const QImage image(png);
    ASSERT_EQ(image.size(), QSize(1200, 800));
    // Not blank: the beds, the path and the legend make many colours.
    QSet<QRgb> colours;
    for (int y = 0; y < image.height(); y += 7)
        for (int x = 0; x < image.width(); x += 7)
            colours.insert(image.pixel(x, y));
    EXPECT_GT(colours.size(), 20);

    const QString pdf = dir.filePath(QStringLiteral("plan.pdf"));
    ASSERT_TRUE(w.writeMapImage(pdf, QSize(1600, 1000)));
    QFile f(pdf);
    ASSERT_TRUE(f.open(QIODevice::ReadOnly));
    const QByteArray bytes = f.readAll();
    EXPECT_TRUE(bytes.startsWith("%PDF"));
    EXPECT_GT(bytes.size(), 10000);
    // 1600 x 1000 px at 96 dpi is a 1200 x 750 pt page.
    const QRegularExpression box(QStringLiteral("/MediaBox \\[0 0 ([0-9.]+) ([0-9.]+)\\]"));
    const QRegularExpressionMatch m = box.match(QString::fromLatin1(bytes));
    ASSERT_TRUE(m.hasMatch());
    EXPECT_NEAR(m.captured(1).toDouble(), 1200.0, 1.0);
    EXPECT_NEAR(m.captured(2).toDouble(), 750.0, 1.0);

    auto bad = w.writeMapImage(dir.filePath(QStringLiteral("tiny.png")), QSize(4, 4));
    ASSERT_FALSE(bad);
    EXPECT_TRUE(bad.error().message.contains(QStringLiteral("16 to 20000")));
    EXPECT_FALSE(w.writeMapImage(QStringLiteral("/nonexistent-folder/plan.png"), QSize(100, 100)));
}

TEST(Icons, importAddAndFitAreDistinct)
{
    const QImage importIcon = icons::importAnchors().pixmap(22, 22).toImage();
    const QImage addIcon = icons::addAnchor().pixmap(22, 22).toImage();
    const QImage fitIcon = icons::fitToField().pixmap(22, 22).toImage();
    EXPECT_FALSE(importIcon.isNull());
    EXPECT_NE(importIcon, addIcon);
    EXPECT_NE(importIcon, fitIcon);
    EXPECT_NE(addIcon, fitIcon);
    const QImage book = QApplication::style()->standardIcon(QStyle::SP_DesktopIcon).pixmap(22, 22).toImage();
    EXPECT_NE(fitIcon.convertToFormat(book.format()), book);
}

TEST(MapView, aFindingClickedInTheReportIsZoomedTo)
{
    QStandardPaths::setTestModeEnabled(true);
    MissionDocument doc;
    ASSERT_TRUE(doc.loadDemo());
    ASSERT_TRUE(testing::waitForPlan(doc));
    MainWindow w(&doc);
    w.resize(1200, 800);
    w.show();
    QCoreApplication::processEvents();
    w.map()->fitToField();
    const double before = w.map()->pixelsPerMetre();
    auto* report = w.findChild<CheckReportDock*>();
    ASSERT_NE(report, nullptr);
    ASSERT_GT(report->tree()->topLevelItemCount(), 0);
    const PathFinding& f = doc.mission()->report.findings.front();
    emit report->findingActivated(QPointF(f.position.x(), f.position.y()));
    const double side = std::min(w.map()->viewport()->width(), w.map()->viewport()->height());
    EXPECT_GE(w.map()->pixelsPerMetre(), std::max(before, side / 12.0) - 1e-6);
    const QPointF centre = w.map()->mapToScene(w.map()->viewport()->rect().center());
    EXPECT_NEAR(centre.x(), f.position.x(), 0.2);
    EXPECT_NEAR(centre.y(), f.position.y(), 0.2);
}

}  // namespace
}  // namespace sp
