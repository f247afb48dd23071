#include "plan/cubic_spline.h"

#include <Eigen/Dense>
#include <gtest/gtest.h>

#include <array>
#include <limits>
#include <cmath>
#include <numbers>
#include <random>
#include <vector>

using sp::CubicSpline;
using sp::SplineSegment;

namespace {

// READING-NOTES §1: the nine points behind Tables IV/V.
const std::vector<Eigen::Vector2d> kPaperKnots = {
    {4.2990, 0.2982}, {4.2990, 2.5127}, {4.2990, 4.7273}, {3.8879, 6.9429}, {6.0977, 8.0444},
    {8.4102, 6.9310}, {7.8963, 4.7178}, {7.8963, 2.5032}, {7.8963, 0.2886},
};

// Coefficients of one segment, in the order a, b, c, d.
Eigen::Vector2d evalPos(const SplineSegment& s, double tau)
{
    return {s.x[0] + tau * (s.x[1] + tau * (s.x[2] + tau * s.x[3])),
            s.y[0] + tau * (s.y[1] + tau * (s.y[2] + tau * s.y[3]))};
}
Eigen::Vector2d evalVel(const SplineSegment& s, double tau)
{
    return {s.x[1] + tau * (2 * s.x[2] + 3 * tau * s.x[3]), s.y[1] + tau * (2 * s.y[2] + 3 * tau * s.y[3])};
}
Eigen::Vector2d evalAcc(const SplineSegment& s, double tau)
{
    return {2 * s.x[2] + 6 * tau * s.x[3], 2 * s.y[2] + 6 * tau * s.y[3]};
}

struct RandomSpline {
    std::vector<Eigen::Vector2d> knots;
    std::vector<double> times;
    Eigen::Vector2d v0, vN;
};

RandomSpline makeRandom(std::mt19937& rng, int minKnots = 2, int maxKnots = 50)
{
    std::uniform_int_distribution<int> count(minKnots, maxKnots);
    std::uniform_real_distribution<double> coord(-100.0, 100.0);
    std::uniform_real_distribution<double> logT(std::log(0.1), std::log(50.0));
    std::uniform_real_distribution<double> vel(-5.0, 5.0);
    RandomSpline r;
    const int n = count(rng);
    for (int k = 0; k < n; ++k)
        r.knots.emplace_back(coord(rng), coord(rng));
    for (int i = 0; i + 1 < n; ++i)
        r.times.push_back(std::exp(logT(rng)));  // log-uniform: ratios up to 500 between neighbours
    r.v0 = {vel(rng), vel(rng)};
    r.vN = {vel(rng), vel(rng)};
    return r;
}

/// The interior velocities from a dense LU of the same system (test reference only).
std::vector<Eigen::Vector2d> denseVelocities(const RandomSpline& r)
{
    const int n = static_cast<int>(r.times.size());
    std::vector<Eigen::Vector2d> v(n + 1);
    v[0] = r.v0;
    v[n] = r.vN;
    if (n < 2)
        return v;
    const int m = n - 1;
    Eigen::MatrixXd A = Eigen::MatrixXd::Zero(m, m);
    Eigen::MatrixXd rhs(m, 2);
    for (int k = 0; k < m; ++k) {
        const double Tk = r.times[k], Tk1 = r.times[k + 1];
        const Eigen::Vector2d c = 3.0 / (Tk * Tk1) *
                                  (Tk * Tk * (r.knots[k + 2] - r.knots[k + 1]) + Tk1 * Tk1 * (r.knots[k + 1] - r.knots[k]));
        rhs.row(k) = c.transpose();
        A(k, k) = 2 * (Tk + Tk1);
        if (k > 0)
            A(k, k - 1) = Tk1;
        else
            rhs.row(k) -= Tk1 * r.v0.transpose();
        if (k + 1 < m)
            A(k, k + 1) = Tk;
        else
            rhs.row(k) -= Tk * r.vN.transpose();
    }
    const Eigen::MatrixXd sol = A.fullPivLu().solve(rhs);
    for (int k = 0; k < m; ++k)
        v[k + 1] = sol.row(k).transpose();
    return v;
}

double maxAbs(const std::vector<Eigen::Vector2d>& pts)
{
    double s = 0.0;
    for (const auto& p : pts)
        s = std::max(s, p.cwiseAbs().maxCoeff());
    return s;
}

}  // namespace

