#include "sim/gaussian_noise.h"
#include "sim/pose_estimator.h"

#include "control/reference.h"

#include <gtest/gtest.h>

#include <Eigen/LU>

#include <cmath>
#include <numbers>

using namespace sp;

namespace {

EstimatorConfig config(EstimatorKind kind)
{
    EstimatorConfig c;
    c.kind = kind;
    return c;
}

// A robot on a circle of radius R at speed v, starting at the origin heading along +X (body
// velocities constant: v_x = v, v_y = 0, r = v / R). The exact pose at time t.
struct Circle {
    double v = 0.5, R = 3.0;
    [[nodiscard]] Eigen::Vector3d nu() const { return {v, 0.0, v / R}; }
    [[nodiscard]] Eigen::Vector3d pose(double t) const
    {
        const double a = v / R * t;
        return {R * std::sin(a), R * (1.0 - std::cos(a)), a};
    }
};

// Drives an estimator along the circle for `seconds` with odometry at 100 Hz and fixes at
// 10 Hz delivered `latency` late (fix noise sigma, seeded), and returns the RMS and max position
// error of the estimate against the truth over the last half.
struct Errors {
    double rms = 0.0, max = 0.0;
};
Errors drive(PoseEstimator& est, const Circle& c, double latency, double sigma = 0.0, std::uint64_t seed = 1,
             double seconds = 20.0)
{
    GaussianNoise noise(seed, 7);
    est.reset(0.0, c.pose(0.0), c.nu());
    const int ticks = static_cast<int>(std::lround(seconds / 0.01));
    const int latencyTicks = static_cast<int>(std::lround(latency / 0.01));
    double sum = 0.0;
    int count = 0;
    Errors e;
    for (int k = 1; k <= ticks; ++k) {
        const double t = k * 0.01;
        est.addOdometry(t, c.nu());
        const int measured = k - latencyTicks;  // fixes every 10 ticks, measured at tick `measured`
        if (measured >= 0 && measured % 10 == 0) {
            Eigen::Vector3d fix = c.pose(measured * 0.01);
            fix.x() += noise(sigma);
            fix.y() += noise(sigma);
            fix.z() = wrapAngle(fix.z());
            EXPECT_TRUE(est.addFix(measured * 0.01, fix));
        }
        if (k > ticks / 2) {
            const double d = (est.pose().head<2>() - c.pose(t).head<2>()).norm();
            sum += d * d;
            ++count;
            e.max = std::max(e.max, d);
        }
    }
    e.rms = std::sqrt(sum / count);
    return e;
}

}  // namespace

TEST(PoseEstimator, integratesConstantTwistExactlyAlongAnArc)
{
    PoseEstimator est(config(EstimatorKind::PropagatedFix));
    const Circle c;
    est.reset(0.0, c.pose(0.0), c.nu());
    for (int k = 1; k <= 1000; ++k)
        ASSERT_TRUE(est.addOdometry(k * 0.01, c.nu()));
    // 10 s, 1.67 rad of arc: exact to rounding, not just to the integration order.
    EXPECT_NEAR(est.pose().x(), c.pose(10.0).x(), 1e-12);
    EXPECT_NEAR(est.pose().y(), c.pose(10.0).y(), 1e-12);
    EXPECT_NEAR(est.pose().z(), c.pose(10.0).z(), 1e-12);
    EXPECT_DOUBLE_EQ(est.time(), 10.0);
}

TEST(PoseEstimator, latencyCompensationBeatsHoldingTheFix)
{
    // READING-NOTES §5: at 0.5 m/s the robot moves 5 cm between 10 Hz fixes, and the fix is 50 ms old.
    const Circle c;
    PoseEstimator hold(config(EstimatorKind::HoldFix));
    PoseEstimator prop(config(EstimatorKind::PropagatedFix));
    PoseEstimator kalman(config(EstimatorKind::Kalman));
    const Errors eh = drive(hold, c, 0.05);
    const Errors ep = drive(prop, c, 0.05);
    const Errors ek = drive(kalman, c, 0.05);
    // Held: between 2.5 cm (just delivered, 50 ms old) and 7 cm (140 ms old, the last update
    // before the next fix) behind.
    EXPECT_GT(eh.max, 0.065);
    EXPECT_GT(eh.rms, 0.04);
    // Propagated with exact odometry: the re-integration removes the latency entirely.
    EXPECT_LT(ep.max, 1e-9);
    EXPECT_LT(ek.max, 1e-6);
}

TEST(PoseEstimator, aFixAppliedInThePastIsCarriedToThePresent)
{
    // A fix measured 50 ms ago replaces the estimate at its own time; what it says (here: 5 cm
    // further +X) arrives in the present through the odometry since.
    const Circle c;
    PoseEstimator prop(config(EstimatorKind::PropagatedFix));
    prop.reset(0.0, c.pose(0.0), c.nu());
    for (int k = 1; k <= 15; ++k)
        prop.addOdometry(k * 0.01, c.nu());
    Eigen::Vector3d wrong = c.pose(0.10);
    wrong.x() += 0.05;  // a fix 5 cm off, measured at t = 0.10 s, delivered at 0.15 s
    ASSERT_TRUE(prop.addFix(0.10, wrong));
    // The 5 cm error is carried forward unchanged, not lost to the latency or applied twice.
    const Eigen::Vector3d truth = c.pose(0.15);
    EXPECT_NEAR(prop.pose().x() - truth.x(), 0.05, 1e-12);
    EXPECT_NEAR(prop.pose().y() - truth.y(), 0.0, 1e-12);
}

