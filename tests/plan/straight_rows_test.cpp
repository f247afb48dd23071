// The straight-rows path style (docs/uturn.md, "Straight-rows turn"): rows exactly straight,
// curvature-continuous U / omega turns inside the headland with the radius rule, timing.
#include "field/field_model.h"
#include "plan/path_check.h"
#include "plan/path_planner.h"
#include "plan/straight_rows.h"
#include "plan/turn_geometry.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <random>

using namespace sp;

namespace {

constexpr double kPi = std::numbers::pi;

Row makeRow(Eigen::Vector2d a, Eigen::Vector2d b, const char* an, const char* bn)
{
    Row r;
    r.start = a;
    r.end = b;
    r.startName = QString::fromLatin1(an);
    r.endName = QString::fromLatin1(bn);
    return r;
}

// The demo's surveyed row ends (local frame, READING-NOTES §1 p1, p3, p7, p9).
std::vector<Row> demoRows()
{
    return {makeRow({4.2990, 0.2982}, {4.2990, 4.7273}, "p1", "p3"),
            makeRow({7.8963, 4.7178}, {7.8963, 0.2886}, "p7", "p9")};
}

// Serpentine rows along +y (or along `heading`), `spacing` apart, to the right of travel or left.
std::vector<Row> serpentine(int count, double spacing, double length, bool toTheLeft = false, double heading = kPi / 2)
{
    const Eigen::Vector2d f(std::cos(heading), std::sin(heading));
    const Eigen::Vector2d right(f.y(), -f.x());
    const Eigen::Vector2d side = toTheLeft ? Eigen::Vector2d(-right) : right;
    std::vector<Row> rows;
    for (int k = 0; k < count; ++k) {
        const Eigen::Vector2d a = k * spacing * side, b = a + length * f;
        rows.push_back(k % 2 == 0 ? makeRow(a, b, "S", "E") : makeRow(b, a, "S", "E"));
    }
    return rows;
}

Timing fixed(double t)
{
    Timing timing;
    timing.segmentTimeS = t;
    return timing;
}

Timing speeds(double row = 0.5, double turn = 0.3)
{
    Timing timing;
    timing.rowSpeedMps = row;
    timing.turnSpeedMps = turn;
    return timing;
}

FieldParams withSpacing(double spacing, double wb = 5.0)
{
    FieldParams f;
    f.wp = spacing - f.wf;
    f.wb = wb;
    return f;
}

struct Planned {
    PlannedPath path;
    FieldModel field;
    PathReport report;
};

Planned plan(const std::vector<Row>& rows, const FieldParams& field, const Timing& timing,
             const VehicleFootprint& vehicle = {})
{
    auto path = planStraightRows(rows, field, timing, vehicle);
    EXPECT_TRUE(path.has_value()) << (path ? "" : path.error().message.toStdString());
    if (!path)
        return {};
    auto model = FieldModel::fromRows(rows, field);
    EXPECT_TRUE(model.has_value());
    PathReport report = checkPath(*path, *model, vehicle);
    return {std::move(*path), std::move(*model), std::move(report)};
}

// Largest lateral offset of a Row segment from its row's line, from 200 samples per segment.
double rowDeviation(const PlannedPath& p, const std::vector<Row>& rows)
{
    double worst = 0.0;
    const auto& kt = p.spline.knotTimes();
    for (std::size_t i = 0; i < p.roles.size(); ++i) {
        if (p.roles[i] != SegmentRole::Row)
            continue;
        const Row& r = rows[static_cast<std::size_t>(p.segmentRow[i])];
        const Eigen::Vector2d u = (r.end - r.start).normalized(), n(-u.y(), u.x());
        for (int k = 0; k <= 200; ++k) {
            const double t = kt[i] + (kt[i + 1] - kt[i]) * k / 200.0;
            worst = std::max(worst, std::abs(n.dot(p.spline.position(t) - r.start)));
        }
    }
    return worst;
}

struct Smoothness {
    double maxCurvatureStep = 0.0;  // largest |kappa| change between samples about 1 cm apart, 1/m
    double maxKnotJump = 0.0;       // largest |kappa(t-) - kappa(t+)| at a knot, 1/m
    double maxAccel = 0.0;          // m/s^2
    double maxCurvature = 0.0;      // 1/m
};

// Samples the whole path a little under 1 cm of arc apart (away from the rest ends, where the
// curvature of a cubic is not defined), and both sides of every interior knot.
Smoothness smoothness(const PlannedPath& p)
{
    Smoothness s;
    const CubicSpline& sp = p.spline;
    const double T = sp.duration();
    double prevK = std::nan("");
    double t = 0.0;
    while (t < T) {
        const SplineSample x = sp.sample(t);
        s.maxAccel = std::max(s.maxAccel, x.acceleration.norm());
        if (x.speed > 0.02) {
            if (std::isfinite(prevK))
                s.maxCurvatureStep = std::max(s.maxCurvatureStep, std::abs(x.curvature - prevK));
            prevK = x.curvature;
            s.maxCurvature = std::max(s.maxCurvature, std::abs(x.curvature));
        } else {
            prevK = std::nan("");
        }
        t += std::clamp(0.009 / std::max(x.speed, 1e-3), 1e-3, 0.5);
    }
    const auto& kt = sp.knotTimes();
    for (std::size_t k = 1; k + 1 < kt.size(); ++k) {
        const SplineSample a = sp.sample(kt[k] - 1e-7), b = sp.sample(kt[k] + 1e-7);
        if (a.speed > 0.02 && b.speed > 0.02)
            s.maxKnotJump = std::max(s.maxKnotJump, std::abs(a.curvature - b.curvature));
    }
    return s;
}

void expectGoodPath(const Planned& p, const std::vector<Row>& rows, const VehicleFootprint& vehicle = {})
{
    EXPECT_FALSE(p.report.hasErrors());
    for (const PathFinding& f : p.report.findings)
        EXPECT_NE(f.severity, PathFinding::Severity::Error) << f.message.toStdString();
    EXPECT_LT(rowDeviation(p.path, rows), 1e-3);
    EXPECT_LT(p.report.rowDeviationMaxM, 1e-3);
    ASSERT_FALSE(p.path.turns.empty());
    double chosen = 1e9;
    for (const TurnSummary& t : p.path.turns)
        chosen = std::min(chosen, t.radiusM);
    // The spline through the turn's knots keeps the chosen radius (the bends are drawn 0.1 % wider).
    EXPECT_GE(p.report.minRadiusM, chosen);
    EXPECT_GE(p.report.minRadiusM, 1.15 * vehicle.physicalMinRadius());
    EXPECT_TRUE(p.report.headlandOk);
    EXPECT_GE(p.report.headlandWorstM, 0.09);  // the 10 cm margin, less the spline's deviation
    EXPECT_EQ(p.report.wheelOnBedM, 0.0);
    EXPECT_GT(p.report.minLaneMarginM, 0.129);  // w/2 - w_f/2 = 0.13 m all along the rows
    const Smoothness s = smoothness(p.path);
    EXPECT_LT(s.maxCurvatureStep, 0.02);
    EXPECT_LT(s.maxKnotJump, 0.02);
    EXPECT_LE(s.maxCurvature, 1.0 / chosen);
    // Starts and ends at rest.
    EXPECT_EQ(p.path.spline.sample(0.0).speed, 0.0);
    EXPECT_LT(p.path.spline.sample(p.path.spline.duration()).speed, 1e-12);
    // Knots are interpolated; the path runs from the first row's start to the last row's end.
    const auto& kt = p.path.spline.knotTimes();
    ASSERT_EQ(kt.size(), p.path.points.size());
    for (std::size_t k = 0; k < p.path.points.size(); ++k)
        EXPECT_LT((p.path.spline.position(kt[k]) - p.path.points[k].position).norm(), 1e-9);
    EXPECT_LT((p.path.points.front().position - rows.front().start).norm(), 1e-12);
    EXPECT_LT((p.path.points.back().position - rows.back().end).norm(), 1e-12);
}

void printFigures(const char* what, const Planned& p)
{
    const Smoothness s = smoothness(p.path);
    std::printf("[figures] straight-rows %s: turn radius %.4f m (%s), min radius %.4f m, row deviation %.2e m, "
                "lane margin %.4f m, headland clearance %.4f m, depth %.3f m, max accel %.4f m/s^2, "
                "max curvature step %.2e 1/m, max knot jump %.2e 1/m, %zu segments, %.1f s\n",
                what, p.path.turns.front().radiusM, toString(p.path.turns.front().type).toStdString().c_str(), p.report.minRadiusM,
                p.report.rowDeviationMaxM, p.report.minLaneMarginM, p.report.headlandWorstM,
                p.path.turns.front().depthM, s.maxAccel, s.maxCurvatureStep, s.maxKnotJump,
                p.path.spline.segmentCount(), p.path.spline.duration());
}

}  // namespace

