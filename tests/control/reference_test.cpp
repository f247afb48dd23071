#include "closed_loop.h"
#include "control/path_projection.h"
#include "control/reference.h"
#include "reverse_path.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <random>

namespace sp {
namespace {

bool nearKnot(const CubicSpline& s, double t, double margin)
{
    for (const double k : s.knotTimes())
        if (std::abs(t - k) < margin)
            return true;
    return false;
}

// Central differences of the reference against its analytic derivatives, away from the knots
// (psi'' contains the jerk, which jumps there) and from the rest ends.
void checkAgainstFiniteDifferences(const CubicSpline& spline, double h)
{
    const double T = spline.duration();
    int checked = 0;
    double worstDpsi = 0.0, worstDdpsi = 0.0;
    for (double t = 0.05 * T; t < 0.95 * T; t += T / 997.0) {
        if (nearKnot(spline, t, 3.0 * h))
            continue;
        const Reference a = referenceAt(spline, t - h), b = referenceAt(spline, t + h), r = referenceAt(spline, t);
        if (r.speed < 1e-3)
            continue;
        Eigen::Vector3d fd = (b.p - a.p) / (2.0 * h);
        fd.z() = wrapAngle(b.p.z() - a.p.z()) / (2.0 * h);
        const Eigen::Vector3d fdd = (b.dp - a.dp) / (2.0 * h);
        // Truncation error h^2/6 times the next derivative; the scales are those of the demo.
        ASSERT_NEAR(r.dp.x(), fd.x(), 1e-6) << "t " << t;
        ASSERT_NEAR(r.dp.y(), fd.y(), 1e-6) << "t " << t;
        ASSERT_NEAR(r.dp.z(), fd.z(), 1e-5 * (1.0 + std::abs(r.dp.z()))) << "t " << t;
        ASSERT_NEAR(r.ddp.x(), fdd.x(), 1e-6) << "t " << t;
        ASSERT_NEAR(r.ddp.y(), fdd.y(), 1e-6) << "t " << t;
        ASSERT_NEAR(r.ddp.z(), fdd.z(), 1e-4 * (1.0 + std::abs(r.ddp.z()))) << "t " << t;
        worstDpsi = std::max(worstDpsi, std::abs(r.dp.z() - fd.z()));
        worstDdpsi = std::max(worstDdpsi, std::abs(r.ddp.z() - fdd.z()));
        ++checked;
    }
    EXPECT_GT(checked, 500);
    ::testing::Test::RecordProperty("worst_dpsi_error", test::sci(worstDpsi));
    ::testing::Test::RecordProperty("worst_ddpsi_error", test::sci(worstDdpsi));
}

TEST(Reference, derivativesMatchFiniteDifferencesOnTheDemoAtThePapersTiming)
{
    checkAgainstFiniteDifferences(test::demoPath(test::paperTiming()).spline, 1e-3);
}

TEST(Reference, derivativesMatchFiniteDifferencesOnTheDemoAtRowAndTurnSpeeds)
{
    checkAgainstFiniteDifferences(test::demoPath(test::speedTiming()).spline, 1e-4);
}

TEST(Reference, headingIsTheDirectionOfTravel)
{
    const CubicSpline& s = test::demoPath(test::speedTiming()).spline;
    for (double t = 1.0; t < s.duration() - 1.0; t += 0.37) {
        const Reference r = referenceAt(s, t);
        ASSERT_NEAR(r.p.z(), std::atan2(r.dp.y(), r.dp.x()), 1e-12);
        ASSERT_NEAR(r.speed, r.dp.head<2>().norm(), 1e-12);
        ASSERT_GT(r.p.z(), -std::numbers::pi);
        ASSERT_LE(r.p.z(), std::numbers::pi);
    }
}

TEST(Reference, circleHasConstantHeadingRate)
{
    const CubicSpline c = test::circle(3.0, 0.5, 1.0);
    for (double t = 1.0; t < c.duration() - 1.0; t += 0.5) {
        const Reference r = referenceAt(c, t);
        EXPECT_NEAR(r.dp.z(), 0.5 / 3.0, 2e-3) << t;  // the spline approximates the circle
        EXPECT_NEAR(r.ddp.z(), 0.0, 5e-3) << t;
    }
}

TEST(Reference, atRestTheLimitingDirectionAndZeroRates)
{
    const CubicSpline& s = test::demoPath(test::paperTiming()).spline;
    const Reference start = referenceAt(s, 0.0);
    EXPECT_EQ(start.speed, 0.0);
    EXPECT_TRUE(start.dp.isZero(0.0));
    EXPECT_EQ(start.ddp.z(), 0.0);
    EXPECT_NEAR(start.p.z(), s.sample(0.0).heading, 1e-15);
    // Row 1 runs along +y: the limiting direction at rest is along it, not atan2(0, 0) = 0.
    EXPECT_NEAR(start.p.z(), std::numbers::pi / 2.0, 0.05);
    const Reference soon = referenceAt(s, 1e-3);
    EXPECT_NEAR(soon.p.z(), start.p.z(), 1e-3);

    const Reference end = referenceAt(s, s.duration());
    EXPECT_TRUE(end.dp.isZero(0.0));
    EXPECT_EQ(end.ddp.z(), 0.0);
    EXPECT_NEAR(end.p.z(), -std::numbers::pi / 2.0, 0.05);  // row 2 runs along -y

    // Past the end the reference waits at the end point without the end's braking acceleration.
    const Reference after = referenceAt(s, s.duration() + 5.0);
    EXPECT_EQ(after.p, end.p);
    EXPECT_TRUE(after.dp.isZero(0.0));
    EXPECT_TRUE(after.ddp.isZero(0.0));
    const Reference before = referenceAt(s, -1.0);
    EXPECT_EQ(before.p, start.p);
    EXPECT_TRUE(before.ddp.isZero(0.0));
    const Reference nan = referenceAt(s, std::numeric_limits<double>::quiet_NaN());
    EXPECT_TRUE(nan.dp.isZero(0.0));
}

TEST(Reference, emptySplineGivesZeros)
{
    const Reference r = referenceAt(CubicSpline{}, 3.0);
    EXPECT_TRUE(r.p.isZero(0.0));
    EXPECT_TRUE(r.dp.isZero(0.0));
    EXPECT_TRUE(r.ddp.isZero(0.0));
}

TEST(Reference, wrapAngleMapsIntoMinusPiPi)
{
    constexpr double pi = std::numbers::pi;
    EXPECT_DOUBLE_EQ(wrapAngle(0.3), 0.3);
    EXPECT_DOUBLE_EQ(wrapAngle(pi), pi);
    EXPECT_DOUBLE_EQ(wrapAngle(-pi), pi);
    EXPECT_NEAR(wrapAngle(3.0 * pi / 2.0), -pi / 2.0, 1e-15);
    EXPECT_NEAR(wrapAngle(-7.0 * pi / 2.0), pi / 2.0, 1e-14);
    EXPECT_NEAR(wrapAngle(2.0 * pi + 0.1), 0.1, 1e-15);
    EXPECT_TRUE(std::isnan(wrapAngle(std::numeric_limits<double>::quiet_NaN())));
}

// Reverse legs (docs/controllers.md, "Reverse legs").

TEST(PathReference, legsSplitAtTheDirectionChanges)
{
    const test::ReversePath rp = test::reversePath();
    const PathReference ref(rp.spline, rp.reverse);
    ASSERT_EQ(ref.legs().size(), 3u);
    EXPECT_TRUE(ref.hasReverse());
    EXPECT_FALSE(ref.legs()[0].reverse);
    EXPECT_TRUE(ref.legs()[1].reverse);
    EXPECT_FALSE(ref.legs()[2].reverse);
    EXPECT_EQ(ref.legs()[0].t0, 0.0);
    EXPECT_EQ(ref.legs()[0].t1, rp.cuspTimes[0]);
    EXPECT_EQ(ref.legs()[1].t1, rp.cuspTimes[1]);
    EXPECT_EQ(ref.legs()[2].t1, rp.spline.duration());
    EXPECT_EQ(ref.legAt(-1.0), 0u);
    EXPECT_EQ(ref.legAt(rp.cuspTimes[0] - 1e-9), 0u);
    EXPECT_EQ(ref.legAt(rp.cuspTimes[0]), 1u);  // a cusp belongs to the leg starting there
    EXPECT_EQ(ref.legAt(rp.cuspTimes[1]), 2u);
    EXPECT_EQ(ref.legAt(rp.spline.duration() + 5.0), 2u);
    EXPECT_EQ(ref.legAt(std::numeric_limits<double>::quiet_NaN()), 0u);

    const PathReference forward(rp.spline);
    ASSERT_EQ(forward.legs().size(), 1u);
    EXPECT_FALSE(forward.hasReverse());
}

TEST(PathReference, forwardSegmentsGiveTheSplineReference)
{
    const PlannedPath path = test::demoPath(test::speedTiming());
    const PathReference ref(path.spline, path.reverse);
    for (double t = -1.0; t < path.spline.duration() + 1.0; t += 0.37) {
        const Reference a = ref.at(t), b = referenceAt(path.spline, t);
        ASSERT_EQ(a.p, b.p) << t;
        ASSERT_EQ(a.dp, b.dp) << t;
        ASSERT_EQ(a.ddp, b.ddp) << t;
        ASSERT_FALSE(a.reverse);
        ASSERT_EQ(a.signedSpeed, b.speed);
    }
}

TEST(PathReference, reverseLegHeadsAgainstTheVelocityWithNegativeSpeed)
{
    const test::ReversePath rp = test::reversePath();
    const PathReference ref(rp.spline, rp.reverse);
    int reverseSamples = 0;
    constexpr double h = 1e-4;
    for (double t = 0.05; t < rp.spline.duration() - 0.05; t += 0.05) {
        const Reference r = ref.at(t);
        const SplineSample s = rp.spline.sample(t);
        const bool onReverse = t >= rp.cuspTimes[0] && t < rp.cuspTimes[1];
        ASSERT_EQ(r.reverse, onReverse) << t;
        if (s.speed < 1e-3)
            continue;
        // The body heading is the velocity's direction, turned by pi on the reverse leg.
        const double expected = onReverse ? s.heading + std::numbers::pi : s.heading;
        ASSERT_NEAR(wrapAngle(r.p.z() - expected), 0.0, 1e-12) << t;
        ASSERT_NEAR(r.signedSpeed, onReverse ? -s.speed : s.speed, 1e-12) << t;
        // The body velocity along the heading is signedSpeed: R(psi)^T p' = (signedSpeed, 0).
        const double along = std::cos(r.p.z()) * r.dp.x() + std::sin(r.p.z()) * r.dp.y();
        const double across = -std::sin(r.p.z()) * r.dp.x() + std::cos(r.p.z()) * r.dp.y();
        ASSERT_NEAR(along, r.signedSpeed, 1e-12) << t;
        ASSERT_NEAR(across, 0.0, 1e-12) << t;
        // Derivatives of the heading and of the signed speed by central differences, away from
        // the knots (the jerk jumps there).
        if (!nearKnot(rp.spline, t, 3.0 * h)) {
            const Reference a = ref.at(t - h), b = ref.at(t + h);
            ASSERT_NEAR(r.dp.z(), wrapAngle(b.p.z() - a.p.z()) / (2.0 * h), 1e-5 * (1.0 + std::abs(r.dp.z()))) << t;
            ASSERT_NEAR(r.signedAccel, (b.signedSpeed - a.signedSpeed) / (2.0 * h), 1e-6) << t;
        }
        if (onReverse)
            ++reverseSamples;
    }
    EXPECT_GT(reverseSamples, 150);
}

TEST(PathReference, headingIsContinuousThroughTheCusps)
{
    const test::ReversePath rp = test::reversePath();
    const PathReference ref(rp.spline, rp.reverse);
    for (const double tc : rp.cuspTimes) {
        const Reference at = ref.at(tc);
        EXPECT_EQ(at.speed, 0.0);
        EXPECT_EQ(at.signedSpeed, 0.0);
        EXPECT_EQ(at.dp.z(), 0.0);
        for (const double eps : {1e-2, 1e-3, 1e-4}) {
            const Reference before = ref.at(tc - eps), after = ref.at(tc + eps);
            EXPECT_NE(before.reverse, after.reverse) << tc;
            // The heading turns at most by its rate times eps on either side; no jump by pi.
            EXPECT_LT(std::abs(wrapAngle(after.p.z() - before.p.z())), 0.05 * eps / 1e-2) << tc << " eps " << eps;
            EXPECT_LT(std::abs(wrapAngle(at.p.z() - before.p.z())), 0.05 * eps / 1e-2) << tc << " eps " << eps;
        }
    }
}

TEST(PathReference, hintedLookupIsBitForBitTheSame)
{
    const test::ReversePath rp = test::reversePath();
    const PlannedPath demo = test::demoPath(test::speedTiming());
    for (const PathReference& ref : {PathReference(rp.spline, rp.reverse), PathReference(demo.spline)}) {
        const double T = ref.spline().duration();
        std::size_t hint = 0;
        std::mt19937 rng(7);
        std::uniform_real_distribution<double> anywhere(-1.0, T + 1.0);
        auto same = [](const Reference& a, const Reference& b) {
            return a.p == b.p && a.dp == b.dp && a.ddp == b.ddp && a.speed == b.speed &&
                   a.reverse == b.reverse && a.signedSpeed == b.signedSpeed && a.signedAccel == b.signedAccel;
        };
        // In order, as a loop asks (knots and cusps included), then anywhere with a stale hint.
        for (double t = -0.5; t <= T + 0.5; t += 0.01)
            ASSERT_TRUE(same(ref.at(t, hint), ref.at(t))) << t;
        for (const double k : ref.spline().knotTimes())
            ASSERT_TRUE(same(ref.at(k, hint), ref.at(k))) << k;
        for (int i = 0; i < 2000; ++i) {
            const double t = anywhere(rng);
            ASSERT_TRUE(same(ref.at(t, hint), ref.at(t))) << t;
        }
        hint = 1u << 30;  // out of range: still valid
        ASSERT_TRUE(same(ref.at(0.5 * T, hint), ref.at(0.5 * T)));
    }
}

TEST(PathProjection, closestPointStaysOnTheLegOfItsHint)
{
    const test::ReversePath rp = test::reversePath();
    const PathReference ref(rp.spline, rp.reverse);
    const PathProjection proj(ref);
    for (std::size_t leg = 0; leg < 3; ++leg) {
        const double t0 = ref.legs()[leg].t0, t1 = ref.legs()[leg].t1;
        std::size_t hint = proj.indexAtTime(t0);
        ASSERT_EQ(proj.legOfIndex(hint), leg);
        // Walk a point along the leg, 5 cm to the side: the projection follows it and never
        // leaves the leg, even where the other leg of the cusp is as close.
        for (double t = t0; t <= t1; t += 0.02) {
            const Reference r = ref.at(t);
            const Eigen::Vector2d q = r.p.head<2>() + 0.05 * Eigen::Vector2d(-std::sin(r.p.z()), std::cos(r.p.z()));
            const PathProjection::Projection p = proj.closest(q, hint);
            ASSERT_EQ(proj.legOfIndex(p.index), leg) << "t " << t;
            ASSERT_GE(p.t, t0 - 1e-12);
            ASSERT_LE(p.t, t1 + 1e-12);
            hint = p.index;
        }
    }
    // Past a cusp the look-ahead continues along the leg's end tangent instead of folding back.
    const std::size_t lastOfLeg0 = proj.indexAtTime(rp.cuspTimes[0]) - 1;
    const double sCusp = proj.arcLengthAtTime(rp.cuspTimes[0]);
    const Eigen::Vector2d cusp = rp.spline.position(rp.cuspTimes[0]);
    const Eigen::Vector2d beyond = proj.pointAtArcLength(sCusp + 0.5, lastOfLeg0);
    const Reference atCusp = ref.at(rp.cuspTimes[0]);
    // The forward leg's direction of travel at its end is the body heading there.
    const Eigen::Vector2d u(std::cos(atCusp.p.z()), std::sin(atCusp.p.z()));
    EXPECT_NEAR((beyond - cusp).dot(u), 0.5, 1e-3);
}

}  // namespace
}  // namespace sp
