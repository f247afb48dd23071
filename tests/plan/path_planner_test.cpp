#include "plan/path_planner.h"
#include "plan/segment_times.h"
#include "plan/uturn.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>

using sp::FieldParams;
using sp::PathPoint;
using sp::PlannedPath;
using sp::PointOrigin;
using sp::Row;
using sp::SegmentRole;
using sp::Timing;

namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kRowLen = 4.4291;
constexpr double kSpacing = 3.597;

Row makeRow(Eigen::Vector2d a, Eigen::Vector2d b, const char* an, const char* bn)
{
    Row r;
    r.start = a;
    r.end = b;
    r.startName = QString::fromLatin1(an);
    r.endName = QString::fromLatin1(bn);
    return r;
}

// The demo-like field: row 1 up the y axis, row 2 one row spacing to the right, back down.
std::vector<Row> demoRows()
{
    return {makeRow({0, 0}, {0, kRowLen}, "A1", "A2"), makeRow({kSpacing, kRowLen}, {kSpacing, 0}, "B1", "B2")};
}

Timing fixed(double t)
{
    Timing timing;
    timing.segmentTimeS = t;
    return timing;
}

void expectInterpolates(const PlannedPath& p)
{
    ASSERT_EQ(p.spline.segmentCount(), p.points.size() - 1);
    const auto& kt = p.spline.knotTimes();
    for (std::size_t k = 0; k < p.points.size(); ++k)
        EXPECT_LE((p.spline.position(kt[k]) - p.points[k].position).norm(), 1e-9) << sp::pointLabel(k).toStdString();
    EXPECT_EQ(p.spline.segments().front().x[1], 0.0);
    EXPECT_EQ(p.spline.sample(p.spline.duration()).speed, 0.0);
}

}  // namespace

TEST(PathPlanner, demoGeometryGivesThePapersNineKnots)
{
    const FieldParams field;  // Table II
    auto p = sp::planPath(demoRows(), field, fixed(40.0));
    ASSERT_TRUE(p) << p.error().message.toStdString();
    ASSERT_EQ(p->points.size(), 9u);

    const std::vector<PointOrigin> origins = {PointOrigin::Anchor, PointOrigin::RowMidpoint, PointOrigin::Anchor,
                                              PointOrigin::UTurn,  PointOrigin::UTurn,       PointOrigin::UTurn,
                                              PointOrigin::Anchor, PointOrigin::RowMidpoint, PointOrigin::Anchor};
    const std::vector<int> pointRows = {0, 0, 0, 0, 0, 0, 1, 1, 1};
    const QStringList names = {"A1", "", "A2", "", "", "", "B1", "", "B2"};
    for (std::size_t k = 0; k < 9; ++k) {
        SCOPED_TRACE(testing::Message() << "knot " << k);
        EXPECT_EQ(p->points[k].origin, origins[k]);
        EXPECT_EQ(p->points[k].row, pointRows[k]);
        EXPECT_EQ(sp::pointLabel(k), QStringLiteral("p%1").arg(k + 1));
        EXPECT_EQ(p->points[k].name, names[static_cast<int>(k)]);
    }
    EXPECT_EQ(p->points[1].position, Eigen::Vector2d(0, kRowLen / 2));
    EXPECT_EQ(p->points[7].position, Eigen::Vector2d(kSpacing, kRowLen / 2));

    const std::vector<SegmentRole> roles = {SegmentRole::Row,  SegmentRole::Row,  SegmentRole::Turn, SegmentRole::Turn,
                                            SegmentRole::Turn, SegmentRole::Turn, SegmentRole::Row,  SegmentRole::Row};
    EXPECT_EQ(p->roles, roles);
    EXPECT_EQ(p->segmentRow, (std::vector<int>{0, 0, 0, 0, 0, 0, 1, 1}));
    EXPECT_EQ(p->segmentTimes, std::vector<double>(8, 40.0));
    EXPECT_DOUBLE_EQ(p->spline.duration(), 320.0);
    EXPECT_TRUE(p->warnings.isEmpty()) << p->warnings.join(QLatin1Char('\n')).toStdString();

    // Knots 3..5 (p4, p5, p6) are Table III's, and match the golden figures relative to p3.
    auto u = sp::tableIIIUTurn(Eigen::Vector2d(0, kRowLen), Eigen::Vector2d(kSpacing, kRowLen), kPi / 2,
                               field.rowSpacing(), field.rm);
    ASSERT_TRUE(u);
    EXPECT_EQ(p->points[3].position, u->p4);
    EXPECT_EQ(p->points[4].position, u->p5);
    EXPECT_EQ(p->points[5].position, u->p6);
    EXPECT_NEAR((p->points[4].position - Eigen::Vector2d(1.7985, kRowLen + 4.2365)).norm(), 0.0, 1e-4);
    expectInterpolates(*p);
    // Row 1 takes 0-80 s, the turn 80-240 s, row 2 240-320 s (READING-NOTES §6).
    EXPECT_NEAR((p->spline.position(80.0) - Eigen::Vector2d(0, kRowLen)).norm(), 0.0, 1e-9);
    EXPECT_NEAR((p->spline.position(240.0) - Eigen::Vector2d(kSpacing, kRowLen)).norm(), 0.0, 1e-9);
}