// --- golden -------------------------------------------------------------------------------------

TEST(CubicSplineGolden, reproducesTablesIVandV)
{
    // READING-NOTES §1: Tables IV/V print their rows reversed (d, c, b, a); these are the
    // corrected b, c, d with the lost minus signs restored.
    const std::array<double, 8> bx = {0, 0.1304, -0.5218, 0.7233, 3.0246, 0.7453, -0.6099, 0.1525};
    const std::array<double, 8> cx = {-0.1304, 0.2609, -0.9131, 2.1582, 0.1431, -2.4224, 1.0673, -0.3049};
    const std::array<double, 8> dx = {0.1304, -0.3913, 1.0238, -0.6717, -0.8552, 1.1632, -0.4574, 0.1525};
    const std::array<double, 8> by = {0, 2.7876, 2.1368, 1.9556, -0.0080, -1.9595, -2.1339, -2.7884};
    const std::array<double, 8> cy = {3.8559, -1.0683, 0.4175, -0.5988, -1.3648, -0.5867, 0.4124, -1.0669};
    const std::array<double, 8> dy = {-1.6414, 0.4953, -0.3388, -0.2554, 0.2594, 0.3330, -0.4931, 1.6408};

    const std::vector<double> times(8, 1.0);
    auto s = CubicSpline::fitClamped(kPaperKnots, times, Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero());
    ASSERT_TRUE(s) << s.error().message.toStdString();
    ASSERT_EQ(s->segmentCount(), 8u);
    for (std::size_t i = 0; i < 8; ++i) {
        const SplineSegment& g = s->segments()[i];
        SCOPED_TRACE(testing::Message() << "segment " << i + 1);
        EXPECT_DOUBLE_EQ(g.T, 1.0);
        EXPECT_DOUBLE_EQ(g.x[0], kPaperKnots[i].x());
        EXPECT_DOUBLE_EQ(g.y[0], kPaperKnots[i].y());
        EXPECT_NEAR(g.x[1], bx[i], 5e-4);
        EXPECT_NEAR(g.x[2], cx[i], 5e-4);
        EXPECT_NEAR(g.x[3], dx[i], 5e-4);
        EXPECT_NEAR(g.y[1], by[i], 5e-4);
        EXPECT_NEAR(g.y[2], cy[i], 5e-4);
        EXPECT_NEAR(g.y[3], dy[i], 5e-4);
    }
    EXPECT_DOUBLE_EQ(s->duration(), 8.0);
    EXPECT_NEAR((s->position(8.0) - kPaperKnots[8]).norm(), 0.0, 1e-12);
}

TEST(CubicSplineGolden, coefficientFormulasMatchHermiteConditions)
{
    // c and d of eqs. (7)-(8) as derived in docs/spline.md: one segment with given end
    // velocities must meet p and v at both ends exactly.
    const std::vector<Eigen::Vector2d> knots = {{1.0, -2.0}, {4.0, 3.0}};
    const std::vector<double> times = {2.5};
    const Eigen::Vector2d v0(0.3, -1.2), vN(-0.7, 2.0);
    auto s = CubicSpline::fitClamped(knots, times, v0, vN);
    ASSERT_TRUE(s);
    ASSERT_EQ(s->segmentCount(), 1u);
    const SplineSegment& g = s->segments()[0];
    const double T = 2.5;
    const Eigen::Vector2d dp = knots[1] - knots[0];
    const Eigen::Vector2d c = (3 * dp / T - 2 * v0 - vN) / T;
    const Eigen::Vector2d d = (2 * (knots[0] - knots[1]) / T + v0 + vN) / (T * T);
    EXPECT_NEAR(g.x[2], c.x(), 1e-14);
    EXPECT_NEAR(g.y[2], c.y(), 1e-14);
    EXPECT_NEAR(g.x[3], d.x(), 1e-14);
    EXPECT_NEAR(g.y[3], d.y(), 1e-14);
    EXPECT_NEAR((evalPos(g, T) - knots[1]).norm(), 0.0, 1e-13);
    EXPECT_NEAR((evalVel(g, 0) - v0).norm(), 0.0, 1e-15);
    EXPECT_NEAR((evalVel(g, T) - vN).norm(), 0.0, 1e-13);
}

