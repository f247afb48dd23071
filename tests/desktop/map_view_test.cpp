#include "../support/farm_field.h"
#include "anchor_table_dock.h"
#include "check_report_dock.h"
#include "commands.h"
#include "map_view.h"
#include "mission_document.h"
#include "parameter_dock.h"
#include "plan_wait.h"

#include <QDoubleSpinBox>
#include <QFile>
#include <QLabel>
#include <QTemporaryDir>
#include <QTreeWidget>
#include <QSignalSpy>
#include <QTableWidget>
#include <QTest>

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <numbers>

namespace sp {
namespace {

struct Fixture {
    MissionDocument doc;
    std::unique_ptr<MapView> map;

    Fixture()
    {
        EXPECT_TRUE(doc.loadDemo().has_value());
        EXPECT_TRUE(testing::waitForPlan(doc));
        map = std::make_unique<MapView>(&doc);
        map->resize(900, 700);
        map->show();
        QCoreApplication::processEvents();
        map->fitToField();
    }
};

TEST(MapView, demoShowsAnchorsGeneratedPointsAndFindings)
{
    Fixture f;
    EXPECT_EQ(f.map->featureCount(MapView::Layer::Anchors), 4);
    // p2, p4, p5, p6, p8: two row mid-points and three U-turn points.
    EXPECT_EQ(f.map->featureCount(MapView::Layer::Generated), 5);
    EXPECT_EQ(f.map->featureCount(MapView::Layer::Beds), 2);
    EXPECT_EQ(f.map->featureCount(MapView::Layer::Path), 1);
    EXPECT_EQ(f.map->featureCount(MapView::Layer::WheelTracks), 2);
    EXPECT_EQ(f.map->featureCount(MapView::Layer::Wheels), 4);
    EXPECT_EQ(f.map->featureCount(MapView::Layer::Boundary), 1);
    EXPECT_EQ(f.map->featureCount(MapView::Layer::Violations), static_cast<int>(f.doc.mission()->report.findings.size()));
    EXPECT_GT(f.map->featureCount(MapView::Layer::Violations), 0);
}

TEST(MapView, fitToFieldPutsEveryAnchorInsideTheView)
{
    Fixture f;
    for (int i = 0; i < 4; ++i) {
        const QPoint p = f.map->anchorViewportPos(i);
        EXPECT_TRUE(f.map->viewport()->rect().contains(p)) << i;
    }
    // North is up: p3 (north end of row 1) is drawn above p1.
    EXPECT_LT(f.map->anchorViewportPos(1).y(), f.map->anchorViewportPos(0).y());
}

TEST(MapView, mouseDragMovesAnAnchorReplansAndUndoRestoresIt)
{
    Fixture f;
    const Geodetic before = f.doc.anchors().anchors[1].position;
    const Eigen::Vector2d p4Before = f.doc.mission()->path.points[3].position;
    QSignalSpy planned(&f.doc, &MissionDocument::planned);
    const QPoint start = f.map->anchorViewportPos(1);
    const QPoint end = start + QPoint(0, -25);  // up: north
    QTest::mousePress(f.map->viewport(), Qt::LeftButton, {}, start);
    QTest::mouseMove(f.map->viewport(), start + QPoint(0, -10));
    QTest::mouseMove(f.map->viewport(), end);
    QTest::mouseRelease(f.map->viewport(), Qt::LeftButton, {}, end);

    // The anchor moved at once, on the map too; the plan follows.
    EXPECT_GT(f.doc.anchors().anchors[1].position.latDeg, before.latDeg);
    EXPECT_LE((f.map->anchorViewportPos(1) - end).manhattanLength(), 2);
    ASSERT_TRUE(testing::waitForPlan(f.doc));
    EXPECT_GE(planned.count(), 1);
    ASSERT_NE(f.doc.mission(), nullptr);
    EXPECT_GT(f.doc.mission()->path.points[3].position.y(), p4Before.y() + 0.1);  // the U-turn moved north too
    EXPECT_EQ(f.doc.undoStack()->count(), 1);  // the whole drag is one step
    EXPECT_TRUE(f.doc.isDirty());

    f.doc.undoStack()->undo();
    EXPECT_EQ(f.doc.anchors().anchors[1].position, before);
    ASSERT_TRUE(testing::waitForPlan(f.doc));
    EXPECT_EQ(f.doc.mission()->path.points[3].position, p4Before);
    EXPECT_FALSE(f.doc.isDirty());
    EXPECT_EQ(f.map->anchorViewportPos(1), start);
}

TEST(MapView, twoDragsAreTwoUndoSteps)
{
    Fixture f;
    const Geodetic before = f.doc.anchors().anchors[0].position;
    for (int drag = 0; drag < 2; ++drag) {
        const QPoint start = f.map->anchorViewportPos(0);
        QTest::mousePress(f.map->viewport(), Qt::LeftButton, {}, start);
        QTest::mouseMove(f.map->viewport(), start + QPoint(8, 0));
        QTest::mouseMove(f.map->viewport(), start + QPoint(16, 0));
        QTest::mouseRelease(f.map->viewport(), Qt::LeftButton, {}, start + QPoint(16, 0));
    }
    EXPECT_EQ(f.doc.undoStack()->count(), 2);
    const Geodetic afterTwo = f.doc.anchors().anchors[0].position;
    f.doc.undoStack()->undo();
    const Geodetic afterOne = f.doc.anchors().anchors[0].position;
    EXPECT_GT(afterOne.lonDeg, before.lonDeg);
    EXPECT_LT(afterOne.lonDeg, afterTwo.lonDeg);
    f.doc.undoStack()->undo();
    EXPECT_EQ(f.doc.anchors().anchors[0].position, before);
}

TEST(MapView, dragApiMovesTheAnchorToTheLocalPosition)
{
    Fixture f;
    const Eigen::Vector2d target = f.doc.mission()->path.points[0].position + Eigen::Vector2d(0.3, -0.2);
    f.map->dragAnchorTo(0, QPointF(target.x(), target.y()));
    ASSERT_TRUE(testing::waitForPlan(f.doc));
    ASSERT_NE(f.doc.mission(), nullptr);
    EXPECT_LT((f.doc.mission()->path.points[0].position - target).norm(), 1e-6);
}

TEST(MapView, deleteKeyRemovesTheSelectedAnchorAndCtrlClickAddsOne)
{
    Fixture f;
    QTest::mouseClick(f.map->viewport(), Qt::LeftButton, {}, f.map->anchorViewportPos(3));
    EXPECT_EQ(f.map->selectedAnchor(), 3);
    QTest::keyClick(f.map.get(), Qt::Key_Delete);
    EXPECT_EQ(f.doc.anchors().anchors.size(), 3u);
    EXPECT_EQ(f.map->featureCount(MapView::Layer::Anchors), 3);
    ASSERT_TRUE(testing::waitForPlan(f.doc));
    EXPECT_TRUE(f.doc.planError().has_value());  // odd count: the map still shows the anchors

    const QPoint where = f.map->viewport()->rect().center() + QPoint(40, 60);
    QTest::mouseClick(f.map->viewport(), Qt::LeftButton, Qt::ControlModifier, where);
    EXPECT_EQ(f.doc.anchors().anchors.size(), 4u);
    EXPECT_EQ(f.map->featureCount(MapView::Layer::Anchors), 4);
    EXPECT_LE((f.map->anchorViewportPos(3) - where).manhattanLength(), 2);

    f.doc.undoStack()->undo();
    f.doc.undoStack()->undo();
    EXPECT_EQ(f.doc.anchors().anchors.size(), 4u);
    EXPECT_EQ(f.doc.anchors().anchors[3].name, QStringLiteral("p9"));
}

TEST(MapView, layersCanBeSwitchedOff)
{
    Fixture f;
    f.map->setLayerVisible(MapView::Layer::WheelTracks, false);
    EXPECT_FALSE(f.map->isLayerVisible(MapView::Layer::WheelTracks));
    f.map->setLayerVisible(MapView::Layer::Anchors, false);
    // A hidden anchor cannot be grabbed: a press there pans instead of dragging.
    const QPoint p = f.map->anchorViewportPos(0);
    QTest::mousePress(f.map->viewport(), Qt::LeftButton, {}, p);
    QTest::mouseMove(f.map->viewport(), p + QPoint(20, 0));
    QTest::mouseRelease(f.map->viewport(), Qt::LeftButton, {}, p + QPoint(20, 0));
    EXPECT_EQ(f.doc.undoStack()->count(), 0);
}

TEST(MapView, cursorReadoutGivesLocalProjectedAndGeodetic)
{
    Fixture f;
    QSignalSpy spy(f.map.get(), &MapView::cursorMoved);
    const QPoint at = f.map->anchorViewportPos(0);
    QTest::mouseMove(f.map->viewport(), at);
    // Offscreen delivers the move at once; on a real X server (xcb) QTest moves the pointer and the
    // event arrives through the event loop.
    if (spy.count() == 0)
        spy.wait(2000);
    ASSERT_GE(spy.count(), 1);
    const auto c = spy.last().at(0).value<CursorPosition>();
    const Anchor& p1 = f.doc.anchors().anchors[0];
    ASSERT_TRUE(c.geodetic.has_value());
    // Within a pixel or so of the anchor (a pixel is a few centimetres here).
    EXPECT_NEAR(c.geodetic->latDeg, p1.position.latDeg, 1e-6);
    EXPECT_NEAR(c.geodetic->lonDeg, p1.position.lonDeg, 1e-6);
    EXPECT_NEAR(c.projected.easting, f.doc.mission()->projected[0].easting, 0.1);
}

TEST(Docks, anchorTableEditsGoThroughCommandsAndFollowTheMap)
{
    Fixture f;
    AnchorTableDock dock(&f.doc);
    QTableWidget* t = dock.table();
    ASSERT_EQ(t->rowCount(), 4);
    t->item(0, 0)->setText(QStringLiteral("start"));
    EXPECT_EQ(f.doc.anchors().anchors[0].name, QStringLiteral("start"));
    t->item(1, 1)->setText(QStringLiteral("not a number"));
    EXPECT_EQ(f.doc.undoStack()->count(), 1);  // refused, the cell shows the old value again
    EXPECT_EQ(t->item(1, 1)->text(), QString::number(f.doc.anchors().anchors[1].position.latDeg, 'f', 8));
    t->item(1, 1)->setText(QStringLiteral("22.6465330"));
    EXPECT_NEAR(f.doc.anchors().anchors[1].position.latDeg, 22.646533, 1e-12);
    EXPECT_EQ(f.doc.undoStack()->count(), 2);

    QObject::connect(f.map.get(), &MapView::anchorSelected, &dock, &AnchorTableDock::selectAnchor);
    f.map->selectAnchor(2);
    EXPECT_EQ(t->currentRow(), 2);
}

TEST(Docks, parameterDockEditsAreUndoableAndFailuresReported)
{
    Fixture f;
    ParameterDock dock(&f.doc);
    CheckReportDock report(&f.doc);
    const int groups = report.tree()->topLevelItemCount();
    EXPECT_GT(groups, 0);
    dock.spinBox(QStringLiteral("w_p"))->setValue(10.0);  // Table III has no solution
    ASSERT_TRUE(testing::waitForPlan(f.doc));
    EXPECT_EQ(f.doc.mission(), nullptr);
    EXPECT_EQ(report.tree()->topLevelItemCount(), 1);  // the planning error
    // The last good plan stays drawn, faded (issue 11, item 4).
    EXPECT_EQ(f.map->featureCount(MapView::Layer::Path), 1);
    EXPECT_TRUE(f.map->showsLastGoodPlan());
    EXPECT_TRUE(f.map->planFaded());
    f.doc.undoStack()->undo();
    EXPECT_DOUBLE_EQ(dock.spinBox(QStringLiteral("w_p"))->value(), 2.797);  // at once
    ASSERT_TRUE(testing::waitForPlan(f.doc));
    EXPECT_NE(f.doc.mission(), nullptr);
    EXPECT_EQ(report.tree()->topLevelItemCount(), groups);

    dock.spinBox(QStringLiteral("track"))->setValue(1.2);
    EXPECT_DOUBLE_EQ(f.doc.settings().vehicle.track, 1.2);
    dock.spinBox(QStringLiteral("steer_limit"))->setValue(25.0);
    EXPECT_NEAR(f.doc.settings().vehicle.steerLimitRad, 25.0 * std::numbers::pi / 180.0, 1e-12);
    EXPECT_EQ(f.doc.undoStack()->count(), 2);
}

TEST(Docks, clickingAFindingGivesItsPositionAndTheMapCentresOnIt)
{
    Fixture f;
    CheckReportDock report(&f.doc);
    const auto& findings = f.doc.mission()->report.findings;
    ASSERT_FALSE(findings.empty());
    QSignalSpy spy(&report, &CheckReportDock::findingActivated);
    QObject::connect(&report, &CheckReportDock::findingActivated, f.map.get(), &MapView::centreOn);
    ASSERT_GT(report.tree()->topLevelItemCount(), 0);
    QTreeWidgetItem* first = report.tree()->topLevelItem(0)->childCount() > 0 ? report.tree()->topLevelItem(0)->child(0)
                                                                              : report.tree()->topLevelItem(0);
    emit report.tree()->itemClicked(first, 0);
    ASSERT_EQ(spy.count(), 1);
    const QPointF p = spy.last().at(0).toPointF();
    bool known = false;
    for (const PathFinding& finding : findings)
        known = known || (std::abs(finding.position.x() - p.x()) < 1e-9 && std::abs(finding.position.y() - p.y()) < 1e-9);
    EXPECT_TRUE(known);
    const QPointF centre = f.map->mapToScene(f.map->viewport()->rect().center());
    EXPECT_LT(std::hypot(centre.x() - p.x(), centre.y() - p.y()), 0.2);
}

// Issue 11, item 4: a plan that fails keeps the field on the map (the last good plan, faded, the
// failure marked), its message covers nothing, and it names the edit rather than the survey file.
TEST(MapView, aFailedPlanKeepsTheLastGoodPlanAndItsMessageCoversNothing)
{
    QTemporaryDir dir;
    testing::FarmFieldSpec spec;
    spec.rows = 8;
    spec.rowLengthM = 60.0;
    const QString csv = dir.filePath(QStringLiteral("yunlin-farm.csv"));
    {
        QFile file(csv);
        ASSERT_TRUE(file.open(QIODevice::WriteOnly));
        file.write(testing::farmCsv(spec));
    }
    MissionDocument doc;
    ASSERT_TRUE(doc.importAnchors(csv, AnchorImportOptions{.csvEpsg = 3826}));
    ASSERT_TRUE(testing::waitForPlan(doc));
    ASSERT_NE(doc.mission(), nullptr);
    MapView map(&doc);
    map.resize(1000, 640);
    map.show();
    QCoreApplication::processEvents();
    map.fitToField();
    const int beds = map.featureCount(MapView::Layer::Beds);
    EXPECT_EQ(beds, 8);
    EXPECT_FALSE(map.errorBar()->isVisible());

    // Delete r8e: r8s has no partner.
    int r8e = -1;
    for (std::size_t i = 0; i < doc.anchors().anchors.size(); ++i)
        if (doc.anchors().anchors[i].name == QLatin1String("r8e"))
            r8e = static_cast<int>(i);
    ASSERT_GE(r8e, 0);
    ASSERT_TRUE(commands::deleteAnchor(doc, r8e));
    ASSERT_TRUE(testing::waitForPlan(doc));
    QCoreApplication::processEvents();
    ASSERT_EQ(doc.mission(), nullptr);
    ASSERT_TRUE(doc.planError());
    EXPECT_TRUE(map.showsLastGoodPlan());
    EXPECT_TRUE(map.planFaded());
    EXPECT_EQ(map.featureCount(MapView::Layer::Beds), beds);
    EXPECT_EQ(map.featureCount(MapView::Layer::Path), 1);

    const QString text = map.errorBar()->text();
    EXPECT_TRUE(map.errorBar()->isVisible());
    EXPECT_TRUE(text.contains(QStringLiteral("After “Delete anchor r8e”"))) << text.toStdString();
    EXPECT_TRUE(text.contains(QStringLiteral("r8s has no end"))) << text.toStdString();
    EXPECT_FALSE(text.contains(QStringLiteral("yunlin-farm.csv"))) << text.toStdString();
    EXPECT_FALSE(text.contains(QStringLiteral("r8s: r8s"))) << text.toStdString();
    EXPECT_EQ(doc.planErrorText(), text.mid(text.indexOf(QStringLiteral("After")), doc.planErrorText().size()));

    // The bar is above the viewport, and every anchor is inside the viewport below it.
    const QRect viewport = map.viewport()->geometry();
    EXPECT_GE(viewport.top(), map.errorBar()->geometry().bottom());
    for (int i = 0; i < static_cast<int>(doc.anchors().anchors.size()); ++i) {
        const QPoint at = map.anchorViewportPos(i);
        EXPECT_TRUE(map.viewport()->rect().adjusted(4, 4, -4, -4).contains(at))
            << doc.anchors().anchors[static_cast<std::size_t>(i)].name.toStdString() << " at " << at.x() << ", " << at.y();
    }

    // Undo: the plan is back, unfaded, and the bar gone.
    doc.undoStack()->undo();
    ASSERT_TRUE(testing::waitForPlan(doc));
    QCoreApplication::processEvents();
    EXPECT_NE(doc.mission(), nullptr);
    EXPECT_FALSE(map.showsLastGoodPlan());
    EXPECT_FALSE(map.planFaded());
    EXPECT_FALSE(map.errorBar()->isVisible());
    EXPECT_EQ(map.viewport()->geometry().top(), map.frameWidth());

    // A turn that does not fit names its two rows, which the map marks.
    FieldParams shallow = doc.settings().field;
    shallow.wb = 1.0;
    ASSERT_TRUE(commands::setFieldParams(doc, shallow));
    ASSERT_TRUE(testing::waitForPlan(doc));
    ASSERT_TRUE(doc.planError());
    EXPECT_EQ(doc.planError()->rows.size(), 2u) << doc.planErrorText().toStdString();
    EXPECT_TRUE(doc.planErrorText().startsWith(QStringLiteral("After “Change field parameters”"))) << doc.planErrorText().toStdString();
    EXPECT_TRUE(map.showsLastGoodPlan());
}

// Issue 11, "Readable at every size": an undo that changes the field's extent fits the field
// again, even when the user had zoomed in; an undo that leaves the extent alone keeps the view.
TEST(MapView, anUndoThatChangesTheExtentRefitsTheField)
{
    Fixture f;
    const double fitted = f.map->pixelsPerMetre();
    // Move the first anchor 20 m west: the field grows, and the view is left as it was.
    const Anchor a = f.doc.anchors().anchors.front();
    auto local = f.doc.geodeticToLocal(a.position);
    ASSERT_TRUE(local);
    auto far = f.doc.localToGeodetic(*local + Eigen::Vector2d(-20.0, 0.0), a.position.heightM);
    ASSERT_TRUE(far);
    ASSERT_TRUE(commands::moveAnchor(f.doc, 0, *far));
    ASSERT_TRUE(testing::waitForPlan(f.doc));
    QCoreApplication::processEvents();
    // The user zooms in; the undo brings the small field back, and it is fitted whole.
    f.map->scale(3.0, 3.0);
    const double zoomed = f.map->pixelsPerMetre();
    f.doc.undoStack()->undo();
    ASSERT_TRUE(testing::waitForPlan(f.doc));
    QCoreApplication::processEvents();
    EXPECT_NEAR(f.map->pixelsPerMetre(), fitted, fitted * 0.02);
    EXPECT_LT(f.map->pixelsPerMetre(), zoomed);

    // An edit and its undo that leave the extent alone (a rename) keep the user's zoom.
    f.map->scale(2.0, 2.0);
    const double kept = f.map->pixelsPerMetre();
    ASSERT_TRUE(commands::renameAnchor(f.doc, 0, QStringLiteral("renamed")));
    ASSERT_TRUE(testing::waitForPlan(f.doc));
    f.doc.undoStack()->undo();
    ASSERT_TRUE(testing::waitForPlan(f.doc));
    QCoreApplication::processEvents();
    EXPECT_DOUBLE_EQ(f.map->pixelsPerMetre(), kept);
}

// Issue 11, "What a desktop tool has": the measure tool gives distance and area in metres and
// square metres, and changes nothing of the mission.
TEST(MapView, theMeasureToolGivesDistanceAndArea)
{
    Fixture f;
    const int edits = f.doc.undoStack()->count();
    const std::size_t anchors = f.doc.anchors().anchors.size();
    f.map->setMeasureMode(true);
    QSignalSpy said(f.map.get(), &MapView::message);
    // A 3 m x 4 m right triangle in the local frame, clicked where its corners are on screen.
    const QPointF origin = f.map->mapToScene(f.map->viewport()->rect().center());
    for (const QPointF& d : {QPointF(0, 0), QPointF(3, 0), QPointF(3, 4)}) {
        const QPoint at = f.map->mapFromScene(origin + d);
        QTest::mouseClick(f.map->viewport(), Qt::LeftButton, {}, at);
    }
    ASSERT_EQ(f.map->measurePoints().size(), 3u);
    const double tolerance = 2.0 / f.map->pixelsPerMetre();  // a click lands on a whole pixel
    EXPECT_NEAR(f.map->measuredLengthM(), 7.0, 2.0 * tolerance);
    EXPECT_NEAR(f.map->measuredAreaM2(), 6.0, 8.0 * tolerance);
    EXPECT_TRUE(f.map->measureText().contains(QStringLiteral(" m, area "))) << f.map->measureText().toStdString();
    EXPECT_TRUE(f.map->measureText().endsWith(QStringLiteral(" m²")));
    EXPECT_EQ(said.count(), 3);
    (void)f.map->viewport()->grab();  // draws without trouble
    // Nothing of the mission changed: no anchor added, no undo step.
    EXPECT_EQ(f.doc.anchors().anchors.size(), anchors);
    EXPECT_EQ(f.doc.undoStack()->count(), edits);
    // Esc starts a new measurement; leaving the mode clears it.
    QTest::keyClick(f.map.get(), Qt::Key_Escape);
    EXPECT_TRUE(f.map->measurePoints().empty());
    EXPECT_TRUE(f.map->measureMode());
    QTest::mouseClick(f.map->viewport(), Qt::LeftButton, {}, f.map->viewport()->rect().center());
    EXPECT_EQ(f.map->measurePoints().size(), 1u);
    EXPECT_TRUE(f.map->measureText().endsWith(QStringLiteral("0.00 m")));
    f.map->setMeasureMode(false);
    EXPECT_TRUE(f.map->measurePoints().empty());
}

}  // namespace
}  // namespace sp
