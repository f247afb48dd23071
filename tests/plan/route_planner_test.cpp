// Row orders (serpentine, skip:K, auto) and the turns that fit a narrow headland (K-turns).

#include "field/field_model.h"
#include "plan/path_check.h"
#include "plan/plan_cache.h"
#include "plan/route_planner.h"
#include "plan/straight_rows.h"
#include "plan/turn_planner.h"

#include "support/farm_field.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <numbers>
#include <numeric>

using namespace sp;

namespace {

constexpr double kPi = std::numbers::pi;

Timing speeds()
{
    Timing t;
    t.rowSpeedMps = 0.5;
    t.turnSpeedMps = 0.3;
    return t;
}

/// The fields: rows 3.597 m apart (w_f + w_p), in driving order, from tests/support.
std::vector<Row> farmRows(int count, double length, double spacing = 3.597)
{
    sp::testing::FarmFieldSpec spec;
    spec.rows = count;
    spec.rowLengthM = length;
    spec.spacingM = spacing;
    return *rowsFromAnchors(sp::testing::farmLocalAnchors(spec));
}

struct Planned {
    PlannedPath path;
    PathReport report;
};

Planned planAndCheck(const std::vector<Row>& rows, const FieldParams& field, const RowOrder& order,
                     const VehicleFootprint& vehicle = {})
{
    auto path = planStraightRows(rows, field, speeds(), vehicle, StraightRowsParams{}, order);
    EXPECT_TRUE(path.has_value()) << (path ? "" : path.error().message.toStdString());
    if (!path)
        return {};
    const auto model = FieldModel::fromRows(rows, field);
    return {*path, checkPath(*path, *model, vehicle)};
}

std::vector<int> routeRows(const PlannedPath& p)
{
    std::vector<int> r;
    for (const RouteStep& s : p.route)
        r.push_back(s.row);
    return r;
}

double wrapPi(double a) { return std::remainder(a, 2.0 * kPi); }

}  // namespace

TEST(RowOrderNames, roundTripAndReject)
{
    for (const char* name : {"survey", "serpentine", "skip:1", "skip:3", "auto"})
        EXPECT_EQ(toString(*rowOrderFromString(QLatin1String(name))), QLatin1String(name));
    EXPECT_EQ(toString(*rowOrderFromString(QStringLiteral("skip"))), QStringLiteral("skip:1"));
    for (const char* bad : {"skip:0", "skip:-1", "skip:x", "Auto", "", "zigzag"})
        EXPECT_FALSE(rowOrderFromString(QLatin1String(bad)).has_value()) << bad;
}

TEST(RowsAcrossField, sortsByPositionFromRowZerosSide)
{
    std::vector<Row> rows = farmRows(5, 20.0);
    std::reverse(rows.begin() + 1, rows.end());  // 0, 4, 3, 2, 1 in the vector
    EXPECT_EQ(rowsAcrossField(rows), (std::vector<int>{0, 4, 3, 2, 1}));
    std::vector<Row> backwards = farmRows(5, 20.0);
    std::reverse(backwards.begin(), backwards.end());  // row 0 is the field's east side
    EXPECT_EQ(rowsAcrossField(backwards), (std::vector<int>{0, 1, 2, 3, 4}));
    std::swap(backwards[1], backwards[3]);
    EXPECT_EQ(rowsAcrossField(backwards), (std::vector<int>{0, 3, 2, 1, 4}));
}

