// The map's layers and what they draw by zoom level: polylines kept at levels of detail, labels
// that never overlap, knot markers only when zoomed in, findings clustered when zoomed out, and
// layers that remake only what changed.
#include "../support/farm_field.h"
#include "commands.h"
#include "label_placer.h"
#include "layers/anchors_layer.h"
#include "layers/findings_layer.h"
#include "layers/generated_points_layer.h"
#include "layers/path_layer.h"
#include "lod_polyline.h"
#include "map_view.h"
#include "mission_document.h"
#include "plan_wait.h"

#include <QFile>
#include <QTemporaryDir>
#include <QTest>

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <random>

namespace sp {
namespace {

// Seeded random walks of a few thousand points (several chunks): every level keeps every point
// of the full line within its tolerance, keeps both ends, and has no more points than the level
// below it.
TEST(LodPolyline, everyLevelKeepsThePolylineWithinItsTolerance)
{
    std::mt19937 rng(7);
    std::normal_distribution<double> step(0.0, 0.03);
    for (int trial = 0; trial < 5; ++trial) {
        QPolygonF full;
        QPointF p(0, 0);
        const int n = 2500 + 700 * trial;
        for (int i = 0; i < n; ++i) {
            p += QPointF(0.02 + step(rng), step(rng));
            full << p;
        }
        const map::LodPolyline line(full);
        EXPECT_EQ(line.points(), full);
        for (int level = 1; level < map::LodPolyline::kLevels; ++level) {
            const double tol = map::LodPolyline::toleranceM(level);
            EXPECT_LE(line.pointCount(level), line.pointCount(level - 1));
            // Every point of the full line lies within the tolerance of the level's segments.
            for (qsizetype i = 0; i < full.size(); i += 7)
                EXPECT_TRUE(line.isNear(full[i], tol + 1e-9, level)) << "trial " << trial << " level " << level << " point " << i;
        }
        EXPECT_TRUE(line.isNear(full.front(), 1e-9, map::LodPolyline::kLevels - 1));
        EXPECT_TRUE(line.isNear(full.back(), 1e-9, map::LodPolyline::kLevels - 1));
        EXPECT_LT(line.pointCount(map::LodPolyline::kLevels - 1), full.size() / 10);
    }
}

TEST(LodPolyline, theLevelIsTheCoarsestWithinAPixel)
{
    for (double ppm : {0.1, 1.0, 3.0, 12.5, 50.0, 400.0}) {
        const int level = map::LodPolyline::levelFor(ppm);
        EXPECT_LE(map::LodPolyline::toleranceM(level) * ppm, map::LodPolyline::kMaxErrorPx) << ppm;
        if (level + 1 < map::LodPolyline::kLevels) {
            EXPECT_GT(map::LodPolyline::toleranceM(level + 1) * ppm, map::LodPolyline::kMaxErrorPx) << ppm;
        }
    }
    EXPECT_EQ(map::LodPolyline::levelFor(1000.0), 0);
}

// Seeded random label boxes: the ones placed never overlap, and one that overlaps nothing placed
// is never refused.
TEST(LabelPlacer, placedLabelsNeverOverlap)
{
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> x(0, 800), y(0, 600), w(10, 90), h(8, 20);
    map::LabelPlacer placer(0.0);
    std::vector<QRectF> placed;
    for (int i = 0; i < 600; ++i) {
        const QRectF r(x(rng), y(rng), w(rng), h(rng));
        bool free = true;
        for (const QRectF& q : placed)
            free = free && !q.intersects(r);
        const bool ok = placer.place(r);
        EXPECT_EQ(ok, free) << i;
        if (ok)
            placed.push_back(r);
    }
    EXPECT_EQ(placer.placed(), static_cast<int>(placed.size()));
    EXPECT_GT(placed.size(), 20u);
    EXPECT_LT(placed.size(), 600u);
}

/// An 8-row farm (60 m rows, straight rows) imported from an EPSG:3826 CSV, shown on a map.
struct FarmMap {
    QTemporaryDir dir;
    MissionDocument doc;
    std::unique_ptr<MapView> map;