TEST(PathStyle, namesRoundTrip)
{
    EXPECT_EQ(toString(PathStyle::PaperSpline), QStringLiteral("paper-spline"));
    EXPECT_EQ(toString(PathStyle::StraightRows), QStringLiteral("straight-rows"));
    EXPECT_EQ(pathStyleFromString(QStringLiteral("paper-spline")), PathStyle::PaperSpline);
    EXPECT_EQ(pathStyleFromString(QStringLiteral("straight-rows")), PathStyle::StraightRows);
    EXPECT_FALSE(pathStyleFromString(QStringLiteral("Straight-Rows")).has_value());
    EXPECT_FALSE(pathStyleFromString(QString()).has_value());
    EXPECT_EQ(pathStyleNames(), QStringLiteral("paper-spline, straight-rows"));
}

TEST(PathStyle, paperSplineOptionIsTheOldPlanner)
{
    const auto old = planPath(demoRows(), FieldParams{}, fixed(40.0));
    PlanOptions paper;
    paper.style = PathStyle::PaperSpline;
    const auto viaOptions = planPath(demoRows(), FieldParams{}, fixed(40.0), paper);
    ASSERT_TRUE(old && viaOptions);
    ASSERT_EQ(old->spline.segmentCount(), viaOptions->spline.segmentCount());
    for (std::size_t i = 0; i < old->spline.segmentCount(); ++i) {
        EXPECT_EQ(old->spline.segments()[i].x, viaOptions->spline.segments()[i].x);
        EXPECT_EQ(old->spline.segments()[i].y, viaOptions->spline.segments()[i].y);
    }
    EXPECT_TRUE(viaOptions->turns.empty());
    PlanOptions straight;
    straight.style = PathStyle::StraightRows;
    const auto s = planPath(demoRows(), FieldParams{}, fixed(40.0), straight);
    ASSERT_TRUE(s.has_value());
    EXPECT_EQ(s->turns.size(), 1u);
}

