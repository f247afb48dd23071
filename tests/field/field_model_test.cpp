#include "field/field_model.h"

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>

namespace sp {
namespace {

Row row(Eigen::Vector2d s, Eigen::Vector2d e)
{
    return Row{s, e, QStringLiteral("s"), QStringLiteral("e"), {}, {}};
}

// Two rows along +y, 3.597 m apart, driven up then down (the paper's layout with round numbers).
std::vector<Row> twoRows()
{
    return {row({0.0, 0.0}, {0.0, 20.0}), row({3.597, 20.0}, {3.597, 0.0})};
}

double signedArea(const std::vector<Eigen::Vector2d>& poly)
{
    double a = 0.0;
    for (std::size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++)
        a += poly[j].x() * poly[i].y() - poly[i].x() * poly[j].y();
    return a / 2.0;
}

bool isConvexCcw(const std::vector<Eigen::Vector2d>& poly)
{
    const std::size_t n = poly.size();
    for (std::size_t i = 0; i < n; ++i) {
        const Eigen::Vector2d a = poly[i], b = poly[(i + 1) % n], c = poly[(i + 2) % n];
        const Eigen::Vector2d ab = b - a, bc = c - b;
        if (ab.x() * bc.y() - ab.y() * bc.x() <= 0.0)
            return false;
    }
    return true;
}

TEST(Bed, lateralOffsetAlongAndContains)
{
    const Bed b{{0.0, 0.0}, {0.0, 20.0}, 0.8};
    EXPECT_DOUBLE_EQ(b.length(), 20.0);
    EXPECT_NEAR(b.lateralOffset({-0.53, 5.0}), 0.53, 1e-12);  // left of travel along +y is -x
    EXPECT_NEAR(b.lateralOffset({0.53, 5.0}), -0.53, 1e-12);
    EXPECT_NEAR(b.along({0.3, 7.5}), 7.5, 1e-12);
    EXPECT_NEAR(b.along({0.3, -2.0}), -2.0, 1e-12);
    EXPECT_TRUE(b.contains({0.39, 10.0}));
    EXPECT_FALSE(b.contains({0.41, 10.0}));
    EXPECT_TRUE(b.contains({0.41, 10.0}, 0.02));
    EXPECT_FALSE(b.contains({0.0, -0.01}));
    EXPECT_FALSE(b.contains({0.0, 20.01}));
    EXPECT_TRUE(b.contains({0.0, 20.0}));
}

TEST(FieldModel, bedsFollowTheRows)
{
    const auto f = FieldModel::fromRows(twoRows(), FieldParams{});
    ASSERT_TRUE(f.has_value()) << f.error().toString().toStdString();
    ASSERT_EQ(f->beds().size(), 2u);
    EXPECT_EQ(f->rows().size(), 2u);
    EXPECT_DOUBLE_EQ(f->beds()[0].width, 0.8);
    EXPECT_EQ(f->beds()[1].start, Eigen::Vector2d(3.597, 20.0));
    EXPECT_EQ(f->beds()[1].end, Eigen::Vector2d(3.597, 0.0));
    EXPECT_EQ(f->params(), FieldParams{});
}

TEST(FieldModel, boundaryIsHeadlandAndOuterFurrowAroundTheBeds)
{
    const auto f = FieldModel::fromRows(twoRows(), FieldParams{});
    ASSERT_TRUE(f.has_value());
    const auto& poly = f->boundary();
    ASSERT_EQ(poly.size(), 4u);
    EXPECT_TRUE(isConvexCcw(poly));
    // x from -(w_f/2 + w_p) to 3.597 + w_f/2 + w_p, y from -w_b to 20 + w_b.
    const double outer = 0.4 + 2.797;
    const double minX = std::min_element(poly.begin(), poly.end(), [](auto& a, auto& b) { return a.x() < b.x(); })->x();
    const double maxX = std::max_element(poly.begin(), poly.end(), [](auto& a, auto& b) { return a.x() < b.x(); })->x();
    const double minY = std::min_element(poly.begin(), poly.end(), [](auto& a, auto& b) { return a.y() < b.y(); })->y();
    const double maxY = std::max_element(poly.begin(), poly.end(), [](auto& a, auto& b) { return a.y() < b.y(); })->y();
    EXPECT_NEAR(minX, -outer, 1e-12);
    EXPECT_NEAR(maxX, 3.597 + outer, 1e-12);
    EXPECT_NEAR(minY, -5.0, 1e-12);
    EXPECT_NEAR(maxY, 25.0, 1e-12);
    EXPECT_NEAR(signedArea(poly), (3.597 + 2.0 * outer) * 30.0, 1e-9);
}

TEST(FieldModel, singleRowGetsAFurrowOnBothSides)
{
    const auto f = FieldModel::fromRows({row({10.0, 0.0}, {0.0, 0.0})}, FieldParams{});  // driven along -x
    ASSERT_TRUE(f.has_value());
    ASSERT_EQ(f->boundary().size(), 4u);
    EXPECT_NEAR(signedArea(f->boundary()), 2.0 * 3.197 * 20.0, 1e-9);
    EXPECT_NEAR(f->boundaryClearance({5.0, 0.0}), 3.197, 1e-12);
    EXPECT_NEAR(f->boundaryClearance({-4.0, 0.0}), 1.0, 1e-12);
    EXPECT_NEAR(f->boundaryClearance({5.0, 4.197}), -1.0, 1e-12);
}

TEST(FieldModel, clearanceIsSignedDistanceToBoundary)
{
    const auto f = FieldModel::fromRows(twoRows(), FieldParams{});
    ASSERT_TRUE(f.has_value());
    // In the top headland, 1 m below the top edge and far from the sides.
    EXPECT_NEAR(f->boundaryClearance({1.8, 24.0}), 1.0, 1e-12);
    EXPECT_TRUE(f->insideField({1.8, 24.0}));
    // 0.5 m above the top edge.
    EXPECT_NEAR(f->boundaryClearance({1.8, 25.5}), -0.5, 1e-12);
    EXPECT_FALSE(f->insideField({1.8, 25.5}));
    // Outside beyond a corner: Euclidean distance to the corner.
    EXPECT_NEAR(f->boundaryClearance({-3.197 - 3.0, -5.0 - 4.0}), -5.0, 1e-12);
    // In the outer furrow of row 1.
    EXPECT_NEAR(f->boundaryClearance({-2.197, 10.0}), 1.0, 1e-12);
    // On the boundary: zero, and counted as inside.
    EXPECT_NEAR(f->boundaryClearance({1.0, 25.0}), 0.0, 1e-12);
    EXPECT_TRUE(f->insideField({1.0, 25.0}));
}

TEST(FieldModel, bedAtFindsTheBed)
{
    const auto f = FieldModel::fromRows(twoRows(), FieldParams{});
    ASSERT_TRUE(f.has_value());
    EXPECT_EQ(f->bedAt({0.1, 10.0}), 0);
    EXPECT_EQ(f->bedAt({3.597 - 0.39, 0.5}), 1);
    EXPECT_EQ(f->bedAt({1.8, 10.0}), -1);   // furrow
    EXPECT_EQ(f->bedAt({0.0, 22.0}), -1);   // headland beyond the bed end
    EXPECT_EQ(f->bedAt({0.53, 10.0}), -1);  // a perfect right wheel track
    EXPECT_EQ(f->bedAt({0.45, 10.0}), -1);
    EXPECT_EQ(f->bedAt({0.45, 10.0}, 0.06), 0);  // a 12 cm tyre touches it
}

TEST(FieldModel, rotatedFieldIsTheSameField)
{
    const FieldParams params;
    const auto plain = FieldModel::fromRows(twoRows(), params);
    ASSERT_TRUE(plain.has_value());

    const Eigen::Rotation2Dd rot(37.0 * std::numbers::pi / 180.0);
    const Eigen::Vector2d shift(2501.25, -730.5);
    auto move = [&](const Eigen::Vector2d& p) -> Eigen::Vector2d { return rot * p + shift; };
    std::vector<Row> rows;
    for (const Row& r : twoRows())
        rows.push_back(row(move(r.start), move(r.end)));
    const auto turned = FieldModel::fromRows(rows, params);
    ASSERT_TRUE(turned.has_value());

    EXPECT_EQ(turned->boundary().size(), plain->boundary().size());
    EXPECT_NEAR(signedArea(turned->boundary()), signedArea(plain->boundary()), 1e-6);
    EXPECT_TRUE(isConvexCcw(turned->boundary()));
    EXPECT_NEAR(turned->rows()[0].heading(), std::numbers::pi / 2.0 + 37.0 * std::numbers::pi / 180.0, 1e-12);

    std::mt19937 rng(20240611);
    std::uniform_real_distribution<double> x(-8.0, 12.0), y(-10.0, 30.0);
    for (int i = 0; i < 2000; ++i) {
        const Eigen::Vector2d p(x(rng), y(rng));
        const Eigen::Vector2d q = move(p);
        ASSERT_NEAR(turned->boundaryClearance(q), plain->boundaryClearance(p), 1e-9) << p.transpose();
        ASSERT_EQ(turned->bedAt(q), plain->bedAt(p)) << p.transpose();
        ASSERT_EQ(turned->insideField(q), plain->insideField(p));
        ASSERT_NEAR(turned->beds()[1].lateralOffset(q), plain->beds()[1].lateralOffset(p), 1e-9);
        ASSERT_NEAR(turned->beds()[0].along(q), plain->beds()[0].along(p), 1e-9);
    }
}

TEST(FieldModel, paperRowsGiveTheExpectedField)
{
    // READING-NOTES §1: rows p1 -> p3 and p7 -> p9.
    const auto f = FieldModel::fromRows(
        {row({4.2990, 0.2982}, {4.2990, 4.7273}), row({7.8963, 4.7178}, {7.8963, 0.2886})}, FieldParams{});
    ASSERT_TRUE(f.has_value());
    EXPECT_TRUE(isConvexCcw(f->boundary()));
    // The apex p5 of the paper's turn lies in the headland, 1.68 m inside the top edge (which
    // tilts: the two row ends differ by 9.5 mm in y).
    EXPECT_EQ(f->bedAt({6.0977, 8.0444}), -1);
    EXPECT_NEAR(f->boundaryClearance({6.0977, 8.0444}), 4.7273 + 5.0 - 8.0444, 5e-3);
    // The row-1 wheel tracks of a perfect path are off the bed, the row centre is on it.
    EXPECT_EQ(f->bedAt({4.2990 - 0.53, 2.5}), -1);
    EXPECT_EQ(f->bedAt({4.2990 + 0.53, 2.5}), -1);
    EXPECT_EQ(f->bedAt({4.2990, 2.5}), 0);
    EXPECT_EQ(f->bedAt({7.8963, 2.5}), 1);
}

TEST(FieldModel, randomFieldsContainEveryBedAndHeadland)
{
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> angle(-std::numbers::pi, std::numbers::pi), len(3.0, 60.0),
        jitter(-0.5, 0.5), unit(0.0, 1.0);
    std::uniform_int_distribution<int> count(1, 6);
    const FieldParams params;
    for (int trial = 0; trial < 200; ++trial) {
        const double a = angle(rng);
        const Eigen::Vector2d u(std::cos(a), std::sin(a)), n(-u.y(), u.x());
        std::vector<Row> rows;
        const int k = count(rng);
        for (int i = 0; i < k; ++i) {
            const Eigen::Vector2d base = i * params.rowSpacing() * n + jitter(rng) * u;
            const Eigen::Vector2d s = base, e = base + len(rng) * u;
            rows.push_back(i % 2 == 0 ? row(s, e) : row(e, s));  // serpentine driving order
        }
        const auto f = FieldModel::fromRows(rows, params);
        ASSERT_TRUE(f.has_value());
        ASSERT_TRUE(isConvexCcw(f->boundary())) << "trial " << trial;
        for (std::size_t i = 0; i < f->beds().size(); ++i) {
            const Bed& b = f->beds()[i];
            const Eigen::Vector2d bu = (b.end - b.start).normalized(), bn(-bu.y(), bu.x());
            for (double side : {-1.0, 1.0}) {
                // Bed corners lie inside, and so do the headland corners w_b beyond them.
                ASSERT_GT(f->boundaryClearance(b.start + side * 0.4 * bn), 0.0);
                ASSERT_GT(f->boundaryClearance(b.end + side * 0.4 * bn), 0.0);
                ASSERT_GE(f->boundaryClearance(b.end + params.wb * bu + side * 0.4 * bn), -1e-9);
                ASSERT_GE(f->boundaryClearance(b.start - params.wb * bu + side * 0.4 * bn), -1e-9);
            }
            // The outer furrow of the outermost rows lies inside.
            const Eigen::Vector2d mid = (b.start + b.end) / 2.0;
            if (i == 0) {
                ASSERT_GE(f->boundaryClearance(mid - 3.197 * n), -1e-9);
            }
            if (i + 1 == f->beds().size()) {
                ASSERT_GE(f->boundaryClearance(mid + 3.197 * n), -1e-9);
            }
            // Random points on the bed are found on a bed.
            const Eigen::Vector2d p = b.start + unit(rng) * (b.end - b.start) + (unit(rng) - 0.5) * 0.79 * bn;
            ASSERT_GE(f->bedAt(p), 0);
        }
        // Sign of the clearance agrees with insideField, and points far away are outside.
        ASSERT_FALSE(f->insideField(rows.front().start - 1000.0 * n));
        ASSERT_LT(f->boundaryClearance(rows.front().start + 1000.0 * u), -900.0);
    }
}

TEST(FieldModel, errors)
{
    const auto none = FieldModel::fromRows({}, FieldParams{});
    ASSERT_FALSE(none.has_value());
    EXPECT_EQ(none.error().kind, Error::Kind::Invalid);

    FieldParams bad;
    bad.wb = -1.0;
    const auto badParams = FieldModel::fromRows(twoRows(), bad);
    ASSERT_FALSE(badParams.has_value());
    EXPECT_EQ(badParams.error().field, QStringLiteral("w_b"));

    auto rows = twoRows();
    rows[1].end = rows[1].start;
    const auto zero = FieldModel::fromRows(rows, FieldParams{});
    ASSERT_FALSE(zero.has_value());
    EXPECT_TRUE(zero.error().message.contains(QStringLiteral("Row 2"))) << zero.error().message.toStdString();
}

}  // namespace
}  // namespace sp
