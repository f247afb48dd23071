#include "../support/farm_field.h"
#include "geo/anchor_import.h"
#include "mission/demo.h"
#include "mission/mission.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>

namespace sp {
namespace {

// The demo anchors, projected to EPSG:3826 and shifted by the site's coordinates, are the paper's
// p1, p3, p7, p9 of Tables IV/V (shared/data/README.md; READING-NOTES §1).
TEST(DemoMission, LocalFrameReproducesThePapersRowEnds)
{
    auto m = demoMission();
    ASSERT_TRUE(m) << m.error().toString().toStdString();
    EXPECT_EQ(*m->settings.epsg, 3826);
    ASSERT_EQ(m->path.points.size(), 9u);
    const struct {
        std::size_t index;
        double x, y;
    } expected[] = {{0, 4.2990, 0.2982}, {2, 4.2990, 4.7273}, {6, 7.8963, 4.7178}, {8, 7.8963, 0.2886}};
    for (const auto& e : expected) {
        EXPECT_NEAR(m->path.points[e.index].position.x(), e.x, 2e-3) << "knot " << e.index;
        EXPECT_NEAR(m->path.points[e.index].position.y(), e.y, 2e-3) << "knot " << e.index;
        EXPECT_EQ(m->path.points[e.index].origin, PointOrigin::Anchor);
    }
    EXPECT_EQ(m->path.points[1].origin, PointOrigin::RowMidpoint);
    EXPECT_EQ(m->path.points[4].origin, PointOrigin::UTurn);
    EXPECT_EQ(m->path.points[0].name, QStringLiteral("p1"));
}

TEST(DemoMission, PaperTimingAndRestAtBothEnds)
{
    auto m = demoMission();
    ASSERT_TRUE(m);
    ASSERT_EQ(m->path.segmentTimes.size(), 8u);
    for (double T : m->path.segmentTimes)
        EXPECT_DOUBLE_EQ(T, 40.0);
    EXPECT_DOUBLE_EQ(m->path.spline.duration(), 320.0);
    EXPECT_LT(m->path.spline.sample(0.0).speed, 1e-12);
    EXPECT_LT(m->path.spline.sample(320.0).speed, 1e-12);
}

TEST(DemoMission, ChecksFlagTheWheelsAndTheTightTurn)
{
    auto m = demoMission();
    ASSERT_TRUE(m);
    // The paper's global spline bends the row ends, so two wheels cut onto the beds
    // (READING-NOTES §1: "this global spline is a poor path"); the radius is only a warning.
    EXPECT_TRUE(m->report.hasErrors());
    bool wheelError = false;
    for (const PathFinding& f : m->report.findings) {
        EXPECT_NE(f.kind, PathFinding::Kind::RadiusBelowPhysical);
        wheelError = wheelError || f.kind == PathFinding::Kind::WheelOnBed;
    }
    EXPECT_TRUE(wheelError);
    EXPECT_TRUE(m->report.headlandOk);
    EXPECT_LT(m->report.minRadiusM, m->settings.field.rm);
    EXPECT_GT(m->report.minRadiusM, m->report.vehicleMinRadiusM);
    EXPECT_FALSE(m->allWarnings().isEmpty());
}

TEST(Mission, DefaultCrsAndOriginAreResolved)
{
    auto anchors = demoAnchors();
    ASSERT_TRUE(anchors);
    // Rows as surveyed (the default, geometry pairing, puts every row's start on one headland:
    // the straight-rows planner drives such rows in Survey order only once the route through
    // them alternates, which is the route planner's RowOrder::Auto).
    MissionSettings settings;
    settings.anchorOrder = AnchorOrder::Driving;
    settings.rowOrder = RowOrder{RowOrder::Kind::Survey, 1};
    auto m = buildMission(*anchors, settings);
    ASSERT_TRUE(m) << m.error().toString().toStdString();
    EXPECT_EQ(*m->settings.epsg, 3826);  // the anchors lie in Taiwan
    ASSERT_TRUE(m->settings.origin.has_value());
    // Origin is the centroid rounded to whole metres, so the local points stay within a few metres.
    for (const PathPoint& p : m->path.points)
        EXPECT_LT(p.position.norm(), 10.0);
    EXPECT_EQ(m->settings.origin->easting, std::round(m->settings.origin->easting));
}

TEST(Mission, UnknownCrsIsAnError)
{
    auto anchors = demoAnchors();
    ASSERT_TRUE(anchors);
    MissionSettings s;
    s.epsg = 4326;  // geographic, not a plane CRS
    auto m = buildMission(*anchors, s);
    ASSERT_FALSE(m);
    EXPECT_EQ(m.error().kind, Error::Kind::Crs);
}

TEST(Mission, ImpossibleTurnIsAGeometryError)
{
    auto anchors = demoAnchors();
    ASSERT_TRUE(anchors);
    auto s = demoSettings();
    ASSERT_TRUE(s);
    s->field.rm = 1.0;  // (w_f + w_p)/2 = 1.7985 m > r_m
    auto m = buildMission(*anchors, *s);
    ASSERT_FALSE(m);
    EXPECT_EQ(m.error().kind, Error::Kind::Geometry);
}

TEST(Mission, StraightRowsDemoPassesItsChecks)
{
    auto anchors = demoAnchors();
    auto s = demoSettings();
    ASSERT_TRUE(anchors && s);
    s->pathStyle = PathStyle::StraightRows;
    for (const Timing& timing : {s->timing, Timing{std::nullopt, 0.5, 0.3}}) {
        s->timing = timing;
        auto m = buildMission(*anchors, *s);
        ASSERT_TRUE(m) << m.error().toString().toStdString();
        EXPECT_FALSE(m->report.hasErrors());
        EXPECT_LT(m->report.rowDeviationMaxM, 1e-3);
        EXPECT_GE(m->report.minRadiusM, m->report.vehicleMinRadiusM);
        EXPECT_EQ(m->report.wheelOnBedM, 0.0);
        EXPECT_TRUE(m->report.headlandOk);
        EXPECT_EQ(m->settings.pathStyle, PathStyle::StraightRows);
    }
}

// Issue 11, item 8: an anchor surveyed RTK float (or DGPS, or single) is a warning of the plan at
// the anchor, naming it and the wheels' 13 cm; the import's note about it is not repeated.
TEST(Mission, anAnchorThatIsNotRtkFixedIsAWarningAtTheAnchor)
{
    auto anchors = demoAnchors();
    auto s = demoSettings();
    ASSERT_TRUE(anchors && s);
    s->pathStyle = PathStyle::StraightRows;
    anchors->anchors[2].fix = FixQuality::RtkFloat;
    anchors->anchors[3].fix = FixQuality::Dgps;
    anchors->fixNotes << QStringLiteral("demo: p7 is rtk-float, not rtk-fixed");
    auto m = buildMission(*anchors, *s);
    ASSERT_TRUE(m) << m.error().toString().toStdString();
    std::vector<const PathFinding*> fix;
    for (const PathFinding& f : m->report.findings)
        if (f.kind == PathFinding::Kind::AnchorNotFixed)
            fix.push_back(&f);
    ASSERT_EQ(fix.size(), 2U);
    EXPECT_EQ(fix[0]->severity, PathFinding::Severity::Warning);
    EXPECT_FALSE(m->report.hasErrors());
    EXPECT_TRUE(fix[0]->message.contains(anchors->anchors[2].name)) << fix[0]->message.toStdString();
    EXPECT_TRUE(fix[0]->message.contains(QStringLiteral("RTK float"))) << fix[0]->message.toStdString();
    EXPECT_TRUE(fix[0]->message.contains(QStringLiteral("13 cm"))) << fix[0]->message.toStdString();
    EXPECT_TRUE(fix[1]->message.contains(QStringLiteral("DGPS")));
    // At the anchor, on its row: p7 starts the demo's second row (row index 1).
    const std::size_t row = static_cast<std::size_t>(fix[0]->row);
    ASSERT_LT(row, m->pairing.rows.size());
    const Row& r = m->pairing.rows[row];
    EXPECT_LT(std::min((fix[0]->position - r.start).norm(), (fix[0]->position - r.end).norm()), 1e-9);
    // Not an import remark as well.
    for (const QString& w : m->allWarnings())
        EXPECT_FALSE(w.contains(QStringLiteral("not rtk-fixed"))) << w.toStdString();
}

TEST(Mission, StraightRowsInAShallowHeadlandIsAGeometryError)
{
    auto anchors = demoAnchors();
    auto s = demoSettings();
    ASSERT_TRUE(anchors && s);
    s->pathStyle = PathStyle::StraightRows;
    // 2 m: shallower than any turn of the robot needs, three- and five-point turns included.
    s->field.wb = 2.0;
    auto m = buildMission(*anchors, *s);
    ASSERT_FALSE(m);
    EXPECT_EQ(m.error().kind, Error::Kind::Geometry);
    EXPECT_TRUE(m.error().message.contains(QStringLiteral("w_b = 2.000 m"))) << m.error().message.toStdString();
}

TEST(Mission, InvalidParameterIsNamed)
{
    auto anchors = demoAnchors();
    ASSERT_TRUE(anchors);
    MissionSettings s;
    s.field.wf = -0.8;
    auto m = buildMission(*anchors, s);
    ASSERT_FALSE(m);
    EXPECT_FALSE(m.error().field.isEmpty());
}

TEST(Mission, KeepsTheRowPairing)
{
    auto m = demoMission();
    ASSERT_TRUE(m);
    EXPECT_EQ(m->pairing.lines, (QStringList{QStringLiteral("row 1: p1 -> p3"), QStringLiteral("row 2: p7 -> p9")}));
    EXPECT_EQ(m->pairing.anchorIndex.size(), 2u);
    EXPECT_EQ(m->field.rows().size(), 2u);
}

TEST(Mission, ShuffledAnchorsAndRowsAsLinesGiveTheSamePlan)
{
    // The 8-row field (60 m rows), each row's entry end named r<k>s as the robot drives
    // them (odd rows from the south, even rows from the north). Listed in driving order and
    // paired in driving order; shuffled (r1s first) and paired by geometry and names; and drawn
    // as lines, one per row in shuffled order: the same rows, so the same plan.
    auto driving = importAnchorsFromBytes(testing::farmCsv({.rows = 8, .rowLengthM = 60.0}), QStringLiteral("farm.csv"),
                                          AnchorImportOptions{3826});
    ASSERT_TRUE(driving) << driving.error().toString().toStdString();
    for (Anchor& a : driving->anchors) {
        const int row = a.name.mid(1).chopped(1).toInt();
        if (row % 2 == 0)
            a.name = a.name.chopped(1) + (a.name.endsWith(u's') ? u'e' : u's');
    }
    AnchorSet shuffled = *driving;
    std::mt19937 rng(42);
    std::shuffle(shuffled.anchors.begin() + 1, shuffled.anchors.end(), rng);
    AnchorSet lines = shuffled;
    for (Anchor& a : lines.anchors)
        a.rowFeature = a.name.mid(1).chopped(1).toInt() - 1;
    for (std::size_t i = 0; i < lines.anchors.size(); ++i)  // each line from its start to its end
        for (std::size_t j = i + 1; j < lines.anchors.size(); ++j)
            if (lines.anchors[j].rowFeature == lines.anchors[i].rowFeature && lines.anchors[i].name.endsWith(u'e'))
                std::swap(lines.anchors[i], lines.anchors[j]);

    MissionSettings settings;
    settings.pathStyle = PathStyle::StraightRows;
    settings.rowOrder = RowOrder{RowOrder::Kind::Survey, 1};
    settings.anchorOrder = AnchorOrder::Driving;
    auto expected = buildMission(*driving, settings);
    ASSERT_TRUE(expected) << expected.error().toString().toStdString();
    settings.anchorOrder = AnchorOrder::Geometry;
    for (const AnchorSet* set : {&*driving, &shuffled, &lines}) {
        auto m = buildMission(*set, settings);
        ASSERT_TRUE(m) << m.error().toString().toStdString();
        EXPECT_EQ(m->pairing.lines, expected->pairing.lines);
        ASSERT_EQ(m->path.spline.segmentCount(), expected->path.spline.segmentCount());
        for (std::size_t i = 0; i < m->path.spline.segmentCount(); ++i) {
            EXPECT_EQ(m->path.spline.segments()[i].x, expected->path.spline.segments()[i].x) << "segment " << i;
            EXPECT_EQ(m->path.spline.segments()[i].y, expected->path.spline.segments()[i].y) << "segment " << i;
        }
        EXPECT_EQ(m->report.wheelOnBedM, expected->report.wheelOnBedM);
    }
    EXPECT_EQ(expected->pairing.lines[1], QStringLiteral("row 2: r2s -> r2e"));
}

TEST(Mission, PaperStyleDrivesTheRowsOfTheRoute)
{
    // Six rows surveyed as driven (alternately south-north and north-south), ends named a/b,
    // which say nothing of the direction: paired by geometry every row starts on one headland,
    // and the paper's style must still drive them alternately, as the route does, with the same
    // knots as the rows paired in driving order; the path's rows are the field's.
    QByteArray csv("name,lat,lon,alt_m,fix,hdop\n");
    for (int k = 0; k < 6; ++k) {
        const double lon = 120.606151819 + 0.000035 * k;
        const double south = 22.646492796, north = 22.646532795;
        const double first = k % 2 == 0 ? south : north, second = k % 2 == 0 ? north : south;
        csv += QStringLiteral("r%1a,%2,%3,23.5,rtk-fixed,0.6\nr%1b,%4,%3,23.5,rtk-fixed,0.6\n")
                   .arg(k)
                   .arg(first, 0, 'f', 9)
                   .arg(lon, 0, 'f', 9)
                   .arg(second, 0, 'f', 9)
                   .toLatin1();
    }
    auto set = importAnchorsFromBytes(csv, QStringLiteral("rows.csv"));
    ASSERT_TRUE(set) << set.error().toString().toStdString();
    MissionSettings settings = legacyMissionSettings();
    auto expected = buildMission(*set, settings);
    ASSERT_TRUE(expected) << expected.error().toString().toStdString();
    settings.anchorOrder = AnchorOrder::Geometry;
    settings.rowOrder = RowOrder{RowOrder::Kind::Auto, 1};
    auto m = buildMission(*set, settings);
    ASSERT_TRUE(m) << m.error().toString().toStdString();
    EXPECT_EQ(m->path.order.kind, RowOrder::Kind::Serpentine);
    ASSERT_EQ(m->path.points.size(), expected->path.points.size());
    for (std::size_t i = 0; i < m->path.points.size(); ++i) {
        EXPECT_NEAR((m->path.points[i].position - expected->path.points[i].position).norm(), 0.0, 1e-9) << "knot " << i;
        EXPECT_EQ(m->path.points[i].name, expected->path.points[i].name) << "knot " << i;
    }
    ASSERT_EQ(m->path.route.size(), 6u);
    for (std::size_t k = 0; k < 6; ++k) {
        // Geometry pairing orients every row from the south; the route drives odd ones back.
        EXPECT_EQ(m->path.route[k].forward, k % 2 == 0) << "row " << k + 1;
        const Row& row = m->field.rows()[static_cast<std::size_t>(m->path.route[k].row)];
        const Eigen::Vector2d entry = m->path.route[k].forward ? row.start : row.end;
        EXPECT_NEAR((entry - expected->path.points[6 * k].position).norm(), 0.0, 1e-9) << "row " << k + 1;
    }
    EXPECT_EQ(m->path.segmentRow, expected->path.segmentRow);
    EXPECT_EQ(m->report.wheelOnBedM, expected->report.wheelOnBedM);
    EXPECT_EQ(m->report.minRadiusM, expected->report.minRadiusM);
}

TEST(Mission, PairingErrorsNameTheAnchors)
{
    auto set = importAnchorsFromBytes(QByteArray("name,lat,lon\np1,22.646492796,120.606151819\n"
                                                 "p3,22.646532795,120.606151705\np7,22.646532795,120.606186706\n"),
                                      QStringLiteral("odd.csv"));
    ASSERT_TRUE(set);
    MissionSettings settings = legacyMissionSettings();
    auto driving = buildMission(*set, settings);
    ASSERT_FALSE(driving);
    EXPECT_TRUE(driving.error().message.contains(QStringLiteral("p7 starts row 2 but no anchor ends it")))
        << driving.error().toString().toStdString();
    settings.anchorOrder = AnchorOrder::Geometry;
    auto geometry = buildMission(*set, settings);
    ASSERT_FALSE(geometry);
    EXPECT_TRUE(geometry.error().message.startsWith(QStringLiteral("p7 has no end"))) << geometry.error().toString().toStdString();
    EXPECT_EQ(geometry.error().file, QStringLiteral("odd.csv"));
    EXPECT_EQ(geometry.error().line, 4);
}

TEST(Mission, NoAnchors)
{
    auto m = buildMission(AnchorSet{}, MissionSettings{});
    ASSERT_FALSE(m);
}

}  // namespace
}  // namespace sp