TEST(StraightRows, demoAtThePapersSegmentTime)
{
    const Planned p = plan(demoRows(), FieldParams{}, fixed(40.0));
    printFigures("demo T=40", p);
    expectGoodPath(p, demoRows());
    // Table II's r_m = 2.5 m needs more than the 5 m headland: the largest radius that fits.
    const TurnSummary& t = p.path.turns.front();
    EXPECT_LT(t.radiusM, 2.5);
    EXPECT_GT(t.radiusM, 1.15 * VehicleFootprint{}.physicalMinRadius());
    EXPECT_EQ(t.type, TurnType::Omega);  // (w_f + w_p)/2 = 1.80 m is less than the radius
    EXPECT_FALSE(t.turnsLeft);
    EXPECT_LE(t.depthM, 5.0 - 0.1 + 1e-9);
    ASSERT_EQ(p.path.warnings.size(), 1);
    EXPECT_TRUE(p.path.warnings.front().contains(QStringLiteral("less than r_m = 2.500 m")))
        << p.path.warnings.front().toStdString();
    // Each row 2 T, the turn 4 T: the paper's 80 s / 160 s / 80 s.
    const auto& kt = p.path.spline.knotTimes();
    double rowTime[2] = {0, 0}, turnTime = 0;
    for (std::size_t i = 0; i < p.path.roles.size(); ++i)
        (p.path.roles[i] == SegmentRole::Row ? rowTime[p.path.segmentRow[i]] : turnTime) += kt[i + 1] - kt[i];
    EXPECT_NEAR(rowTime[0], 80.0, 1e-9);
    EXPECT_NEAR(turnTime, 160.0, 1e-9);
    EXPECT_NEAR(rowTime[1], 80.0, 1e-9);
    EXPECT_NEAR(p.path.spline.duration(), 320.0, 1e-9);
    EXPECT_LT(smoothness(p.path).maxAccel, 0.01);
}