TEST(PathPlanner, papersSurveyedPointsPlanWithoutWarning)
{
    // READING-NOTES §1's p1, p3, p7, p9: spacing 3.5973 m, within 5 cm of the circle.
    const std::vector<Row> rows = {makeRow({4.2990, 0.2982}, {4.2990, 4.7273}, "p1", "p3"),
                                   makeRow({7.8963, 4.7178}, {7.8963, 0.2886}, "p7", "p9")};
    auto p = sp::planPath(rows, FieldParams{}, fixed(40.0));
    ASSERT_TRUE(p) << p.error().message.toStdString();
    EXPECT_EQ(p->points.size(), 9u);
    EXPECT_TRUE(p->warnings.isEmpty());
    EXPECT_EQ(p->points[0].name, QStringLiteral("p1"));
    EXPECT_EQ(p->points[6].name, QStringLiteral("p7"));
    expectInterpolates(*p);
}

TEST(PathPlanner, threeRowsGiveTwoTurnsOnAlternatingEnds)
{
    std::vector<Row> rows = demoRows();
    rows.push_back(makeRow({2 * kSpacing, 0}, {2 * kSpacing, kRowLen}, "C1", "C2"));
    auto p = sp::planPath(rows, FieldParams{}, fixed(40.0));
    ASSERT_TRUE(p) << p.error().message.toStdString();
    ASSERT_EQ(p->points.size(), 15u);
    ASSERT_EQ(p->roles.size(), 14u);
    EXPECT_EQ(sp::pointLabel(p->points.size() - 1), QStringLiteral("p15"));
    EXPECT_EQ(p->points[12].name, QStringLiteral("C1"));
    EXPECT_EQ(p->points[14].name, QStringLiteral("C2"));
    EXPECT_EQ(p->segmentRow, (std::vector<int>{0, 0, 0, 0, 0, 0, 1, 1, 1, 1, 1, 1, 2, 2}));

    // First turn: right, beyond the top end (y > row length). Second turn: left, below y = 0.
    for (std::size_t k = 3; k <= 5; ++k) {
        EXPECT_EQ(p->points[k].origin, PointOrigin::UTurn);
        EXPECT_EQ(p->points[k].row, 0);
        EXPECT_GT(p->points[k].position.y(), kRowLen);
    }
    for (std::size_t k = 9; k <= 11; ++k) {
        EXPECT_EQ(p->points[k].origin, PointOrigin::UTurn);
        EXPECT_EQ(p->points[k].row, 1);
        EXPECT_LT(p->points[k].position.y(), 0.0);
    }
    auto second = sp::tableIIIUTurn(Eigen::Vector2d(kSpacing, 0), Eigen::Vector2d(2 * kSpacing, 0), -kPi / 2,
                                    kSpacing, 2.5);
    ASSERT_TRUE(second);
    EXPECT_TRUE(second->turnsLeft);
    EXPECT_EQ(p->points[9].position, second->p4);
    EXPECT_EQ(p->points[10].position, second->p5);
    EXPECT_EQ(p->points[11].position, second->p6);
    // The second turn mirrors the first about the middle of the field's height.
    EXPECT_NEAR(p->points[10].position.y(), -4.2365, 1e-4);
    EXPECT_NEAR(p->points[10].position.x(), kSpacing + 1.7985, 1e-4);
    expectInterpolates(*p);
}