TEST(RowOrders, serpentineAlternatesAndSkipComesBack)
{
    const std::vector<Row> rows = farmRows(8, 30.0);
    FieldParams field;
    field.wb = 8.0;  // everything fits: the orders are what they are asked to be
    const Planned s = planAndCheck(rows, field, RowOrder{RowOrder::Kind::Serpentine, 1});
    EXPECT_EQ(routeRows(s.path), (std::vector<int>{0, 1, 2, 3, 4, 5, 6, 7}));
    for (std::size_t k = 0; k < s.path.route.size(); ++k)
        EXPECT_TRUE(s.path.route[k].forward) << k;  // driving-order rows already alternate
    const Planned k1 = planAndCheck(rows, field, RowOrder{RowOrder::Kind::Skip, 1});
    EXPECT_EQ(routeRows(k1.path), (std::vector<int>{0, 2, 4, 6, 7, 5, 3, 1}));
    EXPECT_EQ(k1.path.order, (RowOrder{RowOrder::Kind::Skip, 1}));
    const Planned k2 = planAndCheck(rows, field, RowOrder{RowOrder::Kind::Skip, 2});
    EXPECT_EQ(routeRows(k2.path), (std::vector<int>{0, 3, 6, 7, 4, 1, 2, 5}));
    for (const Planned* p : {&s, &k1, &k2}) {
        EXPECT_FALSE(p->report.hasErrors());
        // Each row is entered at the headland the previous row left at.
        for (std::size_t k = 0; k + 1 < p->path.route.size(); ++k) {
            const RouteStep& a = p->path.route[k];
            const RouteStep& b = p->path.route[k + 1];
            const Row& ra = rows[static_cast<std::size_t>(a.row)];
            const Row& rb = rows[static_cast<std::size_t>(b.row)];
            const Eigen::Vector2d aExit = a.forward ? ra.end : ra.start;
            const Eigen::Vector2d bEntry = b.forward ? rb.start : rb.end;
            EXPECT_LT(std::abs(aExit.y() - bEntry.y()), 1.0) << k;
            EXPECT_EQ(p->path.turns[k].fromRow, a.row);
            EXPECT_EQ(p->path.turns[k].toRow, b.row);
        }
    }
}

// Rows 2.5 m apart, closer than two turning radii, with a deep headland: the neighbour takes a slow
// omega turn, the row after it a plain U, so skipping rows is quicker and auto finds it. Its choice
// must be the best of every route in its class (turns spanning at most 3 rows, never more than 5
// rows ahead of the first row not driven yet), checked here against all such routes.
TEST(RowOrders, autoIsTheQuickestOfItsClassAndSkipsWhenThatIsQuicker)
{
    const int n = 7;
    const std::vector<Row> rows = farmRows(n, 20.0, 2.5);
    FieldParams field;
    field.wf = 0.4;
    field.wp = 2.1;
    field.wb = 8.0;
    const VehicleFootprint vehicle;
    StraightRowsParams params;
    auto model = FieldModel::fromRows(rows, field);
    ASSERT_TRUE(model.has_value());
    TurnCache cache;
    TurnPlanner planner(*model, vehicle, params, speeds(), &cache);
    auto best = planRoute(rows, RowOrder{RowOrder::Kind::Auto, 1}, planner);
    ASSERT_TRUE(best.has_value()) << best.error().message.toStdString();

    // Every route of the class, costed with the same planner.
    const std::vector<int> across = rowsAcrossField(rows);
    const auto side = [&](int row) { return rows[static_cast<std::size_t>(row)].start.y() < rows[static_cast<std::size_t>(row)].end.y() ? 0 : 1; };
    double bruteBest = INFINITY;
    std::vector<int> bruteRoute;
    std::vector<int> route{0};
    std::vector<bool> used(static_cast<std::size_t>(n), false);
    used[0] = true;
    std::function<void(double)> walk = [&](double cost) {
        if (static_cast<int>(route.size()) == n) {
            if (cost < bruteBest - 1e-9) {
                bruteBest = cost;
                bruteRoute = route;
            }
            return;
        }
        int lowest = 0;
        while (used[static_cast<std::size_t>(lowest)])
            ++lowest;
        const int c = route.back();
        const int entry = static_cast<int>((route.size() - 1) % 2);
        for (int b = std::max(0, c - 3); b <= std::min(n - 1, c + 3); ++b) {
            if (used[static_cast<std::size_t>(b)] || b > lowest + 5)
                continue;
            const Row& ra = rows[static_cast<std::size_t>(across[static_cast<std::size_t>(c)])];
            const Row& rb = rows[static_cast<std::size_t>(across[static_cast<std::size_t>(b)])];
            const bool fa = side(across[static_cast<std::size_t>(c)]) == entry;
            const bool fb = side(across[static_cast<std::size_t>(b)]) == 1 - entry;
            const Eigen::Vector2d aExit = fa ? ra.end : ra.start, aEntry = fa ? ra.start : ra.end;
            const Eigen::Vector2d bEntry = fb ? rb.start : rb.end, bExit = fb ? rb.end : rb.start;
            const Eigen::Vector2d ua = aExit - aEntry, ub = bExit - bEntry;
            auto d = planner.design(Pose2{aExit, std::atan2(ua.y(), ua.x())}, Pose2{bEntry, std::atan2(ub.y(), ub.x())},
                                    across[static_cast<std::size_t>(c)], across[static_cast<std::size_t>(b)]);
            if (!d)
                continue;
            used[static_cast<std::size_t>(b)] = true;
            route.push_back(b);
            walk(cost + planner.estimatedDurationS(*d));
            route.pop_back();
            used[static_cast<std::size_t>(b)] = false;
        }
    };
    walk(0.0);
    ASSERT_TRUE(std::isfinite(bruteBest));
    EXPECT_NEAR(best->turnTimeS, bruteBest, 1e-6);
    std::vector<int> chosen;
    for (const RouteStep& s : best->route)
        chosen.push_back(static_cast<int>(std::find(across.begin(), across.end(), s.row) - across.begin()));
    EXPECT_EQ(chosen.size(), bruteRoute.size());

    // Neighbours need an omega here; auto's route is quicker.
    const auto serp = planRoute(rows, RowOrder{RowOrder::Kind::Serpentine, 1}, planner);
    ASSERT_TRUE(serp.has_value());
    EXPECT_EQ(serp->turns.front().type, TurnType::Omega);
    EXPECT_LT(best->turnTimeS, serp->turnTimeS);
    std::printf("[figures] 2.5 m rows, 8 m headland: auto %s %.1f s of turns, serpentine %.1f s\n",
                toString(best->order).toStdString().c_str(), best->turnTimeS, serp->turnTimeS);
}

