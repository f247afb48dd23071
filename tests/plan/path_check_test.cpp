#include "plan/path_check.h"

#include "field/field_model.h"
#include "plan/cubic_spline.h"
#include "plan/path_planner.h"

#include <gtest/gtest.h>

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
        points.push_back(PathPoint{k, PointOrigin::Anchor, 0, {}, {}});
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

}  // namespace
}  // namespace sp
