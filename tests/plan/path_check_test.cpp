#include "plan/path_check.h"

#include "field/field_model.h"
#include "plan/cubic_spline.h"
#include "plan/path_planner.h"
#include "plan/plan_cache.h"

#include "../support/farm_field.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>

#include <cmath>
#include <iostream>
#include <numbers>
#include <random>

namespace sp {
namespace {

using Kind = PathFinding::Kind;
using Severity = PathFinding::Severity;

Row row(Eigen::Vector2d s, Eigen::Vector2d e)
{
    return Row{s, e, QStringLiteral("start"), QStringLiteral("end"), {}, {}};
}

FieldModel field(std::vector<Row> rows, const FieldParams& params = {})
{
    auto f = FieldModel::fromRows(std::move(rows), params);
    EXPECT_TRUE(f.has_value());
    return *f;
}

PlannedPath knotsPath(const std::vector<Eigen::Vector2d>& knots, std::vector<SegmentRole> roles,
                      std::vector<int> segmentRow, std::vector<double> times)
{
    std::vector<PathPoint> points;
    for (const auto& k : knots)
        points.push_back(PathPoint{k, PointOrigin::Anchor, 0, {}});
    auto p = pathFromKnots(std::move(points), std::move(roles), std::move(segmentRow), std::move(times));
    EXPECT_TRUE(p.has_value()) << (p ? "" : p.error().toString().toStdString());
    return *p;
}

// A path made of explicit cubic segments (no fitting), e.g. curves with a known curvature.
PlannedPath segmentsPath(std::vector<SplineSegment> segs, SegmentRole role)
{
    PlannedPath p;
    p.roles.assign(segs.size(), role);
    p.segmentRow.assign(segs.size(), 0);
    for (const auto& s : segs)
        p.segmentTimes.push_back(s.T);
    auto spline = CubicSpline::fromSegments(std::move(segs));
    EXPECT_TRUE(spline.has_value());
    p.spline = *spline;
    return p;
}

const PathFinding* find(const PathReport& r, Kind kind)
{
    for (const auto& f : r.findings)
        if (f.kind == kind)
            return &f;
    return nullptr;
}

// READING-NOTES §1: the nine points behind Tables IV/V.
const std::vector<Eigen::Vector2d> kPaperPoints = {
    {4.2990, 0.2982}, {4.2990, 2.5127}, {4.2990, 4.7273}, {3.8879, 6.9429}, {6.0977, 8.0444},
    {8.4102, 6.9310}, {7.8963, 4.7178}, {7.8963, 2.5032}, {7.8963, 0.2886}};

std::vector<Row> paperRows() { return {row(kPaperPoints[0], kPaperPoints[2]), row(kPaperPoints[6], kPaperPoints[8])}; }

PlannedPath paperPath()
{
    using R = SegmentRole;
    return knotsPath(kPaperPoints, {R::Row, R::Row, R::Turn, R::Turn, R::Turn, R::Turn, R::Row, R::Row},
                     {0, 0, 0, 0, 0, 0, 1, 1}, std::vector<double>(8, 1.0));
}

TEST(PathCheck, paperNinePointsBulgeAndTurnTooTight)
{
    const FieldModel f = field(paperRows());
    const PathReport r = checkPath(paperPath(), f, VehicleFootprint{});

    // READING-NOTES §1: row 1 bulges 8.8 cm, row 2 10.3 cm, the tightest radius is 0.89 m.
    ASSERT_EQ(r.rows.size(), 2u);
    EXPECT_EQ(r.rows[0].row, 0);
    EXPECT_EQ(r.rows[1].row, 1);
    EXPECT_NEAR(r.rows[0].maxM, 0.088, 1e-3);
    EXPECT_NEAR(r.rows[1].maxM, 0.103, 1e-3);
    EXPECT_DOUBLE_EQ(r.rowDeviationMaxM, r.rows[1].maxM);
    EXPECT_GT(r.rows[0].tS, 0.0);
    EXPECT_LT(r.rows[0].tS, 2.0);
    EXPECT_GT(r.rows[1].tS, 6.0);
    EXPECT_LT(r.rows[1].tS, 8.0);
    EXPECT_NEAR(r.minRadiusM, 0.89, 0.01);
    EXPECT_NEAR(r.vehicleMinRadiusM, 1.386, 5e-4);
    EXPECT_DOUBLE_EQ(r.rmM, 2.5);

    const PathFinding* physical = find(r, Kind::RadiusBelowPhysical);
    ASSERT_NE(physical, nullptr);
    EXPECT_EQ(physical->severity, Severity::Error);
    EXPECT_DOUBLE_EQ(physical->tS, r.minRadiusTS);
    const PathFinding* planning = find(r, Kind::RadiusBelowRm);
    ASSERT_NE(planning, nullptr);
    EXPECT_EQ(planning->severity, Severity::Warning);
    EXPECT_TRUE(planning->message.contains(QStringLiteral("0.89 m"))) << planning->message.toStdString();
    EXPECT_TRUE(r.hasErrors());

    int bulges = 0;
    for (const auto& fd : r.findings)
        if (fd.kind == Kind::RowDeviation) {
            ++bulges;
            EXPECT_EQ(fd.severity, Severity::Warning);
        }
    EXPECT_EQ(bulges, 2);
    const PathFinding* row2 = nullptr;
    for (const auto& fd : r.findings)
        if (fd.kind == Kind::RowDeviation && fd.message.startsWith(QStringLiteral("Row 2")))
            row2 = &fd;
    ASSERT_NE(row2, nullptr);
    EXPECT_TRUE(row2->message.contains(QStringLiteral("10.3 cm"))) << row2->message.toStdString();
    EXPECT_DOUBLE_EQ(row2->tS, r.rows[1].tS);
    // The finding's position is the path point at that time.
    EXPECT_NEAR((row2->position - paperPath().spline.position(row2->tS)).norm(), 0.0, 1e-12);

    // The bulge eats into the 13 cm clearance of the +-w/2 tracks but leaves them off the beds.
    // The wheels themselves sit +-L/2 along a body that turns with the bulge, and two of them
    // cut onto a bed (by 11.0 cm at worst).
    EXPECT_LT(r.left.minMarginM, 0.13);
    EXPECT_GT(r.left.minMarginM, 0.0);
    EXPECT_GT(r.right.minMarginM, 0.0);
    EXPECT_DOUBLE_EQ(r.left.onBedM + r.right.onBedM, 0.0);
    EXPECT_NEAR(r.minLaneMarginM, -0.110, 1e-3);
    EXPECT_GT(r.wheelOnBedM, 0.0);
    EXPECT_NE(find(r, Kind::WheelOnBed), nullptr);
    EXPECT_TRUE(r.headlandOk);
    EXPECT_GT(r.headlandWorstM, 0.0);

    std::cout << "paper nine points: bulge row 1 " << r.rows[0].maxM << " m at t = " << r.rows[0].tS << " s, row 2 "
              << r.rows[1].maxM << " m at t = " << r.rows[1].tS << " s; min radius " << r.minRadiusM
              << " m at t = " << r.minRadiusTS << " s; margins left " << r.left.minMarginM << " m, right "
              << r.right.minMarginM << " m; headland worst " << r.headlandWorstM << " m\n";
}

TEST(PathCheck, paperMinRadiusIsAgainstABruteForceScan)
{
    // An independent dense scan of the spline's own curvature (excluding 1 cm of arc at each end
    // by time: about 0.05 s on these segments) finds the same minimum radius.
    const PlannedPath p = paperPath();
    const PathReport r = checkPath(p, field(paperRows()), VehicleFootprint{});
    double best = std::numeric_limits<double>::infinity();
    for (double t = 0.1; t <= 7.9; t += 1e-4)
        best = std::min(best, 1.0 / std::abs(p.spline.sample(t).curvature));
    EXPECT_LE(r.minRadiusM, best + 1e-12);
    EXPECT_NEAR(r.minRadiusM, best, 1e-6);
    EXPECT_NEAR(1.0 / std::abs(p.spline.sample(r.minRadiusTS).curvature), r.minRadiusM, 1e-9);
}

TEST(PathCheck, restEndsAreExcludedFromTheRadius)
{
    // Leaving rest the curvature diverges like 1/t: keep only a micrometre of arc out and the
    // "minimum radius" is a few centimetres, right at the start.
    const PlannedPath p = paperPath();
    PathCheckOptions options;
    options.restEndExclusionM = 1e-6;
    const PathReport raw = checkPath(p, field(paperRows()), VehicleFootprint{}, options);
    EXPECT_LT(raw.minRadiusM, 0.5);
    EXPECT_TRUE(raw.minRadiusTS < 0.01 || raw.minRadiusTS > 7.99) << raw.minRadiusTS;

    // With the default 1 cm, the start of segment 1 is far from binding: radius ~ 264 t m.
    const PathReport r = checkPath(p, field(paperRows()), VehicleFootprint{});
    EXPECT_GT(r.minRadiusTS, 0.5);
    EXPECT_LT(r.minRadiusTS, 7.5);
    // Near rest p ~ c t^2 + d t^3, so the radius tends to 4|c|^3 / (3 |c x d|) t: 264 t m here.
    const SplineSegment& s1 = p.spline.segments()[0];
    const Eigen::Vector2d c(s1.x[2], s1.y[2]), d(s1.x[3], s1.y[3]);
    const double slope = 4.0 * std::pow(c.norm(), 3) / (3.0 * std::abs(c.x() * d.y() - c.y() * d.x()));
    EXPECT_NEAR(slope, 264.0, 2.0);
    for (double t : {1e-5, 1e-4})
        EXPECT_NEAR(1.0 / std::abs(p.spline.sample(t).curvature) / t, slope, 0.01 * slope) << t;
    // At 1 cm of arc (t ~ sqrt(0.01 / |c|)) the radius is already about 12 m.
    const double tOneCm = std::sqrt(0.01 / c.norm());
    EXPECT_GT(1.0 / std::abs(p.spline.sample(tOneCm).curvature), 10.0);
}

TEST(PathCheck, demoTurnIsTightButDrivable)
{
    // READING-NOTES §6: rows p1 -> p3 and p7 -> p9, Table III U-turn with Table II, T = 40 s.
    const auto rows = paperRows();
    Timing timing;
    timing.segmentTimeS = 40.0;
    const auto path = planPath(rows, FieldParams{}, timing);
    ASSERT_TRUE(path.has_value()) << path.error().toString().toStdString();
    ASSERT_EQ(path->spline.segmentCount(), 8u);
    const PathReport r = checkPath(*path, field(rows), VehicleFootprint{});

    std::cout << "demo (T = 40 s): bulge row 1 " << r.rows[0].maxM << " m at t = " << r.rows[0].tS << " s, row 2 "
              << r.rows[1].maxM << " m at t = " << r.rows[1].tS << " s; min radius " << r.minRadiusM << " m at t = "
              << r.minRadiusTS << " s; margins left " << r.left.minMarginM << " m at t = " << r.left.minMarginTS
              << " s, right " << r.right.minMarginM << " m at t = " << r.right.minMarginTS << " s; on bed "
              << r.wheelOnBedM << " m; headland worst " << r.headlandWorstM << " m\n";
    for (const auto& fd : r.findings)
        std::cout << "  " << (fd.severity == Severity::Error ? "error: " : "warning: ") << fd.message.toStdString()
                  << "\n";

    // READING-NOTES §3: tightest radius about 1.48 m, below r_m but above the physical 1.386 m.
    EXPECT_NEAR(r.minRadiusM, 1.48, 0.01);
    EXPECT_GT(r.minRadiusTS, 80.0);
    EXPECT_LT(r.minRadiusTS, 240.0);
    EXPECT_EQ(find(r, Kind::RadiusBelowPhysical), nullptr);
    ASSERT_NE(find(r, Kind::RadiusBelowRm), nullptr);
    ASSERT_EQ(r.rows.size(), 2u);
    EXPECT_GT(r.rows[0].maxM, 0.0);
    EXPECT_GT(r.rows[1].maxM, 0.0);
    EXPECT_LE(r.minLaneMarginM, 0.13 + 1e-12);
    EXPECT_DOUBLE_EQ(r.minLaneMarginM,
                     std::min({r.left.minMarginM, r.right.minMarginM, r.frontLeft.minMarginM, r.frontRight.minMarginM,
                               r.rearLeft.minMarginM, r.rearRight.minMarginM}));
    // The +-w/2 tracks stay off the beds, but the body turns about 14 deg off the rows near their
    // ends, so the inner rear wheel leaving row 1 and the inner front wheel entering row 2 cut
    // 8.1 cm onto the beds: the paper's global spline is not a path to hand the robot.
    EXPECT_GT(r.left.minMarginM, 0.0);
    EXPECT_NEAR(r.minLaneMarginM, -0.081, 1e-3);
    EXPECT_GT(r.rearLeft.onBedM, 1.0);
    EXPECT_GT(r.frontLeft.onBedM, 1.0);
    EXPECT_DOUBLE_EQ(r.frontRight.onBedM + r.rearRight.onBedM, 0.0);
    ASSERT_NE(find(r, Kind::WheelOnBed), nullptr);

    // The footprint stays inside, but only just: a front corner passes about 1.4 cm inside the
    // top edge of the headland shortly after the apex. Cross-check with a brute-force scan.
    EXPECT_TRUE(r.headlandOk);
    EXPECT_EQ(find(r, Kind::OutsideHeadland), nullptr);
    const FieldModel f = field(rows);
    double worst = std::numeric_limits<double>::infinity();
    for (double t = 80.0; t <= 240.0; t += 2e-3) {
        const SplineSample s = path->spline.sample(t);
        const Eigen::Vector2d u(std::cos(s.heading), std::sin(s.heading)), n(-u.y(), u.x());
        for (double a : {1.2, -1.2})
            for (double b : {0.53, -0.53})
                worst = std::min(worst, f.boundaryClearance(s.position + a * u + b * n));
    }
    EXPECT_LE(r.headlandWorstM, worst + 1e-12);
    EXPECT_NEAR(r.headlandWorstM, worst, 1e-6);
    EXPECT_GT(r.headlandWorstM, 0.0);
    EXPECT_LT(r.headlandWorstM, 0.05);
    EXPECT_TRUE(r.hasErrors());  // the wheels on the beds, above

    // Lane margins against a brute-force scan of the wheel tracks along both rows.
    for (double side : {1.0, -1.0}) {
        double best = std::numeric_limits<double>::infinity();
        for (double t = 0.0; t <= 320.0; t += 1e-3) {
            if (t > 80.0 && t < 240.0)
                continue;
            const SplineSample s = path->spline.sample(t);
            const Eigen::Vector2d q =
                s.position + side * 0.53 * Eigen::Vector2d(-std::sin(s.heading), std::cos(s.heading));
            best = std::min(best, std::abs(f.beds()[t <= 80.0 ? 0 : 1].lateralOffset(q)) - 0.4);
        }
        const WheelTrackReport& w = side > 0 ? r.left : r.right;
        EXPECT_LE(w.minMarginM, best + 1e-12);
        EXPECT_NEAR(w.minMarginM, best, 1e-9);
    }
    // The first row segment starts at rest on the row and ends on it (p2), so its lateral cubic
    // e2 tau^2 + e3 tau^3 has e3 = -e2 / T and its extremum at tau = 2T/3 = 26.67 s.
    EXPECT_NEAR(r.right.minMarginTS, 80.0 / 3.0, 1e-5);

    // The four wheels against a brute-force scan: +-L/2 along the heading, +-w/2 across.
    const struct {
        double lx, ly;
        const WheelTrackReport& w;
    } wheels[] = {{0.8, 0.53, r.frontLeft}, {0.8, -0.53, r.frontRight}, {-0.8, 0.53, r.rearLeft}, {-0.8, -0.53, r.rearRight}};
    for (const auto& wh : wheels) {
        double best = std::numeric_limits<double>::infinity();
        for (double t = 0.0; t <= 320.0; t += 1e-3) {
            if (t > 80.0 && t < 240.0)
                continue;
            const SplineSample s = path->spline.sample(t);
            const Eigen::Vector2d u(std::cos(s.heading), std::sin(s.heading)), n(-u.y(), u.x());
            const Bed& bed = f.beds()[t <= 80.0 ? 0 : 1];
            const Eigen::Vector2d q = s.position + wh.lx * u + wh.ly * n;
            if (bed.along(q) < 0.0 || bed.along(q) > bed.length())
                continue;  // not alongside the bed: no crop beside the wheel
            best = std::min(best, std::abs(bed.lateralOffset(q)) - 0.4);
        }
        EXPECT_LE(wh.w.minMarginM, best + 1e-12) << wh.lx << ", " << wh.ly;
        EXPECT_NEAR(wh.w.minMarginM, best, 1e-4) << wh.lx << ", " << wh.ly;  // the scan's 1 ms step
    }
}

TEST(PathCheck, straightSingleRowIsPerfect)
{
    const FieldModel f = field({row({0.0, 0.0}, {20.0, 0.0})});
    const PathReport r = checkPath(knotsPath({{0.0, 0.0}, {10.0, 0.0}, {20.0, 0.0}}, {SegmentRole::Row, SegmentRole::Row},
                                             {0, 0}, {20.0, 20.0}),
                                   f, VehicleFootprint{});
    ASSERT_EQ(r.rows.size(), 1u);
    EXPECT_NEAR(r.rows[0].maxM, 0.0, 1e-12);
    EXPECT_NEAR(r.left.minMarginM, 0.13, 1e-12);  // w/2 - w_f/2, READING-NOTES §3
    EXPECT_NEAR(r.right.minMarginM, 0.13, 1e-12);
    EXPECT_DOUBLE_EQ(r.left.onBedM, 0.0);
    EXPECT_DOUBLE_EQ(r.right.onBedM, 0.0);
    EXPECT_TRUE(std::isinf(r.minRadiusM));
    EXPECT_TRUE(r.headlandOk);
    EXPECT_TRUE(std::isinf(r.headlandWorstM));
    EXPECT_TRUE(r.findings.empty());
    EXPECT_FALSE(r.hasErrors());

    // A tyre width eats half itself out of the margin.
    VehicleFootprint tyres;
    tyres.tyreWidth = 0.1;
    const PathReport t = checkPath(knotsPath({{0.0, 0.0}, {10.0, 0.0}, {20.0, 0.0}}, {SegmentRole::Row, SegmentRole::Row},
                                             {0, 0}, {20.0, 20.0}),
                                   f, tyres);
    EXPECT_NEAR(t.minLaneMarginM, 0.08, 1e-12);
}

TEST(PathCheck, shiftedPathPutsOneWheelOnTheBed)
{
    // The path runs 0.3 m left of the row: the right wheel track (0.23 m left of the centre line)
    // lies on the 0.8 m bed for the bed's whole 20 m.
    const FieldModel f = field({row({0.0, 0.0}, {20.0, 0.0})});
    const PathReport r = checkPath(knotsPath({{-2.0, 0.3}, {10.0, 0.3}, {22.0, 0.3}}, {SegmentRole::Row, SegmentRole::Row},
                                             {0, 0}, {24.0, 24.0}),
                                   f, VehicleFootprint{});
    EXPECT_NEAR(r.rows[0].maxM, 0.3, 1e-12);
    EXPECT_NEAR(r.left.minMarginM, 0.83 - 0.4, 1e-12);
    EXPECT_NEAR(r.right.minMarginM, 0.23 - 0.4, 1e-12);
    EXPECT_DOUBLE_EQ(r.left.onBedM, 0.0);
    EXPECT_NEAR(r.right.onBedM, 20.0, 1e-8);
    // Both right wheels run the same 20 m over the bed: 40 wheel-metres.
    EXPECT_NEAR(r.frontRight.onBedM, 20.0, 1e-8);
    EXPECT_NEAR(r.rearRight.onBedM, 20.0, 1e-8);
    EXPECT_NEAR(r.wheelOnBedM, 40.0, 1e-8);
    const PathFinding* onBed = find(r, Kind::WheelOnBed);
    ASSERT_NE(onBed, nullptr);
    EXPECT_EQ(onBed->severity, Severity::Error);
    EXPECT_TRUE(onBed->message.contains(QStringLiteral("right wheel"))) << onBed->message.toStdString();
    EXPECT_TRUE(onBed->message.contains(QStringLiteral("20.00 m")));
    EXPECT_TRUE(onBed->message.contains(QStringLiteral("row 1's bed"))) << onBed->message.toStdString();
    EXPECT_TRUE(onBed->message.contains(QStringLiteral("(x = 0.00 m, y = -0.23 m)"))) << onBed->message.toStdString();
    EXPECT_NEAR(onBed->position.x(), 0.0, 1e-6);  // enters at the bed start
    EXPECT_NEAR(onBed->position.y(), 0.3 - 0.53, 1e-6);
    ASSERT_NE(find(r, Kind::RowDeviation), nullptr);
    EXPECT_TRUE(r.hasErrors());
}

TEST(PathCheck, diagonalCrossingMatchesAnalyticLength)
{
    // A straight path of slope 1/10 across a bed along +x: each wheel track is a parallel line
    // that crosses the strip |y| < w_f/2 + tyre/2 over 2 (w_f/2 + tyre/2) sqrt(1 + m^2) / m.
    const FieldModel f = field({row({0.0, 0.0}, {20.0, 0.0})});
    const PlannedPath p = knotsPath({{0.0, -1.0}, {10.0, 0.0}, {20.0, 1.0}}, {SegmentRole::Row, SegmentRole::Row},
                                    {0, 0}, {10.0, 10.0});
    const double m = 0.1;
    for (double tyre : {0.0, 0.1}) {
        VehicleFootprint v;
        v.tyreWidth = tyre;
        const PathReport r = checkPath(p, f, v);
        const double expected = 2.0 * (0.4 + tyre / 2.0) * std::sqrt(1.0 + m * m) / m;
        EXPECT_NEAR(r.left.onBedM, expected, 1e-7) << "tyre " << tyre;
        EXPECT_NEAR(r.right.onBedM, expected, 1e-7) << "tyre " << tyre;
        // Where a track crosses the centre line its margin is -(w_f/2 + tyre/2).
        EXPECT_NEAR(r.left.minMarginM, -(0.4 + tyre / 2.0), 1e-9);
        EXPECT_NEAR(r.right.minMarginM, -(0.4 + tyre / 2.0), 1e-9);
    }
}

TEST(PathCheck, wheelOnBedThroughACurve)
{
    // A row path that bows 0.6 m to the left: its right wheel track swings over the bed in the
    // middle and off it again. Cross-check the length over the bed with a fine polyline.
    const FieldModel f = field({row({0.0, 0.0}, {20.0, 0.0})});
    const PlannedPath p = knotsPath({{0.0, 0.0}, {10.0, 0.6}, {20.0, 0.0}}, {SegmentRole::Row, SegmentRole::Row},
                                    {0, 0}, {12.0, 12.0});
    const PathReport r = checkPath(p, f, VehicleFootprint{});
    for (double side : {1.0, -1.0}) {
        double len = 0.0;
        Eigen::Vector2d prev = Eigen::Vector2d::Zero();
        bool prevOn = false;
        const int n = 400000;
        for (int k = 0; k <= n; ++k) {
            const double t = p.spline.duration() * k / n;
            const SplineSample s = p.spline.sample(t);
            const Eigen::Vector2d q =
                s.position + side * 0.53 * Eigen::Vector2d(-std::sin(s.heading), std::cos(s.heading));
            const bool on = f.bedAt(q) >= 0;
            if (k > 0 && on && prevOn)
                len += (q - prev).norm();
            prev = q;
            prevOn = on;
        }
        const double measured = side > 0 ? r.left.onBedM : r.right.onBedM;
        EXPECT_NEAR(measured, len, 1e-3) << "side " << side;
    }
    EXPECT_DOUBLE_EQ(r.left.onBedM, 0.0);
    EXPECT_GT(r.right.onBedM, 5.0);
    const PathFinding* onBed = find(r, Kind::WheelOnBed);
    ASSERT_NE(onBed, nullptr);
    EXPECT_TRUE(onBed->message.contains(QStringLiteral("right wheel"))) << onBed->message.toStdString();
    EXPECT_NEAR(std::abs(f.beds()[0].lateralOffset(onBed->position)), 0.4, 1e-6);  // on the bed edge
}

TEST(PathCheck, turnPushedOutsideTheHeadland)
{
    // Row along +y ending at y = 20; headland to y = 25. A straight "turn" on to y = 26 puts the
    // front of the 2.4 m body at 27.2 m: 2.2 m outside.
    const FieldModel f = field({row({0.0, 0.0}, {0.0, 20.0})});
    const PathReport out =
        checkPath(knotsPath({{0.0, 0.0}, {0.0, 10.0}, {0.0, 20.0}, {0.0, 26.0}},
                            {SegmentRole::Row, SegmentRole::Row, SegmentRole::Turn}, {0, 0, 0}, {10.0, 10.0, 6.0}),
                  f, VehicleFootprint{});
    EXPECT_FALSE(out.headlandOk);
    EXPECT_NEAR(out.headlandWorstM, -2.2, 1e-6);
    const PathFinding* h = find(out, Kind::OutsideHeadland);
    ASSERT_NE(h, nullptr);
    EXPECT_EQ(h->severity, Severity::Error);
    EXPECT_TRUE(h->message.contains(QStringLiteral("2.20 m"))) << h->message.toStdString();
    EXPECT_TRUE(h->message.contains(QStringLiteral("front")));
    EXPECT_NEAR(h->position.y(), 27.2, 1e-6);
    EXPECT_NEAR(std::abs(h->position.x()), 0.53, 1e-6);
    EXPECT_TRUE(out.hasErrors());

    // Stopping at 23 m leaves 0.8 m to spare.
    const PathReport in =
        checkPath(knotsPath({{0.0, 0.0}, {0.0, 10.0}, {0.0, 20.0}, {0.0, 23.0}},
                            {SegmentRole::Row, SegmentRole::Row, SegmentRole::Turn}, {0, 0, 0}, {10.0, 10.0, 3.0}),
                  f, VehicleFootprint{});
    EXPECT_TRUE(in.headlandOk);
    EXPECT_NEAR(in.headlandWorstM, 0.8, 1e-6);
    EXPECT_EQ(find(in, Kind::OutsideHeadland), nullptr);
}

TEST(PathCheck, parabolaRadiusIsAnalytic)
{
    // x = tau - 1, y = k (tau - 1)^2: the vertex radius is 1 / (2 k), at tau = 1.
    for (double k : {0.25, 0.5}) {
        SplineSegment s;
        s.T = 2.0;
        s.x = Eigen::Vector4d(-1.0, 1.0, 0.0, 0.0);
        s.y = Eigen::Vector4d(k, -2.0 * k, k, 0.0);
        const FieldModel f = field({row({-1.0, -20.0}, {-1.0, -10.0})});
        const PathReport r = checkPath(segmentsPath({s}, SegmentRole::Turn), f, VehicleFootprint{});
        EXPECT_NEAR(r.minRadiusM, 1.0 / (2.0 * k), 1e-12);
        EXPECT_NEAR(r.minRadiusTS, 1.0, 1e-6);
        EXPECT_NE(find(r, Kind::RadiusBelowRm), nullptr);
        EXPECT_EQ(find(r, Kind::RadiusBelowPhysical) != nullptr, 1.0 / (2.0 * k) < 1.386);
        EXPECT_TRUE(r.rows.empty());
    }
}

TEST(PathCheck, cubicRadiusIsAnalytic)
{
    // y = x^3 for x in [-1, 1]: |kappa| = 6|x| / (1 + 9 x^4)^(3/2) peaks where 45 x^4 = 1, with
    // radius (6/5)^(3/2) 45^(1/4) / 6.
    SplineSegment s;
    s.T = 2.0;
    s.x = Eigen::Vector4d(-1.0, 1.0, 0.0, 0.0);
    s.y = Eigen::Vector4d(-1.0, 3.0, -3.0, 1.0);
    const FieldModel f = field({row({-1.0, -20.0}, {-1.0, -10.0})});
    const PathReport r = checkPath(segmentsPath({s}, SegmentRole::Turn), f, VehicleFootprint{});
    const double xPeak = std::pow(45.0, -0.25);
    EXPECT_NEAR(r.minRadiusM, std::pow(1.2, 1.5) * std::pow(45.0, 0.25) / 6.0, 1e-12);
    EXPECT_NEAR(std::abs(r.minRadiusTS - 1.0), xPeak, 1e-6);
    EXPECT_TRUE(r.hasErrors());  // 0.57 m is below the physical 1.386 m
}

TEST(PathCheck, randomStraightRowsHaveSymmetricMargins)
{
    std::mt19937 rng(424242);
    std::uniform_real_distribution<double> angle(-std::numbers::pi, std::numbers::pi), coord(-500.0, 500.0),
        length(5.0, 120.0), track(0.9, 1.8), bed(0.3, 0.8), shift(-0.05, 0.05);
    for (int trial = 0; trial < 100; ++trial) {
        const double a = angle(rng);
        const Eigen::Vector2d u(std::cos(a), std::sin(a)), n(-u.y(), u.x());
        const Eigen::Vector2d s(coord(rng), coord(rng));
        const double len = length(rng);
        FieldParams params;
        params.wf = bed(rng);
        VehicleFootprint v;
        v.track = track(rng);
        const FieldModel f = field({row(s, s + len * u)}, params);

        // On the centre line: both margins are w/2 - w_f/2.
        const PlannedPath centred = knotsPath({s, s + 0.5 * len * u, s + len * u}, {SegmentRole::Row, SegmentRole::Row},
                                              {0, 0}, {len, len});
        const PathReport r = checkPath(centred, f, v);
        const double expected = v.track / 2.0 - params.wf / 2.0;
        ASSERT_NEAR(r.left.minMarginM, expected, 1e-9) << "trial " << trial;
        ASSERT_NEAR(r.right.minMarginM, expected, 1e-9) << "trial " << trial;
        ASSERT_NEAR(r.rows[0].maxM, 0.0, 1e-9);
        ASSERT_DOUBLE_EQ(r.wheelOnBedM, 0.0);

        // Shifted sideways by delta: the margins move by +-delta and still sum to w - w_f.
        const double delta = shift(rng);
        const Eigen::Vector2d o = delta * n;
        const PathReport d = checkPath(knotsPath({s + o, s + 0.5 * len * u + o, s + len * u + o},
                                                 {SegmentRole::Row, SegmentRole::Row}, {0, 0}, {len, len}),
                                       f, v);
        ASSERT_NEAR(d.left.minMarginM, expected + delta, 1e-9);
        ASSERT_NEAR(d.right.minMarginM, expected - delta, 1e-9);
        ASSERT_NEAR(d.left.minMarginM + d.right.minMarginM, 2.0 * expected, 1e-9);
        ASSERT_NEAR(d.rows[0].maxM, std::abs(delta), 1e-9);
    }
}

TEST(PathCheck, inconsistentPathIsAProgrammingError)
{
    PlannedPath p = paperPath();
    const FieldModel f = field(paperRows());
    p.segmentRow[7] = 2;
    EXPECT_THROW((void)checkPath(p, f, VehicleFootprint{}), std::invalid_argument);
    p = paperPath();
    p.roles.pop_back();
    EXPECT_THROW((void)checkPath(p, f, VehicleFootprint{}), std::invalid_argument);
}

// --- Reference scans with the checks' body geometry ------------------------------------------------

// The body at time t: at the path point, heading along the spline's velocity, or against it on a
// reverse segment.
struct Body {
    Eigen::Vector2d p, u;
    [[nodiscard]] Eigen::Vector2d at(double lx, double ly) const { return p + lx * u + ly * Eigen::Vector2d(-u.y(), u.x()); }
};

Body bodyAt(const PlannedPath& path, double t)
{
    const SplineSample s = path.spline.sample(t);
    const double h = s.heading + (path.isReverse(path.spline.segmentAt(t)) ? std::numbers::pi : 0.0);
    return {s.position, Eigen::Vector2d(std::cos(h), std::sin(h))};
}

// Every knot (where a spline's curvature may have a kink) and every dt between, but none within
// dt / 10 of a knot: right next to a stop the spline's velocity is rounding noise, and so would be
// the heading sampled from it.
std::vector<double> scanTimes(const PlannedPath& path, double dt)
{
    const std::vector<double>& knots = path.spline.knotTimes();
    std::vector<double> ts(knots.begin(), knots.end());
    const double T = path.spline.duration();
    for (long k = 1; k * dt < T; ++k) {
        const double t = static_cast<double>(k) * dt;
        const auto next = std::lower_bound(knots.begin(), knots.end(), t);
        const bool nearKnot = (next != knots.end() && *next - t < dt / 10.0) ||
                              (next != knots.begin() && t - *(next - 1) < dt / 10.0);
        if (!nearKnot)
            ts.push_back(t);
    }
    std::sort(ts.begin(), ts.end());
    return ts;
}

// Length over any bed of the body point (lx, ly), as a fine polyline.
double scanOnBed(const PlannedPath& path, const FieldModel& f, double lx, double ly, double margin, double dt)
{
    double len = 0.0;
    Eigen::Vector2d prev = Eigen::Vector2d::Zero();
    bool prevOn = false;
    bool first = true;
    for (double t : scanTimes(path, dt)) {
        const Eigen::Vector2d q = bodyAt(path, t).at(lx, ly);
        const bool on = f.bedAt(q, margin) >= 0;
        if (!first && on && prevOn)
            len += (q - prev).norm();
        prev = q;
        prevOn = on;
        first = false;
    }
    return len;
}

// Smallest clearance of a footprint corner over the Turn segments.
double scanHeadland(const PlannedPath& path, const FieldModel& f, const VehicleFootprint& v, double dt)
{
    const double hl = v.bodyLength / 2.0, hw = (v.track + v.tyreWidth) / 2.0;
    double worst = std::numeric_limits<double>::infinity();
    for (double t : scanTimes(path, dt)) {
        if (path.roles[path.spline.segmentAt(t)] != SegmentRole::Turn)
            continue;
        const Body b = bodyAt(path, t);
        for (double a : {hl, -hl})
            for (double c : {hw, -hw})
                worst = std::min(worst, f.boundaryClearance(b.at(a, c)));
    }
    return worst;
}

// Smallest radius of curvature, leaving out `exclusion` metres of arc around every instant at rest
// (knots where the speed vanishes).
double scanMinRadius(const PlannedPath& path, double exclusion, double dt)
{
    const std::vector<double> ts = scanTimes(path, dt);
    std::vector<double> arc(ts.size(), 0.0);
    for (std::size_t k = 1; k < ts.size(); ++k)
        arc[k] = arc[k - 1] + (path.spline.position(ts[k]) - path.spline.position(ts[k - 1])).norm();
    std::vector<double> restArc;
    const auto& kt = path.spline.knotTimes();
    for (std::size_t k = 0; k < kt.size(); ++k) {
        const double t = kt[k];
        const double v = k + 1 < kt.size() ? path.spline.sample(t).speed
                                           : path.spline.segments().back().T * 0.0 + path.spline.sample(t).speed;
        if (v < 1e-9) {
            const auto it = std::lower_bound(ts.begin(), ts.end(), t);
            restArc.push_back(arc[static_cast<std::size_t>(std::min<std::ptrdiff_t>(it - ts.begin(), ts.size() - 1))]);
        }
    }
    double best = std::numeric_limits<double>::infinity();
    for (std::size_t k = 0; k < ts.size(); ++k) {
        bool nearRest = false;
        for (double r : restArc)
            nearRest = nearRest || std::abs(arc[k] - r) < exclusion;
        if (nearRest)
            continue;
        const double kappa = std::abs(path.spline.sample(ts[k]).curvature);
        if (kappa > 0.0)
            best = std::min(best, 1.0 / kappa);
    }
    return best;
}

// A cubic from its end points and end velocities (Hermite), over T seconds.
SplineSegment hermite(Eigen::Vector2d p0, Eigen::Vector2d v0, Eigen::Vector2d p1, Eigen::Vector2d v1, double T)
{
    const Eigen::Vector2d c = (3.0 * (p1 - p0) / T - 2.0 * v0 - v1) / T;
    const Eigen::Vector2d d = (2.0 * (p0 - p1) / T + v0 + v1) / (T * T);
    SplineSegment s;
    s.T = T;
    s.x = Eigen::Vector4d(p0.x(), v0.x(), c.x(), d.x());
    s.y = Eigen::Vector4d(p0.y(), v0.y(), c.y(), d.y());
    return s;
}

// A K-turn-like manoeuvre: forward 3 m along +x to rest, reverse 2 m along a curve (two segments,
// the body still facing +x, its front trailing), and forward again along a straight to rest.
// The legs meet in true cusps: each leaves rest exactly against the way the last one arrived.
PlannedPath reverseLegPath()
{
    const Eigen::Vector2d zero = Eigen::Vector2d::Zero();
    const Eigen::Vector2d p0(0.0, 0.0), p1(3.0, 0.0), pm(2.0, 0.4), p2(1.2, 1.0);
    std::vector<SplineSegment> segs;
    segs.push_back(hermite(p0, zero, p1, zero, 6.0));
    // Leaving rest along -x: the c coefficient has no y part, so the middle velocity's y is 3 pm.y / T.
    const Eigen::Vector2d vm(-0.4, 3.0 * (pm.y() - p1.y()) / 4.0);
    segs.push_back(hermite(p1, zero, pm, vm, 4.0));
    segs.push_back(hermite(pm, vm, p2, zero, 4.0));
    // Arriving at p2 along -a(T); forward again the other way, 2 m.
    const SplineSegment& last = segs.back();
    const Eigen::Vector2d aEnd(2.0 * last.x[2] + 6.0 * last.x[3] * last.T, 2.0 * last.y[2] + 6.0 * last.y[3] * last.T);
    const Eigen::Vector2d arriving = (-aEnd).normalized();
    segs.push_back(hermite(p2, zero, p2 - 2.0 * arriving, zero, 6.0));
    PlannedPath p = segmentsPath(segs, SegmentRole::Turn);
    p.reverse = {false, true, true, false};
    return p;
}

TEST(PathCheckReverse, legsMeetInCuspsWithAContinuousHeading)
{
    const PlannedPath p = reverseLegPath();
    const auto& kt = p.spline.knotTimes();
    for (std::size_t k : {1u, 3u}) {  // the cusps: at rest, the body heading the same on both sides
        EXPECT_LT(p.spline.sample(kt[k]).speed, 1e-12);
        const Body before = bodyAt(p, kt[k] - 1e-6), after = bodyAt(p, kt[k] + 1e-6);
        EXPECT_GT(before.u.dot(after.u), 1.0 - 1e-6) << k;
    }
}

TEST(PathCheckReverse, restExclusionCoversTheCusps)
{
    const PlannedPath p = reverseLegPath();
    const FieldModel f = field({row({2.0, 1.6}, {4.5, 1.6})});
    // Leaving each cusp sideways-curved the curvature diverges: kept in, the "minimum radius" is a
    // few millimetres, at a cusp.
    PathCheckOptions tiny;
    tiny.restEndExclusionM = 1e-6;
    const PathReport raw = checkPath(p, f, VehicleFootprint{}, tiny);
    const auto& kt = p.spline.knotTimes();
    EXPECT_LT(raw.minRadiusM, 0.05);
    EXPECT_TRUE(std::abs(raw.minRadiusTS - kt[1]) < 0.05 || std::abs(raw.minRadiusTS - kt[3]) < 0.05)
        << raw.minRadiusTS;
    // With 1 cm of arc left out around every instant at rest (ends and cusps), the radius is the
    // curve's, as a scan that leaves the same arc out finds it.
    const PathReport r = checkPath(p, f, VehicleFootprint{});
    const double scan = scanMinRadius(p, 0.01, 1e-4);
    EXPECT_LE(r.minRadiusM, scan + 1e-9);
    EXPECT_NEAR(r.minRadiusM, scan, 1e-3 * scan);
    for (std::size_t k : {1u, 3u})
        EXPECT_GT(std::abs(r.minRadiusTS - kt[k]), 0.01) << "at a cusp";
}

TEST(PathCheckReverse, wheelsFollowTheBodyNotTheTangent)
{
    // Reversing from (3, 0) to (1.2, 1.0), the body turns from facing +x to facing -37 degrees; the
    // rear-left wheel leads, 0.8 m behind and 0.53 m left of the centre, and crosses a bed along +x
    // at y = 1.8 (from x = 0 to 1.5); the other wheels stay off it.
    const PlannedPath p = reverseLegPath();
    const FieldModel f = field({row({0.0, 1.8}, {1.5, 1.8})});
    const VehicleFootprint v;
    const PathReport r = checkPath(p, f, v);
    const struct {
        double lx, ly;
        const WheelTrackReport& w;
    } wheels[] = {{0.0, 0.53, r.left}, {0.0, -0.53, r.right}, {0.8, 0.53, r.frontLeft}, {0.8, -0.53, r.frontRight},
                  {-0.8, 0.53, r.rearLeft}, {-0.8, -0.53, r.rearRight}};
    for (const auto& wh : wheels)
        EXPECT_NEAR(wh.w.onBedM, scanOnBed(p, f, wh.lx, wh.ly, 0.0, 1e-4), 1e-3) << wh.lx << ", " << wh.ly;
    EXPECT_GT(r.rearLeft.onBedM, 0.3);
    EXPECT_DOUBLE_EQ(r.frontLeft.onBedM + r.frontRight.onBedM + r.rearRight.onBedM, 0.0);
    // Had the body followed the tangent on the reverse leg, the rear-left wheel would have crossed
    // the bed only when driving forwards again, at the end.
    PlannedPath forward = p;
    forward.reverse.clear();
    const PathReport tangent = checkPath(forward, f, v);
    std::cout << "reverse leg: rear-left " << r.rearLeft.onBedM << " m over the bed; following the tangent "
              << tangent.rearLeft.onBedM << " m\n";
    EXPECT_GT(r.rearLeft.onBedM - tangent.rearLeft.onBedM, 0.3);
    const PathFinding* onBed = find(r, Kind::WheelOnBed);
    ASSERT_NE(onBed, nullptr);
    EXPECT_TRUE(onBed->message.contains(QStringLiteral("rear-left"))) << onBed->message.toStdString();
    EXPECT_EQ(onBed->row, 0);
    EXPECT_GT(onBed->tS, 10.0);  // on the reverse leg
    EXPECT_LT(onBed->tS, 14.0);
    // The footprint stays in the field, as a scan of the corners finds.
    EXPECT_TRUE(r.headlandOk);
    const double scan = scanHeadland(p, f, v, 1e-4);
    EXPECT_LE(r.headlandWorstM, scan + 1e-9);
    EXPECT_NEAR(r.headlandWorstM, scan, 1e-5);
}

TEST(PathCheckReverse, backingOutOfTheHeadlandIsTheRearCorners)
{
    // Row along +y ending at y = 20, headland to y = 25. Facing -y, the robot drives forward from
    // y = 23.5 to 21, then backs up to 24.5: its rear (at +y) leads, 1.2 m behind the centre, and
    // leaves the field by 0.7 m.
    const FieldModel f = field({row({0.0, 0.0}, {0.0, 20.0})});
    const Eigen::Vector2d zero = Eigen::Vector2d::Zero();
    std::vector<SplineSegment> segs = {hermite({0.0, 23.5}, zero, {0.0, 21.0}, zero, 5.0),
                                       hermite({0.0, 21.0}, zero, {0.0, 24.5}, zero, 7.0)};
    PlannedPath p = segmentsPath(segs, SegmentRole::Turn);
    p.reverse = {false, true};
    const PathReport r = checkPath(p, f, VehicleFootprint{});
    EXPECT_FALSE(r.headlandOk);
    EXPECT_NEAR(r.headlandWorstM, -0.7, 1e-6);
    const PathFinding* h = find(r, Kind::OutsideHeadland);
    ASSERT_NE(h, nullptr);
    EXPECT_TRUE(h->message.contains(QStringLiteral("rear"))) << h->message.toStdString();
    EXPECT_NEAR(h->position.y(), 25.7, 1e-6);
    EXPECT_NEAR(h->tS, 12.0, 1e-6);
    EXPECT_EQ(h->row, 0);
}

TEST(PathCheck, reverseFlagsOfTheWrongSizeAreAProgrammingError)
{
    PlannedPath p = paperPath();
    p.reverse = {true, false};
    EXPECT_THROW((void)checkPath(p, field(paperRows()), VehicleFootprint{}), std::invalid_argument);
}

// --- Findings say which row -------------------------------------------------------------------------

TEST(PathCheck, findingsNameTheirRow)
{
    const PathReport r = checkPath(paperPath(), field(paperRows()), VehicleFootprint{});
    ASSERT_FALSE(r.findings.empty());
    for (const PathFinding& fd : r.findings) {
        ASSERT_GE(fd.row, 0) << fd.message.toStdString();
        ASSERT_LT(fd.row, 2);
        switch (fd.kind) {
        case Kind::RowDeviation:  // "Row 2 bulges ..."
            EXPECT_TRUE(fd.message.startsWith(QStringLiteral("Row %1 ").arg(fd.row + 1))) << fd.message.toStdString();
            break;
        case Kind::WheelOnBed:  // "... starts on row 2's bed ..."
            EXPECT_TRUE(fd.message.contains(QStringLiteral("row %1's bed").arg(fd.row + 1))) << fd.message.toStdString();
            break;
        case Kind::RadiusBelowPhysical:
        case Kind::RadiusBelowRm:  // the turn after row 1 (segments 2-5 leave row 0)
            EXPECT_EQ(fd.row, paperPath().segmentRow[paperPath().spline.segmentAt(fd.tS)]);
            break;
        case Kind::OutsideHeadland:
            break;
        case Kind::AnchorNotFixed:  // buildMission's, never checkPath's
            ADD_FAILURE() << fd.message.toStdString();
            break;
        case Kind::SpeedAboveLimit:  // "Row 2 is driven at up to ..." or "The turn after row 1 ..."
            EXPECT_TRUE(fd.message.startsWith(QStringLiteral("Row %1 ").arg(fd.row + 1)) ||
                        fd.message.contains(QStringLiteral("after row %1 ").arg(fd.row + 1)))
                << fd.message.toStdString();
            break;
        case Kind::TurnTooSlow:  // "The turn from row 1 to row 2 ..."
            EXPECT_TRUE(fd.message.contains(QStringLiteral("from row %1 ").arg(fd.row + 1))) << fd.message.toStdString();
            break;
        }
    }
    // The turn pushed out of a single row's headland: "During the turn after row 1".
    const PathReport out =
        checkPath(knotsPath({{0.0, 0.0}, {0.0, 10.0}, {0.0, 20.0}, {0.0, 26.0}},
                            {SegmentRole::Row, SegmentRole::Row, SegmentRole::Turn}, {0, 0, 0}, {10.0, 10.0, 6.0}),
                  field({row({0.0, 0.0}, {0.0, 20.0})}), VehicleFootprint{});
    const PathFinding* h = find(out, Kind::OutsideHeadland);
    ASSERT_NE(h, nullptr);
    EXPECT_EQ(h->row, 0);
}

// --- Straight rows in closed form, the rest certified: against brute force ----------------------------

TEST(PathCheck, rowsLaidEndToEndPutTheNextBedUnderAWheel)
{
    // Rows 1 (y 0..20) and 2 (y 24..40) on one line; a straight Row segment of row 1 runs 0.3 m to
    // its left from y = 0 to 30. The right track (0.23 m left of the centre line) lies over bed 1
    // for 20 m and over bed 2 for 6 m; the own bed's margin is constant, -0.17 m.
    const FieldModel f = field({row({0.0, 0.0}, {0.0, 20.0}), row({0.0, 24.0}, {0.0, 40.0})});
    const PlannedPath p = knotsPath({{-0.3, 0.0}, {-0.3, 15.0}, {-0.3, 30.0}}, {SegmentRole::Row, SegmentRole::Row},
                                    {0, 0}, {15.0, 15.0});
    const PathReport r = checkPath(p, f, VehicleFootprint{});
    EXPECT_NEAR(r.right.minMarginM, 0.23 - 0.4, 1e-12);
    EXPECT_NEAR(r.right.onBedM, 26.0, 1e-8);
    EXPECT_NEAR(r.frontRight.onBedM, 19.2 + 6.8, 1e-8);  // +0.8 m ahead: bed 1 until y = 19.2, bed 2 from 23.2
    EXPECT_NEAR(r.rearRight.onBedM, 20.0 + 5.2, 1e-8);   // -0.8 m behind: bed 1 from y = 0.8, bed 2 from 24.8
    EXPECT_DOUBLE_EQ(r.left.onBedM + r.frontLeft.onBedM + r.rearLeft.onBedM, 0.0);
    // The longest stretches lie on row 1's bed.
    for (const PathFinding& fd : r.findings) {
        if (fd.kind == Kind::WheelOnBed) {
            EXPECT_EQ(fd.row, 0) << fd.message.toStdString();
        }
    }
}

// The farm fields of the benchmarks, straight rows at 0.5 / 0.3 m/s, against scans of the path.
void expectFarmPathMatchesScans(const testing::FarmFieldSpec& spec)
{
    auto rows = rowsFromAnchors(testing::farmLocalAnchors(spec));
    ASSERT_TRUE(rows.has_value());
    Timing timing;
    timing.rowSpeedMps = 0.5;
    timing.turnSpeedMps = 0.3;
    PlanOptions options;
    options.rowOrder = RowOrder{RowOrder::Kind::Survey, 1};
    const auto path = planPath(*rows, FieldParams{}, timing, options);
    ASSERT_TRUE(path.has_value()) << path.error().toString().toStdString();
    const FieldModel f = field(*rows);
    const PathReport r = checkPath(*path, f, options.vehicle);

    // Headland: the certified search finds the scan's minimum, never above it.
    const double headland = scanHeadland(*path, f, options.vehicle, 2e-3);
    EXPECT_LE(r.headlandWorstM, headland + 1e-12);
    EXPECT_NEAR(r.headlandWorstM, headland, 1e-6);
    // Radius: likewise (the path starts and ends at rest).
    const double radius = scanMinRadius(*path, 0.01, 2e-3);
    EXPECT_LE(r.minRadiusM, radius + 1e-12);
    EXPECT_NEAR(r.minRadiusM, radius, 1e-6);
    // Lane margins on the rows: w/2 - w_f/2 for every track and wheel (the rows are straight).
    for (const WheelTrackReport* w : {&r.left, &r.right, &r.frontLeft, &r.frontRight, &r.rearLeft, &r.rearRight}) {
        EXPECT_NEAR(w->minMarginM, 0.13, 1e-9);
        EXPECT_DOUBLE_EQ(w->onBedM, 0.0);
    }
    // Nothing over a bed anywhere, as a scan of the four wheels confirms.
    for (double lx : {0.8, -0.8})
        for (double ly : {0.53, -0.53})
            EXPECT_DOUBLE_EQ(scanOnBed(*path, f, lx, ly, 0.0, 5e-3), 0.0);
    EXPECT_TRUE(r.headlandOk);
    EXPECT_FALSE(r.hasErrors());
}

TEST(PathCheck, farmFieldAgainstScans)
{
    testing::FarmFieldSpec spec;
    spec.rows = 8;
    spec.rowLengthM = 60.0;
    expectFarmPathMatchesScans(spec);
}

TEST(PathCheck, noisyFarmFieldAgainstScans)
{
    // Survey noise: rows neither parallel nor of equal length, the boundary following their ends.
    testing::FarmFieldSpec spec;
    spec.rows = 8;
    spec.rowLengthM = 60.0;
    spec.noiseM = 0.02;
    spec.seed = 3;
    expectFarmPathMatchesScans(spec);
}

TEST(PathCheck, randomTurnsAgainstScans)
{
    // Seeded random turns from row 1 to row 2 of a three-row field, some bulging out of the 5 m
    // headland or cutting over the bed ends, some driven backwards: the certified search must find
    // what fine scans find, and never report a minimum above theirs.
    std::mt19937 rng(99);
    std::uniform_real_distribution<double> jitter(-0.6, 0.6), up(0.0, 3.0), time(1.5, 4.0);
    std::bernoulli_distribution backwards(0.3);
    const double s = 3.597;
    const FieldModel f = field({row({0.0, 0.0}, {0.0, 20.0}), row({s, 20.0}, {s, 0.0}), row({2 * s, 0.0}, {2 * s, 20.0})});
    const VehicleFootprint v;
    int outside = 0, overBeds = 0, reversed = 0;
    for (int trial = 0; trial < 12; ++trial) {
        using R = SegmentRole;
        const std::vector<Eigen::Vector2d> knots = {
            {0.0, 16.0}, {0.0, 20.0}, {-0.4 + jitter(rng), 21.5 + up(rng)}, {s / 2.0 + jitter(rng), 22.0 + up(rng)},
            {s + 0.4 + jitter(rng), 21.5 + up(rng)}, {s, 20.0}, {s, 16.0}};
        std::vector<double> times;
        for (int k = 0; k < 6; ++k)
            times.push_back(time(rng));
        PlannedPath p = knotsPath(knots, {R::Row, R::Turn, R::Turn, R::Turn, R::Turn, R::Row}, {0, 0, 0, 0, 0, 1}, times);
        if (backwards(rng)) {
            p.reverse = {false, false, true, true, false, false};
            ++reversed;
        }
        const PathReport r = checkPath(p, f, v);
        outside += r.headlandOk ? 0 : 1;
        overBeds += r.wheelOnBedM > 0.0 ? 1 : 0;
        const double headland = scanHeadland(p, f, v, 2e-4);
        EXPECT_LE(r.headlandWorstM, headland + 1e-9) << "trial " << trial;
        EXPECT_NEAR(r.headlandWorstM, headland, 5e-4) << "trial " << trial;
        const struct {
            double lx, ly;
            const WheelTrackReport& w;
        } wheels[] = {{0.0, 0.53, r.left}, {0.0, -0.53, r.right}, {0.8, 0.53, r.frontLeft},
                      {0.8, -0.53, r.frontRight}, {-0.8, 0.53, r.rearLeft}, {-0.8, -0.53, r.rearRight}};
        for (const auto& wh : wheels)
            EXPECT_NEAR(wh.w.onBedM, scanOnBed(p, f, wh.lx, wh.ly, 0.0, 2e-4), 2e-3)
                << "trial " << trial << " wheel " << wh.lx << ", " << wh.ly;
        const double radius = scanMinRadius(p, 0.01, 2e-4);
        EXPECT_LE(r.minRadiusM, radius + 1e-9) << "trial " << trial;
        EXPECT_NEAR(r.minRadiusM, radius, 1e-4 * radius) << "trial " << trial;
    }
    // The seed gives every case: turns leaving the field, wheels over beds, reverse legs.
    std::cout << "random turns: " << outside << " leave the field, " << overBeds << " put a wheel on a bed, "
              << reversed << " driven backwards\n";
    EXPECT_GT(outside, 0);
    EXPECT_GT(overBeds, 0);
    EXPECT_GT(reversed, 0);
}

}  // namespace
}  // namespace sp