TEST(StraightRows, demoAtRowAndTurnSpeeds)
{
    const Planned p = plan(demoRows(), FieldParams{}, speeds());
    printFigures("demo 0.5/0.3", p);
    expectGoodPath(p, demoRows());
    // Cruise speeds: the middle of each row at 0.5 m/s... (the first row accelerates from rest
    // over 1.9 m, so its end is at cruise), and the apex of the turn at 0.3 m/s.
    const auto& kt = p.path.spline.knotTimes();
    for (std::size_t i = 0; i < p.path.roles.size(); ++i)
        if (p.path.roles[i] == SegmentRole::Row && p.path.segmentRow[i] == 0 && i + 1 < p.path.roles.size() &&
            p.path.roles[i + 1] == SegmentRole::Turn) {
            EXPECT_NEAR(p.path.spline.sample(kt[i + 1]).speed, 0.5, 1e-9);
        }
    double turnMid = 0.0, turnStart = -1, turnEnd = 0;
    for (std::size_t i = 0; i < p.path.roles.size(); ++i)
        if (p.path.roles[i] == SegmentRole::Turn) {
            if (turnStart < 0)
                turnStart = kt[i];
            turnEnd = kt[i + 1];
        }
    turnMid = p.path.spline.sample(0.5 * (turnStart + turnEnd)).speed;
    EXPECT_NEAR(turnMid, 0.3, 0.005);
    // Speed changes at 0.1 m/s^2 peak; the centripetal part adds v^2 / r in the turn.
    const Smoothness s = smoothness(p.path);
    EXPECT_LT(s.maxAccel, 0.12 + 0.3 * 0.3 / p.path.turns.front().radiusM);
}

TEST(StraightRows, deepHeadlandUsesRm)
{
    const FieldParams field = withSpacing(3.597, 12.0);
    const auto rows = serpentine(2, 3.597, 10.0);
    const Planned p = plan(rows, field, speeds());
    printFigures("w_b 12 m", p);
    expectGoodPath(p, rows);
    EXPECT_DOUBLE_EQ(p.path.turns.front().radiusM, 2.5);
    EXPECT_EQ(p.path.turns.front().type, TurnType::Omega);
    EXPECT_TRUE(p.path.warnings.isEmpty());
    EXPECT_GE(p.report.minRadiusM, 2.5);
    EXPECT_TRUE(p.report.findings.empty()) << p.report.findings.front().message.toStdString();
}

TEST(StraightRows, wideSpacingsGiveAPlainUWithAStraightAcross)
{
    for (double spacing : {5.6, 8.0, 14.4}) {
        // A U of r_m reaches 1.41 m + 3.0 m + 0.53 m beyond the row end: 6 m of headland hold it.
        const FieldParams field = withSpacing(spacing, 6.0);
        const auto rows = serpentine(3, spacing, 20.0);
        const Planned p = plan(rows, field, speeds());
        printFigures(("spacing " + std::to_string(spacing)).c_str(), p);
        expectGoodPath(p, rows);
        ASSERT_EQ(p.path.turns.size(), 2u);
        for (const TurnSummary& t : p.path.turns) {
            EXPECT_NE(t.type, TurnType::Omega) << spacing;
            EXPECT_DOUBLE_EQ(t.radiusM, 2.5) << spacing;
        }
        // Turns alternate: right at the top, left at the bottom.
        EXPECT_FALSE(p.path.turns[0].turnsLeft);
        EXPECT_TRUE(p.path.turns[1].turnsLeft);
        EXPECT_TRUE(p.path.warnings.isEmpty());
    }
}

TEST(StraightRows, bothTurnDirectionsAndAnyHeadingAreMirrorImages)
{
    for (double heading : {kPi / 2, 0.0, 0.6458, -kPi / 2, 2.9}) {
        const auto right = serpentine(2, 3.597, 8.0, false, heading);
        const auto left = serpentine(2, 3.597, 8.0, true, heading);
        const Planned r = plan(right, FieldParams{}, fixed(40.0));
        const Planned l = plan(left, FieldParams{}, fixed(40.0));
        expectGoodPath(r, right);
        expectGoodPath(l, left);
        EXPECT_FALSE(r.path.turns.front().turnsLeft);
        EXPECT_TRUE(l.path.turns.front().turnsLeft);
        EXPECT_NEAR(r.path.turns.front().radiusM, l.path.turns.front().radiusM, 2e-4);
        EXPECT_NEAR(r.report.minRadiusM, l.report.minRadiusM, 1e-3 * r.report.minRadiusM);
        EXPECT_NEAR(r.path.spline.duration(), l.path.spline.duration(), 1e-9);
    }
}