// Issue 10: "The 8-row field must plan, with every check passing, at w_b = 4 m and at w_b = 3 m.
// The robot's footprint stays inside the headland on every turn."
TEST(NarrowHeadland, theEightRowFieldPlansAtFourAndThreeMetres)
{
    const std::vector<Row> rows = farmRows(8, 60.0);
    for (const double wb : {4.0, 3.0}) {
        FieldParams field;
        field.wb = wb;
        const Planned p = planAndCheck(rows, field, RowOrder{RowOrder::Kind::Auto, 1});
        ASSERT_EQ(p.path.turns.size(), 7u) << wb;
        EXPECT_FALSE(p.report.hasErrors()) << wb;
        EXPECT_TRUE(p.report.headlandOk) << wb;
        EXPECT_GE(p.report.headlandWorstM, 0.1 - 1e-3) << wb;
        EXPECT_EQ(p.report.wheelOnBedM, 0.0) << wb;
        EXPECT_NEAR(p.report.rowDeviationMaxM, 0.0, 1e-9) << wb;
        for (const TurnSummary& t : p.path.turns) {
            EXPECT_LE(t.depthM, wb - 0.1 + 1e-6) << wb;
            if (wb == 3.0) {
                EXPECT_EQ(t.type, TurnType::KTurn);
            }
        }
        std::printf("[figures] 8 rows, w_b = %.0f m: %s, %s turns, %.1f s of turns, headland clearance %.3f m\n", wb,
                    toString(p.path.order).toStdString().c_str(), toString(p.path.turns.front().type).toStdString().c_str(),
                    [&] {
                        double t = 0.0;
                        for (const TurnSummary& s : p.path.turns)
                            t += s.durationS;
                        return t;
                    }(),
                    p.report.headlandWorstM);
    }
}

