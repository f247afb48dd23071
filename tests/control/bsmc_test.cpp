#include "closed_loop.h"
#include "control/bsmc_controller.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

namespace sp {
namespace {

// V2 of eq. (26): 1/2 e1'e1 + 1/2 S'S (READING-NOTES §5; units mixed as in the paper).
double lyapunovV2(const ControlOutput& out) { return 0.5 * out.e1.squaredNorm() + 0.5 * out.S.squaredNorm(); }

ActuatorLimits idealActuators()
{
    ActuatorLimits a;
    a.steerLagS = 0.0;
    a.steerRateMaxRadPerS = 1e3;
    return a;
}

TEST(Bsmc, convergesOnAStraightLineFromAnOffset)
{
    const CubicSpline line = test::straightLine(0.5, 40.0);
    const VehicleParams p;
    const ActuatorLimits lim;
    const VehicleModel plant(p, lim);
    auto c = makeController(ControllerKind::Bsmc, ControllerParams{}, p, lim, line);
    PlantState s = test::stateOnReference(line, 0.0);
    s.pose += Eigen::Vector3d(-0.1, 0.2, 0.1);  // behind, to the left, turned left
    double errorAt5 = 0.0;
    test::runLoop(*c, plant, s, 0.0, 30.0, [&](const test::LoopSample& q) {
        if (std::abs(q.t - 5.0) < 1e-9)
            errorAt5 = q.out.e1.norm();
    });
    const ControlOutput last = c->update({30.0, s.pose, s.nu, s.deltaF, s.deltaR});
    EXPECT_LT(errorAt5, 0.01);           // e1 decays at about k + C1 = 3 /s on the surface
    EXPECT_LT(last.e1.norm(), 1e-6);
    EXPECT_LT(last.S.norm(), 1e-6);
}

// V2 must not increase along a disturbance-free run with exact state feedback: in continuous time
// V2' = e1.S - (k + C1)|e1|^2 - h|S|^2 - rho S.sat(S/Phi) < 0 since 4 (k + C1) h > 1. The plant is
// integrated at 1 kHz and the law runs at 100 Hz (zero-order hold).
// - Ideal actuators (no lag, no rate limit): V2 never rises by more than 1e-9 of V2(0) from one
//   update to the next (the hold of 10 ms is all that separates the run from the theory).
// - Default actuators (50 ms lag, 60 deg/s): while the rate limit cuts the command (the first
//   50 ms from an offset) V2 may rise, by less than 1 % of V2(0); otherwise by less than 1e-6 of
//   V2(0), since the lag is not in the law's model.
// Either way V2 falls below 1e-6 of V2(0) within 40 s.
void checkV2(const char* label, const CubicSpline& path, const Eigen::Vector3d& offset, const ActuatorLimits& lim,
             bool ideal)
{
    const VehicleParams p;
    const VehicleModel plant(p, lim);
    auto c = makeController(ControllerKind::Bsmc, ControllerParams{}, p, lim, path);
    PlantState s = test::stateOnReference(path, 0.0);
    s.pose += offset;
    double prev = -1.0, v20 = -1.0, worst = 0.0, worstUnsaturated = 0.0;
    test::runLoop(*c, plant, s, 0.0, 40.0, [&](const test::LoopSample& q) {
        const double v2 = lyapunovV2(q.out);
        if (v20 < 0.0)
            v20 = v2;
        if (prev >= 0.0) {
            const double rise = v2 - prev;
            worst = std::max(worst, rise);
            if (!q.out.saturated)
                worstUnsaturated = std::max(worstUnsaturated, rise);
            if (ideal)
                ASSERT_LE(rise, 1e-9 * v20) << "t " << q.t;
            else if (q.out.saturated)
                ASSERT_LE(rise, 0.01 * v20) << "t " << q.t;
            else
                ASSERT_LE(rise, 1e-6 * v20) << "t " << q.t;
        }
        prev = v2;
    });
    EXPECT_LT(prev, 1e-6 * v20);
    const std::string l(label);
    ::testing::Test::RecordProperty(l + "_v2_initial", test::sci(v20));
    ::testing::Test::RecordProperty(l + "_v2_worst_rise", test::sci(worst));
    ::testing::Test::RecordProperty(l + "_v2_worst_rise_unsaturated", test::sci(worstUnsaturated));
    ::testing::Test::RecordProperty(l + "_v2_final", test::sci(prev));
}

TEST(Bsmc, lyapunovV2NeverIncreasesOnALineWithIdealActuators)
{
    checkV2("line", test::straightLine(0.5, 40.0), {0.0, 0.1, 0.05}, idealActuators(), true);
}

TEST(Bsmc, lyapunovV2NeverIncreasesOnACircleWithIdealActuators)
{
    checkV2("circle", test::circle(5.0, 0.5, 1.0), {0.1, 0.0, 0.05}, idealActuators(), true);
}

TEST(Bsmc, lyapunovV2RisesOnlyWhileTheDefaultActuatorsLimit)
{
    checkV2("line", test::straightLine(0.5, 40.0), {0.0, 0.1, 0.05}, ActuatorLimits{}, false);
    checkV2("circle", test::circle(5.0, 0.5, 1.0), {0.1, 0.0, 0.05}, ActuatorLimits{}, false);
}

TEST(Bsmc, slopeIsHeldInsideTheBoundaryLayer)
{
    // A 2 % cross slope pushes with 0.196 m/s^2 < rho_bar: the error settles inside the boundary
    // layer, |e1| <= Phi / (k + C1).
    const CubicSpline line = test::straightLine(0.5, 40.0);
    const VehicleParams p;
    const ActuatorLimits lim;
    const ControllerParams gains;
    const VehicleModel plant(p, lim);
    auto c = makeController(ControllerKind::Bsmc, gains, p, lim, line);
    PlantState s = test::stateOnReference(line, 0.0);
    const Eigen::Vector2d slope(0.0, -p.massKg * p.g * 0.02);
    double worstLate = 0.0;
    test::runLoop(
        *c, plant, s, 0.0, 60.0,
        [&](const test::LoopSample& q) {
            if (q.t > 20.0)
                worstLate = std::max(worstLate, q.out.e1.head<2>().norm());
        },
        slope);
    EXPECT_LT(worstLate, gains.phi / (gains.k + gains.C1));
    EXPECT_GT(worstLate, 1e-4);  // the slope is felt
    ::testing::Test::RecordProperty("slope_2pc_error_m", test::sci(worstLate));
}

struct DemoRun {
    double rms = 0.0, max = 0.0;
    double endError = 0.0;
};

DemoRun runDemo(ControllerKind kind, const Timing& timing)
{
    const PlannedPath path = test::demoPath(timing);
    const VehicleParams p;
    const ActuatorLimits lim;
    const VehicleModel plant(p, lim);
    auto c = makeController(kind, ControllerParams{}, p, lim, path.spline);
    const PathProjection proj(path.spline);
    PlantState s = test::stateOnReference(path.spline, 0.0);
    std::size_t hint = 0;
    double sum2 = 0.0;
    int n = 0;
    DemoRun r;
    test::runLoop(*c, plant, s, 0.0, path.spline.duration() + 2.0, [&](const test::LoopSample& q) {
        const auto pr = proj.closest(q.plant.pose.head<2>(), hint);
        hint = pr.index;
        sum2 += pr.lateral * pr.lateral;
        r.max = std::max(r.max, std::abs(pr.lateral));
        ++n;
    });
    r.rms = std::sqrt(sum2 / n);
    r.endError = (s.pose.head<2>() - path.spline.position(path.spline.duration())).norm();
    return r;
}

TEST(Bsmc, tracksTheDemoWithTheExactModel)
{
    // No disturbances, exact state: the figures of the controller alone (docs/controllers.md).
    const DemoRun paper = runDemo(ControllerKind::Bsmc, test::paperTiming());
    EXPECT_LT(paper.max, 1e-3);
    EXPECT_LT(paper.endError, 1e-3);
    const DemoRun fast = runDemo(ControllerKind::Bsmc, test::speedTiming());
    // At 0.3 m/s the demo turn is tighter (1.20 m) than the physical minimum (1.39 m) and saturates.
    EXPECT_LT(fast.rms, 0.01);
    EXPECT_LT(fast.max, 0.04);
    EXPECT_LT(fast.endError, 1e-3);
    std::printf("BSMC demo, exact model: 40 s segments rms %.2e m max %.2e m; 0.5/0.3 m/s rms %.4f m max %.4f m\n",
                paper.rms, paper.max, fast.rms, fast.max);
}

TEST(FeedForward, nominalInputsReproduceTheReferenceOnAFeasiblePath)
{
    // Open loop on the exact model, no lag: the nominal inputs alone drive the robot round a 3 m
    // circle (feasible: 3 m > 1.39 m) within a few millimetres. Any error in the inversion would
    // make an open loop drift.
    const CubicSpline circle = test::circle(3.0, 0.5, 1.0);
    const VehicleParams p;
    const ActuatorLimits lim = idealActuators();
    const VehicleModel plant(p, lim);
    auto c = makeController(ControllerKind::FeedForward, ControllerParams{}, p, lim, circle);
    PlantState s = test::stateOnReference(circle, 0.0);
    double worst = 0.0;
    test::runLoop(*c, plant, s, 0.0, circle.duration(), [&](const test::LoopSample& q) {
        worst = std::max(worst, q.out.e1.head<2>().norm());
        EXPECT_TRUE(q.out.S.isZero(0.0));
    });
    EXPECT_LT(worst, 5e-3);
}

TEST(FeedForward, driftsWhenThePlantDiffersFromTheModel)
{
    // 20 % less cornering stiffness in the plant: no feedback, so the error grows (the paper's
    // "without BSMC", Fig. 7), while BSMC on the same plant stays within a centimetre.
    const CubicSpline circle = test::circle(3.0, 0.5, 1.0);
    const VehicleParams model;
    VehicleParams plantParams;
    plantParams.cAlphaF *= 0.8;
    plantParams.cAlphaR *= 0.8;
    const ActuatorLimits lim;
    const VehicleModel plant(plantParams, lim);
    double worst[2] = {0.0, 0.0};
    int i = 0;
    for (const ControllerKind kind : {ControllerKind::FeedForward, ControllerKind::Bsmc}) {
        auto c = makeController(kind, ControllerParams{}, model, lim, circle);
        PlantState s = test::stateOnReference(circle, 0.0);
        test::runLoop(*c, plant, s, 0.0, circle.duration(), [&](const test::LoopSample& q) {
            worst[i] = std::max(worst[i], q.out.e1.head<2>().norm());
        });
        ++i;
    }
    EXPECT_GT(worst[0], 0.05);
    EXPECT_LT(worst[1], 0.01);
}

}  // namespace
}  // namespace sp
