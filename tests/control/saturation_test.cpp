// Saturation (READING-NOTES §3, issue 3): a path whose tightest radius is 0.7 times the physical
// minimum L / (2 tan delta_max). The controller must turn at its limit, keep the sign of the yaw
// moment, and rejoin within 0.1 m of the path after the tight part.

#include "closed_loop.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

namespace sp {
namespace {

struct TightPath {
    PlannedPath path;
    double tightStart = -1.0, tightEnd = -1.0;  // where the path's radius is below the physical minimum, s
};

// The paper's demo scaled down until its tightest radius (1.197 m at 0.5 m/s rows and 0.3 m/s
// turns) is 0.7 x 1.386 m; rows, field and speeds keep their proportions.
TightPath tightPath(double physicalMin)
{
    const double f = 0.7 * physicalMin / test::tightestRadius(test::demoPath(test::speedTiming()).spline);
    std::vector<Row> rows(2);
    rows[0].start = f * Eigen::Vector2d(4.2990, 0.2982);
    rows[0].end = f * Eigen::Vector2d(4.2990, 4.7273);
    rows[1].start = f * Eigen::Vector2d(7.8963, 4.7178);
    rows[1].end = f * Eigen::Vector2d(7.8963, 0.2886);
    FieldParams field;
    field.wf *= f;
    field.wp *= f;
    field.ww *= f;
    field.wb *= f;
    field.rm *= f;
    TightPath t;
    t.path = *planPath(rows, field, test::speedTiming());
    for (double time = 0.0; time < t.path.spline.duration(); time += 0.005) {
        const SplineSample q = t.path.spline.sample(time);
        if (q.speed > test::kCurvatureMinSpeed && std::abs(q.curvature) * physicalMin > 1.0) {
            if (t.tightStart < 0.0)
                t.tightStart = time;
            t.tightEnd = time;
        }
    }
    return t;
}

struct StrayResult {
    double maxStray = 0.0;        // largest distance to the path over the run, m
    double maxAfterTight = 0.0;   // largest distance to the path after the tight part, m
    double timeBackWithin1cm = -1.0;  // first time after the tight part from which it stays within 1 cm, s
    bool turnedAtTheLimit = false;    // both axles at the limit, in opposite phase, in the tight part
    bool yawMomentSignKept = true;
    int saturatedUpdates = 0;
};

StrayResult drive(ControllerKind kind, const TightPath& tp)
{
    const VehicleParams p;
    const ActuatorLimits lim;
    const VehicleModel plant(p, lim);
    auto c = makeController(kind, ControllerParams{}, p, lim, tp.path.spline);
    const PathProjection proj(tp.path.spline);
    PlantState s = test::stateOnReference(tp.path.spline, 0.0);
    std::size_t hint = 0;
    StrayResult r;
    double lastOutside1cm = tp.tightEnd;
    test::runLoop(*c, plant, s, 0.0, tp.path.spline.duration() + 2.0, [&](const test::LoopSample& q) {
        const auto pr = proj.closest(q.plant.pose.head<2>(), hint);
        hint = pr.index;
        const double d = std::abs(pr.lateral);
        r.maxStray = std::max(r.maxStray, d);
        if (q.t > tp.tightEnd) {
            r.maxAfterTight = std::max(r.maxAfterTight, d);
            if (d > 0.01)
                lastOutside1cm = q.t;
        }
        r.saturatedUpdates += q.out.saturated;
        if (q.t >= tp.tightStart && q.t <= tp.tightEnd && q.out.saturated) {
            const double dF = q.out.cmd.deltaF, dR = q.out.cmd.deltaR;
            if (std::abs(std::abs(dF) - lim.steerMaxRad) < 1e-9 && std::abs(std::abs(dR) - lim.steerMaxRad) < 1e-9 &&
                dF * dR < 0.0)
                r.turnedAtTheLimit = true;
            // The turn goes left (rows run +y then -y with the next row at +x: a right turn, the
            // yaw rate is negative): a saturated command must still ask for yaw the same way,
            // i.e. a front angle below the rear angle.
            if (dF > dR + 1e-12)
                r.yawMomentSignKept = false;
        }
    });
    r.timeBackWithin1cm = lastOutside1cm - tp.tightEnd;
    return r;
}

TEST(Saturation, pathIsSeventyPercentOfThePhysicalMinimum)
{
    const VehicleParams p;
    const double rMin = p.wheelbase() / (2.0 * std::tan(ActuatorLimits{}.steerMaxRad));
    const TightPath tp = tightPath(rMin);
    EXPECT_NEAR(test::tightestRadius(tp.path.spline, 0.005) / rMin, 0.7, 0.005);
    EXPECT_GT(tp.tightStart, 0.0);
    EXPECT_GT(tp.tightEnd, tp.tightStart);
}

TEST(Saturation, bsmcTurnsAtItsLimitAndRejoinsWithinTenCentimetres)
{
    const VehicleParams p;
    const double rMin = p.wheelbase() / (2.0 * std::tan(ActuatorLimits{}.steerMaxRad));
    const TightPath tp = tightPath(rMin);
    const StrayResult r = drive(ControllerKind::Bsmc, tp);
    EXPECT_GT(r.saturatedUpdates, 100);
    EXPECT_TRUE(r.turnedAtTheLimit);
    EXPECT_TRUE(r.yawMomentSignKept);
    EXPECT_LT(r.maxAfterTight, 0.1);
    EXPECT_GE(r.timeBackWithin1cm, 0.0);
    EXPECT_LT(r.timeBackWithin1cm, 5.0);
    EXPECT_LT(r.maxStray, 0.2);
    ::testing::Test::RecordProperty("bsmc_max_stray_m", test::sci(r.maxStray));
    ::testing::Test::RecordProperty("bsmc_max_after_tight_m", test::sci(r.maxAfterTight));
    std::printf("saturation, BSMC: tight part %.2f-%.2f s; strayed at most %.4f m, %.4f m after the tight part, "
                "back within 1 cm %.2f s after it; %d saturated updates\n",
                tp.tightStart, tp.tightEnd, r.maxStray, r.maxAfterTight, r.timeBackWithin1cm, r.saturatedUpdates);
}

TEST(Saturation, geometricControllersAlsoRejoin)
{
    const VehicleParams p;
    const double rMin = p.wheelbase() / (2.0 * std::tan(ActuatorLimits{}.steerMaxRad));
    const TightPath tp = tightPath(rMin);
    for (const ControllerKind kind : {ControllerKind::PurePursuit, ControllerKind::Stanley}) {
        const StrayResult r = drive(kind, tp);
        EXPECT_LT(r.maxStray, 0.3) << toString(kind).toStdString();
        std::printf("saturation, %s: strayed at most %.4f m, %.4f m after the tight part\n",
                    toString(kind).toStdString().c_str(), r.maxStray, r.maxAfterTight);
    }
}

}  // namespace
}  // namespace sp