// A K-turn is legs that join exactly: the same point at each cusp, where the direction of travel
// flips and the body's heading does not; at rest there; curvature zero at every cusp (the steering
// straight while the robot stops); the legs alternate forward and reverse, and the last ends on the
// next row's start heading along it.
TEST(KTurn, legsJoinAtRestWithTheBodyHeadingContinuous)
{
    const std::vector<Row> rows = farmRows(3, 30.0);
    FieldParams field;
    field.wb = 3.0;
    auto model = FieldModel::fromRows(rows, field);
    ASSERT_TRUE(model.has_value());
    VehicleFootprint vehicle;
    StraightRowsParams params;
    TurnPlanner planner(*model, vehicle, params, speeds(), nullptr);
    const Pose2 from{rows[0].end, rows[0].heading()};
    const Pose2 to{rows[1].start, rows[1].heading()};
    auto d = planner.design(from, to, 0, 1);
    ASSERT_TRUE(d.has_value()) << d.error().describe().toStdString();
    ASSERT_EQ(d->type, TurnType::KTurn);
    ASSERT_TRUE(d->legs.size() == 3 || d->legs.size() == 5);
    double rotation = 0.0;
    for (std::size_t i = 0; i < d->legs.size(); ++i) {
        const TurnLeg& leg = d->legs[i];
        EXPECT_EQ(leg.reverse, i % 2 == 1) << i;
        EXPECT_NEAR(leg.curve.curvature(0.0), 0.0, 1e-12) << i;
        EXPECT_NEAR(leg.curve.curvature(leg.curve.length()), 0.0, 1e-12) << i;
        const double h0 = leg.curve.pose(0.0).heading, h1 = leg.curve.end().heading;
        rotation += h1 - h0;
        if (i + 1 < d->legs.size()) {
            const TurnLeg& next = d->legs[i + 1];
            EXPECT_LT((leg.curve.end().position - next.curve.pose(0.0).position).norm(), 1e-12) << i;
            EXPECT_NEAR(std::abs(wrapPi(next.curve.pose(0.0).heading - h1)), kPi, 1e-12) << i;  // travel flips
        }
    }
    EXPECT_LT((d->legs.back().curve.end().position - to.position).norm(), 1e-9);
    EXPECT_NEAR(wrapPi(d->legs.back().curve.end().heading - to.heading), 0.0, 1e-9);
    EXPECT_NEAR(std::abs(rotation), kPi, 1e-9);  // the body turns half a circle, one way throughout

    // The spline follows it: reverse segments flagged, at rest at each cusp, body heading continuous.
    auto path = planStraightRows(rows, field, speeds(), vehicle, params, RowOrder{RowOrder::Kind::Serpentine, 1});
    ASSERT_TRUE(path.has_value()) << path.error().message.toStdString();
    ASSERT_EQ(path->reverse.size(), path->spline.segmentCount());
    int cusps = 0;
    for (std::size_t i = 1; i < path->reverse.size(); ++i) {
        if (path->reverse[i] == path->reverse[i - 1])
            continue;
        ++cusps;
        const double t = path->spline.knotTimes()[i];
        EXPECT_LT(path->spline.sample(t).speed, 1e-9) << i;
        const auto body = [&](double tt, bool reverse) {
            const SplineSample s = path->spline.sample(tt);
            return reverse ? s.heading + kPi : s.heading;
        };
        EXPECT_NEAR(wrapPi(body(t - 1e-3, path->reverse[i - 1]) - body(t + 1e-3, path->reverse[i])), 0.0, 0.01) << i;
    }
    EXPECT_EQ(cusps, 2 * static_cast<int>(d->legs.size() - 1));  // two turns

    // And every sample of it, checked independently: footprint inside, wheels off the beds.
    const double hl = vehicle.bodyLength / 2.0, hw = vehicle.track / 2.0;
    for (double t = 0.0; t < path->spline.duration(); t += 0.05) {
        const std::size_t seg = path->spline.segmentAt(t);
        if (path->roles[seg] != SegmentRole::Turn)
            continue;
        const SplineSample s = path->spline.sample(t);
        const double h = path->isReverse(seg) ? s.heading + kPi : s.heading;
        const Eigen::Vector2d u(std::cos(h), std::sin(h)), n(-u.y(), u.x());
        for (const double a : {hl, -hl})
            for (const double b : {hw, -hw})
                ASSERT_GE(model->boundaryClearance(s.position + a * u + b * n), 0.1 - 2e-3) << t;
        for (const double a : {0.8, -0.8})
            for (const double b : {hw, -hw})
                ASSERT_LT(model->bedAt(s.position + a * u + b * n), 0) << t;
    }
}

TEST(KTurn, notTriedWhenTheVehicleMayNotReverse)
{
    const std::vector<Row> rows = farmRows(4, 30.0);
    FieldParams field;
    field.wb = 3.0;
    VehicleFootprint vehicle;
    vehicle.canReverse = false;
    auto path = planStraightRows(rows, field, speeds(), vehicle, StraightRowsParams{}, RowOrder{RowOrder::Kind::Auto, 1});
    ASSERT_FALSE(path.has_value());
    const QString m = path.error().message;
    EXPECT_TRUE(m.contains(QStringLiteral("No row order fits"))) << m.toStdString();
    EXPECT_TRUE(m.contains(QStringLiteral("a U-turn needs a headland of"))) << m.toStdString();
    EXPECT_TRUE(m.contains(QStringLiteral("may not reverse"))) << m.toStdString();
}


