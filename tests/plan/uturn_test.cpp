#include "plan/uturn.h"

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

using sp::tableIIIUTurn;
using sp::UTurnPoints;

namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kWf = 0.8, kWp = 2.797, kRm = 2.5;  // Table II
constexpr double kSpacing = kWf + kWp;

double deg(double d)
{
    return d * kPi / 180.0;
}

// READING-NOTES §2, relative to p3, paper frame (rows along +y, next row at +x).
const Eigen::Vector2d kPc(1.7985, 1.7365);
const Eigen::Vector2d kP4(-0.5027, 2.7134);
const Eigen::Vector2d kP5(1.7985, 4.2365);
const Eigen::Vector2d kP6(4.0997, 2.7134);
const Eigen::Vector2d kP7(3.5970, 0.0);

/// The golden point as it must appear for a row with the given heading starting its turn at p3,
/// mirrored (x' -> -x') for a turn to the left.
Eigen::Vector2d place(const Eigen::Vector2d& golden, const Eigen::Vector2d& p3, double headingRad, bool left)
{
    const Eigen::Vector2d g(left ? -golden.x() : golden.x(), golden.y());
    return p3 + Eigen::Rotation2Dd(headingRad - kPi / 2) * g;
}

void expectPlaced(const UTurnPoints& u, const Eigen::Vector2d& p3, double heading, bool left, double tol)
{
    EXPECT_LE((u.pc - place(kPc, p3, heading, left)).norm(), tol);
    EXPECT_LE((u.p4 - place(kP4, p3, heading, left)).norm(), tol);
    EXPECT_LE((u.p5 - place(kP5, p3, heading, left)).norm(), tol);
    EXPECT_LE((u.p6 - place(kP6, p3, heading, left)).norm(), tol);
    EXPECT_EQ(u.turnsLeft, left);
    EXPECT_NEAR(u.theta, deg(43.995), 1e-5);
}

}  // namespace

TEST(UTurnGolden, tableIIWithTableIII)
{
    const Eigen::Vector2d p3(0, 0);
    auto u = tableIIIUTurn(p3, kP7, kPi / 2, kSpacing, kRm);
    ASSERT_TRUE(u) << u.error().message.toStdString();
    EXPECT_NEAR(u->theta * 180.0 / kPi, 43.995, 5e-4);
    EXPECT_NEAR(u->pc.x(), 1.7985, 1e-4);
    EXPECT_NEAR(u->pc.y(), 1.7365, 1e-4);
    EXPECT_NEAR(u->p4.x(), -0.5027, 1e-4);
    EXPECT_NEAR(u->p4.y(), 2.7134, 1e-4);
    EXPECT_NEAR(u->p5.x(), 1.7985, 1e-4);
    EXPECT_NEAR(u->p5.y(), 4.2365, 1e-4);
    EXPECT_NEAR(u->p6.x(), 4.0997, 1e-4);
    EXPECT_NEAR(u->p6.y(), 2.7134, 1e-4);
    EXPECT_FALSE(u->turnsLeft);

    // p3..p7 all lie on the circle of radius r_m about p_c.
    for (const Eigen::Vector2d& p : {p3, u->p4, u->p5, u->p6, kP7})
        EXPECT_NEAR((p - u->pc).norm(), kRm, 1e-12);
    // p_c lies on the perpendicular bisector of p3 p7: the turn is symmetric.
    EXPECT_NEAR(u->pc.x(), kSpacing / 2, 1e-12);
    EXPECT_NEAR(u->p4.y(), u->p6.y(), 1e-12);
}

TEST(UTurn, rotatedFramesEqualTheRotatedGolden)
{
    const Eigen::Vector2d p3(12.5, -7.25);
    for (double headingDeg : {0.0, 37.0, -90.0, 180.0, 90.0, 251.3}) {
        SCOPED_TRACE(testing::Message() << "heading " << headingDeg << " deg");
        const double h = deg(headingDeg);
        const Eigen::Vector2d p7 = place(kP7, p3, h, false);
        auto u = tableIIIUTurn(p3, p7, h, kSpacing, kRm);
        ASSERT_TRUE(u) << u.error().message.toStdString();
        expectPlaced(*u, p3, h, false, 1e-4);
        for (const Eigen::Vector2d& p : {p3, u->p4, u->p5, u->p6, p7})
            EXPECT_NEAR((p - u->pc).norm(), kRm, 1e-9);
        // The turn is made beyond p3: the apex p5 lies r_m + r_m sin(theta) ahead of p3.
        const Eigen::Vector2d forward(std::cos(h), std::sin(h));
        EXPECT_NEAR((u->p5 - p3).dot(forward), kRm * (1 + std::sin(u->theta)), 1e-9);
    }
}

TEST(UTurn, nextRowToTheLeftMirrorsTheTurn)
{
    const Eigen::Vector2d p3(0, 0);
    // Paper frame, next row at -x (to the left of travel along +y).
    auto u = tableIIIUTurn(p3, Eigen::Vector2d(-3.597, 0), kPi / 2, kSpacing, kRm);
    ASSERT_TRUE(u);
    EXPECT_TRUE(u->turnsLeft);
    EXPECT_NEAR(u->pc.x(), -1.7985, 1e-4);
    EXPECT_NEAR(u->p4.x(), 0.5027, 1e-4);
    EXPECT_NEAR(u->p6.x(), -4.0997, 1e-4);
    EXPECT_NEAR(u->p5.y(), 4.2365, 1e-4);
    for (double headingDeg : {0.0, 37.0, -90.0, 180.0}) {
        SCOPED_TRACE(testing::Message() << "heading " << headingDeg << " deg");
        const double h = deg(headingDeg);
        const Eigen::Vector2d q3(-3.0, 8.0);
        auto l = tableIIIUTurn(q3, place(kP7, q3, h, true), h, kSpacing, kRm);
        ASSERT_TRUE(l);
        expectPlaced(*l, q3, h, true, 1e-4);
    }
}