TEST(CubicSpline, straightLineAtConstantSpeedIsExactlyLinear)
{
    // Equally spaced collinear knots, equal times and the matching end velocity: the clamped
    // spline must be the line itself (c = d = 0), which any error in the system would break.
    std::vector<Eigen::Vector2d> knots;
    for (int k = 0; k < 12; ++k)
        knots.emplace_back(2.0 + 1.5 * k, -1.0 + 0.5 * k);
    const std::vector<double> times(11, 3.0);
    const Eigen::Vector2d v(0.5, 0.5 / 3.0);
    auto s = CubicSpline::fitClamped(knots, times, v, v);
    ASSERT_TRUE(s);
    for (const SplineSegment& g : s->segments()) {
        EXPECT_NEAR(g.x[1], v.x(), 1e-13);
        EXPECT_NEAR(g.y[1], v.y(), 1e-13);
        EXPECT_NEAR(g.x[2], 0.0, 1e-13);
        EXPECT_NEAR(g.y[3], 0.0, 1e-13);
    }
    const auto mid = s->sample(10.0);
    EXPECT_NEAR(mid.curvature, 0.0, 1e-12);
    EXPECT_NEAR(mid.heading, std::atan2(v.y(), v.x()), 1e-12);
}

// --- seeded random properties ---------------------------------------------------------------------

TEST(CubicSplineProperty, interpolatesIsC2AndMeetsEndVelocities)
{
    std::mt19937 rng(20240611u);
    for (int trial = 0; trial < 400; ++trial) {
        const RandomSpline r = makeRandom(rng);
        SCOPED_TRACE(testing::Message() << "trial " << trial << ", " << r.knots.size() << " knots");
        auto s = CubicSpline::fitClamped(r.knots, r.times, r.v0, r.vN);
        ASSERT_TRUE(s) << s.error().message.toStdString();
        const auto& seg = s->segments();
        ASSERT_EQ(seg.size(), r.times.size());
        ASSERT_EQ(s->knotTimes().size(), r.knots.size());

        const double posTol = 1e-10 * (1.0 + maxAbs(r.knots));
        double velScale = std::max(r.v0.norm(), r.vN.norm());
        double accScale = 0.0;
        for (const auto& g : seg) {
            velScale = std::max({velScale, evalVel(g, 0).norm(), evalVel(g, g.T).norm()});
            accScale = std::max({accScale, evalAcc(g, 0).norm(), evalAcc(g, g.T).norm()});
        }
        const double velTol = 1e-10 * (1.0 + velScale);
        const double accTol = 1e-9 * (1.0 + accScale);

        for (std::size_t i = 0; i < seg.size(); ++i) {
            EXPECT_DOUBLE_EQ(seg[i].T, r.times[i]);
            // Right side of knot i and left side of knot i+1.
            EXPECT_LE((evalPos(seg[i], 0) - r.knots[i]).norm(), posTol) << "knot " << i << " from the right";
            EXPECT_LE((evalPos(seg[i], seg[i].T) - r.knots[i + 1]).norm(), posTol) << "knot " << i + 1 << " from the left";
            EXPECT_LE((s->position(s->knotTimes()[i]) - r.knots[i]).norm(), posTol) << "knot " << i;
        }
        for (std::size_t i = 0; i + 1 < seg.size(); ++i) {
            EXPECT_LE((evalVel(seg[i], seg[i].T) - evalVel(seg[i + 1], 0)).norm(), velTol) << "C1 at knot " << i + 1;
            EXPECT_LE((evalAcc(seg[i], seg[i].T) - evalAcc(seg[i + 1], 0)).norm(), accTol) << "C2 at knot " << i + 1;
        }
        EXPECT_LE((evalVel(seg.front(), 0) - r.v0).norm(), 1e-15 * (1 + velScale));
        EXPECT_LE((evalVel(seg.back(), seg.back().T) - r.vN).norm(), velTol);
        EXPECT_LE((s->position(s->duration()) - r.knots.back()).norm(), posTol);

        std::uniform_real_distribution<double> when(-1.0, s->duration() + 1.0);
        for (int q = 0; q < 20; ++q) {
            const auto smp = s->sample(when(rng));
            EXPECT_TRUE(smp.position.allFinite() && smp.velocity.allFinite() && smp.acceleration.allFinite() &&
                        smp.jerk.allFinite() && std::isfinite(smp.heading) && std::isfinite(smp.curvature) &&
                        std::isfinite(smp.speed));
        }
    }
}

