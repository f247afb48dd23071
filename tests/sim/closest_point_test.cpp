#include "sim/closest_point.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <vector>

using namespace sp;

namespace {

CubicSpline fit(const std::vector<Eigen::Vector2d>& knots, const std::vector<double>& times)
{
    auto s = CubicSpline::fitClamped(knots, times, Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero());
    EXPECT_TRUE(s.has_value());
    return *s;
}

// Brute force: the global minimum of |q - p(t)| over a dense grid, refined by golden section.
double bruteDistance(const CubicSpline& s, const Eigen::Vector2d& q, double lo, double hi)
{
    const int n = 20000;
    double best = INFINITY, bestT = lo;
    for (int i = 0; i <= n; ++i) {
        const double t = lo + (hi - lo) * i / n;
        const double d = (s.position(t) - q).norm();
        if (d < best) {
            best = d;
            bestT = t;
        }
    }
    double a = std::max(lo, bestT - (hi - lo) / n), b = std::min(hi, bestT + (hi - lo) / n);
    auto f = [&](double t) { return (s.position(t) - q).norm(); };
    for (int i = 0; i < 200; ++i) {
        const double m1 = a + (b - a) * 0.381966, m2 = a + (b - a) * 0.618034;
        if (f(m1) < f(m2))
            b = m2;
        else
            a = m1;
    }
    return (s.position(0.5 * (a + b)) - q).norm();
}

}  // namespace

TEST(ClosestPoint, straightPathGivesTheSignedPerpendicularOffset)
{
    // A straight row along +Y from (0,0) to (0,10) in 20 s, at rest at both ends.
    const CubicSpline s = fit({{0.0, 0.0}, {0.0, 5.0}, {0.0, 10.0}}, {10.0, 10.0});
    ClosestPointSearch search(s);
    for (double y : {0.5, 2.0, 5.0, 7.5, 9.9}) {
        const ClosestPoint left = search.project({-0.05, y});  // left of +Y is -X
        EXPECT_NEAR(left.crossTrack, 0.05, 1e-12) << y;
        EXPECT_NEAR(left.point.y(), y, 1e-9);
        EXPECT_NEAR(s.position(left.t).y(), y, 1e-9);
        EXPECT_NEAR(left.heading, 0.5 * std::numbers::pi, 1e-9);
        const ClosestPoint right = search.project({0.13, y});
        EXPECT_NEAR(right.crossTrack, -0.13, 1e-12);
    }
}

TEST(ClosestPoint, pointsBeyondTheEndsProjectOntoTheEnds)
{
    const CubicSpline s = fit({{0.0, 0.0}, {0.0, 5.0}, {0.0, 10.0}}, {10.0, 10.0});
    ClosestPointSearch search(s);
    // At the clamped (resting) start the slope of the distance is exactly zero: the search must
    // still leave t = 0 for a point ahead.
    const ClosestPoint ahead = search.project({0.0, 0.3}, 0.0);
    EXPECT_GT(ahead.t, 0.0);
    EXPECT_NEAR(ahead.point.y(), 0.3, 1e-9);
    const ClosestPoint before = search.project({0.1, -1.0}, 5.0);
    EXPECT_NEAR(before.t, 0.0, 1e-9);
    EXPECT_NEAR(std::abs(before.crossTrack), std::hypot(0.1, 1.0), 1e-12);
    const ClosestPoint after = search.project({0.0, 12.0}, 5.0);
    EXPECT_NEAR(after.t, 20.0, 1e-9);
    EXPECT_NEAR(std::abs(after.crossTrack), 2.0, 1e-12);
}

