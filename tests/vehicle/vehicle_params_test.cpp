#include "vehicle/vehicle_params.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>

namespace sp {
namespace {

TEST(VehicleParams, tableOneDefaults)
{
    const VehicleParams p;
    EXPECT_EQ(p.massKg, 440.0);
    EXPECT_EQ(p.izKgM2, 121.0);
    EXPECT_EQ(p.wheelbase(), 1.6);
    EXPECT_EQ(p.track, 1.06);
    EXPECT_EQ(p.bodyLength, 2.4);
    EXPECT_EQ(p.cAlphaF, 765.79);
    EXPECT_EQ(p.cAlphaR, 765.79);
    EXPECT_EQ(p.mu, 0.45);
    EXPECT_TRUE(validate(p).has_value());
    const ActuatorLimits a;
    EXPECT_NEAR(a.steerMaxRad, 30.0 * std::numbers::pi / 180.0, 1e-15);  // READING-NOTES §3
    EXPECT_NEAR(p.wheelbase() / (2.0 * std::tan(a.steerMaxRad)), 1.386, 1e-3);
    EXPECT_TRUE(validate(a).has_value());
}

TEST(VehicleParams, errorsNameTheParameter)
{
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const auto expectField = [](const VehicleParams& p, const char* field) {
        const auto r = validate(p);
        ASSERT_FALSE(r.has_value()) << field;
        EXPECT_EQ(r.error().field, QString::fromLatin1(field));
        EXPECT_TRUE(r.error().message.contains(QString::fromLatin1(field))) << r.error().message.toStdString();
    };
    VehicleParams p;
    p.massKg = 0.0;
    expectField(p, "massKg");
    p = {};
    p.izKgM2 = -1.0;
    expectField(p, "izKgM2");
    p = {};
    p.lf = nan;
    expectField(p, "lf");
    p = {};
    p.cAlphaR = 0.0;
    expectField(p, "cAlphaR");
    p = {};
    p.mu = -0.1;
    expectField(p, "mu");
    p = {};
    p.lowSpeedBlendEndMps = p.lowSpeedBlendStartMps;
    expectField(p, "lowSpeedBlendEndMps");

    const auto r = validate(VehicleParams{.massKg = -5.0});
    ASSERT_FALSE(r.has_value());
    EXPECT_EQ(r.error().message,
              QStringLiteral("The vehicle mass m (massKg) must be finite and greater than 0 kg; it is -5 kg."));
}

TEST(ActuatorLimits, errorsNameTheParameter)
{
    const auto field = [](const ActuatorLimits& a) { return validate(a).error().field; };
    ActuatorLimits a;
    a.steerMaxRad = 0.5 * std::numbers::pi;
    EXPECT_EQ(field(a), QStringLiteral("steerMaxRad"));
    EXPECT_TRUE(validate(a).error().message.contains(QStringLiteral("90 deg")));
    a = {};
    a.steerRateMaxRadPerS = 0.0;
    EXPECT_EQ(field(a), QStringLiteral("steerRateMaxRadPerS"));
    a = {};
    a.steerLagS = -0.01;
    EXPECT_EQ(field(a), QStringLiteral("steerLagS"));
    a = {};
    a.steerLagS = 0.0;  // no lag is allowed
    EXPECT_TRUE(validate(a).has_value());
    a.accelMaxMps2 = std::numeric_limits<double>::infinity();
    EXPECT_EQ(field(a), QStringLiteral("accelMaxMps2"));
}

}  // namespace
}  // namespace sp
