#include "vehicle/vehicle_model.h"

#include <Eigen/Dense>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <random>

namespace sp {
namespace {

constexpr double kDt = 1e-3;  // 1 kHz plant

double kineticEnergy(const VehicleParams& p, const PlantState& s)
{
    return 0.5 * p.massKg * (s.nu.x() * s.nu.x() + s.nu.y() * s.nu.y()) + 0.5 * p.izKgM2 * s.nu.z() * s.nu.z();
}

// Holds v_x at `speed` (the Coriolis term r v_y would otherwise change it).
ActuatorCommand holdSpeed(const PlantState& s, double speed, double deltaF, double deltaR)
{
    return {deltaF, deltaR, 5.0 * (speed - s.nu.x()) - s.nu.z() * s.nu.y()};
}

TEST(VehicleModel, straightLineAcceleration)
{
    const VehicleModel m(VehicleParams{}, ActuatorLimits{});
    PlantState s;
    s.nu.x() = 1.0;
    for (int i = 0; i < 2000; ++i)
        m.step(s, {0.0, 0.0, 0.5}, Eigen::Vector2d::Zero(), kDt);
    EXPECT_NEAR(s.nu.x(), 2.0, 1e-12);
    EXPECT_NEAR(s.pose.x(), 1.0 * 2.0 + 0.5 * 0.5 * 4.0, 1e-9);
    EXPECT_EQ(s.pose.y(), 0.0);
    EXPECT_EQ(s.pose.z(), 0.0);
    EXPECT_EQ(s.nu.y(), 0.0);

    // The command is clamped to the acceleration limit (1 m/s^2), also in the outputs.
    PlantOutputs out;
    m.step(s, {0.0, 0.0, 5.0}, Eigen::Vector2d::Zero(), kDt, &out);
    EXPECT_NEAR(s.nu.x(), 2.0 + 1.0 * kDt, 1e-12);
    EXPECT_NEAR(out.Fx, 440.0, 1e-12);
}

TEST(VehicleModel, startsFromRestThroughTheLowSpeedBlend)
{
    const VehicleModel m(VehicleParams{}, ActuatorLimits{});
    PlantState s;
    s.pose.z() = 0.7;
    for (int i = 0; i < 4000; ++i)
        m.step(s, {0.0, 0.0, 0.5}, Eigen::Vector2d::Zero(), kDt);
    EXPECT_NEAR(s.nu.x(), 2.0, 1e-12);
    EXPECT_NEAR(s.pose.x(), 4.0 * std::cos(0.7), 1e-9);
    EXPECT_NEAR(s.pose.y(), 4.0 * std::sin(0.7), 1e-9);
    EXPECT_NEAR(s.pose.z(), 0.7, 1e-15);
}

TEST(VehicleModel, atRestNothingMovesAndNothingIsNaN)
{
    const VehicleModel m(VehicleParams{}, ActuatorLimits{});
    PlantState s;
    PlantOutputs out;
    for (int i = 0; i < 3000; ++i)
        m.step(s, {0.7, -0.7, 0.0}, Eigen::Vector2d::Zero(), kDt, &out);
    EXPECT_TRUE(s.pose.isZero(0.0));
    EXPECT_TRUE(s.nu.isZero(0.0));
    EXPECT_NEAR(s.deltaF, 30.0 * std::numbers::pi / 180.0, 1e-12);  // clamped to the limit
    EXPECT_NEAR(s.deltaR, -30.0 * std::numbers::pi / 180.0, 1e-12);
    EXPECT_EQ(out.dynamicWeight, 0.0);
    EXPECT_EQ(out.Fyf, 0.0);
    EXPECT_TRUE(std::isfinite(out.alphaF));
}

TEST(VehicleModel, steeringFollowsLagAndRateLimit)
{
    ActuatorLimits lim;
    lim.steerLagS = 0.05;
    lim.steerRateMaxRadPerS = 100.0;  // out of the way: the pure first-order lag
    const VehicleModel lagOnly(VehicleParams{}, lim);
    PlantState s;
    for (int i = 0; i < 100; ++i)
        lagOnly.step(s, {0.2, -0.1, 0.0}, Eigen::Vector2d::Zero(), kDt);
    EXPECT_NEAR(s.deltaF, 0.2 * (1.0 - std::exp(-0.1 / 0.05)), 1e-12);
    EXPECT_NEAR(s.deltaR, -0.1 * (1.0 - std::exp(-0.1 / 0.05)), 1e-12);

    const VehicleModel m(VehicleParams{}, ActuatorLimits{});  // 60 deg/s
    PlantState r;
    double prev = 0.0;
    for (int i = 0; i < 2000; ++i) {
        m.step(r, {1.0, 0.0, 0.0}, Eigen::Vector2d::Zero(), kDt);
        ASSERT_LE(r.deltaF, ActuatorLimits{}.steerMaxRad);
        ASSERT_LE(r.deltaF - prev, ActuatorLimits{}.steerRateMaxRadPerS * kDt + 1e-15);
        prev = r.deltaF;
    }
    EXPECT_NEAR(r.deltaF, ActuatorLimits{}.steerMaxRad, 1e-6);  // never past 30 deg
}

// Linear bicycle model with front and rear steering, steady state at speed vx: the two linear
// equations 0 = Fyf + Fyr - m r vx, 0 = l_f Fyf - l_r Fyr with Fy = -C alpha and
// alpha = (vy +- l r)/vx - delta (eqs. (18)-(19)).
Eigen::Vector2d linearSteadyState(const VehicleParams& p, double vx, double dF, double dR)
{
    const double cf = p.cAlphaF, cr = p.cAlphaR;
    Eigen::Matrix2d A;
    Eigen::Vector2d b;
    // Fyf = -cf ((vy + lf r)/vx - dF), Fyr = -cr ((vy - lr r)/vx - dR); unknowns (vy, r).
    A << -(cf + cr) / vx, -(cf * p.lf - cr * p.lr) / vx - p.massKg * vx,
         -(cf * p.lf - cr * p.lr) / vx, -(cf * p.lf * p.lf + cr * p.lr * p.lr) / vx;
    b << -(cf * dF + cr * dR), -(cf * p.lf * dF - cr * p.lr * dR);
    return A.colPivHouseholderQr().solve(b);
}

TEST(VehicleModel, steadyCorneringMatchesTheLinearBicycleModelAtSmallSlip)
{
    VehicleParams p;
    p.lf = 0.7;  // asymmetric, so that v_y and r are both non-trivial
    p.lr = 0.9;
    p.cAlphaR = 900.0;
    const VehicleModel m(p, ActuatorLimits{});
    for (const auto& [vx, dF, dR] : {std::tuple{1.0, 0.03, -0.01}, std::tuple{0.5, 0.02, 0.01},
                                     std::tuple{1.5, -0.02, 0.015}}) {
        PlantState s;
        s.nu.x() = vx;
        for (int i = 0; i < 30000; ++i)
            m.step(s, holdSpeed(s, vx, dF, dR), Eigen::Vector2d::Zero(), kDt);
        const Eigen::Vector2d lin = linearSteadyState(p, vx, dF, dR);
        EXPECT_NEAR(s.nu.x(), vx, 1e-4);
        EXPECT_NEAR(s.nu.y(), lin.x(), 0.01 * std::abs(lin.x()) + 1e-6) << vx;
        EXPECT_NEAR(s.nu.z(), lin.y(), 0.01 * std::abs(lin.y())) << vx;
    }
}

TEST(VehicleModel, oppositePhaseAtLowSpeedTurnsOnTheKinematicRadius)
{
    const VehicleParams p;
    const ActuatorLimits lim;
    const VehicleModel m(p, lim);
    for (const double delta : {0.1, 0.3, lim.steerMaxRad}) {
        const double radius = p.wheelbase() / (2.0 * std::tan(delta));  // READING-NOTES §3
        PlantState s;
        s.nu.x() = 0.03;  // below the blend: kinematic
        s.deltaF = delta;
        s.deltaR = -delta;
        s.nu.z() = 0.03 / radius;  // on the no-slip manifold from the start
        // Turn centre: radius to the left of the start pose (heading +X).
        const Eigen::Vector2d centre(0.0, radius);
        double worst = 0.0;
        for (int i = 0; i < 60000; ++i) {
            m.step(s, holdSpeed(s, 0.03, delta, -delta), Eigen::Vector2d::Zero(), kDt);
            worst = std::max(worst, std::abs((s.pose.head<2>() - centre).norm() - radius));
        }
        EXPECT_NEAR(s.nu.z() * radius, 0.03, 1e-9) << delta;  // r = v / R
        EXPECT_NEAR(s.nu.y(), 0.0, 1e-12);                     // no sideslip in opposite phase
        EXPECT_LT(worst, 1e-6 * radius) << delta;
    }
    EXPECT_NEAR(p.wheelbase() / (2.0 * std::tan(lim.steerMaxRad)), 1.3856, 1e-4);
}

TEST(VehicleModel, tyresDissipateEnergyWithStraightWheels)
{
    const VehicleParams p;
    const VehicleModel m(p, ActuatorLimits{});
    PlantState s;
    s.nu << 1.0, 0.2, 0.3;
    double e = kineticEnergy(p, s);
    const double e0 = e;
    for (int i = 0; i < 5000; ++i) {
        m.step(s, {0.0, 0.0, 0.0}, Eigen::Vector2d::Zero(), kDt);
        const double next = kineticEnergy(p, s);
        ASSERT_LE(next, e * (1.0 + 1e-12)) << "step " << i;
        e = next;
    }
    const double lateralEnergy = 0.5 * p.massKg * 0.2 * 0.2 + 0.5 * p.izKgM2 * 0.3 * 0.3;
    // Part of the lateral energy is turned into forward speed by the r v_y terms, the rest is lost.
    EXPECT_LT(e, e0 - 0.5 * lateralEnergy);
    EXPECT_NEAR(s.nu.y(), 0.0, 1e-3);  // the lateral motion dies out
    EXPECT_NEAR(s.nu.z(), 0.0, 1e-3);
}

TEST(VehicleModel, coriolisTermsKeepTheSpeedWithoutTyreForces)
{
    // Pure rotation of the body velocity: with cornering stiffness near zero the tyres give no
    // force, and r v_y, -r v_x only turn the velocity vector in the body frame.
    VehicleParams p;
    p.cAlphaF = p.cAlphaR = 1e-9;
    const VehicleModel m(p, ActuatorLimits{});
    PlantState s;
    s.nu << 1.0, 0.0, 0.5;
    for (int i = 0; i < 2000; ++i)
        m.step(s, {0.0, 0.0, 0.0}, Eigen::Vector2d::Zero(), kDt);
    EXPECT_NEAR(s.nu.head<2>().norm(), 1.0, 1e-9);
    EXPECT_NEAR(s.nu.z(), 0.5, 1e-9);
    // In the local frame the velocity does not turn: the body spins under a straight-line motion.
    const double c = std::cos(s.pose.z()), sn = std::sin(s.pose.z());
    EXPECT_NEAR(c * s.nu.x() - sn * s.nu.y(), 1.0, 1e-6);
    EXPECT_NEAR(sn * s.nu.x() + c * s.nu.y(), 0.0, 1e-6);
}

TEST(VehicleModel, mirroredInputsGiveMirroredMotion)
{
    const VehicleModel m(VehicleParams{}, ActuatorLimits{});
    PlantState a, b;
    a.nu.x() = b.nu.x() = 0.6;
    for (int i = 0; i < 5000; ++i) {
        const double d = 0.2 * std::sin(1e-3 * i);
        m.step(a, {d, -0.5 * d, 0.1}, Eigen::Vector2d(0.0, 30.0), kDt);
        m.step(b, {-d, 0.5 * d, 0.1}, Eigen::Vector2d(0.0, -30.0), kDt);
    }
    EXPECT_NEAR(a.pose.x(), b.pose.x(), 1e-12);
    EXPECT_NEAR(a.pose.y(), -b.pose.y(), 1e-12);
    EXPECT_NEAR(a.pose.z(), -b.pose.z(), 1e-12);
    EXPECT_NEAR(a.nu.y(), -b.nu.y(), 1e-12);
    EXPECT_GT(std::abs(a.pose.y()), 0.01);
}

TEST(VehicleModel, lateralForcePushesTheRobotSideways)
{
    const VehicleParams p;
    const VehicleModel m(p, ActuatorLimits{});
    PlantState s;
    s.nu.x() = 0.5;
    PlantOutputs out;
    const Eigen::Vector2d slope(0.0, -p.massKg * p.g * 0.05);  // 5 % grade, downhill towards -Y
    for (int i = 0; i < 10000; ++i)
        m.step(s, holdSpeed(s, 0.5, 0.0, 0.0), slope, kDt, &out);
    EXPECT_LT(s.pose.y(), -0.01);
    // Steady crabbing: the tyres carry the slope force.
    EXPECT_NEAR(out.Fyf + out.Fyr, -slope.y(), 1.0);
    EXPECT_NEAR(s.nu.y(), -s.nu.x() * std::tan(-slope.y() / (2.0 * p.cAlphaF)), 1e-4);
}

TEST(VehicleModel, seededRandomInputsNeverGiveNaN)
{
    const ActuatorLimits lim;
    const VehicleModel m(VehicleParams{}, lim);
    std::mt19937 rng(20240611);
    std::uniform_real_distribution<double> unit(-1.0, 1.0);
    const double nan = std::numeric_limits<double>::quiet_NaN();
    for (int run = 0; run < 200; ++run) {
        PlantState s;
        s.pose << 10.0 * unit(rng), 10.0 * unit(rng), 4.0 * unit(rng);
        s.nu << 1.0 + 1.2 * unit(rng), 0.3 * unit(rng), 0.6 * unit(rng);
        ActuatorCommand u;
        Eigen::Vector2d f = Eigen::Vector2d::Zero();
        double prevF = s.deltaF;
        for (int i = 0; i < 5000; ++i) {
            if (i % 10 == 0) {
                u = {0.8 * unit(rng), 0.8 * unit(rng), 3.0 * unit(rng)};
                f << 300.0 * unit(rng), 300.0 * unit(rng);
                if (unit(rng) > 0.98)
                    u.deltaF = nan;  // a broken command must not break the plant
                if (unit(rng) > 0.98)
                    f.x() = nan;
            }
            PlantOutputs out;
            m.step(s, u, f, kDt, &out);
            ASSERT_TRUE(s.pose.allFinite() && s.nu.allFinite()) << "run " << run << " step " << i;
            ASSERT_TRUE(std::isfinite(out.Fyf) && std::isfinite(out.Fyr) && std::isfinite(out.alphaF));
            ASSERT_LE(std::abs(s.deltaF), lim.steerMaxRad + 1e-12);
            ASSERT_LE(std::abs(s.deltaR), lim.steerMaxRad + 1e-12);
            ASSERT_LE(std::abs(s.deltaF - prevF), lim.steerRateMaxRadPerS * kDt + 1e-12);
            ASSERT_LE(std::abs(s.nu.x()), 20.0);
            prevF = s.deltaF;
        }
    }
}

TEST(VehicleModel, nonPositiveStepLeavesTheStateAlone)
{
    const VehicleModel m(VehicleParams{}, ActuatorLimits{});
    PlantState s;
    s.nu.x() = 1.0;
    m.step(s, {0.1, 0.1, 1.0}, Eigen::Vector2d::Zero(), 0.0);
    m.step(s, {0.1, 0.1, 1.0}, Eigen::Vector2d::Zero(), std::numeric_limits<double>::quiet_NaN());
    EXPECT_EQ(s.nu.x(), 1.0);
    EXPECT_EQ(s.deltaF, 0.0);
    EXPECT_TRUE(s.pose.isZero(0.0));
}

// advance() carries the heading's cosine and sine, the steering tangents and the slip-angle
// arctangents from step to step; it must stay step() to rounding in every speed range, with the
// steering moving, a side force, any heading, and also at a coarse dt where the series give way to
// the library calls.
TEST(VehicleModel, advanceEqualsRepeatedStepsToRounding)
{
    const VehicleModel m(VehicleParams{}, ActuatorLimits{});
    std::mt19937_64 rng(20261213);
    std::uniform_real_distribution<double> unit(-1.0, 1.0);
    const double dMax = ActuatorLimits{}.steerMaxRad;
    for (const double dt : {kDt, 0.02}) {
        for (const double vx : {0.02, 0.07, 0.5, 2.0}) {  // kinematic, blend, dynamic
            for (int trial = 0; trial < 20; ++trial) {
                PlantState a;
                a.pose = Eigen::Vector3d(10.0 * unit(rng), 10.0 * unit(rng), std::numbers::pi * unit(rng));
                a.nu = Eigen::Vector3d(vx, 0.01 * vx * unit(rng), 0.2 * vx * unit(rng));
                a.deltaF = dMax * unit(rng);
                a.deltaR = dMax * unit(rng);
                PlantState b = a;
                const Eigen::Vector2d force(50.0 * unit(rng), 50.0 * unit(rng));
                for (int hold = 0; hold < 30; ++hold) {
                    const ActuatorCommand u{dMax * unit(rng), dMax * unit(rng), 0.5 * unit(rng)};
                    m.advance(a, u, force, dt, 10);
                    for (int i = 0; i < 10; ++i)
                        m.step(b, u, force, dt);
                }
                const double scale = 1.0 + b.pose.head<2>().norm();
                EXPECT_NEAR(a.pose.x(), b.pose.x(), 1e-12 * scale) << vx << " " << dt;
                EXPECT_NEAR(a.pose.y(), b.pose.y(), 1e-12 * scale) << vx << " " << dt;
                EXPECT_NEAR(a.pose.z(), b.pose.z(), 1e-12) << vx << " " << dt;
                EXPECT_NEAR(a.nu.x(), b.nu.x(), 1e-12) << vx << " " << dt;
                EXPECT_NEAR(a.nu.y(), b.nu.y(), 1e-12) << vx << " " << dt;
                EXPECT_NEAR(a.nu.z(), b.nu.z(), 1e-12) << vx << " " << dt;
                EXPECT_NEAR(a.deltaF, b.deltaF, 1e-13) << vx << " " << dt;
                EXPECT_NEAR(a.deltaR, b.deltaR, 1e-13) << vx << " " << dt;
            }
        }
    }
}

// The kinematic range's no-slip turn through advance(): opposite-phase steering at 0.03 m/s gives
// r = v / R with R = L / (2 tan delta), which only holds if the carried tangents are right.
TEST(VehicleModel, advanceKeepsTheKinematicTurnRadius)
{
    const VehicleParams p;
    const VehicleModel m(p, ActuatorLimits{});
    for (const double delta : {0.1, 0.3, -0.45}) {
        PlantState s;
        s.nu.x() = 0.03;
        s.deltaF = delta;
        s.deltaR = -delta;
        for (int k = 0; k < 500; ++k)
            m.advance(s, holdSpeed(s, 0.03, delta, -delta), Eigen::Vector2d::Zero(), kDt, 10);
        const double radius = p.wheelbase() / (2.0 * std::tan(delta));
        EXPECT_NEAR(s.nu.z() * radius, 0.03, 1e-9) << delta;
        EXPECT_NEAR(s.nu.y(), 0.0, 1e-12) << delta;
    }
}

TEST(VehicleModel, advanceOfNoStepsLeavesTheStateAlone)
{
    const VehicleModel m(VehicleParams{}, ActuatorLimits{});
    PlantState s;
    s.nu.x() = 1.0;
    m.advance(s, {0.1, 0.1, 1.0}, Eigen::Vector2d::Zero(), kDt, 0);
    m.advance(s, {0.1, 0.1, 1.0}, Eigen::Vector2d::Zero(), kDt, -3);
    m.advance(s, {0.1, 0.1, 1.0}, Eigen::Vector2d::Zero(), 0.0, 10);
    EXPECT_EQ(s.nu.x(), 1.0);
    EXPECT_EQ(s.deltaF, 0.0);
    EXPECT_TRUE(s.pose.isZero(0.0));
}

}  // namespace
}  // namespace sp