TEST(PathPlanner, singleRowHasNoTurn)
{
    auto p = sp::planPath({makeRow({1, 1}, {5, 4}, "S", "E")}, FieldParams{}, fixed(10.0));
    ASSERT_TRUE(p);
    ASSERT_EQ(p->points.size(), 3u);
    EXPECT_EQ(p->roles, (std::vector<SegmentRole>{SegmentRole::Row, SegmentRole::Row}));
    EXPECT_EQ(p->points[1].position, Eigen::Vector2d(3, 2.5));
    expectInterpolates(*p);
}

TEST(PathPlanner, speedsTimingUsesChordOverSpeedByRole)
{
    Timing timing;
    timing.rowSpeedMps = 0.5;
    timing.turnSpeedMps = 0.25;
    auto p = sp::planPath(demoRows(), FieldParams{}, timing);
    ASSERT_TRUE(p) << p.error().message.toStdString();
    ASSERT_EQ(p->segmentTimes.size(), 8u);
    for (std::size_t i = 0; i < 8; ++i) {
        const double chord = (p->points[i + 1].position - p->points[i].position).norm();
        const double v = p->roles[i] == SegmentRole::Row ? 0.5 : 0.25;
        EXPECT_DOUBLE_EQ(p->segmentTimes[i], chord / v) << "segment " << i;
        EXPECT_DOUBLE_EQ(p->spline.segments()[i].T, p->segmentTimes[i]);
    }
    EXPECT_NEAR(p->segmentTimes[0], kRowLen / 2 / 0.5, 1e-12);
    // p3 -> p4: chord |(-0.5027, 2.7134)| = 2.7596 m at 0.25 m/s.
    EXPECT_NEAR(p->segmentTimes[2], 2.7596 / 0.25, 1e-3);
    expectInterpolates(*p);
}

TEST(PathPlanner, warnsWhenTheNextRowIsOffTheTurnCircle)
{
    std::vector<Row> rows = demoRows();
    rows[1].start.x() = 3.8;  // surveyed 0.203 m wider than w_f + w_p
    rows[1].end.x() = 3.8;
    auto p = sp::planPath(rows, FieldParams{}, fixed(40.0));
    ASSERT_TRUE(p) << p.error().message.toStdString();
    ASSERT_EQ(p->warnings.size(), 1);
    const QString w = p->warnings.front();
    // |(3.8, 0) - (1.7985, 1.7365)| - 2.5 = 0.150 m.
    EXPECT_TRUE(w.contains(QStringLiteral("0.150 m outside the U-turn circle"))) << w.toStdString();
    EXPECT_TRUE(w.contains(QStringLiteral("row 2 (anchors B1 -> B2)"))) << w.toStdString();
    EXPECT_TRUE(w.contains(QStringLiteral("3.800 m"))) << w.toStdString();
    EXPECT_TRUE(w.contains(QStringLiteral("3.597 m"))) << w.toStdString();

    rows[1].start.x() = 3.62;  // 2 cm off: within tolerance
    rows[1].end.x() = 3.62;
    auto q = sp::planPath(rows, FieldParams{}, fixed(40.0));
    ASSERT_TRUE(q);
    EXPECT_TRUE(q->warnings.isEmpty());
}

TEST(PathPlannerErrors, tableIIIFailureNamesTheRows)
{
    FieldParams wide;
    wide.wp = 4.6;  // (0.8 + 4.6)/2 = 2.7 m > r_m = 2.5 m
    std::vector<Row> rows = {makeRow({0, 0}, {0, 5}, "A1", "A2"), makeRow({5.4, 5}, {5.4, 0}, "B1", "B2")};
    auto p = sp::planPath(rows, wide, fixed(40.0));
    ASSERT_FALSE(p);
    EXPECT_EQ(p.error().kind, sp::Error::Kind::Geometry);
    const QString m = p.error().message;
    EXPECT_TRUE(m.startsWith(QStringLiteral("Cannot plan the U-turn from row 1 (anchors A1 -> A2) to row 2 (anchors B1 -> B2): ")))
        << m.toStdString();
    EXPECT_TRUE(m.contains(QStringLiteral("2.700 m"))) << m.toStdString();
    EXPECT_EQ(p.error().feature, QStringLiteral("row 1 -> row 2"));
}

