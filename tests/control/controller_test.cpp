#include "closed_loop.h"
#include "control/controller.h"
#include "control/force_inversion.h"
#include "control/path_projection.h"
#include "reverse_path.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

namespace sp {
namespace {

TEST(ControllerKind, namesRoundTrip)
{
    for (const ControllerKind k :
         {ControllerKind::Bsmc, ControllerKind::FeedForward, ControllerKind::PurePursuit, ControllerKind::Stanley}) {
        const auto parsed = parseControllerKind(toString(k));
        ASSERT_TRUE(parsed.has_value());
        EXPECT_EQ(*parsed, k);
    }
    EXPECT_EQ(toString(ControllerKind::Bsmc), QStringLiteral("bsmc"));
    EXPECT_EQ(toString(ControllerKind::FeedForward), QStringLiteral("feedforward"));
    EXPECT_EQ(toString(ControllerKind::PurePursuit), QStringLiteral("pure-pursuit"));
    EXPECT_EQ(toString(ControllerKind::Stanley), QStringLiteral("stanley"));
    EXPECT_EQ(*parseControllerKind(u"  Pure-Pursuit "), ControllerKind::PurePursuit);
}

TEST(ControllerKind, unknownNameListsTheValidOnes)
{
    const auto r = parseControllerKind(u"mpc");
    ASSERT_FALSE(r.has_value());
    EXPECT_EQ(r.error().message,
              QStringLiteral("Unknown controller \"mpc\"; expected one of bsmc, feedforward, pure-pursuit, stanley."));
    EXPECT_EQ(r.error().field, QStringLiteral("controller"));
}

TEST(ControllerParams, defaultsAreTableOneAndValid)
{
    const ControllerParams p;
    EXPECT_EQ(p.C1, 2.0);
    EXPECT_EQ(p.h, 3.0);
    EXPECT_EQ(p.k, 1.0);
    EXPECT_TRUE(validate(p).has_value());
}

TEST(ControllerParams, errorsNameTheParameter)
{
    const auto field = [](const ControllerParams& p) { return validate(p).error().field; };
    ControllerParams p;
    p.C1 = 0.0;
    EXPECT_EQ(field(p), QStringLiteral("C1"));
    p = {};
    p.h = std::numeric_limits<double>::quiet_NaN();
    EXPECT_EQ(field(p), QStringLiteral("h"));
    p = {};
    p.phi = 0.0;
    EXPECT_EQ(field(p), QStringLiteral("phi"));
    p = {};
    p.rhoBar = -0.1;
    EXPECT_EQ(field(p), QStringLiteral("rhoBar"));
    p = {};
    p.rhoBar = 0.0;  // no switching term is allowed
    EXPECT_TRUE(validate(p).has_value());
    p.lowSpeedEndMps = p.lowSpeedStartMps;
    EXPECT_EQ(field(p), QStringLiteral("lowSpeedEndMps"));
    p = {};
    p.lookAheadMinM = 0.0;
    EXPECT_EQ(field(p), QStringLiteral("lookAheadMinM"));
    p = {};
    p.k = -1.0;
    EXPECT_EQ(validate(p).error().message,
              QStringLiteral("The BSMC gain k (k) must be finite and greater than 0 1/s; it is -1 1/s."));
}

TEST(LimitAxleForces, insideTheRangesTheDemandIsKept)
{
    bool sat = true;
    const AxleForces f = limitAxleForces({100.0, -50.0}, {-300.0, 300.0}, {-200.0, 200.0}, 0.8, 0.8, sat);
    EXPECT_FALSE(sat);
    EXPECT_EQ(f.front, 100.0);
    EXPECT_EQ(f.rear, -50.0);
}

TEST(LimitAxleForces, scalesBothAxlesTogetherAndKeepsTheYawMomentsSign)
{
    // The front asks for twice its limit, the rear is inside its own: clamping each axle on its own
    // would give (300, -250) and flip nothing, but change the ratio of lateral force to yaw moment;
    // scaling keeps the ratio.
    bool sat = false;
    const AxleForces d{600.0, -250.0};
    const AxleForces f = limitAxleForces(d, {-300.0, 300.0}, {-400.0, 400.0}, 0.8, 0.8, sat);
    EXPECT_TRUE(sat);
    EXPECT_NEAR(f.front, 300.0, 1e-12);
    EXPECT_NEAR(f.rear, -125.0, 1e-12);
    EXPECT_NEAR(f.front / f.rear, d.front / d.rear, 1e-12);

    // A demand whose per-axle clamp would flip the yaw moment: l_f Fyf - l_r Fyr = 0.8 (500 - 450) > 0
    // wanted, per-axle clamping to 100 / 450 gives 0.8 (100 - 450) < 0.
    const AxleForces flip = limitAxleForces({500.0, 450.0}, {-100.0, 100.0}, {-500.0, 500.0}, 0.8, 0.8, sat);
    EXPECT_TRUE(sat);
    EXPECT_GT(0.8 * flip.front - 0.8 * flip.rear, 0.0);
    EXPECT_NEAR(flip.front / flip.rear, 500.0 / 450.0, 1e-12);
}

TEST(LimitAxleForces, whenZeroForceIsOutOfReachTheYawMomentsSignStillHolds)
{
    // A sliding robot: the front cannot even reach zero force. Clamping the demand (10, 20) gives
    // (50, 20), a yaw moment of the wrong sign; the corner with the largest moment of the wanted sign
    // is taken instead.
    bool sat = false;
    const AxleForces f = limitAxleForces({10.0, 20.0}, {50.0, 300.0}, {-100.0, 100.0}, 0.8, 0.8, sat);
    EXPECT_TRUE(sat);
    EXPECT_LT(0.8 * 10.0 - 0.8 * 20.0, 0.0);
    EXPECT_LT(0.8 * f.front - 0.8 * f.rear, 0.0);
    EXPECT_EQ(f.front, 50.0);
    EXPECT_EQ(f.rear, 100.0);
}

TEST(ForceInversion, commandedSteeringGivesTheDemandedAccelerations)
{
    // Seeded property: for states in the dynamic range and demands the tyres can meet, the plant's
    // tyre forces at the commanded angles reproduce B u = b (READING-NOTES §5).
    VehicleParams p;
    p.lf = 0.7;
    p.lr = 0.9;
    const ActuatorLimits lim;
    const ForceInversion inv(p, lim, 0.05, 0.1);
    const VehicleModel plant(p, lim);
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    int checked = 0;
    for (int i = 0; i < 20000; ++i) {
        const Eigen::Vector3d nu(0.3 + 1.2 * std::abs(u(rng)), 0.1 * u(rng), 0.3 * u(rng));
        const Eigen::Vector3d b(0.5 * u(rng), 0.8 * u(rng), 1.0 * u(rng));
        const auto res = inv.invert(b, nu, nu, 0.0, 0.0);
        ASSERT_LE(std::abs(res.cmd.deltaF), lim.steerMaxRad + 1e-12);
        ASSERT_LE(std::abs(res.cmd.deltaR), lim.steerMaxRad + 1e-12);
        if (res.saturated)
            continue;
        PlantState s;
        s.nu = nu;
        s.deltaF = res.cmd.deltaF;
        s.deltaR = res.cmd.deltaR;
        const PlantOutputs o = plant.outputs(s);
        ASSERT_NEAR((o.Fyf + o.Fyr) / p.massKg, b.y(), 1e-9);
        ASSERT_NEAR((p.lf * o.Fyf - p.lr * o.Fyr) / p.izKgM2, b.z(), 1e-9);
        ASSERT_NEAR(res.cmd.ax, b.x(), 1e-15);
        ++checked;
    }
    EXPECT_GT(checked, 10000);
}

TEST(ForceInversion, atAStandstillTheWheelsHoldTheirAngle)
{
    const ForceInversion inv(VehicleParams{}, ActuatorLimits{}, 0.05, 0.1);
    const auto res = inv.invert(Eigen::Vector3d(0.1, 0.0, 0.5), Eigen::Vector3d::Zero(),
                                Eigen::Vector3d(0.0, 0.01, -0.02), 0.12, -0.07);
    EXPECT_NEAR(res.cmd.deltaF, 0.12, 1e-15);
    EXPECT_NEAR(res.cmd.deltaR, -0.07, 1e-15);
    EXPECT_NEAR(res.cmd.ax, 0.1, 1e-15);
}

TEST(ForceInversion, kinematicRangeSteersOnTheWantedCurvature)
{
    // At 4 cm/s the wanted motion r = v / R with no sideslip needs opposite-phase angles with
    // tan(delta) = L / (2 R).
    const VehicleParams p;
    const ForceInversion inv(p, ActuatorLimits{}, 0.05, 0.1);
    const double v = 0.04, R = 2.0;
    const auto res = inv.invert(Eigen::Vector3d::Zero(), Eigen::Vector3d(v, 0.0, v / R),
                                Eigen::Vector3d(v, 0.0, v / R), 0.0, 0.0);
    EXPECT_NEAR(std::tan(res.cmd.deltaF), p.wheelbase() / (2.0 * R), 1e-12);
    EXPECT_NEAR(res.cmd.deltaR, -res.cmd.deltaF, 1e-12);
    EXPECT_FALSE(res.saturated);
}

TEST(ForceInversion, reverseLegSteersByTheKinematicRelationsWithNegativeSpeed)
{
    // Backing up at 0.3 m/s on a circle of radius R, no sideslip, turning left as seen from the
    // body (r = v_x / R < 0 going backwards along a left-hand arc): the dynamic weight is 0 for
    // v_x < 0, and v_y + l_f r = v_x tan(delta_f), v_y - l_r r = v_x tan(delta_r) give the same
    // opposite-phase angles as forwards on that circle.
    const VehicleParams p;
    const ForceInversion inv(p, ActuatorLimits{}, 0.05, 0.1);
    EXPECT_EQ(inv.dynamicWeight(-0.3), 0.0);
    const double vx = -0.3, R = 2.0;
    const Eigen::Vector3d nu(vx, 0.0, vx / R);
    const auto res = inv.invert(Eigen::Vector3d::Zero(), nu, nu, 0.0, 0.0, true);
    EXPECT_NEAR(std::tan(res.cmd.deltaF), p.wheelbase() / (2.0 * R), 1e-12);
    EXPECT_NEAR(res.cmd.deltaR, -res.cmd.deltaF, 1e-12);
    EXPECT_NEAR(vx * std::tan(res.cmd.deltaF), nu.y() + p.lf * nu.z(), 1e-12);
    EXPECT_NEAR(vx * std::tan(res.cmd.deltaR), nu.y() - p.lr * nu.z(), 1e-12);
    // Near the cusp the wanted v_x passes through zero: it is floored in the leg's direction, so a
    // small forward wish on a reverse leg steers as for backing up at the standstill speed, and
    // the same wish on a forward leg as before (floored at +0.02 m/s).
    const Eigen::Vector3d tiny(0.001, 0.0, 0.002);
    const auto back = inv.invert(Eigen::Vector3d::Zero(), Eigen::Vector3d(0.03, 0.0, 0.0), tiny, 0.0, 0.0, true);
    const auto fwd = inv.invert(Eigen::Vector3d::Zero(), Eigen::Vector3d(0.03, 0.0, 0.0), tiny, 0.0, 0.0, false);
    EXPECT_NEAR(std::tan(back.cmd.deltaF), p.lf * tiny.z() / -0.02, 1e-12);
    EXPECT_NEAR(std::tan(fwd.cmd.deltaF), p.lf * tiny.z() / 0.02, 1e-12);
}

class EveryController : public ::testing::TestWithParam<ControllerKind> {};

TEST_P(EveryController, nonFiniteInputGivesAFiniteCommand)
{
    const CubicSpline line = test::straightLine(0.5, 20.0);
    auto c = makeController(GetParam(), ControllerParams{}, VehicleParams{}, ActuatorLimits{}, line);
    ASSERT_TRUE(c);
    ControlInput in{1.0, {0.5, 0.0, 0.0}, {0.5, 0.0, 0.0}, 0.0, 0.0};
    const ControlOutput good = c->update(in);
    EXPECT_TRUE(std::isfinite(good.cmd.deltaF) && std::isfinite(good.cmd.ax));
    in.t = 1.01;
    in.pose.x() = std::numeric_limits<double>::quiet_NaN();
    const ControlOutput bad = c->update(in);
    EXPECT_TRUE(bad.saturated);
    EXPECT_EQ(bad.cmd.ax, 0.0);
    EXPECT_EQ(bad.cmd.deltaF, good.cmd.deltaF);
    EXPECT_EQ(bad.cmd.deltaR, good.cmd.deltaR);
}

TEST_P(EveryController, commandsRespectTheSteeringAngleAndRateLimits)
{
    const PlannedPath path = test::demoPath(test::speedTiming());
    const VehicleParams p;
    const ActuatorLimits lim;
    auto c = makeController(GetParam(), ControllerParams{}, p, lim, path.spline);
    const VehicleModel plant(p, lim);
    PlantState s = test::stateOnReference(path.spline, 0.0);
    s.pose.x() += 0.15;  // start off the path so that the controllers work hard
    double prevF = s.deltaF, prevR = s.deltaR;
    test::runLoop(*c, plant, s, 0.0, path.spline.duration(), [&](const test::LoopSample& q) {
        ASSERT_LE(std::abs(q.out.cmd.deltaF), lim.steerMaxRad + 1e-12);
        ASSERT_LE(std::abs(q.out.cmd.deltaR), lim.steerMaxRad + 1e-12);
        ASSERT_LE(std::abs(q.out.cmd.deltaF - prevF), lim.steerRateMaxRadPerS * 0.01 + 1e-12) << q.t;
        ASSERT_LE(std::abs(q.out.cmd.deltaR - prevR), lim.steerRateMaxRadPerS * 0.01 + 1e-12) << q.t;
        ASSERT_LE(std::abs(q.out.cmd.ax), lim.accelMaxMps2);
        ASSERT_TRUE(q.plant.pose.allFinite());
        prevF = q.out.cmd.deltaF;
        prevR = q.out.cmd.deltaR;
    });
}

TEST_P(EveryController, resetForgetsThePreviousCommand)
{
    const CubicSpline line = test::straightLine(0.5, 20.0);
    auto c = makeController(GetParam(), ControllerParams{}, VehicleParams{}, ActuatorLimits{}, line);
    ControlInput in{1.0, {0.5, 0.3, 0.0}, {0.5, 0.0, 0.0}, 0.0, 0.0};
    const ControlOutput first = c->update(in);
    in.t = 1.01;
    (void)c->update(in);
    c->reset();
    in.t = 1.0;
    const ControlOutput again = c->update(in);
    EXPECT_DOUBLE_EQ(again.cmd.deltaF, first.cmd.deltaF);
    EXPECT_DOUBLE_EQ(again.cmd.deltaR, first.cmd.deltaR);
}

// Reverse legs (docs/controllers.md, "Reverse legs"): the forward-reverse-forward path of
// reverse_path.h at 0.3 m/s, exact state, from rest on the start. Measured at the point each law
// tracks: the centre, but Stanley's leading axle (front forwards, rear backwards), whose centre
// runs l^2 / (2 R) inside a curve by design (8 cm on the 4 m reverse arc). At a cusp Stanley
// hands over from one axle to the other, which is off the path by up to that much, so its bound
// holds from 3 s after each cusp (and the start, where the centre is put on the path) on, and
// 10 cm everywhere.
TEST_P(EveryController, drivesTheReverseLegOfAThreePointTurn)
{
    const test::ReversePath rp = test::reversePath(0.3);
    const PathReference ref(rp.spline, rp.reverse);
    const PathProjection proj(ref);
    const VehicleParams p;
    const ActuatorLimits lim;
    auto c = makeController(GetParam(), ControllerParams{}, p, lim, ref);
    const VehicleModel plant(p, lim);
    PlantState s;
    s.pose = ref.at(0.0).p;
    const bool stanley = GetParam() == ControllerKind::Stanley;
    double worst = 0.0, worstHeading = 0.0, slowestReverse = 0.0, worstHandover = 0.0;
    std::size_t hint = 0, leg = 0;
    test::runLoop(*c, plant, s, 0.0, rp.spline.duration() + 3.0, [&](const test::LoopSample& q) {
        // Offset from the leg of the time-indexed reference.
        const Reference r = ref.at(q.t);
        const std::size_t l = ref.legAt(q.t);
        if (l != leg || q.t == 0.0) {
            hint = proj.indexAtTime(q.t);
            leg = l;
        }
        const Eigen::Vector2d u(std::cos(q.plant.pose.z()), std::sin(q.plant.pose.z()));
        const Eigen::Vector2d point =
            q.plant.pose.head<2>() + (stanley ? (r.reverse ? -p.lr : p.lf) : 0.0) * u;
        const PathProjection::Projection pr = proj.closest(point, hint);
        hint = pr.index;
        ASSERT_EQ(proj.legOfIndex(pr.index), l) << q.t;
        const bool handover = stanley && q.t < ref.legs()[l].t0 + 3.0;
        double& bound = handover ? worstHandover : worst;
        bound = std::max(bound, std::abs(pr.lateral));
        worstHeading = std::max(worstHeading, std::abs(wrapAngle(q.plant.pose.z() - r.p.z())));
        if (r.reverse)
            slowestReverse = std::min(slowestReverse, q.plant.nu.x());
        ASSERT_TRUE(q.plant.pose.allFinite());
    });
    const Eigen::Vector2d end = rp.spline.position(rp.spline.duration());
    const double endError = (s.pose.head<2>() - end).norm();
    std::printf("[figures] %s on the reverse path: |cross-track| <= %.4f m (%.4f m in Stanley's axle handover), "
                "|heading error| <= %.4f rad, end %.4f m off\n",
                qPrintable(toString(GetParam())), worst, worstHandover, worstHeading, endError);
    // It really drove backwards, and stayed on the path throughout.
    EXPECT_LT(slowestReverse, -0.25);
    EXPECT_LT(worst, 0.03);
    EXPECT_LT(worstHandover, 0.10);
    EXPECT_LT(worstHeading, 0.1);
    // Feed-forward has no feedback to stop it on the end point; the others do.
    if (GetParam() != ControllerKind::FeedForward) {
        EXPECT_LT(endError, 0.03);
    }
    ::testing::Test::RecordProperty("worst_cross_track_m", test::sci(worst));
    ::testing::Test::RecordProperty("worst_heading_rad", test::sci(worstHeading));
}

INSTANTIATE_TEST_SUITE_P(All, EveryController,
                         ::testing::Values(ControllerKind::Bsmc, ControllerKind::FeedForward,
                                           ControllerKind::PurePursuit, ControllerKind::Stanley),
                         [](const auto& info) {
                             QString n = toString(info.param);
                             n.remove(QLatin1Char('-'));
                             return n.toStdString();
                         });

}  // namespace
}  // namespace sp