TEST(CubicSplineProperty, thomasSolveMatchesDenseReference)
{
    std::mt19937 rng(7u);
    for (int trial = 0; trial < 200; ++trial) {
        const RandomSpline r = makeRandom(rng);
        SCOPED_TRACE(testing::Message() << "trial " << trial);
        auto s = CubicSpline::fitClamped(r.knots, r.times, r.v0, r.vN);
        ASSERT_TRUE(s);
        const auto v = denseVelocities(r);
        double scale = 1.0;
        for (const auto& vk : v)
            scale = std::max(scale, vk.norm());
        for (std::size_t k = 0; k < s->segmentCount(); ++k) {
            const auto& g = s->segments()[k];
            EXPECT_NEAR(g.x[1], v[k].x(), 1e-11 * scale) << "v_" << k;
            EXPECT_NEAR(g.y[1], v[k].y(), 1e-11 * scale) << "v_" << k;
        }
    }
}

TEST(CubicSplineProperty, headingAtRestIsTheLimitingDirection)
{
    std::mt19937 rng(99u);
    for (int trial = 0; trial < 200; ++trial) {
        RandomSpline r = makeRandom(rng);
        r.v0.setZero();
        r.vN.setZero();
        SCOPED_TRACE(testing::Message() << "trial " << trial);
        auto s = CubicSpline::fitClamped(r.knots, r.times, r.v0, r.vN);
        ASSERT_TRUE(s);
        const auto start = s->sample(0.0);
        const auto end = s->sample(s->duration());
        EXPECT_EQ(start.speed, 0.0);
        EXPECT_EQ(start.curvature, 0.0);
        EXPECT_EQ(end.speed, 0.0);
        EXPECT_EQ(end.curvature, 0.0);
        const double h = 1e-7 * std::min(r.times.front(), r.times.back());
        const auto afterStart = s->sample(h);
        const auto beforeEnd = s->sample(s->duration() - h);
        EXPECT_GT(afterStart.speed, 0.0);
        EXPECT_NEAR(std::remainder(start.heading - afterStart.heading, 2 * std::numbers::pi), 0.0, 1e-4);
        EXPECT_NEAR(std::remainder(end.heading - beforeEnd.heading, 2 * std::numbers::pi), 0.0, 1e-4);
    }
}

TEST(CubicSplineProperty, hundredThousandKnotsAreCorrectAtSampledKnots)
{
    // Far from the ends, a clamped spline is reproduced exactly by the sub-spline through a
    // window of its knots clamped with its own velocities there: a strong check of the long solve.
    std::mt19937 rng(100000u);
    std::uniform_real_distribution<double> coord(-50.0, 50.0);
    std::uniform_real_distribution<double> dur(0.2, 20.0);
    const std::size_t n = 100000;
    std::vector<Eigen::Vector2d> knots(n);
    std::vector<double> times(n - 1);
    for (auto& k : knots)
        k = {coord(rng), coord(rng)};
    for (auto& t : times)
        t = dur(rng);
    const Eigen::Vector2d v0(1.0, -2.0), vN(0.5, 0.25);
    auto s = CubicSpline::fitClamped(knots, times, v0, vN);
    ASSERT_TRUE(s);
    ASSERT_EQ(s->segmentCount(), n - 1);
    const auto& seg = s->segments();
    EXPECT_EQ(seg.front().x[1], v0.x());
    EXPECT_NEAR((evalVel(seg.back(), seg.back().T) - vN).norm(), 0.0, 1e-9);

    for (std::size_t centre : {std::size_t{1}, std::size_t{12345}, n / 2, n - 7, n - 2}) {
        SCOPED_TRACE(testing::Message() << "knot " << centre);
        const std::size_t lo = centre >= 6 ? centre - 6 : 0;
        const std::size_t hi = std::min(n - 1, centre + 6);
        EXPECT_LE((evalPos(seg[centre - 1], seg[centre - 1].T) - knots[centre]).norm(), 1e-9);
        EXPECT_LE((evalPos(seg[centre], 0) - knots[centre]).norm(), 1e-12);
        EXPECT_LE((evalAcc(seg[centre - 1], seg[centre - 1].T) - evalAcc(seg[centre], 0)).norm(), 1e-8);

        const Eigen::Vector2d vlo(seg[lo].x[1], seg[lo].y[1]);
        const Eigen::Vector2d vhi = hi == n - 1 ? vN : Eigen::Vector2d(seg[hi].x[1], seg[hi].y[1]);
        std::vector<Eigen::Vector2d> wk(knots.begin() + lo, knots.begin() + hi + 1);
        std::vector<double> wt(times.begin() + lo, times.begin() + hi);
        auto w = CubicSpline::fitClamped(wk, wt, vlo, vhi);
        ASSERT_TRUE(w);
        for (std::size_t i = 0; i < w->segmentCount(); ++i)
            for (int c = 1; c < 4; ++c) {
                EXPECT_NEAR(w->segments()[i].x[c], seg[lo + i].x[c], 1e-9 * (1 + std::abs(seg[lo + i].x[c])));
                EXPECT_NEAR(w->segments()[i].y[c], seg[lo + i].y[c], 1e-9 * (1 + std::abs(seg[lo + i].y[c])));
            }
    }
}