TEST(StraightRows, reversedRowOrderTurnsTheOtherWay)
{
    // The demo driven from p9 back to p1: rows in the other order, each in the other direction.
    std::vector<Row> reversed;
    const auto rows = demoRows();
    reversed.push_back(makeRow(rows[1].end, rows[1].start, "p9", "p7"));
    reversed.push_back(makeRow(rows[0].end, rows[0].start, "p3", "p1"));
    const Planned p = plan(reversed, FieldParams{}, speeds());
    expectGoodPath(p, reversed);
    EXPECT_TRUE(p.path.turns.front().turnsLeft);  // driving +y on x = 7.9, the next row is at x = 4.3
    EXPECT_EQ(p.path.points.front().name, QStringLiteral("p9"));
    EXPECT_EQ(p.path.points.back().name, QStringLiteral("p1"));
}

TEST(StraightRows, layoutRolesRowsAndOrigins)
{
    const auto rows = serpentine(3, 3.597, 6.0);
    const Planned p = plan(rows, FieldParams{}, fixed(40.0));
    expectGoodPath(p, rows);
    const PlannedPath& path = p.path;
    ASSERT_EQ(path.roles.size(), path.segmentRow.size());
    ASSERT_EQ(path.roles.size() + 1, path.points.size());
    ASSERT_EQ(path.turns.size(), 2u);
    // Pieces in order: row 0, turn 0, row 1, turn 1, row 2; the anchors at the row ends.
    int anchors = 0;
    for (std::size_t k = 0; k < path.points.size(); ++k) {
        const PathPoint& pt = path.points[k];
        if (pt.origin == PointOrigin::Anchor) {
            const Row& r = rows[static_cast<std::size_t>(pt.row)];
            EXPECT_TRUE((pt.position - r.start).norm() < 1e-12 || (pt.position - r.end).norm() < 1e-12);
            ++anchors;
        }
    }
    EXPECT_EQ(anchors, 6);
    for (std::size_t i = 0; i + 1 < path.roles.size(); ++i) {
        EXPECT_LE(path.segmentRow[i], path.segmentRow[i + 1]);
        if (path.roles[i] == SegmentRole::Turn && path.roles[i + 1] == SegmentRole::Row) {
            EXPECT_EQ(path.segmentRow[i] + 1, path.segmentRow[i + 1]);
        }
    }
    EXPECT_EQ(path.roles.front(), SegmentRole::Row);
    EXPECT_EQ(path.roles.back(), SegmentRole::Row);
    // Row segments only on rows: every Row segment's knots are on its row's line.
    EXPECT_NEAR(path.spline.duration(), (3 * 2 + 2 * 4) * 40.0, 1e-9);
}

TEST(StraightRows, randomFieldsKeepTheirRowsStraightAndTheirTurnsInside)
{
    std::mt19937 rng(20261213);
    std::uniform_real_distribution<double> spacingD(3.0, 9.0), lenD(3.0, 30.0), headD(-kPi, kPi), wbD(5.0, 8.0);
    for (int trial = 0; trial < 12; ++trial) {
        const double spacing = spacingD(rng);
        const auto rows = serpentine(3, spacing, lenD(rng), trial % 2 == 1, headD(rng));
        const FieldParams field = withSpacing(spacing, wbD(rng));
        const Planned p = plan(rows, field, trial % 3 == 0 ? fixed(40.0) : speeds());
        SCOPED_TRACE("trial " + std::to_string(trial) + " spacing " + std::to_string(spacing));
        expectGoodPath(p, rows);
    }
}