// When an edit breaks one turn of a field (row 5's north end pulled 6.8 m into the headland, a
// spike of the boundary no turn into it fits), auto's refusal names that turn and what each turn
// type would need, not the field's first row.
TEST(RouteSearch, aRefusalNamesTheTurnThatDoesNotFit)
{
    std::vector<Row> rows = farmRows(8, 60.0);
    // Driving order: odd rows (0-based even) run north, so row 5 (index 4) ends in the north.
    ASSERT_GT(rows[4].end.y(), rows[4].start.y());
    rows[4].end.y() += 6.8;
    FieldParams field;
    auto path = planStraightRows(rows, field, speeds(), VehicleFootprint{}, StraightRowsParams{},
                                 RowOrder{RowOrder::Kind::Auto, 1});
    ASSERT_FALSE(path.has_value());
    const QString m = path.error().message;
    EXPECT_TRUE(m.contains(QStringLiteral("No row order fits"))) << m.toStdString();
    EXPECT_TRUE(m.contains(QStringLiteral("row 5"))) << m.toStdString();
    EXPECT_FALSE(m.contains(QStringLiteral("): ."))) << m.toStdString();
    EXPECT_TRUE(m.contains(QStringLiteral("a five-point turn needs a headland of"))) << m.toStdString();
}

// The plan cache: a regular field designs each kind of turn once (congruent turns share a
// design); the same field again designs nothing and gives the same path bit for bit; one anchor
// moved redesigns only the turns whose neighbourhood it changed, and the auto search then
// recomputes only the turn times near it. The path after the move equals a plan from scratch.
TEST(PlanCache, congruentTurnsShareADesignAndAnEditRedesignsOnlyItsNeighbourhood)
{
    std::vector<Row> rows = farmRows(30, 50.0);
    FieldParams field;
    PlanCache cache;
    const RowOrder serpentine{RowOrder::Kind::Serpentine, 1};
    auto first = planStraightRows(rows, field, speeds(), VehicleFootprint{}, StraightRowsParams{}, serpentine, &cache);
    ASSERT_TRUE(first.has_value()) << first.error().message.toStdString();
    // The interior turns at either headland, the two field sides, the first and last turn.
    EXPECT_LT(cache.turns.misses(), 12u);
    EXPECT_GT(cache.turns.hits(), 15u);
    const std::size_t misses = cache.turns.misses();
    auto again = planStraightRows(rows, field, speeds(), VehicleFootprint{}, StraightRowsParams{}, serpentine, &cache);
    ASSERT_TRUE(again.has_value());
    EXPECT_EQ(cache.turns.misses(), misses);
    ASSERT_EQ(first->spline.segmentCount(), again->spline.segmentCount());
    for (std::size_t i = 0; i < first->spline.segmentCount(); ++i)
        ASSERT_EQ(first->spline.segments()[i].x, again->spline.segments()[i].x) << "segment " << i;

    rows[14].end.x() += 0.05;  // one anchor moved 5 cm
    auto moved = planStraightRows(rows, field, speeds(), VehicleFootprint{}, StraightRowsParams{}, serpentine, &cache);
    ASSERT_TRUE(moved.has_value());
    // The moved end turns row 15's bed by 1 mrad: the turns into and out of it, and those whose
    // neighbourhood (two rows either side) holds its bed, at both headlands.
    EXPECT_GT(cache.turns.misses(), misses);
    EXPECT_LE(cache.turns.misses(), misses + 12);
    auto fresh = planStraightRows(rows, field, speeds(), VehicleFootprint{}, StraightRowsParams{}, serpentine);
    ASSERT_TRUE(fresh.has_value());
    ASSERT_EQ(moved->spline.segmentCount(), fresh->spline.segmentCount());
    for (std::size_t i = 0; i < moved->spline.segmentCount(); ++i) {
        ASSERT_EQ(moved->spline.segments()[i].x, fresh->spline.segments()[i].x) << "segment " << i;
        ASSERT_EQ(moved->spline.segments()[i].y, fresh->spline.segments()[i].y) << "segment " << i;
    }

    // Auto: the route search keeps its turn times between searches, except near the edit.
    const RowOrder automatic{RowOrder::Kind::Auto, 1};
    ASSERT_TRUE(planStraightRows(rows, field, speeds(), VehicleFootprint{}, StraightRowsParams{}, automatic, &cache));
    const std::size_t kept = cache.routes.size();
    EXPECT_GT(kept, 100u);
    rows[20].end.x() -= 0.05;
    ASSERT_TRUE(planStraightRows(rows, field, speeds(), VehicleFootprint{}, StraightRowsParams{}, automatic, &cache));
    // Every turn time whose neighbourhood meets the changed bed is recomputed: across up to three
    // row spacings, either way, at both headlands, some 200 of the 30-row field's 330; the rest are kept.
    EXPECT_GT(cache.routes.recomputed(), 0u);
    EXPECT_LT(cache.routes.recomputed(), kept * 3 / 4);
}