// --- evaluation ----------------------------------------------------------------------------------

TEST(CubicSpline, segmentAtFindsTheOwningSegment)
{
    const std::vector<Eigen::Vector2d> knots = {{0, 0}, {1, 0}, {2, 1}, {3, 3}};
    const std::vector<double> times = {1.0, 2.0, 3.0};  // knot times 0, 1, 3, 6
    auto s = CubicSpline::fitClamped(knots, times, Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero());
    ASSERT_TRUE(s);
    EXPECT_EQ(s->knotTimes(), (std::vector<double>{0.0, 1.0, 3.0, 6.0}));
    EXPECT_EQ(s->segmentAt(-5.0), 0u);
    EXPECT_EQ(s->segmentAt(0.0), 0u);
    EXPECT_EQ(s->segmentAt(0.999), 0u);
    EXPECT_EQ(s->segmentAt(1.0), 1u);
    EXPECT_EQ(s->segmentAt(2.99), 1u);
    EXPECT_EQ(s->segmentAt(3.0), 2u);
    EXPECT_EQ(s->segmentAt(6.0), 2u);
    EXPECT_EQ(s->segmentAt(60.0), 2u);
    // Clamped evaluation outside [0, duration].
    EXPECT_EQ(s->position(-1.0), knots.front());
    EXPECT_NEAR((s->position(7.0) - knots.back()).norm(), 0.0, 1e-12);
}

TEST(CubicSpline, sampleGivesDerivativesHeadingAndCurvature)
{
    // x = t, y = t^2 on [0, 2]: heading atan2(2t, 1), curvature 2 / (1 + 4 t^2)^(3/2).
    SplineSegment g;
    g.T = 2.0;
    g.x = Eigen::Vector4d(0, 1, 0, 0);
    g.y = Eigen::Vector4d(0, 0, 1, 0);
    auto s = CubicSpline::fromSegments({g});
    ASSERT_TRUE(s);
    for (double t : {0.0, 0.3, 1.0, 1.7, 2.0}) {
        const auto smp = s->sample(t);
        EXPECT_NEAR(smp.position.x(), t, 1e-15);
        EXPECT_NEAR(smp.position.y(), t * t, 1e-15);
        EXPECT_NEAR(smp.velocity.y(), 2 * t, 1e-15);
        EXPECT_NEAR(smp.acceleration.y(), 2.0, 1e-15);
        EXPECT_EQ(smp.jerk, Eigen::Vector2d::Zero());
        EXPECT_NEAR(smp.speed, std::hypot(1.0, 2 * t), 1e-15);
        EXPECT_NEAR(smp.heading, std::atan2(2 * t, 1.0), 1e-15);
        EXPECT_NEAR(smp.curvature, 2.0 / std::pow(1 + 4 * t * t, 1.5), 1e-14);
    }
    // The mirror image turns right: negative curvature.
    g.y = Eigen::Vector4d(0, 0, -1, 0);
    auto m = CubicSpline::fromSegments({g});
    ASSERT_TRUE(m);
    EXPECT_NEAR(m->sample(0.0).curvature, -2.0, 1e-15);
}