TEST(StraightRows, singleRowRunsFromRestToRestOnItsLine)
{
    const std::vector<Row> rows{makeRow({1.0, 2.0}, {5.0, 5.0}, "A", "B")};  // 5 m long, 36.9 deg
    for (const Timing& timing : {fixed(40.0), speeds()}) {
        auto p = planStraightRows(rows, FieldParams{}, timing, VehicleFootprint{});
        ASSERT_TRUE(p.has_value()) << p.error().message.toStdString();
        EXPECT_TRUE(p->turns.empty());
        EXPECT_LT(rowDeviation(*p, rows), 1e-12);
        for (SegmentRole r : p->roles)
            EXPECT_EQ(r, SegmentRole::Row);
        EXPECT_EQ(p->spline.sample(0.0).speed, 0.0);
        EXPECT_LT(p->spline.sample(p->spline.duration()).speed, 1e-12);
        EXPECT_LT((p->spline.position(p->spline.duration()) - rows[0].end).norm(), 1e-12);
        // Never backwards: the distance along the row grows monotonically.
        const Eigen::Vector2d u = (rows[0].end - rows[0].start).normalized();
        double prev = -1.0;
        for (int k = 0; k <= 2000; ++k) {
            const double along = u.dot(p->spline.position(p->spline.duration() * k / 2000.0) - rows[0].start);
            EXPECT_GE(along, prev - 1e-12);
            prev = along;
        }
        if (timing.segmentTimeS) {
            EXPECT_NEAR(p->spline.duration(), 80.0, 1e-9);  // one row: 2 T
        } else {
            // 0 -> 0.5 m/s over 7.5 s (1.875 m), 1.25 m of cruise, back to rest over 7.5 s.
            EXPECT_NEAR(p->spline.duration(), 7.5 + 1.25 / 0.5 + 7.5, 1e-9);
        }
    }
}

TEST(StraightRowsErrors, shallowHeadlandNamesTheRowsTheRadiusAndWhatEachTurnNeeds)
{
    FieldParams field;
    field.wb = 2.5;  // less than even a five-point turn needs (about 2.95 m)
    const auto path = planStraightRows(demoRows(), field, fixed(40.0), VehicleFootprint{});
    ASSERT_FALSE(path.has_value());
    const QString m = path.error().message;
    EXPECT_EQ(path.error().kind, Error::Kind::Geometry);
    EXPECT_EQ(path.error().feature, QStringLiteral("row 1 -> row 2"));
    EXPECT_TRUE(m.contains(QStringLiteral("row 1 (anchors p1 -> p3)"))) << m.toStdString();
    EXPECT_TRUE(m.contains(QStringLiteral("row 2 (anchors p7 -> p9)"))) << m.toStdString();
    EXPECT_TRUE(m.contains(QStringLiteral("1.593 m"))) << m.toStdString();  // 1.15 x 1.3856 m
    EXPECT_TRUE(m.contains(QStringLiteral("w_b = 2.500 m"))) << m.toStdString();
    for (const char* type : {"a U-turn needs a headland of", "a three-point turn needs a headland of",
                             "a five-point turn needs a headland of"})
        EXPECT_TRUE(m.contains(QLatin1String(type))) << type << ": " << m.toStdString();
    std::printf("[figures] w_b = 2.5 m: %s\n", m.toStdString().c_str());

    // Without reversing, no K-turn is tried at 3 m either.
    field.wb = 3.0;
    VehicleFootprint forwardOnly;
    forwardOnly.canReverse = false;
    const auto noReverse = planStraightRows(demoRows(), field, fixed(40.0), forwardOnly);
    ASSERT_FALSE(noReverse.has_value());
    EXPECT_TRUE(noReverse.error().message.contains(QStringLiteral("may not reverse"))) << noReverse.error().message.toStdString();
}

TEST(StraightRowsErrors, badInputsAreRejected)
{
    EXPECT_FALSE(planStraightRows({}, FieldParams{}, fixed(40.0), VehicleFootprint{}).has_value());
    auto zero = demoRows();
    zero[1].end = zero[1].start;
    const auto z = planStraightRows(zero, FieldParams{}, fixed(40.0), VehicleFootprint{});
    ASSERT_FALSE(z.has_value());
    EXPECT_TRUE(z.error().message.contains(QStringLiteral("Row 2 (anchors p7 -> p9) has zero length")));
    EXPECT_FALSE(planStraightRows(demoRows(), FieldParams{}, fixed(-1.0), VehicleFootprint{}).has_value());
    EXPECT_FALSE(planStraightRows(demoRows(), FieldParams{}, speeds(0.0, 0.3), VehicleFootprint{}).has_value());
    // Rows driven the same way (not serpentine): no headland turn joins them.
    auto same = demoRows();
    std::swap(same[1].start, same[1].end);
    const auto s = planStraightRows(same, FieldParams{}, fixed(40.0), VehicleFootprint{});
    ASSERT_FALSE(s.has_value());
    EXPECT_TRUE(s.error().message.contains(QStringLiteral("antiparallel"))) << s.error().message.toStdString();
}