TEST(ClosestPoint, matchesABruteForceSearchOnACurvedPath)
{
    // A U-shaped path; query points within 0.3 m of it, visited in order of path time as a
    // tracking robot would, with the warm start carried from one to the next.
    const CubicSpline s = fit({{0.0, 0.0}, {0.0, 4.0}, {1.0, 6.0}, {3.0, 6.0}, {4.0, 4.0}, {4.0, 0.0}},
                              {8.0, 5.0, 5.0, 5.0, 8.0});
    ClosestPointSearch search(s);
    std::mt19937_64 rng(11);
    std::uniform_real_distribution<double> off(-0.3, 0.3);
    for (double t = 0.0; t <= s.duration(); t += 0.05) {
        const SplineSample p = s.sample(t);
        const Eigen::Vector2d n(-std::sin(p.heading), std::cos(p.heading));
        const double o = off(rng);
        const Eigen::Vector2d q = p.position + o * n;
        const ClosestPoint c = search.project(q);
        // Against brute force over a window around the true foot point (the search is local).
        const double brute = bruteDistance(s, q, std::max(0.0, t - 3.0), std::min(s.duration(), t + 3.0));
        ASSERT_NEAR(std::abs(c.crossTrack), brute, 1e-9) << "t " << t;
        EXPECT_NEAR((c.point - q).norm(), std::abs(c.crossTrack), 1e-12);
        // Sign: left of the direction of travel is positive.
        if (std::abs(o) > 1e-3 && t > 0.5 && t < s.duration() - 0.5) {
            EXPECT_EQ(c.crossTrack > 0.0, o > 0.0) << "t " << t;
        }
    }
}

TEST(ClosestPoint, staysOnItsBranchOfAnOmegaTurn)
{
    // A bulb whose two sides pass 1 m apart: a point near the first side must not jump to the
    // other one, even though it may be nearly as close to it.
    const CubicSpline s = fit({{0.0, 0.0}, {0.0, 3.0}, {-1.0, 5.0}, {0.5, 6.5}, {2.0, 5.0}, {1.0, 3.0}, {1.0, 0.0}},
                              {6.0, 4.0, 4.0, 4.0, 4.0, 6.0});
    ClosestPointSearch search(s);
    for (double t = 0.0; t < 5.0; t += 0.1)
        search.project(s.position(t) + Eigen::Vector2d(0.45, 0.0));
    const ClosestPoint c = search.project(s.position(5.0) + Eigen::Vector2d(0.45, 0.0));
    EXPECT_LT(c.t, 7.0);  // the first side, not the second (t > 20 s)
}

TEST(ClosestPoint, emptySplineProjectsToTheOrigin)
{
    const CubicSpline s;
    ClosestPointSearch search(s);
    const ClosestPoint c = search.project({3.0, 4.0});
    EXPECT_EQ(c.t, 0.0);
    EXPECT_EQ(c.crossTrack, 5.0);
}

#include "../control/reverse_path.h"

// Reverse legs (docs/simulator.md, "Reverse legs"): near a cusp the path folds back on itself;
// the search on the leg of the reference stays there, and the cross-track sign follows the body,
// so a point held to the body's left is positive on every leg and through both cusps.
TEST(ClosestPoint, staysOnTheLegAcrossACuspWithTheBodyLeftPositive)
{
    const test::ReversePath rp = test::reversePath();
    const PathReference ref(rp.spline, rp.reverse);
    ClosestPointSearch search(ref);
    for (double t = 0.0; t <= rp.spline.duration(); t += 0.01) {
        const Reference r = ref.at(t);
        const std::size_t leg = ref.legAt(t);
        const Eigen::Vector2d left(-std::sin(r.p.z()), std::cos(r.p.z()));
        const ClosestPoint c = search.projectOnLeg(r.p.head<2>() + 0.04 * left, leg);
        ASSERT_EQ(c.leg, leg);
        ASSERT_GE(c.t, ref.legs()[leg].t0) << t;
        ASSERT_LE(c.t, ref.legs()[leg].t1) << t;
        ASSERT_NEAR(c.crossTrack, 0.04, 2e-3) << t;  // exact but where the arc bends away from the normal
        ASSERT_NEAR(wrapAngle(c.heading - r.p.z()), 0.0, 0.05) << t;
    }
    // Past the cusp (the robot overshot it), on the leg ending there and on the leg starting
    // there: the lateral offset from the leg's end tangent, not the distance to the cusp.
    const double tc = rp.cuspTimes[0];
    const Reference cusp = ref.at(tc);
    const Eigen::Vector2d u(std::cos(cusp.p.z()), std::sin(cusp.p.z())), left(-u.y(), u.x());
    for (const std::size_t leg : {std::size_t{0}, std::size_t{1}}) {
        ClosestPointSearch s(ref);
        (void)s.project(cusp.p.head<2>(), tc);
        const ClosestPoint c = s.projectOnLeg(cusp.p.head<2>() + 0.2 * u + 0.03 * left, leg);
        EXPECT_EQ(c.t, tc) << leg;
        EXPECT_NEAR(c.crossTrack, 0.03, 1e-6) << leg;
    }
}