TEST(CubicSpline, headingAtRestUsesAccelerationThenJerk)
{
    // A row along +y from rest to rest: heading +90 deg at both ends, including the end, where
    // the acceleration points backwards (braking).
    const std::vector<Eigen::Vector2d> knots = {{0, 0}, {0, 4}};
    auto s = CubicSpline::fitClamped(knots, std::vector<double>{8.0}, Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero());
    ASSERT_TRUE(s);
    EXPECT_NEAR(s->sample(0.0).heading, std::numbers::pi / 2, 1e-15);
    EXPECT_NEAR(s->sample(8.0).heading, std::numbers::pi / 2, 1e-12);
    EXPECT_EQ(s->sample(8.0).speed, 0.0);
    EXPECT_LT(s->sample(8.0).acceleration.y(), 0.0);

    // Zero velocity and acceleration at t = 0: x = -t^3 starts towards -x (jerk direction).
    SplineSegment g;
    g.T = 1.0;
    g.x = Eigen::Vector4d(0, 0, 0, -1);
    g.y = Eigen::Vector4d(0, 0, 0, 0);
    auto j = CubicSpline::fromSegments({g});
    ASSERT_TRUE(j);
    EXPECT_NEAR(std::abs(j->sample(0.0).heading), std::numbers::pi, 1e-15);
    EXPECT_EQ(j->sample(0.0).curvature, 0.0);

    // A point that never moves: heading 0 by convention, no NaN.
    g.x = Eigen::Vector4d(1, 0, 0, 0);
    auto still = CubicSpline::fromSegments({g});
    ASSERT_TRUE(still);
    EXPECT_EQ(still->sample(0.5).heading, 0.0);
    EXPECT_EQ(still->sample(0.5).curvature, 0.0);
}

TEST(CubicSpline, emptySplineEvaluatesToTheOrigin)
{
    const CubicSpline s;
    EXPECT_EQ(s.segmentCount(), 0u);
    EXPECT_EQ(s.duration(), 0.0);
    EXPECT_EQ(s.position(1.0), Eigen::Vector2d::Zero());
    EXPECT_EQ(s.sample(1.0).speed, 0.0);
}

TEST(CubicSpline, fromSegmentsRoundTrips)
{
    const std::vector<double> times(8, 40.0);
    auto s = CubicSpline::fitClamped(kPaperKnots, times, Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero());
    ASSERT_TRUE(s);
    auto r = CubicSpline::fromSegments(s->segments());
    ASSERT_TRUE(r);
    EXPECT_EQ(r->knotTimes(), s->knotTimes());
    EXPECT_DOUBLE_EQ(r->duration(), 320.0);
    for (double t : {0.0, 13.0, 80.0, 199.5, 320.0})
        EXPECT_EQ(r->position(t), s->position(t));
}

// --- errors ----------------------------------------------------------------------------------------

TEST(CubicSplineErrors, tooFewKnotsOrMismatchedTimes)
{
    const Eigen::Vector2d z = Eigen::Vector2d::Zero();
    const std::vector<Eigen::Vector2d> one = {{0, 0}};
    auto e1 = CubicSpline::fitClamped(one, std::vector<double>{}, z, z);
    ASSERT_FALSE(e1);
    EXPECT_EQ(e1.error().kind, sp::Error::Kind::Invalid);
    EXPECT_TRUE(e1.error().message.contains(QStringLiteral("at least 2 knots")));

    const std::vector<Eigen::Vector2d> three = {{0, 0}, {1, 0}, {2, 0}};
    auto e2 = CubicSpline::fitClamped(three, std::vector<double>{1.0}, z, z);
    ASSERT_FALSE(e2);
    EXPECT_TRUE(e2.error().message.contains(QStringLiteral("needs 2 segment times, but 1 were given")))
        << e2.error().message.toStdString();
}