TEST(PathPlannerErrors, badInputsAreRejected)
{
    EXPECT_FALSE(sp::planPath({}, FieldParams{}, fixed(40.0)));

    auto zero = sp::planPath({makeRow({1, 1}, {1, 1}, "Z1", "Z2")}, FieldParams{}, fixed(40.0));
    ASSERT_FALSE(zero);
    EXPECT_TRUE(zero.error().message.contains(QStringLiteral("Row 1 (anchors Z1 -> Z2) has zero length")))
        << zero.error().message.toStdString();

    auto badT = sp::planPath(demoRows(), FieldParams{}, fixed(-3.0));
    ASSERT_FALSE(badT);
    EXPECT_TRUE(badT.error().message.contains(QStringLiteral("-3 s")));

    Timing slow;
    slow.turnSpeedMps = 0.0;
    auto badV = sp::planPath(demoRows(), FieldParams{}, slow);
    ASSERT_FALSE(badV);
    EXPECT_TRUE(badV.error().message.contains(QStringLiteral("turn speed")));

    FieldParams bad;
    bad.rm = -1.0;
    auto badField = sp::planPath(demoRows(), bad, fixed(40.0));
    ASSERT_FALSE(badField);
    EXPECT_EQ(badField.error().field, QStringLiteral("r_m"));

    // The next row's start straight ahead of the row's end: no side to turn to.
    auto ahead = sp::planPath({makeRow({0, 0}, {0, 4}, "A", "B"), makeRow({0, 6}, {0, 10}, "C", "D")}, FieldParams{},
                              fixed(40.0));
    ASSERT_FALSE(ahead);
    EXPECT_TRUE(ahead.error().message.contains(QStringLiteral("row 1 (anchors A -> B) to row 2")));
}

TEST(PathFromKnots, papersNinePointsReproduceTheGoldenSpline)
{
    const std::vector<Eigen::Vector2d> k = {{4.2990, 0.2982}, {4.2990, 2.5127}, {4.2990, 4.7273},
                                            {3.8879, 6.9429}, {6.0977, 8.0444}, {8.4102, 6.9310},
                                            {7.8963, 4.7178}, {7.8963, 2.5032}, {7.8963, 0.2886}};
    std::vector<PathPoint> pts;
    for (std::size_t i = 0; i < k.size(); ++i)
        pts.push_back(PathPoint{k[i], PointOrigin::Anchor, i < 6 ? 0 : 1, {}});
    const std::vector<SegmentRole> roles = {SegmentRole::Row,  SegmentRole::Row,  SegmentRole::Turn, SegmentRole::Turn,
                                            SegmentRole::Turn, SegmentRole::Turn, SegmentRole::Row,  SegmentRole::Row};
    auto p = sp::pathFromKnots(pts, roles, {0, 0, 0, 0, 0, 0, 1, 1}, std::vector<double>(8, 1.0));
    ASSERT_TRUE(p) << p.error().message.toStdString();
    EXPECT_EQ(p->points.size(), 9u);
    EXPECT_EQ(p->roles, roles);
    EXPECT_NEAR(p->spline.segments()[0].x[2], -0.1304, 5e-4);  // Table IV's lost minus sign
    EXPECT_NEAR(p->spline.segments()[4].x[1], 3.0246, 5e-4);
    EXPECT_NEAR(p->spline.segments()[7].y[3], 1.6408, 5e-4);
    EXPECT_TRUE(p->warnings.isEmpty());

    // Non-zero end velocities are passed through.
    auto moving = sp::pathFromKnots(pts, roles, {0, 0, 0, 0, 0, 0, 1, 1}, std::vector<double>(8, 1.0),
                                    Eigen::Vector2d(0, 0.5), Eigen::Vector2d(0, -0.5));
    ASSERT_TRUE(moving);
    EXPECT_EQ(moving->spline.segments()[0].y[1], 0.5);
}

TEST(PathFromKnots, mismatchedSizesAndBadTimesFail)
{
    std::vector<PathPoint> pts(3);
    pts[0].position = {0, 0};
    pts[1].position = {1, 0};
    pts[2].position = {2, 0};
    const std::vector<SegmentRole> roles2 = {SegmentRole::Row, SegmentRole::Row};
    auto r = sp::pathFromKnots(pts, {SegmentRole::Row}, {0, 0}, {1.0, 1.0});
    ASSERT_FALSE(r);
    EXPECT_TRUE(r.error().message.contains(QStringLiteral("3 knots make 2 segments, but 1 segment roles")))
        << r.error().message.toStdString();
    EXPECT_FALSE(sp::pathFromKnots(pts, roles2, {0}, {1.0, 1.0}));
    EXPECT_FALSE(sp::pathFromKnots(pts, roles2, {0, 0}, {1.0}));
    auto t = sp::pathFromKnots(pts, roles2, {0, 0}, {1.0, 0.0});
    ASSERT_FALSE(t);
    EXPECT_EQ(t.error().feature, QStringLiteral("segment 1"));
    EXPECT_FALSE(sp::pathFromKnots({pts[0]}, {}, {}, {}));
}