    explicit FarmMap(QSize size = {900, 700})
    {
        testing::FarmFieldSpec spec;
        spec.rows = 8;
        spec.rowLengthM = 60.0;
        const QString csv = dir.filePath(QStringLiteral("farm.csv"));
        QFile f(csv);
        EXPECT_TRUE(f.open(QIODevice::WriteOnly));
        f.write(testing::farmCsv(spec));
        f.close();
        auto ok = doc.importAnchors(csv, AnchorImportOptions{.csvEpsg = 3826});
        EXPECT_TRUE(ok.has_value()) << (ok ? "" : ok.error().toString().toStdString());
        map = std::make_unique<MapView>(&doc);
        map->resize(size);
        map->show();
        EXPECT_TRUE(testing::waitForPlan(doc));
        EXPECT_NE(doc.mission(), nullptr) << (doc.planError() ? doc.planError()->toString().toStdString() : "");
        map->fitToField();
    }
    template <typename L>
    const L& layer(MapView::Layer l) const
    {
        return static_cast<const L&>(map->layer(l));
    }
    void paint() const { (void)map->viewport()->grab(); }
};

// A straight-rows turn has a knot every 0.1 m: none of them is drawn when the whole field is on
// screen (they would bury the turn), and they appear when zoomed in on a turn.
TEST(MapLayers, turnKnotsAppearOnlyWhenZoomedIn)
{
    FarmMap f;
    const auto& generated = f.layer<map::GeneratedPointsLayer>(MapView::Layer::Generated);
    ASSERT_GT(generated.featureCount(), 100);
    f.paint();
    EXPECT_EQ(generated.markersDrawn(), 0);
    EXPECT_FALSE(generated.markersShownAt(f.map->pixelsPerMetre()));

    const auto& pts = f.doc.mission()->path.points;
    const Eigen::Vector2d turn = pts[pts.size() / 2].position;
    const double s = 200.0 / f.map->pixelsPerMetre();
    f.map->scale(s, s);
    f.map->centreOn(QPointF(turn.x(), turn.y()));
    f.paint();
    EXPECT_GT(generated.markersDrawn(), 3);
    // Never more than the screen holds at their spacing: 900 x 700 px at 10 px apart at least.
    EXPECT_LT(generated.markersDrawn(), 900 * 700 / 100);
}

// The anchors are always drawn, but their names only where they fit: a small map of the farm
// leaves most out, a close view of one anchor shows its name.
TEST(MapLayers, anchorNamesNeverPileUp)
{
    FarmMap f(QSize(320, 260));
    const auto& anchors = f.layer<map::AnchorsLayer>(MapView::Layer::Anchors);
    ASSERT_EQ(anchors.featureCount(), 16);
    f.paint();
    EXPECT_GT(anchors.labelsDrawn(), 0);
    EXPECT_LT(anchors.labelsDrawn(), 16);
    EXPECT_LT(anchors.radiusAt(f.map->pixelsPerMetre()), map::AnchorsLayer::kRadiusPx);  // crowded: smaller markers

    const QPointF a = *anchors.position(0);
    const double s = 100.0 / f.map->pixelsPerMetre();
    f.map->scale(s, s);
    f.map->centreOn(a);
    f.paint();
    EXPECT_GE(anchors.labelsDrawn(), 1);
    EXPECT_DOUBLE_EQ(anchors.radiusAt(f.map->pixelsPerMetre()), map::AnchorsLayer::kRadiusPx);
}

// A drag moves one anchor: the anchors layer projects that one again, not all of them, and the
// marker is under the mouse at once, before the plan is in.
TEST(MapLayers, aDragReprojectsOnlyTheMovedAnchor)
{
    FarmMap f;
    const auto& anchors = f.layer<map::AnchorsLayer>(MapView::Layer::Anchors);
    const QPoint start = f.map->anchorViewportPos(5);
    const QPoint end = start + QPoint(12, -9);
    QTest::mousePress(f.map->viewport(), Qt::LeftButton, {}, start);
    QTest::mouseMove(f.map->viewport(), end);
    EXPECT_EQ(anchors.lastReprojected(), 1);
    EXPECT_LE((f.map->anchorViewportPos(5) - end).manhattanLength(), 2);
    EXPECT_FALSE(f.doc.planIsCurrent());
    QTest::mouseRelease(f.map->viewport(), Qt::LeftButton, {}, end);
    ASSERT_TRUE(testing::waitForPlan(f.doc));
    EXPECT_EQ(f.doc.undoStack()->count(), 1);
}

// Findings closer than a marker on screen are one marker with their count; zoomed out, the demo's
// findings are one cluster whose tooltip lists them.
TEST(MapLayers, findingsClusterWhenZoomedOut)
{
    MissionDocument doc;
    ASSERT_TRUE(doc.loadDemo().has_value());
    ASSERT_TRUE(testing::waitForPlan(doc));
    MapView map(&doc);
    map.resize(900, 700);
    map.show();
    map.fitToField();
    const auto& findings = static_cast<const map::FindingsLayer&>(map.layer(MapView::Layer::Violations));
    const int n = findings.featureCount();
    ASSERT_GE(n, 2);
    const double s = 0.05 / map.pixelsPerMetre();  // 0.05 px/m: the demo's 30 m in a pixel or two
    map.scale(s, s);
    const Eigen::Vector2d first = doc.mission()->report.findings.front().position;
    map.centreOn(QPointF(first.x(), first.y()));
    (void)map.viewport()->grab();
    EXPECT_EQ(findings.markersDrawn(), 1);
    // The cluster's marker is on its worst finding (an error: the demo's wheels on the beds).
    QPointF at;
    for (const PathFinding& f : doc.mission()->report.findings)
        if (f.severity == PathFinding::Severity::Error) {
            at = QPointF(f.position.x(), f.position.y());
            break;
        }
    const QString tip = findings.toolTipAt(at, map.pixelsPerMetre());
    EXPECT_TRUE(tip.contains(QStringLiteral("%1 findings here").arg(n))) << tip.toStdString();

    map.fitToField();
    const double in = 200.0 / map.pixelsPerMetre();
    map.scale(in, in);
    map.centreOn(at);
    EXPECT_FALSE(findings.toolTipAt(at, map.pixelsPerMetre()).contains(QStringLiteral("findings here")));
}

// A plan that draws the same path keeps the path's items: in the paper's style the vehicle's
// tyre width changes only the checks. A moved anchor brings a new path.
TEST(MapLayers, aPlanThatDrawsTheSamePathKeepsItsItems)
{
    MissionDocument doc;
    ASSERT_TRUE(doc.loadDemo().has_value());
    ASSERT_TRUE(testing::waitForPlan(doc));
    MapView map(&doc);
    const auto& path = static_cast<const map::PathLayer&>(map.layer(MapView::Layer::Path));
    const map::LodPolyline* before = path.line();
    ASSERT_NE(before, nullptr);
    VehicleFootprint v = doc.settings().vehicle;
    v.tyreWidth += 0.02;
    ASSERT_TRUE(commands::setVehicleFootprint(doc, v).has_value());
    ASSERT_TRUE(testing::waitForPlan(doc));
    EXPECT_EQ(path.line(), before);

    Geodetic g = doc.anchors().anchors[1].position;
    g.latDeg += 4e-6;
    ASSERT_TRUE(commands::moveAnchor(doc, 1, g).has_value());
    ASSERT_TRUE(testing::waitForPlan(doc));
    EXPECT_NE(path.line(), before);
}

// What is under the mouse is asked of the layers: an anchor names itself, the path its duration.
TEST(MapLayers, tooltipsComeFromTheLayerUnderTheMouse)
{
    FarmMap f;
    const auto& anchors = f.layer<map::AnchorsLayer>(MapView::Layer::Anchors);
    const QPointF a = *anchors.position(1);  // row 1's north end: nothing lies north of it but the headland
    const QString tip = anchors.toolTipAt(a, f.map->pixelsPerMetre());
    EXPECT_TRUE(tip.contains(f.doc.anchors().anchors[1].name)) << tip.toStdString();
    EXPECT_TRUE(anchors.toolTipAt(a + QPointF(0, 40.0 / f.map->pixelsPerMetre()), f.map->pixelsPerMetre()).isEmpty());
    const auto& path = f.layer<map::PathLayer>(MapView::Layer::Path);
    const Eigen::Vector2d mid = f.doc.mission()->path.spline.sample(f.doc.mission()->path.spline.duration() / 3).position;
    EXPECT_TRUE(path.toolTipAt(QPointF(mid.x(), mid.y()), f.map->pixelsPerMetre()).contains(QStringLiteral("Planned path")));
}

// Issue 11, "Readable at every size": View > Layers switches the labels and the legend, and a
// click on the legend collapses it to one row (and opens it again); the field is fitted anew.
TEST(MapLayers, labelsAndTheLegendCanBeHiddenAndTheLegendCollapsed)
{
    FarmMap f(QSize(900, 700));
    const auto& anchors = f.layer<map::AnchorsLayer>(MapView::Layer::Anchors);
    f.paint();
    ASSERT_GT(anchors.labelsDrawn(), 0);
    f.map->setLabelsVisible(false);
    f.paint();
    EXPECT_EQ(anchors.labelsDrawn(), 0);
    EXPECT_EQ(anchors.featureCount(), 16);  // the markers stay
    f.map->setLabelsVisible(true);
    f.paint();
    EXPECT_GT(anchors.labelsDrawn(), 0);

    const QRectF open = f.map->legendBox();
    ASSERT_FALSE(open.isEmpty());
    const double ppm = f.map->pixelsPerMetre();
    QTest::mouseClick(f.map->viewport(), Qt::LeftButton, {}, open.center().toPoint());
    EXPECT_TRUE(f.map->legendCollapsed());
    const QRectF closed = f.map->legendBox();
    EXPECT_LT(closed.height(), open.height() / 3.0);
    EXPECT_GE(f.map->pixelsPerMetre(), ppm);  // the field may take the room the legend left
    QTest::mouseClick(f.map->viewport(), Qt::LeftButton, {}, closed.center().toPoint());
    EXPECT_FALSE(f.map->legendCollapsed());
    EXPECT_EQ(f.map->legendBox(), open);

    // The rows carry their order in the route as numbers, with the labels.
    f.paint();
    EXPECT_EQ(f.map->rowNumbersDrawn(), 8);
    f.map->setLabelsVisible(false);
    f.paint();
    EXPECT_EQ(f.map->rowNumbersDrawn(), 0);
    f.map->setLabelsVisible(true);

    f.map->setLegendVisible(false);
    EXPECT_TRUE(f.map->legendBox().isEmpty());
    f.map->setLegendVisible(true);
    EXPECT_EQ(f.map->legendBox(), open);
    EXPECT_EQ(f.map->selectedAnchor(), -1);  // the clicks on the legend selected nothing
}

}  // namespace
}  // namespace sp