namespace sp {
namespace {

// Two reports agree: every value to rounding, every time to a nanosecond, the same findings.
void expectSameReport(const PathReport& a, const PathReport& b)
{
    EXPECT_NEAR(a.minRadiusM, b.minRadiusM, 1e-12);
    EXPECT_NEAR(a.minRadiusTS, b.minRadiusTS, 1e-9);
    EXPECT_NEAR(a.headlandWorstM, b.headlandWorstM, 1e-12);
    EXPECT_EQ(a.headlandOk, b.headlandOk);
    EXPECT_NEAR(a.rowDeviationMaxM, b.rowDeviationMaxM, 1e-12);
    ASSERT_EQ(a.rows.size(), b.rows.size());
    for (std::size_t k = 0; k < a.rows.size(); ++k) {
        EXPECT_EQ(a.rows[k].row, b.rows[k].row);
        EXPECT_NEAR(a.rows[k].maxM, b.rows[k].maxM, 1e-12);
    }
    const std::array<const WheelTrackReport*, 6> wa = {&a.left, &a.right, &a.frontLeft, &a.frontRight, &a.rearLeft, &a.rearRight};
    const std::array<const WheelTrackReport*, 6> wb = {&b.left, &b.right, &b.frontLeft, &b.frontRight, &b.rearLeft, &b.rearRight};
    for (std::size_t w = 0; w < 6; ++w) {
        EXPECT_NEAR(wa[w]->minMarginM, wb[w]->minMarginM, 1e-12) << w;
        EXPECT_NEAR(wa[w]->onBedM, wb[w]->onBedM, 1e-9) << w;
    }
    ASSERT_EQ(a.findings.size(), b.findings.size());
    for (std::size_t k = 0; k < a.findings.size(); ++k) {
        EXPECT_EQ(a.findings[k].kind, b.findings[k].kind);
        EXPECT_EQ(a.findings[k].row, b.findings[k].row);
        EXPECT_EQ(a.findings[k].message, b.findings[k].message);
    }
}

struct Drag {
    std::vector<Row> rows;
    FieldParams field;
    Timing timing;
    PlanOptions options;
};

Drag farmDrag(int rowCount, PathStyle style, double wb = 5.0)
{
    testing::FarmFieldSpec spec;
    spec.rows = rowCount;
    spec.rowLengthM = 60.0;
    auto rows = rowsFromAnchors(testing::farmLocalAnchors(spec));
    EXPECT_TRUE(rows.has_value());
    Drag d;
    d.rows = *rows;
    d.field.wb = wb;
    d.timing.rowSpeedMps = 0.5;
    d.timing.turnSpeedMps = 0.3;
    d.options.style = style;
    d.options.rowOrder = RowOrder{RowOrder::Kind::Survey, 1};
    return d;
}

// Moves one row end a few centimetres at a time, as a drag does, planning with a PlanCache as the
// app does and checking every plan with the check cache and without it: the reports agree, and
// the cache measures only the pieces that changed.
void expectCachedChecksAgree(Drag d, std::size_t moved, std::size_t* piecesMeasured, std::size_t* pieces)
{
    PlanCache plans;
    PathCheckCache& cache = plans.checks;
    *piecesMeasured = 0;
    for (int step = 0; step < 4; ++step) {
        if (step > 0)
            d.rows[moved].end += Eigen::Vector2d(0.01 * step, 0.02);
        const FieldModel f = field(d.rows, d.field);
        const auto p = planPath(d.rows, d.field, d.timing, d.options, &plans);
        ASSERT_TRUE(p.has_value()) << p.error().toString().toStdString();
        const std::size_t before = cache.misses();
        const PathReport cached = checkPath(*p, f, d.options.vehicle, {}, &cache);
        const PathReport fresh = checkPath(*p, f, d.options.vehicle);
        SCOPED_TRACE(::testing::Message() << "step " << step);
        expectSameReport(cached, fresh);
        if (step > 0)
            *piecesMeasured = std::max(*piecesMeasured, cache.misses() - before);
        *pieces = cache.size();
    }
}

TEST(PathCheckCache, aDragReChecksOnlyThePiecesNearTheMovedAnchor)
{
    std::size_t measured = 0, kept = 0;
    expectCachedChecksAgree(farmDrag(20, PathStyle::StraightRows), 10, &measured, &kept);
    // 39 pieces (20 rows, 19 turns): the moved row, the turns whose reach holds its bed or the
    // boundary edges it moves (four rows either side on both headlands), nothing else.
    EXPECT_GE(measured, 1u);
    EXPECT_LE(measured, 10u);
    EXPECT_GE(kept, 39u);
}

TEST(PathCheckCache, kTurnsWithTheirCuspsAgreeWithAFreshCheck)
{
    // A 3 m headland: K-turns, whose legs meet at rest (pieces that stop at both ends).
    Drag d = farmDrag(8, PathStyle::StraightRows, 3.0);
    const auto p = planPath(d.rows, d.field, d.timing, d.options);
    ASSERT_TRUE(p.has_value());
    ASSERT_FALSE(p->reverse.empty()) << "expected K-turns at w_b = 3 m";
    std::size_t measured = 0, kept = 0;
    expectCachedChecksAgree(d, 4, &measured, &kept);
    // 29 pieces (8 rows, 7 turns of 3 legs); a K-turn's reach in a 3 m headland (the boundary
    // edges within w_b + l of its footprint) spans most of a field this small, so most are
    // measured again, but not all.
    EXPECT_LT(measured, 29u);
}

TEST(PathCheckCache, thePapersSplineAgreesWithAFreshCheck)
{
    std::size_t measured = 0, kept = 0;
    expectCachedChecksAgree(farmDrag(6, PathStyle::PaperSpline), 3, &measured, &kept);
}

TEST(PathCheckCache, aChangedVehicleOrOptionForgetsTheMeasures)
{
    const Drag d = farmDrag(4, PathStyle::StraightRows);
    const FieldModel f = field(d.rows, d.field);
    const auto p = planPath(d.rows, d.field, d.timing, d.options);
    ASSERT_TRUE(p.has_value());
    PathCheckCache cache;
    (void)checkPath(*p, f, d.options.vehicle, {}, &cache);
    const std::size_t first = cache.misses();
    (void)checkPath(*p, f, d.options.vehicle, {}, &cache);
    EXPECT_EQ(cache.misses(), first);  // all answered from the cache
    VehicleFootprint wider = d.options.vehicle;
    wider.track += 0.1;
    const PathReport r = checkPath(*p, f, wider, {}, &cache);
    EXPECT_EQ(cache.misses(), 2 * first);
    expectSameReport(r, checkPath(*p, f, wider));
}

TEST(PathCheck, aStopJustBeforeAPieceEndLeavesOutArcOfTheNextPiece)
{
    // A Row segment that comes to rest at ts and moves on, 0.5 cm of arc before it ends; then a
    // Turn that bends from its first instant, not at rest. The radius check leaves out 1 cm of arc
    // on either side of the stop: half of it in the turn. Checked by pieces, the two are checked as
    // one, so the result is that of the same path as a single piece.
    const double k = 0.01, ts = 1.0;
    const double T1 = ts + std::cbrt(3.0 * 0.005 / k);  // y(T1) - y(ts) = k (T1 - ts)^3 / 3 = 0.5 cm
    SplineSegment stopping;
    stopping.T = T1;
    stopping.x = Eigen::Vector4d(0.0, 0.0, 0.0, 0.0);
    // y = k/3 ((t - ts)^3 + ts^3): y' = k (t - ts)^2, at rest at ts.
    stopping.y = Eigen::Vector4d(0.0, k * ts * ts, -k * ts, k / 3.0);
    const double y1 = k / 3.0 * (std::pow(T1 - ts, 3) + std::pow(ts, 3)), v1 = k * (T1 - ts) * (T1 - ts);
    SplineSegment turn;
    turn.T = 2.0;
    turn.x = Eigen::Vector4d(0.0, 0.0, 0.02, 0.0);
    turn.y = Eigen::Vector4d(y1, v1, 0.0, 0.0);
    PlannedPath twoPieces = segmentsPath({stopping, turn}, SegmentRole::Turn);
    twoPieces.roles[0] = SegmentRole::Row;
    const PlannedPath onePiece = segmentsPath({stopping, turn}, SegmentRole::Turn);
    const FieldModel f = field({row({0.0, -5.0}, {0.0, 5.0})});
    const PathReport a = checkPath(twoPieces, f, VehicleFootprint{});
    const PathReport b = checkPath(onePiece, f, VehicleFootprint{});
    EXPECT_NEAR(a.minRadiusM, b.minRadiusM, 1e-12);
    EXPECT_NEAR(a.minRadiusTS, b.minRadiusTS, 1e-9);
    // The tightest bend counted lies beyond the half centimetre of the turn left out (its speed is
    // about 1.3 cm/s there, so a few tenths of a second in).
    EXPECT_GT(a.minRadiusTS, T1 + 0.2);
    PathCheckCache cache;
    expectSameReport(checkPath(twoPieces, f, VehicleFootprint{}, {}, &cache), a);
}

// --- Speeds the vehicle or the crop cannot take (issue 11, item 3) ---------------------------------

// Two 20 m rows 1.5 m apart with a turn between them, the rows in `rowT` s each and the turn in
// `turnT` s (three segments of the turn's arc).
PlannedPath timedPath(double rowT, double turnT)
{
    return knotsPath({{0.0, 0.0}, {0.0, 20.0}, {0.5, 21.0}, {1.0, 21.0}, {1.5, 20.0}, {1.5, 0.0}},
                     {SegmentRole::Row, SegmentRole::Turn, SegmentRole::Turn, SegmentRole::Turn, SegmentRole::Row},
                     {0, 0, 0, 0, 1}, {rowT, turnT / 3.0, turnT / 3.0, turnT / 3.0, rowT});
}

TEST(PathCheck, aRowOrTurnFasterThanTheVehicleMayDriveIsAnError)
{
    VehicleFootprint vehicle;
    vehicle.maxRowSpeedMps = 1.0;
    vehicle.maxTurnSpeedMps = 0.6;
    PathReport calm;
    checkSpeeds(timedPath(40.0, 8.0), vehicle, calm);  // rows 0.5 m/s on average, the turn ~0.35 m/s
    EXPECT_EQ(find(calm, Kind::SpeedAboveLimit), nullptr);
    EXPECT_EQ(find(calm, Kind::TurnTooSlow), nullptr);
    EXPECT_GT(calm.rowSpeedMaxMps, 0.5);  // the clamped spline overshoots the mean somewhere
    EXPECT_LT(calm.rowSpeedMaxMps, 1.0);

    PathReport fast;
    checkSpeeds(timedPath(12.0, 8.0), vehicle, fast);  // 20 m in 12 s: faster than 1 m/s at its peak
    const PathFinding* f = find(fast, Kind::SpeedAboveLimit);
    ASSERT_NE(f, nullptr);
    EXPECT_EQ(f->severity, PathFinding::Severity::Error);
    EXPECT_GT(fast.rowSpeedMaxMps, 1.0);
    EXPECT_TRUE(f->message.contains(QStringLiteral("faster than the 1.00 m/s"))) << f->message.toStdString();

    PathReport fastTurn;
    vehicle.maxRowSpeedMps = 10.0;  // the rows' ends hurry into the turn too (one clamped spline)
    checkSpeeds(timedPath(40.0, 2.0), vehicle, fastTurn);  // ~2.6 m of turn in 2 s
    const PathFinding* t = find(fastTurn, Kind::SpeedAboveLimit);
    ASSERT_NE(t, nullptr);
    EXPECT_TRUE(t->message.contains(QStringLiteral("turn after row 1"))) << t->message.toStdString();
    EXPECT_GT(fastTurn.turnSpeedMaxMps, 0.6);
}

TEST(PathCheck, aTurnSlowerThanATenthOfItsRowIsAWarning)
{
    // The case: rows at ~1 m/s on average, the turn crawling at 0.06 m/s.
    VehicleFootprint vehicle;
    vehicle.maxRowSpeedMps = 2.0;
    PathReport r;
    checkSpeeds(timedPath(20.0, 45.0), vehicle, r);
    const PathFinding* f = find(r, Kind::TurnTooSlow);
    ASSERT_NE(f, nullptr);
    EXPECT_EQ(f->severity, PathFinding::Severity::Warning);
    EXPECT_EQ(f->row, 0);
    EXPECT_TRUE(f->message.contains(QStringLiteral("from row 1 to row 2"))) << f->message.toStdString();
    EXPECT_LT(r.slowestTurnSpeedRatio, 0.1);
    // At a fifth of the row speed it is not flagged.
    PathReport ok;
    checkSpeeds(timedPath(20.0, 13.0), vehicle, ok);
    EXPECT_EQ(find(ok, Kind::TurnTooSlow), nullptr);
    EXPECT_GT(ok.slowestTurnSpeedRatio, 0.1);
    // checkPath runs the speed checks too.
    const PathReport whole = checkPath(timedPath(20.0, 45.0), field({row({0.0, 0.0}, {0.0, 20.0}), row({1.5, 20.0}, {1.5, 0.0})}), vehicle);
    EXPECT_NE(find(whole, Kind::TurnTooSlow), nullptr);
}

}  // namespace
}  // namespace sp