TEST(PoseEstimator, kalmanFilterSmoothsNoisyFixes)
{
    const Circle c;
    for (std::uint64_t seed : {1u, 2u, 3u}) {
        PoseEstimator prop(config(EstimatorKind::PropagatedFix));
        PoseEstimator kalman(config(EstimatorKind::Kalman));
        const Errors ep = drive(prop, c, 0.05, 0.01, seed);
        const Errors ek = drive(kalman, c, 0.05, 0.01, seed);
        // The propagated fix carries each fix's 1 cm noise; the filter averages over many.
        EXPECT_GT(ep.rms, 0.01);
        EXPECT_LT(ek.rms, 0.5 * ep.rms) << "seed " << seed;
    }
}

TEST(PoseEstimator, fixBetweenOdometrySamplesIsFusedAtItsOwnTime)
{
    const Circle c;
    PoseEstimator a(config(EstimatorKind::PropagatedFix));
    a.reset(0.0, c.pose(0.0), c.nu());
    for (int k = 1; k <= 20; ++k)
        a.addOdometry(k * 0.01, c.nu());
    Eigen::Vector3d fix = c.pose(0.1234);
    fix.y() += 0.02;
    ASSERT_TRUE(a.addFix(0.1234, fix));
    // Exact odometry: the estimate is the fix moved on by the odometry from 0.1234 s to 0.2 s, so
    // the fix's 2 cm error in Y is still there, unchanged (the heading was right).
    EXPECT_NEAR(a.pose().x(), c.pose(0.2).x(), 1e-12);
    EXPECT_NEAR(a.pose().y(), c.pose(0.2).y() + 0.02, 1e-12);
    EXPECT_NEAR(a.pose().z(), c.pose(0.2).z(), 1e-12);
    // A later fix in the same odometry interval still finds its own place.
    ASSERT_TRUE(a.addFix(0.1250, c.pose(0.1250)));
    EXPECT_NEAR((a.pose() - c.pose(0.2)).norm(), 0.0, 1e-12);
}

TEST(PoseEstimator, refusesFixesOutsideTheBufferAndBadSamples)
{
    const Circle c;
    PoseEstimator est(config(EstimatorKind::Kalman));
    est.reset(0.0, c.pose(0.0), c.nu());
    const int n = static_cast<int>(PoseEstimator::kCapacity) + 50;
    for (int k = 1; k <= n; ++k)
        ASSERT_TRUE(est.addOdometry(k * 0.01, c.nu()));
    const Eigen::Vector3d before = est.pose();
    EXPECT_FALSE(est.addFix(0.2, c.pose(0.2)));                 // older than the buffer
    EXPECT_FALSE(est.addFix(n * 0.01 + 0.005, c.pose(0.0)));    // in the future
    EXPECT_FALSE(est.addFix(n * 0.01, Eigen::Vector3d(NAN, 0.0, 0.0)));
    EXPECT_FALSE(est.addOdometry(n * 0.01, c.nu()));            // not after the last sample
    EXPECT_FALSE(est.addOdometry(n * 0.01 + 0.01, Eigen::Vector3d(INFINITY, 0.0, 0.0)));
    EXPECT_EQ(est.pose(), before);
    // The oldest sample still held accepts a fix.
    const double oldest = (n - static_cast<int>(PoseEstimator::kCapacity) + 1) * 0.01;
    EXPECT_TRUE(est.addFix(oldest, c.pose(oldest)));
}

TEST(PoseEstimator, headingStaysContinuousAcrossPi)
{
    // Three full turns; the fixes carry wrapped headings, the estimate keeps counting.
    const Circle c{0.5, 0.5};
    PoseEstimator est(config(EstimatorKind::Kalman));
    est.reset(0.0, c.pose(0.0), c.nu());
    const double T = 3.0 * 2.0 * std::numbers::pi * c.R / c.v;
    for (int k = 1; k * 0.01 <= T; ++k) {
        est.addOdometry(k * 0.01, c.nu());
        if (k % 10 == 5) {
            Eigen::Vector3d fix = c.pose((k - 5) * 0.01);
            fix.z() = wrapAngle(fix.z());
            est.addFix((k - 5) * 0.01, fix);
        }
    }
    EXPECT_NEAR(est.pose().z(), c.pose(est.time()).z(), 1e-6);
    EXPECT_GT(est.pose().z(), 5.0 * std::numbers::pi);
}

TEST(PoseEstimator, kalmanCovarianceStaysSymmetricPositiveDefinite)
{
    const Circle c;
    PoseEstimator est(config(EstimatorKind::Kalman));
    drive(est, c, 0.05, 0.01, 4);
    const Eigen::Matrix3d P = est.covariance();
    EXPECT_LT((P - P.transpose()).norm(), 1e-15);
    EXPECT_GT(P.determinant(), 0.0);
    EXPECT_GT(P(0, 0), 0.0);
    // Steady state: well below the 1 cm fix noise, above zero.
    EXPECT_LT(std::sqrt(P(0, 0)), 0.01);
}

TEST(GaussianNoise, isSeededAndHasUnitVariance)
{
    GaussianNoise a(42, 1), b(42, 1), c(42, 2), d(43, 1);
    double sum = 0.0, sq = 0.0;
    bool differsStream = false, differsSeed = false;
    const int n = 200000;
    for (int i = 0; i < n; ++i) {
        const double x = a(1.0);
        EXPECT_EQ(x, b(1.0));
        differsStream |= x != c(1.0);
        differsSeed |= x != d(1.0);
        sum += x;
        sq += x * x;
    }
    EXPECT_TRUE(differsStream);
    EXPECT_TRUE(differsSeed);
    EXPECT_NEAR(sum / n, 0.0, 0.01);
    EXPECT_NEAR(sq / n, 1.0, 0.01);
    EXPECT_EQ(a(0.0), 0.0);
}