TEST(TurnGeometry, bendsTurnTheirAngleWithContinuousCurvature)
{
    for (double phi : {0.2, -0.2, kPi / 2, -kPi - 0.6}) {
        std::vector<CurvePiece> pieces;
        appendBend(pieces, phi, 2.0, 1.0);
        const PieceCurve c(Pose2{{0, 0}, 0.3}, pieces);
        EXPECT_NEAR(c.end().heading - 0.3, phi, 1e-12);
        double peak = 0.0;
        for (int k = 0; k <= 1000; ++k)
            peak = std::max(peak, std::abs(c.curvature(c.length() * k / 1000.0)));
        EXPECT_LE(peak, 0.5 + 1e-12);
        EXPECT_EQ(c.curvature(0.0), 0.0);
        EXPECT_NEAR(c.curvature(c.length()), 0.0, 1e-12);
    }
    // A quarter arc of radius 2 (length pi): the closed-form arc.
    const PieceCurve arc(Pose2{{0, 0}, 0.0}, {CurvePiece{kPi, 0.5, 0.5}});
    EXPECT_NEAR(arc.end().position.x(), 2.0, 1e-12);
    EXPECT_NEAR(arc.end().position.y(), 2.0, 1e-12);
    // The clothoid's quadrature against a fine trapezoid integration of its heading.
    const PieceCurve cl(Pose2{{0, 0}, 0.0}, {CurvePiece{1.0, 0.0, 0.5}});
    Eigen::Vector2d ref = Eigen::Vector2d::Zero();
    const int n = 200000;
    for (int k = 0; k < n; ++k) {
        const double s = (k + 0.5) / n;
        ref += Eigen::Vector2d(std::cos(0.25 * s * s), std::sin(0.25 * s * s)) / n;
    }
    EXPECT_LT((cl.end().position - ref).norm(), 1e-9);
}

TEST(TurnGeometry, headlandTurnEndsExactlyOnTheNextRow)
{
    const Pose2 from{{0, 0}, kPi / 2};
    for (double along : {0.0, 0.7, -0.9}) {
        for (double spacing : {2.0, 3.597, 6.0, 12.0}) {
            const Pose2 to{{spacing, along}, -kPi / 2 + 0.01};
            const auto t = planHeadlandTurn(from, to, HeadlandTurnShape{2.0, 1.0, 1.4});
            ASSERT_TRUE(t.has_value()) << t.error().message.toStdString();
            EXPECT_LT((t->curve.end().position - to.position).norm(), 1e-9) << spacing << " " << along;
            EXPECT_NEAR(std::remainder(t->curve.end().heading - to.heading, 2 * kPi), 0.0, 1e-9);
            EXPECT_GE(t->straightOutM, 1.4 - 1e-9);
            EXPECT_GE(t->straightInM, 1.4 - 1e-9);
            EXPECT_EQ(t->omega, spacing < 4.0) << spacing;
        }
    }
}

// The fit tests' even sampling gives the poses pose(s) gives, on a curve of lines, arcs and
// clothoids (a bend of 1 m and of 0.2 m clothoids, a straight between), at coarse and fine steps.
TEST(TurnGeometry, evenSamplesAreThePosesOfTheCurve)
{
    std::vector<CurvePiece> pieces{CurvePiece{0.9, 0.0, 0.0}};
    appendBend(pieces, 2.4, 1.593, 1.0);
    pieces.push_back(CurvePiece{1.7, 0.0, 0.0});
    appendBend(pieces, -0.7, 1.593, 0.2);
    const PieceCurve c(Pose2{{1.0, -2.0}, 0.4}, pieces);
    for (int n : {2, 17, 150, 600}) {
        const std::vector<PieceCurve::Sample> samples = c.samplesEvenly(n);
        ASSERT_EQ(samples.size(), static_cast<std::size_t>(n) + 1);
        for (int k = 0; k <= n; ++k) {
            const PieceCurve::Sample& s = samples[static_cast<std::size_t>(k)];
            const Pose2 p = c.pose(s.s);
            EXPECT_NEAR(s.s, c.length() * k / n, 1e-12);
            EXPECT_LT((s.pose.position - p.position).norm(), 1e-11) << "n " << n << " k " << k;
            EXPECT_NEAR(s.pose.heading, p.heading, 1e-12);
            EXPECT_NEAR(s.direction.x(), std::cos(p.heading), 1e-12);
            EXPECT_NEAR(s.direction.y(), std::sin(p.heading), 1e-12);
        }
    }
}
