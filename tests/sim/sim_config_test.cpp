#include "sim/sim_config.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

using namespace sp;

namespace {
constexpr double kDeg = std::numbers::pi / 180.0;
}

TEST(SimConfig, defaultsAreTheDocumentedDisturbanceSet)
{
    const SimConfig c;
    EXPECT_EQ(c.plantRateHz, 1000.0);
    EXPECT_DOUBLE_EQ(c.gnss.positionSigmaM, 0.01);
    EXPECT_DOUBLE_EQ(c.gnss.headingSigmaRad, 0.2 * kDeg);
    EXPECT_DOUBLE_EQ(c.gnss.rateHz, 10.0);
    EXPECT_DOUBLE_EQ(c.gnss.latencyS, 0.05);
    EXPECT_EQ(c.mismatch, MismatchConfig::uniform(0.2));  // READING-NOTES §5's 20 %
    EXPECT_EQ(c.estimator.kind, EstimatorKind::Kalman);
    EXPECT_EQ(c.slope.grade, 0.0);
    EXPECT_EQ(c.initialOffsetM, 0.0);
    EXPECT_EQ(c.vehicle, VehicleParams{});  // Table I for the controller's model
    EXPECT_TRUE(validate(c).has_value());
}

TEST(SimConfig, uniformMismatchMakesThePlantHeavierAndGripLess)
{
    const MismatchConfig m = MismatchConfig::uniform(0.2);
    EXPECT_DOUBLE_EQ(m.massFraction, 0.2);
    EXPECT_DOUBLE_EQ(m.izFraction, 0.2);
    EXPECT_DOUBLE_EQ(m.cAlphaFraction, -0.2);
    EXPECT_DOUBLE_EQ(m.muFraction, -0.2);

    const SimConfig c;
    const VehicleParams p = plantParams(c);
    EXPECT_DOUBLE_EQ(p.massKg, 440.0 * 1.2);
    EXPECT_DOUBLE_EQ(p.izKgM2, 121.0 * 1.2);
    EXPECT_DOUBLE_EQ(p.cAlphaF, 765.79 * 0.8);
    EXPECT_DOUBLE_EQ(p.cAlphaR, 765.79 * 0.8);
    EXPECT_DOUBLE_EQ(p.mu, 0.45 * 0.8);
    EXPECT_EQ(p.lf, c.vehicle.lf);  // geometry is not mismatched
}

TEST(SimConfig, idealTurnsEveryDisturbanceOff)
{
    const SimConfig c = SimConfig::ideal();
    EXPECT_EQ(c.estimator.kind, EstimatorKind::Exact);
    EXPECT_EQ(plantParams(c), c.vehicle);
    EXPECT_EQ(c.gnss.positionSigmaM, 0.0);
    EXPECT_EQ(c.gnss.headingSigmaRad, 0.0);
    EXPECT_EQ(c.gnss.latencyS, 0.0);
    EXPECT_EQ(c.odometry, (OdometryConfig{0, 0, 0, 0, 0, 0, 0}));
    EXPECT_EQ(slopeForce(c), Eigen::Vector2d::Zero());
    EXPECT_EQ(c.initialOffsetM, 0.0);
    EXPECT_EQ(c.plantRateHz, SimConfig{}.plantRateHz);
    EXPECT_TRUE(validate(c).has_value());
}

TEST(SimConfig, slopeForceIsDownhillWithTheSineOfTheSlopeAngle)
{
    SimConfig c;
    c.slope.grade = 0.1;
    c.slope.downhillRad = 0.5 * std::numbers::pi;  // towards +Y
    const Eigen::Vector2d f = slopeForce(c);
    const double expected = 440.0 * 1.2 * 9.81 * std::sin(std::atan(0.1));  // plant mass, with the mismatch
    EXPECT_NEAR(f.x(), 0.0, 1e-9);
    EXPECT_NEAR(f.y(), expected, 1e-9);
    c.slope.grade = -0.1;  // a negative grade points the other way
    EXPECT_NEAR(slopeForce(c).y(), -expected, 1e-9);
}

TEST(SimConfig, applyFootprintCopiesTheGeometry)
{
    SimConfig c;
    VehicleFootprint f;
    f.track = 1.2;
    f.bodyLength = 3.0;
    f.wheelbase = 2.0;
    f.steerLimitRad = 25.0 * kDeg;
    c.vehicle.lf = 0.6;  // l_f : l_r = 3 : 5 is kept
    c.vehicle.lr = 1.0;
    c.applyFootprint(f);
    EXPECT_EQ(c.vehicle.track, 1.2);
    EXPECT_EQ(c.vehicle.bodyLength, 3.0);
    EXPECT_DOUBLE_EQ(c.vehicle.wheelbase(), 2.0);
    EXPECT_DOUBLE_EQ(c.vehicle.lf, 0.75);
    EXPECT_EQ(c.limits.steerMaxRad, 25.0 * kDeg);
}

TEST(SimConfig, validateNamesTheOffendingField)
{
    struct Case {
        void (*edit)(SimConfig&);
        const char* field;
    };
    const Case cases[] = {
        {[](SimConfig& c) { c.plantRateHz = 0.0; }, "plantRateHz"},
        {[](SimConfig& c) { c.settleTimeS = -1.0; }, "settleTimeS"},
        {[](SimConfig& c) { c.gnss.positionSigmaM = -0.01; }, "gnss.positionSigmaM"},
        {[](SimConfig& c) { c.gnss.headingSigmaRad = std::nan(""); }, "gnss.headingSigmaRad"},
        {[](SimConfig& c) { c.gnss.rateHz = 0.5; }, "gnss.rateHz"},
        {[](SimConfig& c) { c.gnss.latencyS = 1.5; }, "gnss.latencyS"},
        {[](SimConfig& c) { c.odometry.speedScaleError = 0.7; }, "odometry.speedScaleError"},
        {[](SimConfig& c) { c.odometry.yawRateNoiseRadPerS = -1.0; }, "odometry.yawRateNoiseRadPerS"},
        {[](SimConfig& c) { c.estimator.assumedFixSigmaM = -1.0; }, "estimator.assumedFixSigmaM"},
        {[](SimConfig& c) { c.mismatch.muFraction = -1.0; }, "mismatch.muFraction"},
        {[](SimConfig& c) { c.mismatch.massFraction = 1.0; }, "mismatch.massFraction"},
        {[](SimConfig& c) { c.slope.grade = 1.0; }, "slope.grade"},
        {[](SimConfig& c) { c.slope.downhillRad = INFINITY; }, "slope.downhillRad"},
        {[](SimConfig& c) { c.initialOffsetM = 20.0; }, "initialOffsetM"},
        {[](SimConfig& c) { c.vehicle.massKg = -1.0; }, "vehicle.massKg"},
        {[](SimConfig& c) { c.limits.steerLagS = -0.1; }, "limits.steerLagS"},
    };
    for (const Case& k : cases) {
        SimConfig c;
        k.edit(c);
        const auto r = validate(c);
        ASSERT_FALSE(r.has_value()) << k.field;
        EXPECT_EQ(r.error().field, QString::fromLatin1(k.field));
        EXPECT_EQ(r.error().kind, Error::Kind::Invalid);
        // The sentence names the field too, so a person reading only the message knows where.
        EXPECT_TRUE(r.error().message.contains(QString::fromLatin1(k.field).section('.', -1)))
            << r.error().message.toStdString();
    }
}
