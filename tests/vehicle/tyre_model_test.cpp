#include "vehicle/tyre_model.h"
#include "vehicle/vehicle_params.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

namespace sp {
namespace {

TyreModel frontTyre()
{
    const VehicleParams p;
    return {p.cAlphaF, p.mu, p.normalLoadFront()};
}

TEST(TyreModel, perAxleNormalLoadsFollowTheCentreOfGravity)
{
    VehicleParams p;
    EXPECT_NEAR(p.normalLoadFront(), 440.0 * 9.81 / 2.0, 1e-9);
    EXPECT_NEAR(p.normalLoadRear(), 440.0 * 9.81 / 2.0, 1e-9);
    p.lf = 0.6;
    p.lr = 1.0;  // centre of gravity nearer the front: the front carries more
    EXPECT_NEAR(p.normalLoadFront(), 440.0 * 9.81 * 1.0 / 1.6, 1e-9);
    EXPECT_NEAR(p.normalLoadRear(), 440.0 * 9.81 * 0.6 / 1.6, 1e-9);
    EXPECT_NEAR(p.normalLoadFront() + p.normalLoadRear(), p.massKg * p.g, 1e-9);
}

TEST(TyreModel, isLinearUpToHalfTheFrictionLimit)
{
    const TyreModel t = frontTyre();
    const double muN = 0.45 * 440.0 * 9.81 / 2.0;  // 971.19 N
    EXPECT_NEAR(t.maxLateralForce(), muN, 1e-9);
    EXPECT_NEAR(t.switchSlip(), muN / (2.0 * 765.79), 1e-12);  // 0.634 rad
    EXPECT_DOUBLE_EQ(t.force(0.1), -76.579);
    EXPECT_DOUBLE_EQ(t.force(-0.3), 0.3 * 765.79);
    EXPECT_DOUBLE_EQ(t.force(0.0), 0.0);
}

TEST(TyreModel, goldenSaturatedBranch)
{
    // eq. (17) corrected, by hand: -mu N (1 - mu N / (4 C |alpha|)) at alpha = 1 rad.
    const TyreModel t = frontTyre();
    const double muN = 0.45 * 440.0 * 9.81 / 2.0;
    EXPECT_NEAR(t.force(1.0), -muN * (1.0 - muN / (4.0 * 765.79)), 1e-9);
    EXPECT_NEAR(t.force(1.0), -663.2694, 1e-3);
    EXPECT_NEAR(t.force(-1.0), 663.2694, 1e-3);
}

TEST(TyreModel, isContinuousWithContinuousSlopeAtTheSwitch)
{
    const TyreModel t = frontTyre();
    const double a = t.switchSlip();
    const double eps = 1e-9;
    EXPECT_NEAR(t.force(a - eps), t.force(a + eps), 1e-5);
    EXPECT_NEAR(t.force(a), -0.5 * t.maxLateralForce(), 1e-9);
    EXPECT_NEAR(t.slope(a - eps), t.slope(a + eps), 1e-4);
    EXPECT_NEAR(t.slope(a + eps), -765.79, 1e-4);
}

TEST(TyreModel, seededSlipsStayBelowTheFrictionLimitAndAreMonotone)
{
    const TyreModel t = frontTyre();
    std::mt19937 rng(1234);
    std::uniform_real_distribution<double> slip(-20.0, 20.0);
    for (int i = 0; i < 100000; ++i) {
        const double a = slip(rng), b = slip(rng);
        const double fa = t.force(a);
        ASSERT_TRUE(std::isfinite(fa));
        ASSERT_LT(std::abs(fa), t.maxLateralForce()) << "alpha " << a;
        ASSERT_DOUBLE_EQ(t.force(-a), -fa);  // odd
        if (a < b) {
            ASSERT_GT(fa, t.force(b));  // strictly decreasing
        }
        ASSERT_LT(t.slope(a), 0.0);
    }
    EXPECT_GT(std::abs(t.force(1e6)), 0.999 * t.maxLateralForce());  // approached, never reached
}

TEST(TyreModel, inverseRecoversTheSlipAngle)
{
    const TyreModel t = frontTyre();
    for (double a = -1.5; a <= 1.5; a += 0.01) {
        const SlipForForce s = t.slipForForce(t.force(a));
        EXPECT_FALSE(s.limited) << a;
        EXPECT_NEAR(s.alpha, a, 1e-9) << a;
        EXPECT_NEAR(s.force, t.force(a), 1e-9);
    }
}

TEST(TyreModel, inverseLimitsTheForceToWhatTheTyreCanGive)
{
    const TyreModel t = frontTyre();
    const double fMax = std::abs(t.force(TyreModel::kDefaultMaxSlipRad));
    const SlipForForce big = t.slipForForce(2.0 * t.maxLateralForce());
    EXPECT_TRUE(big.limited);
    EXPECT_NEAR(big.force, fMax, 1e-9);
    EXPECT_NEAR(big.alpha, -TyreModel::kDefaultMaxSlipRad, 1e-12);
    const SlipForForce neg = t.slipForForce(-0.99 * t.maxLateralForce(), 0.5);
    EXPECT_TRUE(neg.limited);
    EXPECT_NEAR(neg.force, t.force(0.5), 1e-9);  // a negative force needs a positive slip
    EXPECT_NEAR(neg.alpha, 0.5, 1e-12);
    const SlipForForce nan = t.slipForForce(std::numeric_limits<double>::quiet_NaN());
    EXPECT_TRUE(nan.limited);
    EXPECT_EQ(nan.alpha, 0.0);
}

}  // namespace
}  // namespace sp