TEST(CubicSplineErrors, badSegmentTimeNamesTheSegment)
{
    const Eigen::Vector2d z = Eigen::Vector2d::Zero();
    const std::vector<Eigen::Vector2d> knots = {{0, 0}, {1, 0}, {2, 0}, {3, 1}};
    for (double bad : {0.0, -1.0, std::nan(""), std::numeric_limits<double>::infinity()}) {
        auto e = CubicSpline::fitClamped(knots, std::vector<double>{1.0, 1.0, bad}, z, z);
        ASSERT_FALSE(e) << bad;
        EXPECT_EQ(e.error().kind, sp::Error::Kind::Invalid);
        EXPECT_EQ(e.error().feature, QStringLiteral("segment 2"));
        EXPECT_TRUE(e.error().message.startsWith(QStringLiteral("Segment 2 has time T = ")))
            << e.error().message.toStdString();
        EXPECT_TRUE(e.error().message.contains(QStringLiteral(" s;")));
    }
}

TEST(CubicSplineErrors, nonFiniteKnotOrVelocityIsNamed)
{
    const Eigen::Vector2d z = Eigen::Vector2d::Zero();
    const std::vector<double> times = {1.0, 1.0, 1.0};
    std::vector<Eigen::Vector2d> knots = {{0, 0}, {1, 0}, {2, std::nan("")}, {3, 1}};
    auto e = CubicSpline::fitClamped(knots, times, z, z);
    ASSERT_FALSE(e);
    EXPECT_EQ(e.error().feature, QStringLiteral("knot 2"));
    EXPECT_TRUE(e.error().message.startsWith(QStringLiteral("Knot 2 is not a finite position")));

    knots[2].y() = 0.5;
    auto ev = CubicSpline::fitClamped(knots, times, z, Eigen::Vector2d(std::numeric_limits<double>::infinity(), 0));
    ASSERT_FALSE(ev);
    EXPECT_TRUE(ev.error().message.contains(QStringLiteral("end velocity")));
    EXPECT_EQ(ev.error().feature, QStringLiteral("knot 3"));
}

TEST(CubicSplineErrors, fromSegmentsRejectsBadSegments)
{
    EXPECT_FALSE(CubicSpline::fromSegments({}));
    SplineSegment g;
    g.T = 1.0;
    g.x = Eigen::Vector4d(0, 1, 0, 0);
    g.y = Eigen::Vector4d::Zero();
    SplineSegment bad = g;
    bad.T = -2.0;
    auto e = CubicSpline::fromSegments({g, bad});
    ASSERT_FALSE(e);
    EXPECT_EQ(e.error().feature, QStringLiteral("segment 1"));
    bad = g;
    bad.y[3] = std::nan("");
    auto e2 = CubicSpline::fromSegments({g, g, bad});
    ASSERT_FALSE(e2);
    EXPECT_EQ(e2.error().feature, QStringLiteral("segment 2"));
}

TEST(CubicSplineProperty, refitEqualsAFreshFitAndKeepsTheSplineOnError)
{
    std::mt19937 rng(77u);
    auto spline = CubicSpline::fitClamped(kPaperKnots, std::vector<double>(8, 1.0), Eigen::Vector2d::Zero(),
                                          Eigen::Vector2d::Zero());
    ASSERT_TRUE(spline);
    for (int trial = 0; trial < 50; ++trial) {
        const RandomSpline r = makeRandom(rng);
        auto fresh = CubicSpline::fitClamped(r.knots, r.times, r.v0, r.vN);
        ASSERT_TRUE(fresh);
        ASSERT_TRUE(spline->refitClamped(r.knots, r.times, r.v0, r.vN));
        ASSERT_EQ(spline->segmentCount(), fresh->segmentCount());
        EXPECT_EQ(spline->knotTimes(), fresh->knotTimes());
        for (std::size_t i = 0; i < fresh->segmentCount(); ++i) {
            EXPECT_EQ(spline->segments()[i].x, fresh->segments()[i].x);
            EXPECT_EQ(spline->segments()[i].y, fresh->segments()[i].y);
        }
        // A refit with bad input fails and leaves the last good fit in place.
        std::vector<double> bad = r.times;
        bad.back() = -1.0;
        EXPECT_FALSE(spline->refitClamped(r.knots, bad, r.v0, r.vN));
        EXPECT_EQ(spline->knotTimes(), fresh->knotTimes());
    }
}

