// The plan view's docks on whole fields: the check report grouped by kind and row with counts,
// the hint beside the path style when the paper's style fails, and the new planning settings.
#include "../support/farm_field.h"
#include "anchor_table_dock.h"
#include "check_report_dock.h"
#include "commands.h"
#include "main_window.h"
#include "mission/demo.h"
#include "mission_document.h"
#include "parameter_dock.h"
#include "plan_wait.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFile>
#include <QLabel>
#include <QRegularExpression>
#include <QSpinBox>
#include <QStandardPaths>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QTreeWidget>

#include <gtest/gtest.h>

#include <map>
#include <set>

namespace sp {
namespace {

QString writeFarm(const QTemporaryDir& dir, int rows, double rowLengthM)
{
    testing::FarmFieldSpec spec;
    spec.rows = rows;
    spec.rowLengthM = rowLengthM;
    const QString csv = dir.filePath(QStringLiteral("farm.csv"));
    QFile f(csv);
    EXPECT_TRUE(f.open(QIODevice::WriteOnly));
    f.write(testing::farmCsv(spec));
    return csv;
}

// Every group is one (severity, kind) of the report, errors first; its lines are its rows (the
// findings without a row one line each), and its title counts them.
TEST(CheckReport, groupsTheFindingsByKindAndRowWithCounts)
{
    MissionDocument doc;
    ASSERT_TRUE(doc.loadDemo().has_value());
    ASSERT_TRUE(testing::waitForPlan(doc));
    CheckReportDock dock(&doc);
    const auto& findings = doc.mission()->report.findings;
    ASSERT_FALSE(findings.empty());
    struct Group {
        std::set<int> rows;
        int noRow = 0;
        int total = 0;
    };
    std::map<std::pair<int, int>, Group> expected;  // (0 error / 1 warning, kind)
    for (const PathFinding& f : findings) {
        Group& g = expected[{f.severity == PathFinding::Severity::Error ? 0 : 1, static_cast<int>(f.kind)}];
        ++g.total;
        if (f.row >= 0)
            g.rows.insert(f.row);
        else
            ++g.noRow;
    }
    const bool remarks = !doc.mission()->anchors.warnings.isEmpty() || !doc.mission()->path.warnings.isEmpty();
    QTreeWidget* tree = dock.tree();
    ASSERT_EQ(tree->topLevelItemCount(), static_cast<int>(expected.size()) + (remarks ? 1 : 0));
    int i = 0;
    for (const auto& [key, g] : expected) {
        QTreeWidgetItem* top = tree->topLevelItem(i++);
        EXPECT_EQ(top->childCount(), static_cast<int>(g.rows.size()) + g.noRow) << top->text(0).toStdString();
        // "3 rows: ..." when every finding has its row, "5 findings: ..." otherwise.
        const QString count = g.noRow == 0 ? QStringLiteral("%1 row").arg(g.rows.size()) : QStringLiteral("%1 finding").arg(g.total);
        EXPECT_TRUE(top->text(0).startsWith(count)) << top->text(0).toStdString();
        EXPECT_TRUE(top->data(0, Qt::UserRole + 1).isValid());  // a click shows its first finding
    }
    // Errors come first.
    EXPECT_TRUE(expected.begin()->first.first == 0 || std::none_of(findings.begin(), findings.end(), [](const PathFinding& f) {
        return f.severity == PathFinding::Severity::Error;
    }));
}

// An 8-row farm in the paper's style has findings on most of its rows and turns; the report is a
// handful of groups, and a group with many rows starts closed.
TEST(CheckReport, aFarmsFindingsAreAHandfulOfLines)
{
    QTemporaryDir dir;
    MissionDocument doc;
    ASSERT_TRUE(doc.importAnchors(writeFarm(dir, 8, 60.0), AnchorImportOptions{.csvEpsg = 3826}).has_value());
    ASSERT_TRUE(commands::setPathStyle(doc, PathStyle::PaperSpline).has_value());
    ASSERT_TRUE(testing::waitForPlan(doc));
    ASSERT_NE(doc.mission(), nullptr) << (doc.planError() ? doc.planError()->toString().toStdString() : "");
    const auto& findings = doc.mission()->report.findings;
    ASSERT_GT(findings.size(), 10u);
    CheckReportDock dock(&doc);
    QTreeWidget* tree = dock.tree();
    EXPECT_LE(tree->topLevelItemCount(), 7);  // at most five kinds, in two severities, and the remarks
    EXPECT_LT(tree->topLevelItemCount(), static_cast<int>(findings.size()));
    int lines = 0;
    for (int i = 0; i < tree->topLevelItemCount(); ++i) {
        QTreeWidgetItem* top = tree->topLevelItem(i);
        lines += top->childCount();
        EXPECT_EQ(top->isExpanded(), top->childCount() <= CheckReportDock::kOpenGroupLines) << top->text(0).toStdString();
    }
    EXPECT_GT(lines, 0);
}

// The demo in the paper's style fails its checks: the line under the style box says how far the
// rows bulge and offers straight rows; once chosen, their plan passes and the line goes.
// Issue 11, item 8: an anchor surveyed RTK float is a warning in the report and is marked in the
// anchor table (its fix by name, a warning icon, the reason in the tooltip); RTK fixed ones are not.
TEST(AnchorTable, anAnchorThatIsNotRtkFixedIsMarkedAndReported)
{
    auto anchors = demoAnchors();
    auto settings = demoSettings();
    ASSERT_TRUE(anchors && settings);
    for (Anchor& a : anchors->anchors)
        a.fix = FixQuality::RtkFixed;
    anchors->anchors[2].fix = FixQuality::RtkFloat;
    MissionDocument doc;
    ASSERT_TRUE(doc.reset(*anchors, *settings).has_value());
    ASSERT_TRUE(testing::waitForPlan(doc));
    AnchorTableDock table(&doc);
    CheckReportDock report(&doc);
    QTableWidget* t = table.table();
    ASSERT_EQ(t->rowCount(), 4);
    const int fixColumn = t->columnCount() - 1;
    EXPECT_EQ(t->item(2, fixColumn)->text(), QStringLiteral("RTK float"));
    EXPECT_FALSE(t->item(2, fixColumn)->icon().isNull());
    EXPECT_TRUE(t->item(2, fixColumn)->toolTip().contains(QStringLiteral("not RTK fixed")));
    EXPECT_EQ(t->item(0, fixColumn)->text(), QStringLiteral("RTK fixed"));
    EXPECT_TRUE(t->item(0, fixColumn)->icon().isNull());

    bool reported = false;
    auto* tree = report.findChild<QTreeWidget*>();
    ASSERT_NE(tree, nullptr);
    for (int i = 0; i < tree->topLevelItemCount(); ++i)
        if (tree->topLevelItem(i)->text(0).contains(QStringLiteral("anchor not surveyed RTK fixed")))
            reported = true;
    EXPECT_TRUE(reported);
}

TEST(ParameterDock, aFailureOfThePapersStyleIsSaidNextToTheStyleBox)
{
    MissionDocument doc;
    ASSERT_TRUE(doc.loadDemo().has_value());
    ASSERT_TRUE(testing::waitForPlan(doc));
    ASSERT_TRUE(doc.mission()->report.hasErrors());
    ParameterDock dock(&doc);
    const QString hint = dock.styleHint();
    const QString figure = QString::number(doc.mission()->report.rowDeviationMaxM, 'f', 2);
    EXPECT_TRUE(hint.contains(QStringLiteral("Rows bulge up to %1 m: the straight-rows style keeps them on their centre lines.").arg(figure)))
        << hint.toStdString();
    auto* label = dock.findChild<QLabel*>(QStringLiteral("styleHint"));
    ASSERT_NE(label, nullptr);
    emit label->linkActivated(QStringLiteral("straight-rows"));
    EXPECT_EQ(doc.settings().pathStyle, PathStyle::StraightRows);
    ASSERT_TRUE(testing::waitForPlan(doc));
    EXPECT_FALSE(doc.mission()->report.hasErrors());
    EXPECT_TRUE(dock.styleHint().isEmpty());
    doc.undoStack()->undo();
    ASSERT_TRUE(testing::waitForPlan(doc));
    EXPECT_FALSE(dock.styleHint().isEmpty());
}

// The row order (with its K), the anchor pairing and "may reverse" are settings like the others:
// each edit is one undo step and the dock shows the state back.
TEST(ParameterDock, rowOrderAnchorPairingAndReversingAreUndoableEdits)
{
    MissionDocument doc;
    ASSERT_TRUE(doc.loadDemo().has_value());
    ASSERT_TRUE(testing::waitForPlan(doc));
    ParameterDock dock(&doc);
    QComboBox* order = dock.rowOrderBox();
    EXPECT_EQ(static_cast<RowOrder::Kind>(order->currentData().toInt()), RowOrder::Kind::Survey);  // the demo's
    EXPECT_FALSE(dock.skipBox()->isEnabled());

    order->setCurrentIndex(order->findData(static_cast<int>(RowOrder::Kind::Skip)));
    EXPECT_EQ(doc.settings().rowOrder, (RowOrder{RowOrder::Kind::Skip, 1}));
    EXPECT_TRUE(dock.skipBox()->isEnabled());
    dock.skipBox()->setValue(2);
    EXPECT_EQ(doc.settings().rowOrder, (RowOrder{RowOrder::Kind::Skip, 2}));

    QComboBox* pairing = dock.anchorOrderBox();
    EXPECT_EQ(static_cast<AnchorOrder>(pairing->currentData().toInt()), AnchorOrder::Driving);
    pairing->setCurrentIndex(pairing->findData(static_cast<int>(AnchorOrder::Geometry)));
    EXPECT_EQ(doc.settings().anchorOrder, AnchorOrder::Geometry);

    ASSERT_TRUE(doc.settings().vehicle.canReverse);
    EXPECT_TRUE(dock.canReverseBox()->isChecked());
    dock.canReverseBox()->setChecked(false);
    EXPECT_FALSE(doc.settings().vehicle.canReverse);
    EXPECT_EQ(doc.undoStack()->count(), 4);

    doc.undoStack()->undo();
    EXPECT_TRUE(dock.canReverseBox()->isChecked());
    doc.undoStack()->undo();
    EXPECT_EQ(static_cast<AnchorOrder>(pairing->currentData().toInt()), AnchorOrder::Driving);
    doc.undoStack()->undo();
    EXPECT_EQ(dock.skipBox()->value(), 1);
    doc.undoStack()->undo();
    EXPECT_EQ(static_cast<RowOrder::Kind>(order->currentData().toInt()), RowOrder::Kind::Survey);
    ASSERT_TRUE(testing::waitForPlan(doc));
    EXPECT_FALSE(doc.isDirty());
}

// Opening an anchor file (File > Open, a drop, or `strippilot FILE`: all MainWindow::openPath)
// plans it from the documented defaults, whatever the open mission was.
TEST(MainWindow, anAnchorFileOpensWithTheDocumentedDefaults)
{
    QStandardPaths::setTestModeEnabled(true);
    QTemporaryDir dir;
    MissionDocument doc;
    ASSERT_TRUE(doc.loadDemo().has_value());
    ASSERT_TRUE(testing::waitForPlan(doc));
    MainWindow w(&doc);
    w.setImportOptions(AnchorImportOptions{.csvEpsg = 3826});
    ASSERT_TRUE(w.openPath(writeFarm(dir, 8, 60.0), true));
    EXPECT_EQ(doc.anchors().anchors.size(), 16u);
    MissionSettings expected;
    expected.epsg = 3826;
    expected.origin = doc.settings().origin;
    EXPECT_EQ(doc.settings(), expected);
    ASSERT_TRUE(testing::waitForPlan(doc));
    ASSERT_NE(doc.mission(), nullptr) << (doc.planError() ? doc.planError()->toString().toStdString() : "");
    EXPECT_EQ(doc.mission()->settings.pathStyle, PathStyle::StraightRows);
}

// Issue 11, item 3: the paper's one time for every segment on an 8-row field with 60 m rows makes
// the turns crawl at a fifteenth of the row speed; the check says so, and a maximum row speed in the
// vehicle parameters below what the rows are driven at fails the plan.
TEST(CheckReport, speedsTheVehicleOrTheCropCannotTakeAreFlagged)
{
    QTemporaryDir dir;
    MissionDocument doc;
    ASSERT_TRUE(doc.importAnchors(writeFarm(dir, 8, 60.0), AnchorImportOptions{.csvEpsg = 3826}).has_value());
    ASSERT_TRUE(testing::waitForPlan(doc));
    CheckReportDock report(&doc);
    ParameterDock params(&doc);
    const auto groupTitles = [&] {
        QStringList titles;
        for (int i = 0; i < report.tree()->topLevelItemCount(); ++i)
            titles << report.tree()->topLevelItem(i)->text(0);
        return titles.join(u'\n');
    };
    ASSERT_NE(doc.mission(), nullptr);
    EXPECT_FALSE(groupTitles().contains(QStringLiteral("tenth"))) << groupTitles().toStdString();  // 0.5/0.3 m/s

    ASSERT_TRUE(commands::setTiming(doc, Timing{40.0, 0.5, 0.3}));
    ASSERT_TRUE(testing::waitForPlan(doc));
    ASSERT_NE(doc.mission(), nullptr);
    // One group naming the seven turns' rows ("7 row(s)" untranslated), not seven lines.
    EXPECT_TRUE(groupTitles().contains(QRegularExpression(QStringLiteral("^7 row.*: turn slower than a tenth of its row$"),
                                                          QRegularExpression::MultilineOption)))
        << groupTitles().toStdString();
    EXPECT_LT(doc.mission()->report.slowestTurnSpeedRatio, 0.1);
    EXPECT_FALSE(doc.mission()->report.hasErrors());

    // The rows reach ~0.7 m/s; a robot allowed 0.5 m/s on rows fails the checks.
    QDoubleSpinBox* maxRow = params.findChild<QDoubleSpinBox*>(QStringLiteral("max_row_speed"));
    ASSERT_NE(maxRow, nullptr);
    EXPECT_DOUBLE_EQ(maxRow->value(), 1.0);
    maxRow->setValue(0.5);
    EXPECT_DOUBLE_EQ(doc.settings().vehicle.maxRowSpeedMps, 0.5);
    ASSERT_TRUE(testing::waitForPlan(doc));
    ASSERT_NE(doc.mission(), nullptr);
    EXPECT_TRUE(doc.mission()->report.hasErrors());
    EXPECT_TRUE(groupTitles().contains(QStringLiteral("faster than the robot may drive"))) << groupTitles().toStdString();
    doc.undoStack()->undo();
    ASSERT_TRUE(testing::waitForPlan(doc));
    EXPECT_FALSE(doc.mission()->report.hasErrors());
}

}  // namespace
}  // namespace sp