TEST(PathPlanner, pointOriginNames)
{
    EXPECT_EQ(sp::toString(PointOrigin::Anchor), QStringLiteral("anchor"));
    EXPECT_EQ(sp::toString(PointOrigin::RowMidpoint), QStringLiteral("row-midpoint"));
    EXPECT_EQ(sp::toString(PointOrigin::UTurn), QStringLiteral("uturn"));
}

// --- segment times ----------------------------------------------------------------------------------

TEST(SegmentTimes, chordOverSpeedByRole)
{
    const std::vector<Eigen::Vector2d> knots = {{0, 0}, {3, 4}, {3, 6}, {0, 6}};
    const std::vector<SegmentRole> roles = {SegmentRole::Row, SegmentRole::Turn, SegmentRole::Row};
    auto t = sp::segmentTimesFromSpeeds(knots, roles, 0.5, 0.25);
    ASSERT_TRUE(t) << t.error().message.toStdString();
    ASSERT_EQ(t->size(), 3u);
    EXPECT_DOUBLE_EQ((*t)[0], 5.0 / 0.5);
    EXPECT_DOUBLE_EQ((*t)[1], 2.0 / 0.25);
    EXPECT_DOUBLE_EQ((*t)[2], 3.0 / 0.5);
}

TEST(SegmentTimes, badSpeedsAreRejected)
{
    const std::vector<Eigen::Vector2d> knots = {{0, 0}, {1, 0}};
    const std::vector<SegmentRole> roles = {SegmentRole::Row};
    for (double bad : {0.0, -0.5, std::nan(""), std::numeric_limits<double>::infinity()}) {
        auto row = sp::segmentTimesFromSpeeds(knots, roles, bad, 0.3);
        ASSERT_FALSE(row) << bad;
        EXPECT_EQ(row.error().field, QStringLiteral("rowSpeed"));
        EXPECT_TRUE(row.error().message.contains(QStringLiteral("m/s")));
        auto turn = sp::segmentTimesFromSpeeds(knots, roles, 0.5, bad);
        ASSERT_FALSE(turn) << bad;
        EXPECT_EQ(turn.error().field, QStringLiteral("turnSpeed"));
    }
}

TEST(SegmentTimes, zeroLengthSegmentIsNamed)
{
    const std::vector<Eigen::Vector2d> knots = {{0, 0}, {1, 0}, {1, 0}, {2, 0}};
    const std::vector<SegmentRole> roles = {SegmentRole::Row, SegmentRole::Turn, SegmentRole::Row};
    auto t = sp::segmentTimesFromSpeeds(knots, roles, 0.5, 0.3);
    ASSERT_FALSE(t);
    EXPECT_EQ(t.error().kind, sp::Error::Kind::Invalid);
    EXPECT_EQ(t.error().feature, QStringLiteral("segment 1"));
    EXPECT_TRUE(t.error().message.contains(QStringLiteral("knots 1 and 2 coincide at (1 m, 0 m)")))
        << t.error().message.toStdString();
}

TEST(SegmentTimes, mismatchedRolesAndNonFiniteKnots)
{
    const std::vector<Eigen::Vector2d> knots = {{0, 0}, {1, 0}, {2, 0}};
    auto few = sp::segmentTimesFromSpeeds(knots, std::vector<SegmentRole>{SegmentRole::Row}, 0.5, 0.3);
    ASSERT_FALSE(few);
    EXPECT_TRUE(few.error().message.contains(QStringLiteral("3 knots make 2 segments, but 1 segment roles")));
    const std::vector<Eigen::Vector2d> one = {{0, 0}};
    EXPECT_FALSE(sp::segmentTimesFromSpeeds(one, std::vector<SegmentRole>{}, 0.5, 0.3));
    const std::vector<Eigen::Vector2d> nan = {{0, 0}, {std::nan(""), 0}};
    auto n = sp::segmentTimesFromSpeeds(nan, std::vector<SegmentRole>{SegmentRole::Row}, 0.5, 0.3);
    ASSERT_FALSE(n);
    EXPECT_EQ(n.error().feature, QStringLiteral("segment 0"));
}
