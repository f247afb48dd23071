#include "commands.h"
#include "mission_document.h"
#include "plan_wait.h"

#include "mission/demo.h"
#include "mission/mission_file.h"

#include <QSignalSpy>
#include <QTemporaryDir>

#include <gtest/gtest.h>

namespace sp {
namespace {

MissionDocument* demoDoc(QObject* parent = nullptr)
{
    auto* doc = new MissionDocument(parent);
    auto ok = doc->loadDemo();
    EXPECT_TRUE(ok.has_value()) << (ok ? "" : ok.error().toString().toStdString());
    EXPECT_TRUE(testing::waitForPlan(*doc));
    return doc;
}

TEST(MissionDocument, demoPlansAndIsClean)
{
    std::unique_ptr<MissionDocument> doc(demoDoc());
    ASSERT_NE(doc->mission(), nullptr);
    EXPECT_FALSE(doc->planError().has_value());
    EXPECT_FALSE(doc->isDirty());
    EXPECT_EQ(doc->anchors().anchors.size(), 4u);
    EXPECT_EQ(doc->mission()->path.points.size(), 9u);
    EXPECT_TRUE(doc->settings().epsg.has_value());
    EXPECT_TRUE(doc->settings().origin.has_value());
}

TEST(MissionDocument, moveAnchorReplansAndUndoRestoresExactly)
{
    std::unique_ptr<MissionDocument> doc(demoDoc());
    const Anchor before = doc->anchors().anchors[1];
    const Eigen::Vector2d knotBefore = doc->mission()->path.points[2].position;
    QSignalSpy planned(doc.get(), &MissionDocument::planned);

    Geodetic moved = before.position;
    moved.latDeg += 2e-6;  // about 0.22 m north
    ASSERT_TRUE(commands::moveAnchor(*doc, 1, moved).has_value());
    ASSERT_TRUE(testing::waitForPlan(*doc));
    EXPECT_EQ(planned.count(), 1);
    EXPECT_TRUE(doc->isDirty());
    const Eigen::Vector2d knotAfter = doc->mission()->path.points[2].position;
    EXPECT_GT((knotAfter - knotBefore).norm(), 0.1);

    doc->undoStack()->undo();
    EXPECT_EQ(doc->anchors().anchors[1].position, before.position);  // at once; the plan follows
    ASSERT_TRUE(testing::waitForPlan(*doc));
    EXPECT_EQ(doc->mission()->path.points[2].position, knotBefore);
    EXPECT_FALSE(doc->isDirty());

    doc->undoStack()->redo();
    EXPECT_EQ(doc->anchors().anchors[1].position, moved);
    EXPECT_TRUE(doc->isDirty());
}

TEST(MissionDocument, consecutiveMovesOfOneAnchorMerge)
{
    std::unique_ptr<MissionDocument> doc(demoDoc());
    const Geodetic start = doc->anchors().anchors[0].position;
    for (int i = 1; i <= 5; ++i) {
        Geodetic g = start;
        g.lonDeg += i * 1e-7;
        ASSERT_TRUE(commands::moveAnchor(*doc, 0, g).has_value());
    }
    EXPECT_EQ(doc->undoStack()->count(), 1);
    Geodetic other = doc->anchors().anchors[2].position;
    other.lonDeg += 1e-7;
    ASSERT_TRUE(commands::moveAnchor(*doc, 2, other).has_value());
    EXPECT_EQ(doc->undoStack()->count(), 2);
    doc->undoStack()->undo();
    doc->undoStack()->undo();
    EXPECT_EQ(doc->anchors().anchors[0].position, start);
}

TEST(MissionDocument, addDeleteRenameAreUndoable)
{
    std::unique_ptr<MissionDocument> doc(demoDoc());
    ASSERT_TRUE(commands::renameAnchor(*doc, 0, QStringLiteral("north-west")).has_value());
    EXPECT_EQ(doc->anchors().anchors[0].name, QStringLiteral("north-west"));
    EXPECT_FALSE(commands::renameAnchor(*doc, 1, QStringLiteral("north-west")).has_value());
    EXPECT_FALSE(commands::renameAnchor(*doc, 1, QStringLiteral("  ")).has_value());
    EXPECT_FALSE(commands::deleteAnchor(*doc, 4).has_value());

    ASSERT_TRUE(commands::deleteAnchor(*doc, 3).has_value());
    EXPECT_EQ(doc->anchors().anchors.size(), 3u);
    ASSERT_TRUE(testing::waitForPlan(*doc));
    // Three anchors cannot form rows: the edit stays, the error is reported, nothing crashes.
    EXPECT_EQ(doc->mission(), nullptr);
    ASSERT_TRUE(doc->planError().has_value());
    EXPECT_FALSE(doc->planError()->message.isEmpty());

    Anchor a;
    a.position = doc->anchors().anchors[2].position;
    a.position.latDeg -= 4e-5;
    ASSERT_TRUE(commands::addAnchor(*doc, -1, a).has_value());
    EXPECT_EQ(doc->anchors().anchors.size(), 4u);
    EXPECT_FALSE(doc->anchors().anchors[3].name.isEmpty());
    ASSERT_TRUE(testing::waitForPlan(*doc));
    EXPECT_NE(doc->mission(), nullptr);

    while (doc->undoStack()->canUndo())
        doc->undoStack()->undo();
    EXPECT_EQ(doc->anchors().anchors[0].name, QStringLiteral("p1"));
    EXPECT_EQ(doc->anchors().anchors.size(), 4u);
    EXPECT_FALSE(doc->isDirty());
}

TEST(MissionDocument, tableIIIFailureKeepsDocumentUsable)
{
    std::unique_ptr<MissionDocument> doc(demoDoc());
    FieldParams wide = doc->settings().field;
    wide.wp = 10.0;  // (w_f + w_p)/2 = 5.4 m > r_m = 2.5 m: Table III has no solution
    ASSERT_TRUE(commands::setFieldParams(*doc, wide).has_value());
    ASSERT_TRUE(testing::waitForPlan(*doc));
    EXPECT_EQ(doc->mission(), nullptr);
    ASSERT_TRUE(doc->planError().has_value());
    EXPECT_EQ(doc->planError()->kind, Error::Kind::Geometry);
    EXPECT_FALSE(doc->save().has_value());

    doc->undoStack()->undo();
    EXPECT_DOUBLE_EQ(doc->settings().field.wp, 2.797);
    ASSERT_TRUE(testing::waitForPlan(*doc));
    EXPECT_NE(doc->mission(), nullptr);
    EXPECT_FALSE(doc->planError().has_value());
}

TEST(MissionDocument, invalidParametersAreRefusedWithoutAnUndoStep)
{
    std::unique_ptr<MissionDocument> doc(demoDoc());
    FieldParams bad = doc->settings().field;
    bad.wf = -1.0;
    auto r = commands::setFieldParams(*doc, bad);
    ASSERT_FALSE(r.has_value());
    EXPECT_FALSE(r.error().message.isEmpty());
    VehicleFootprint v = doc->settings().vehicle;
    v.track = 0.0;
    EXPECT_FALSE(commands::setVehicleFootprint(*doc, v).has_value());
    Timing t;
    t.segmentTimeS = -3.0;
    EXPECT_FALSE(commands::setTiming(*doc, t).has_value());
    EXPECT_FALSE(commands::setCrs(*doc, 999999).has_value());
    EXPECT_EQ(doc->undoStack()->count(), 0);
    EXPECT_FALSE(doc->isDirty());
}

TEST(MissionDocument, timingAndVehicleReplan)
{
    std::unique_ptr<MissionDocument> doc(demoDoc());
    const double before = doc->mission()->path.spline.duration();
    Timing t = doc->settings().timing;
    t.segmentTimeS = 20.0;
    ASSERT_TRUE(commands::setTiming(*doc, t).has_value());
    ASSERT_TRUE(testing::waitForPlan(*doc));
    EXPECT_NEAR(doc->mission()->path.spline.duration(), before / 2.0, 1e-9);

    VehicleFootprint v = doc->settings().vehicle;
    v.track = 1.5;
    ASSERT_TRUE(commands::setVehicleFootprint(*doc, v).has_value());
    ASSERT_TRUE(testing::waitForPlan(*doc));
    EXPECT_DOUBLE_EQ(doc->mission()->settings.vehicle.track, 1.5);
    EXPECT_EQ(doc->undoStack()->count(), 2);
}

TEST(MissionDocument, changingTheCrsKeepsTheFieldInPlace)
{
    std::unique_ptr<MissionDocument> doc(demoDoc());
    const Eigen::Vector2d p1 = doc->mission()->path.points[0].position;
    ASSERT_TRUE(commands::setCrs(*doc, 32651).has_value());  // UTM 51N
    ASSERT_TRUE(testing::waitForPlan(*doc));
    ASSERT_NE(doc->mission(), nullptr);
    EXPECT_EQ(doc->settings().epsg, 32651);
    // Same origin position, different grid: within a metre of where it was (grid convergence).
    EXPECT_LT((doc->mission()->path.points[0].position - p1).norm(), 1.0);
    EXPECT_TRUE(doc->crsDisplayName().contains(QStringLiteral("32651")));
}

TEST(MissionDocument, saveThenOpenRoundTrips)
{
    QTemporaryDir dir;
    ASSERT_TRUE(dir.isValid());
    const QString path = dir.filePath(QStringLiteral("field.strippilot.json"));
    std::unique_ptr<MissionDocument> doc(demoDoc());
    Geodetic g = doc->anchors().anchors[2].position;
    g.lonDeg += 3e-7;
    ASSERT_TRUE(commands::moveAnchor(*doc, 2, g).has_value());
    ASSERT_TRUE(commands::renameAnchor(*doc, 2, QStringLiteral("r2-start")).has_value());
    EXPECT_FALSE(doc->save().has_value());  // no file yet
    QSignalSpy dirty(doc.get(), &MissionDocument::dirtyChanged);
    auto saved = doc->saveAs(path);
    ASSERT_TRUE(saved.has_value()) << saved.error().toString().toStdString();
    EXPECT_FALSE(doc->isDirty());
    EXPECT_EQ(doc->filePath(), path);
    EXPECT_GE(dirty.count(), 1);

    MissionDocument reopened;
    auto opened = reopened.open(path);
    ASSERT_TRUE(opened.has_value()) << opened.error().toString().toStdString();
    ASSERT_TRUE(testing::waitForPlan(reopened));
    EXPECT_FALSE(reopened.isDirty());
    ASSERT_EQ(reopened.anchors().anchors.size(), 4u);
    EXPECT_EQ(reopened.anchors().anchors[2].name, QStringLiteral("r2-start"));
    EXPECT_NEAR(reopened.anchors().anchors[2].position.lonDeg, g.lonDeg, 1e-10);
    EXPECT_EQ(reopened.settings().epsg, doc->settings().epsg);
    EXPECT_EQ(reopened.settings().field, doc->settings().field);
    ASSERT_NE(reopened.mission(), nullptr);
    EXPECT_LT((reopened.mission()->path.points[6].position - doc->mission()->path.points[6].position).norm(), 1e-6);
}

TEST(MissionDocument, openingAMissingFileLeavesTheDocumentAlone)
{
    std::unique_ptr<MissionDocument> doc(demoDoc());
    auto r = doc->open(QStringLiteral("/nonexistent/mission.json"));
    ASSERT_FALSE(r.has_value());
    EXPECT_TRUE(r.error().toString().contains(QStringLiteral("mission.json")));
    EXPECT_NE(doc->mission(), nullptr);
    EXPECT_EQ(doc->anchors().anchors.size(), 4u);
}

TEST(MissionDocument, importReplacesAnchorsAndMarksDirty)
{
    std::unique_ptr<MissionDocument> doc(demoDoc());
    auto r = doc->importAnchors(QStringLiteral(STRIPPILOT_SOURCE_DIR "/resources/demo/pingtung-demo-anchors.csv"));
    ASSERT_TRUE(r.has_value()) << r.error().toString().toStdString();
    EXPECT_TRUE(doc->isDirty());
    EXPECT_EQ(doc->anchors().anchors.size(), 4u);
    ASSERT_TRUE(testing::waitForPlan(*doc));
    EXPECT_NE(doc->mission(), nullptr);
    EXPECT_EQ(doc->undoStack()->count(), 0);
}

// An imported field starts from the documented defaults, not from the open mission (here the
// demo: the paper's spline, driving order, rows as surveyed, 40 s segments).
TEST(MissionDocument, anImportedFieldStartsFromTheDocumentedDefaults)
{
    std::unique_ptr<MissionDocument> doc(demoDoc());
    ASSERT_EQ(doc->settings().pathStyle, PathStyle::PaperSpline);
    ASSERT_TRUE(doc->settings().timing.segmentTimeS.has_value());
    VehicleFootprint v = doc->settings().vehicle;
    v.track = 1.4;
    ASSERT_TRUE(commands::setVehicleFootprint(*doc, v).has_value());
    ASSERT_TRUE(doc->importAnchors(QStringLiteral(STRIPPILOT_SOURCE_DIR "/resources/demo/pingtung-demo-anchors.csv")).has_value());
    const MissionSettings& s = doc->settings();
    EXPECT_EQ(s.pathStyle, PathStyle::StraightRows);
    EXPECT_EQ(s.anchorOrder, AnchorOrder::Geometry);
    EXPECT_EQ(s.rowOrder.kind, RowOrder::Kind::Auto);
    EXPECT_FALSE(s.timing.segmentTimeS.has_value());
    EXPECT_DOUBLE_EQ(s.timing.rowSpeedMps, 0.5);
    EXPECT_DOUBLE_EQ(s.timing.turnSpeedMps, 0.3);
    EXPECT_EQ(s.field, FieldParams{});
    EXPECT_EQ(s.vehicle, VehicleFootprint{});
    EXPECT_TRUE(s.epsg.has_value());  // chosen for the new anchors
    ASSERT_TRUE(testing::waitForPlan(*doc));
    ASSERT_NE(doc->mission(), nullptr);
    EXPECT_EQ(doc->mission()->settings.pathStyle, PathStyle::StraightRows);
}

// An edit takes effect at once; its plan follows off the GUI thread. Until it is in, mission()
// is the plan of the state before, so that the map can keep showing it.
TEST(MissionDocument, theStateChangesAtOnceAndThePlanFollows)
{
    std::unique_ptr<MissionDocument> doc(demoDoc());
    const Mission* before = doc->mission();
    ASSERT_NE(before, nullptr);
    QSignalSpy state(doc.get(), &MissionDocument::stateChanged);
    QSignalSpy plan(doc.get(), &MissionDocument::planChanged);
    QSignalSpy planning(doc.get(), &MissionDocument::planningChanged);
    Geodetic g = doc->anchors().anchors[0].position;
    g.lonDeg += 2e-6;
    ASSERT_TRUE(commands::moveAnchor(*doc, 0, g).has_value());
    EXPECT_EQ(state.count(), 1);
    EXPECT_EQ(doc->anchors().anchors[0].position, g);
    EXPECT_FALSE(doc->planIsCurrent());
    EXPECT_EQ(doc->mission(), before);  // no plan delivered from inside the edit
    EXPECT_EQ(plan.count(), 0);
    ASSERT_EQ(planning.count(), 1);
    EXPECT_TRUE(planning.at(0).at(0).toBool());

    ASSERT_TRUE(testing::waitForPlan(*doc));
    EXPECT_EQ(plan.count(), 1);
    ASSERT_EQ(planning.count(), 2);
    EXPECT_FALSE(planning.at(1).at(0).toBool());
    ASSERT_NE(doc->mission(), nullptr);
    EXPECT_NE(doc->mission(), before);
    EXPECT_EQ(doc->mission()->anchors.anchors[0].position, g);
}

// Edits faster than the planner: only the newest state's plan is ever delivered, the older runs
// are skipped or their results dropped.
TEST(MissionDocument, aNewerEditSupersedesAnOlderRun)
{
    std::unique_ptr<MissionDocument> doc(demoDoc());
    QSignalSpy plan(doc.get(), &MissionDocument::planChanged);
    const Geodetic start = doc->anchors().anchors[1].position;
    Geodetic g = start;
    for (int i = 1; i <= 8; ++i) {
        g.latDeg = start.latDeg + i * 1e-6;
        ASSERT_TRUE(commands::moveAnchor(*doc, 1, g).has_value());
    }
    ASSERT_TRUE(testing::waitForPlan(*doc));
    QTest::qWait(50);  // anything still queued from the older runs would arrive now
    EXPECT_EQ(plan.count(), 1);
    ASSERT_NE(doc->mission(), nullptr);
    EXPECT_EQ(doc->mission()->anchors.anchors[1].position, g);
    EXPECT_EQ(doc->undoStack()->count(), 1);  // one gesture, one undo step, as before
}

TEST(MissionDocument, waitForPlanDeliversThePlanOfTheCurrentStateOnce)
{
    std::unique_ptr<MissionDocument> doc(demoDoc());
    QSignalSpy plan(doc.get(), &MissionDocument::planChanged);
    Timing t = doc->settings().timing;
    t.segmentTimeS = 20.0;
    ASSERT_TRUE(commands::setTiming(*doc, t).has_value());
    doc->waitForPlan();
    EXPECT_TRUE(doc->planIsCurrent());
    EXPECT_EQ(plan.count(), 1);
    ASSERT_NE(doc->mission(), nullptr);
    EXPECT_EQ(doc->mission()->settings.timing.segmentTimeS, 20.0);
    QTest::qWait(50);  // the worker's queued delivery finds it taken
    EXPECT_EQ(plan.count(), 1);
    doc->waitForPlan();  // nothing in flight: returns at once
    EXPECT_EQ(plan.count(), 1);
}

// Saving right after an edit writes the plan of that edit, not the one before it.
TEST(MissionDocument, saveWritesThePlanOfTheCurrentState)
{
    QTemporaryDir dir;
    ASSERT_TRUE(dir.isValid());
    const QString path = dir.filePath(QStringLiteral("now.strippilot.json"));
    std::unique_ptr<MissionDocument> doc(demoDoc());
    ASSERT_TRUE(doc->saveAs(path).has_value());
    Geodetic g = doc->anchors().anchors[2].position;
    g.latDeg += 3e-6;
    ASSERT_TRUE(commands::moveAnchor(*doc, 2, g).has_value());
    ASSERT_FALSE(doc->planIsCurrent());
    ASSERT_TRUE(doc->save().has_value());
    EXPECT_TRUE(doc->planIsCurrent());
    auto loaded = loadMission(path);
    ASSERT_TRUE(loaded.has_value()) << loaded.error().toString().toStdString();
    EXPECT_EQ(loaded->anchors.anchors[2].position, g);
    ASSERT_NE(doc->mission(), nullptr);
    EXPECT_LT((loaded->path.points[6].position - doc->mission()->path.points[6].position).norm(), 1e-9);
}

TEST(MissionDocument, rowOrderAndAnchorPairingAreOneUndoStepEach)
{
    std::unique_ptr<MissionDocument> doc(demoDoc());
    ASSERT_TRUE(commands::setRowOrder(*doc, RowOrder{RowOrder::Kind::Skip, 2}).has_value());
    EXPECT_EQ(doc->settings().rowOrder, (RowOrder{RowOrder::Kind::Skip, 2}));
    EXPECT_FALSE(commands::setRowOrder(*doc, RowOrder{RowOrder::Kind::Skip, 0}).has_value());
    ASSERT_TRUE(commands::setAnchorOrder(*doc, AnchorOrder::Geometry).has_value());
    EXPECT_EQ(doc->settings().anchorOrder, AnchorOrder::Geometry);
    EXPECT_EQ(doc->undoStack()->count(), 2);
    ASSERT_TRUE(commands::setAnchorOrder(*doc, AnchorOrder::Geometry).has_value());  // no change, no step
    EXPECT_EQ(doc->undoStack()->count(), 2);
    doc->undoStack()->undo();
    doc->undoStack()->undo();
    EXPECT_EQ(doc->settings().rowOrder.kind, RowOrder::Kind::Survey);  // the demo's
    EXPECT_EQ(doc->settings().anchorOrder, AnchorOrder::Driving);
    ASSERT_TRUE(testing::waitForPlan(*doc));
    EXPECT_FALSE(doc->isDirty());
}

}  // namespace
}  // namespace sp
