#include "closed_loop.h"
#include "control/reference.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>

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

}  // namespace
}  // namespace sp