TEST(UTurn, turnAtTheOtherRowEnd)
{
    // The second row of the paper runs -y (p7 -> p9); turning at its far end (p9, y = 0) towards
    // a third row at +x is a left turn made below y = 0.
    const Eigen::Vector2d p9(3.597, 0.0);
    const Eigen::Vector2d next(7.194, 0.0);
    auto u = tableIIIUTurn(p9, next, -kPi / 2, kSpacing, kRm);
    ASSERT_TRUE(u);
    EXPECT_TRUE(u->turnsLeft);
    EXPECT_NEAR(u->pc.x(), 3.597 + 1.7985, 1e-4);
    EXPECT_NEAR(u->pc.y(), -1.7365, 1e-4);
    EXPECT_NEAR(u->p5.y(), -4.2365, 1e-4);
    EXPECT_NEAR(u->p4.x(), 3.597 - 0.5027, 1e-4);
    EXPECT_NEAR(u->p6.x(), 3.597 + 4.0997, 1e-4);
    EXPECT_LT(u->p4.y(), 0.0);

    // Travelling -y with the next row at -x: a right turn, the paper's turn rotated by 180 deg.
    auto r = tableIIIUTurn(p9, Eigen::Vector2d(0.0, 0.0), -kPi / 2, kSpacing, kRm);
    ASSERT_TRUE(r);
    EXPECT_FALSE(r->turnsLeft);
    expectPlaced(*r, p9, -kPi / 2, false, 1e-4);
}

TEST(UTurn, usesTheGivenSpacingNotTheSurveyedOne)
{
    // p7 surveyed 0.2 m wider: only its side matters, the points follow w_f + w_p.
    const Eigen::Vector2d p3(0, 0);
    auto u = tableIIIUTurn(p3, Eigen::Vector2d(3.797, 0.1), kPi / 2, kSpacing, kRm);
    ASSERT_TRUE(u);
    expectPlaced(*u, p3, kPi / 2, false, 1e-4);
}

TEST(UTurnErrors, halfSpacingBeyondRmHasNoSolution)
{
    auto u = tableIIIUTurn(Eigen::Vector2d(0, 0), Eigen::Vector2d(5.2, 0), kPi / 2, 5.2, 2.5);
    ASSERT_FALSE(u);
    EXPECT_EQ(u.error().kind, sp::Error::Kind::Geometry);
    const QString msg = u.error().message;
    EXPECT_TRUE(msg.contains(QStringLiteral("2.600 m"))) << msg.toStdString();
    EXPECT_TRUE(msg.contains(QStringLiteral("r_m = 2.500 m"))) << msg.toStdString();
    EXPECT_TRUE(msg.contains(QStringLiteral("another turn shape"))) << msg.toStdString();

    // Exactly 2 r_m is still solvable: theta = 0, p_c midway between the rows.
    auto edge = tableIIIUTurn(Eigen::Vector2d(0, 0), Eigen::Vector2d(5.0, 0), kPi / 2, 5.0, 2.5);
    ASSERT_TRUE(edge);
    EXPECT_NEAR(edge->theta, 0.0, 1e-12);
    EXPECT_NEAR((edge->pc - Eigen::Vector2d(2.5, 0)).norm(), 0.0, 1e-12);
}

TEST(UTurnErrors, invalidInputs)
{
    const Eigen::Vector2d p3(0, 0), p7(3.597, 0);
    const double nan = std::nan("");
    for (auto r : {tableIIIUTurn(p3, p7, kPi / 2, 0.0, kRm), tableIIIUTurn(p3, p7, kPi / 2, -1.0, kRm),
                   tableIIIUTurn(p3, p7, kPi / 2, kSpacing, 0.0), tableIIIUTurn(p3, p7, kPi / 2, kSpacing, nan),
                   tableIIIUTurn(p3, p7, nan, kSpacing, kRm), tableIIIUTurn(Eigen::Vector2d(nan, 0), p7, 0, kSpacing, kRm),
                   tableIIIUTurn(p3, p3, kPi / 2, kSpacing, kRm),
                   tableIIIUTurn(p3, Eigen::Vector2d(0, 3), kPi / 2, kSpacing, kRm)}) {
        ASSERT_FALSE(r);
        EXPECT_EQ(r.error().kind, sp::Error::Kind::Invalid) << r.error().message.toStdString();
        EXPECT_FALSE(r.error().message.isEmpty());
    }
    auto same = tableIIIUTurn(p3, p3, kPi / 2, kSpacing, kRm);
    EXPECT_TRUE(same.error().message.contains(QStringLiteral("coincides")));
    auto ahead = tableIIIUTurn(p3, Eigen::Vector2d(0, 3), kPi / 2, kSpacing, kRm);
    EXPECT_TRUE(ahead.error().message.contains(QStringLiteral("3.000 m ahead of p3"))) << ahead.error().message.toStdString();
}
