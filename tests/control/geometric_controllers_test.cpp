#include "closed_loop.h"

#include <gtest/gtest.h>

#include <cmath>

namespace sp {
namespace {

struct Track {
    double lateralLate = 0.0;      // largest |cross-track| of the centre in the last part, m
    double frontLateralLate = 0.0; // the same for the front axle, m
    double alongLate = 0.0;        // largest |s_ref(t) - s| in the last part, m
};

Track run(ControllerKind kind, const CubicSpline& path, const Eigen::Vector3d& offset, double settleS)
{
    const VehicleParams p;
    const ActuatorLimits lim;
    const VehicleModel plant(p, lim);
    auto c = makeController(kind, ControllerParams{}, p, lim, path);
    const PathProjection proj(path);
    PlantState s = test::stateOnReference(path, 0.0);
    s.pose += offset;
    std::size_t hint = proj.indexAtTime(0.0), hintF = hint;
    Track tr;
    test::runLoop(*c, plant, s, 0.0, path.duration(), [&](const test::LoopSample& q) {
        const auto pr = proj.closest(q.plant.pose.head<2>(), hint);
        hint = pr.index;
        const Eigen::Vector2d front =
            q.plant.pose.head<2>() + p.lf * Eigen::Vector2d(std::cos(q.plant.pose.z()), std::sin(q.plant.pose.z()));
        const auto pf = proj.closest(front, hintF);
        hintF = pf.index;
        if (q.t > settleS) {
            tr.lateralLate = std::max(tr.lateralLate, std::abs(pr.lateral));
            tr.frontLateralLate = std::max(tr.frontLateralLate, std::abs(pf.lateral));
            tr.alongLate = std::max(tr.alongLate, std::abs(proj.arcLengthAtTime(q.t) - pr.s));
        }
    });
    return tr;
}

TEST(PurePursuit, tracksAStraightLineFromAnOffset)
{
    const Track t = run(ControllerKind::PurePursuit, test::straightLine(0.5, 30.0), {-0.1, 0.2, 0.0}, 25.0);
    EXPECT_LT(t.lateralLate, 1e-3);
    EXPECT_LT(t.alongLate, 1e-3);  // the speed loop closes the along-track gap
}

TEST(PurePursuit, tracksACircleCuttingItSlightly)
{
    // Pure pursuit aims at a chord: on a circle of radius R with look-ahead L_d its centre settles
    // about L_d^2 / (2 R) (well under that, since the look-ahead point is on the arc) inside.
    const Track t = run(ControllerKind::PurePursuit, test::circle(3.0, 0.5, 1.5), {0.1, 0.0, 0.0}, 25.0);
    EXPECT_LT(t.lateralLate, 0.05);
    EXPECT_LT(t.alongLate, 0.05);
}

TEST(Stanley, tracksAStraightLineFromAnOffset)
{
    const Track t = run(ControllerKind::Stanley, test::straightLine(0.5, 30.0), {-0.1, 0.2, 0.0}, 25.0);
    EXPECT_LT(t.lateralLate, 1e-3);
    EXPECT_LT(t.frontLateralLate, 1e-3);
    EXPECT_LT(t.alongLate, 1e-3);
}

TEST(Stanley, keepsTheFrontAxleOnACircleAndTheCentreInside)
{
    // The law puts the front axle on the path. In opposite phase without tyre slip the centre then
    // runs on sqrt(R^2 - l_f^2): 0.109 m inside a 3 m circle. At 0.2 m/s the slip is small
    // (lateral acceleration 0.013 m/s^2).
    const Track t = run(ControllerKind::Stanley, test::circle(3.0, 0.2, 1.25), {0.1, 0.0, 0.0}, 60.0);
    EXPECT_LT(t.frontLateralLate, 0.01);
    EXPECT_NEAR(t.lateralLate, 3.0 - std::sqrt(9.0 - 0.64), 0.015);
    EXPECT_LT(t.alongLate, 0.15);
}

}  // namespace
}  // namespace sp
