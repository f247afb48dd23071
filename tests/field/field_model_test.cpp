#include "field/field_model.h"

#include "../support/farm_field.h"

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <memory>
#include <numeric>
#include <random>
#include <set>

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

bool segmentsCross(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c, const Eigen::Vector2d& d)
{
    auto orient = [](const Eigen::Vector2d& p, const Eigen::Vector2d& q, const Eigen::Vector2d& r) {
        const double v = (q - p).x() * (r - p).y() - (q - p).y() * (r - p).x();
        return (v > 0.0) - (v < 0.0);
    };
    const int o1 = orient(a, b, c), o2 = orient(a, b, d), o3 = orient(c, d, a), o4 = orient(c, d, b);
    if (o1 == 0 && o2 == 0) {  // collinear: they meet only if they overlap
        const Eigen::Vector2d ab = b - a;
        const double s0 = (c - a).dot(ab), s1 = (d - a).dot(ab);
        return std::max(s0, s1) >= 0.0 && std::min(s0, s1) <= ab.squaredNorm();
    }
    return o1 * o2 <= 0 && o3 * o4 <= 0;
}

// Brute force: positive area and no two non-adjacent edges meet.
bool isSimpleCcw(const std::vector<Eigen::Vector2d>& poly)
{
    const std::size_t n = poly.size();
    if (n < 3 || signedArea(poly) <= 0.0)
        return false;
    for (std::size_t i = 0; i < n; ++i)
        for (std::size_t j = i + 1; j < n; ++j) {
            if (j == i + 1 || (i == 0 && j == n - 1))
                continue;
            if (segmentsCross(poly[i], poly[(i + 1) % n], poly[j], poly[(j + 1) % n]))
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
    // The boundary follows the row ends: row 2's ends lie 9.5 mm and 9.6 mm lower than row 1's, so
    // both headland edges step down across the furrow, each with its bed ends' four corners, and
    // the polygon is concave at row 2's inner top corner.
    EXPECT_TRUE(isSimpleCcw(f->boundary()));
    EXPECT_FALSE(isConvexCcw(f->boundary()));
    EXPECT_EQ(f->boundary().size(), 8u);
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
        // Random lengths and offsets along the rows stagger the ends: the boundary follows them, so
        // it is simple but in general not convex.
        ASSERT_TRUE(isSimpleCcw(f->boundary())) << "trial " << trial;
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

// --- Reference implementations: the field model before the spatial index (brute force) ---------

double refSegmentDistance(const Eigen::Vector2d& p, const Eigen::Vector2d& a, const Eigen::Vector2d& b)
{
    const Eigen::Vector2d ab = b - a;
    const double len2 = ab.squaredNorm();
    const double s = len2 > 0.0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
    return (p - (a + s * ab)).norm();
}

// Even-odd crossing test.
bool refInside(const std::vector<Eigen::Vector2d>& poly, const Eigen::Vector2d& p)
{
    bool inside = false;
    for (std::size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++) {
        const Eigen::Vector2d& a = poly[i];
        const Eigen::Vector2d& b = poly[j];
        if ((a.y() > p.y()) != (b.y() > p.y())) {
            const double xCross = a.x() + (p.y() - a.y()) * (b.x() - a.x()) / (b.y() - a.y());
            if (p.x() < xCross)
                inside = !inside;
        }
    }
    return inside;
}

double refDistance(const std::vector<Eigen::Vector2d>& poly, const Eigen::Vector2d& p)
{
    double d = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++)
        d = std::min(d, refSegmentDistance(p, poly[j], poly[i]));
    return d;
}

int refBedAt(const FieldModel& f, const Eigen::Vector2d& p, double margin)
{
    for (std::size_t i = 0; i < f.beds().size(); ++i)
        if (f.beds()[i].contains(p, margin))
            return static_cast<int>(i);
    return -1;
}

// The boundary before issue 10: the convex hull of the beds' corners pushed out by w_b along the
// row, and one furrow sideways for the outermost rows (projected on row 0's left normal).
std::vector<Eigen::Vector2d> refHull(const std::vector<Row>& rows, const FieldParams& params)
{
    const Eigen::Vector2d u0 = (rows.front().end - rows.front().start).normalized(), n0(-u0.y(), u0.x());
    double minLat = std::numeric_limits<double>::infinity(), maxLat = -minLat;
    for (const Row& r : rows) {
        minLat = std::min(minLat, n0.dot((r.start + r.end) / 2.0));
        maxLat = std::max(maxLat, n0.dot((r.start + r.end) / 2.0));
    }
    std::vector<Eigen::Vector2d> pts;
    for (const Row& r : rows) {
        const Eigen::Vector2d u = (r.end - r.start).normalized(), n(-u.y(), u.x());
        const double lat = n0.dot((r.start + r.end) / 2.0);
        double left = params.wf / 2.0, right = params.wf / 2.0;
        if (lat <= minLat + 1e-3)
            (n.dot(-n0) >= 0.0 ? left : right) = params.wf / 2.0 + params.wp;
        if (lat >= maxLat - 1e-3)
            (n.dot(n0) >= 0.0 ? left : right) = params.wf / 2.0 + params.wp;
        for (const Eigen::Vector2d& e : {Eigen::Vector2d(r.start - params.wb * u), Eigen::Vector2d(r.end + params.wb * u)}) {
            pts.push_back(e + left * n);
            pts.push_back(e - right * n);
        }
    }
    std::sort(pts.begin(), pts.end(), [](auto& a, auto& b) { return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y()); });
    auto turn = [](const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c) {
        const Eigen::Vector2d ab = b - a, ac = c - a;
        return ab.x() * ac.y() - ab.y() * ac.x() <= 1e-9 * ab.norm() * ac.norm();
    };
    std::vector<Eigen::Vector2d> hull;
    for (int pass = 0; pass < 2; ++pass) {
        const std::size_t base = hull.size();
        for (const auto& p : pts) {
            while (hull.size() >= base + 2 && turn(hull[hull.size() - 2], hull.back(), p))
                hull.pop_back();
            hull.push_back(p);
        }
        hull.pop_back();
        std::reverse(pts.begin(), pts.end());
    }
    return hull;
}

std::vector<Row> farmRows(const testing::FarmFieldSpec& spec)
{
    auto rows = rowsFromAnchors(testing::farmLocalAnchors(spec));
    EXPECT_TRUE(rows.has_value());
    return rows ? *rows : std::vector<Row>{};
}

// Rows along +y, `count` of them 3.597 m apart, with seeded random perturbations: the direction
// turned by up to `angleDeg`, sideways by up to `lateralM`, each end moved along the row by up to
// `staggerM`; driven up and down in turn.
std::vector<Row> perturbedRows(int count, std::mt19937& rng, double angleDeg, double lateralM, double staggerM,
                               double length = 40.0)
{
    std::uniform_real_distribution<double> unit(-1.0, 1.0);
    std::vector<Row> rows;
    for (int k = 0; k < count; ++k) {
        const double a = std::numbers::pi / 2.0 + angleDeg * std::numbers::pi / 180.0 * unit(rng);
        const Eigen::Vector2d u(std::cos(a), std::sin(a));
        const Eigen::Vector2d mid(k * 3.597 + lateralM * unit(rng), length / 2.0);
        const Eigen::Vector2d s = mid - (length / 2.0 + staggerM * unit(rng)) * u;
        const Eigen::Vector2d e = mid + (length / 2.0 + staggerM * unit(rng)) * u;
        rows.push_back(k % 2 == 0 ? row(s, e) : row(e, s));
    }
    return rows;
}

void expectSamePolygon(const std::vector<Eigen::Vector2d>& a, const std::vector<Eigen::Vector2d>& b, double tol)
{
    ASSERT_EQ(a.size(), b.size());
    for (std::size_t i = 0; i < a.size(); ++i)
        EXPECT_NEAR((a[i] - b[i]).norm(), 0.0, tol) << "vertex " << i;
}

// --- The boundary that follows the row ends ------------------------------------------------------

TEST(FieldBoundary, rectangularFieldIsTheOldHull)
{
    for (int count : {1, 2, 8, 50}) {
        testing::FarmFieldSpec spec;
        spec.rows = count;
        spec.rowLengthM = count == 8 ? 60.0 : 100.0;
        const auto rows = count == 1 ? std::vector<Row>{row({0.0, 0.0}, {0.0, 100.0})} : farmRows(spec);
        const auto f = FieldModel::fromRows(rows, FieldParams{});
        ASSERT_TRUE(f.has_value());
        EXPECT_EQ(f->boundary().size(), 4u) << count;
        expectSamePolygon(f->boundary(), refHull(rows, FieldParams{}), 1e-9);
        // The rectangle: one furrow beyond the outer beds' edges, w_b beyond the ends.
        const double outer = 0.4 + 2.797;
        EXPECT_NEAR(signedArea(f->boundary()), ((count - 1) * 3.597 + 2.0 * outer) * (spec.rowLengthM + 10.0), 1e-6)
            << count;
    }
}

TEST(FieldBoundary, staggeredEndsGetAHeadlandOfExactlyWb)
{
    // A slanted field edge: every row's north end 1 m further north than its western neighbour's.
    testing::FarmFieldSpec spec;
    spec.rows = 8;
    spec.rowLengthM = 60.0;
    spec.staggerM = 1.0;
    const auto rows = farmRows(spec);
    const FieldParams params;
    const auto f = FieldModel::fromRows(rows, params);
    ASSERT_TRUE(f.has_value());
    EXPECT_TRUE(isSimpleCcw(f->boundary()));
    const auto hull = refHull(rows, params);
    double deepestHullHeadland = 0.0;
    for (const Row& r : rows) {
        const Eigen::Vector2d north = r.start.y() > r.end.y() ? r.start : r.end;
        const Eigen::Vector2d south = r.start.y() > r.end.y() ? r.end : r.start;
        // Across the whole bed end, the boundary lies w_b beyond it, not more and not less.
        for (double across : {-0.4, -0.2, 0.0, 0.2, 0.4}) {
            const Eigen::Vector2d n = north + Eigen::Vector2d(across, 0.0);
            const Eigen::Vector2d s = south + Eigen::Vector2d(across, 0.0);
            EXPECT_NEAR(f->boundaryClearance(n + Eigen::Vector2d(0.0, params.wb)), 0.0, 1e-9);
            EXPECT_GT(f->boundaryClearance(n + Eigen::Vector2d(0.0, params.wb - 0.01)), 0.0);
            EXPECT_LT(f->boundaryClearance(n + Eigen::Vector2d(0.0, params.wb + 0.01)), 0.0);
            EXPECT_NEAR(f->boundaryClearance(s - Eigen::Vector2d(0.0, params.wb)), 0.0, 1e-9);
        }
        // The convex hull of the old rule reaches further beyond some rows' ends.
        double hullTop = north.y();
        while (refInside(hull, Eigen::Vector2d(north.x(), hullTop + 0.01)))
            hullTop += 0.01;
        deepestHullHeadland = std::max(deepestHullHeadland, hullTop - north.y());
    }
    EXPECT_GT(deepestHullHeadland, params.wb + 0.4);
}

TEST(FieldBoundary, concaveNotchFollowsTheEnds)
{
    // Seven rows, 50 m long, except the middle three, which end 10 m short of the others in the
    // north: the north headland has a notch there.
    std::vector<Row> rows;
    for (int k = 0; k < 7; ++k) {
        const double top = (k >= 2 && k <= 4) ? 40.0 : 50.0;
        rows.push_back(k % 2 == 0 ? row({k * 3.597, 0.0}, {k * 3.597, top}) : row({k * 3.597, top}, {k * 3.597, 0.0}));
    }
    const auto f = FieldModel::fromRows(rows, FieldParams{});
    ASSERT_TRUE(f.has_value());
    EXPECT_TRUE(isSimpleCcw(f->boundary()));
    EXPECT_FALSE(isConvexCcw(f->boundary()));
    // Inside the notch: 5 m beyond the short rows' ends is the boundary; beyond that, outside.
    const double mid = 3 * 3.597;
    EXPECT_NEAR(f->boundaryClearance({mid, 45.0}), 0.0, 1e-9);
    EXPECT_LT(f->boundaryClearance({mid, 48.0}), -2.9);
    EXPECT_FALSE(f->insideField({mid, 48.0}));
    EXPECT_TRUE(f->insideField({mid, 44.0}));
    // The long rows keep their full headland.
    EXPECT_NEAR(f->boundaryClearance({0.0, 54.0}), 1.0, 1e-9);
    // The old hull would have put the notch inside the field.
    EXPECT_TRUE(refInside(refHull(rows, FieldParams{}), {mid, 48.0}));
    EXPECT_LT(signedArea(f->boundary()), signedArea(refHull(rows, FieldParams{})) - 3.0 * 3.597 * 9.0);
}

TEST(FieldBoundary, rowOrderAndDirectionDoNotMatter)
{
    std::mt19937 rng(31);
    for (int count : {2, 8, 50}) {
        const auto rows = perturbedRows(count, rng, 1.0, 0.1, 2.0);
        const auto driving = FieldModel::fromRows(rows, FieldParams{});
        ASSERT_TRUE(driving.has_value());
        for (int trial = 0; trial < 5; ++trial) {
            std::vector<int> perm(rows.size());
            std::iota(perm.begin(), perm.end(), 0);
            std::shuffle(perm.begin(), perm.end(), rng);
            std::vector<Row> shuffled;
            std::bernoulli_distribution flip(0.5);
            for (int i : perm) {
                Row r = rows[static_cast<std::size_t>(i)];
                if (flip(rng))
                    std::swap(r.start, r.end);
                shuffled.push_back(r);
            }
            const auto other = FieldModel::fromRows(shuffled, FieldParams{});
            ASSERT_TRUE(other.has_value());
            expectSamePolygon(other->boundary(), driving->boundary(), 1e-9);
            // The same rows across the field, from whichever side row 0 of each list lies on.
            std::vector<int> mapped;
            for (int i : other->acrossOrder())
                mapped.push_back(perm[static_cast<std::size_t>(i)]);
            std::vector<int> reversed(driving->acrossOrder().rbegin(), driving->acrossOrder().rend());
            EXPECT_TRUE(mapped == driving->acrossOrder() || mapped == reversed) << count;
        }
    }
}

TEST(FieldBoundary, acrossOrderStartsOnRowZerosSide)
{
    testing::FarmFieldSpec spec;
    spec.rows = 8;
    spec.rowLengthM = 60.0;
    const auto rows = farmRows(spec);  // west to east
    const auto f = FieldModel::fromRows(rows, FieldParams{});
    ASSERT_TRUE(f.has_value());
    EXPECT_EQ(f->acrossOrder(), (std::vector<int>{0, 1, 2, 3, 4, 5, 6, 7}));

    std::vector<Row> eastToWest(rows.rbegin(), rows.rend());
    const auto g = FieldModel::fromRows(eastToWest, FieldParams{});
    ASSERT_TRUE(g.has_value());
    EXPECT_EQ(g->acrossOrder(), (std::vector<int>{0, 1, 2, 3, 4, 5, 6, 7}));

    // Row 0 second from the east: the order starts in the east.
    std::vector<Row> mixed = rows;
    std::swap(mixed[0], mixed[6]);
    const auto h = FieldModel::fromRows(mixed, FieldParams{});
    ASSERT_TRUE(h.has_value());
    EXPECT_EQ(h->acrossOrder(), (std::vector<int>{7, 0, 5, 4, 3, 2, 1, 6}));
}

TEST(FieldBoundary, rowsEndToEndShareTheirPlace)
{
    // Three places across the field; in the middle one two rows laid end to end with a 4 m gap.
    const std::vector<Row> rows = {row({0.0, 0.0}, {0.0, 30.0}), row({3.597, 30.0}, {3.597, 13.0}),
                                   row({3.597, 9.0}, {3.597, 0.0}), row({7.194, 0.0}, {7.194, 30.0})};
    const auto f = FieldModel::fromRows(rows, FieldParams{});
    ASSERT_TRUE(f.has_value());
    EXPECT_EQ(f->boundary().size(), 4u);  // the rectangle: the gap between the two is inside
    EXPECT_TRUE(f->insideField({3.597, 11.0}));
    EXPECT_EQ(f->acrossOrder(), (std::vector<int>{0, 2, 1, 3}));
    EXPECT_EQ(f->bedAt({3.597, 11.0}), -1);
    EXPECT_EQ(f->bedAt({3.597, 12.0}), -1);
    EXPECT_EQ(f->bedAt({3.597, 14.0}), 1);
    EXPECT_EQ(f->bedAt({3.597, 8.0}), 2);
}

TEST(FieldBoundary, fanOfRowsIsFollowedAndCrossingRowsFallBackToTheHull)
{
    // Rows fanning out by 2 degrees each: not parallel, still a followed boundary.
    std::vector<Row> fan;
    for (int k = 0; k < 6; ++k) {
        const double a = std::numbers::pi / 2.0 + (k - 2.5) * 2.0 * std::numbers::pi / 180.0;
        const Eigen::Vector2d u(std::cos(a), std::sin(a));
        const Eigen::Vector2d s(k * 3.597, 0.0);
        fan.push_back(row(s, s + (30.0 + 2.0 * k) * u));
    }
    const auto f = FieldModel::fromRows(fan, FieldParams{});
    ASSERT_TRUE(f.has_value());
    EXPECT_TRUE(isSimpleCcw(f->boundary()));
    EXPECT_EQ(f->boundary().size(), 4u * 6u);
    for (const Row& r : fan) {
        const Eigen::Vector2d u = (r.end - r.start).normalized();
        EXPECT_NEAR(f->boundaryClearance(r.end + 5.0 * u), 0.0, 1e-9);
        EXPECT_NEAR(f->boundaryClearance(r.start - 5.0 * u), 0.0, 1e-9);
    }

    // A row across the others: no headland to follow; the old convex hull.
    const std::vector<Row> crossing = {row({0.0, 0.0}, {0.0, 30.0}), row({3.597, 30.0}, {3.597, 0.0}),
                                       row({-5.0, 15.0}, {10.0, 15.0})};
    const auto g = FieldModel::fromRows(crossing, FieldParams{});
    ASSERT_TRUE(g.has_value());
    EXPECT_TRUE(isConvexCcw(g->boundary()));
    expectSamePolygon(g->boundary(), refHull(crossing, FieldParams{}), 1e-9);
}

// --- The spatial index against brute force -------------------------------------------------------

TEST(FieldIndex, bedAtAndClearanceAgreeWithBruteForce)
{
    std::mt19937 rng(20240917);
    for (int count : {1, 2, 8, 50}) {
        for (int trial = 0; trial < 4; ++trial) {
            const auto rows = perturbedRows(count, rng, 1.5, 0.15, 3.0);
            const auto f = FieldModel::fromRows(rows, FieldParams{});
            ASSERT_TRUE(f.has_value());
            const auto& poly = f->boundary();
            ASSERT_TRUE(count > 8 || isSimpleCcw(poly)) << count;  // brute force is O(n^2)
            Eigen::AlignedBox2d box;
            for (const auto& v : poly)
                box.extend(v);
            std::uniform_real_distribution<double> x(box.min().x() - 8.0, box.max().x() + 8.0),
                y(box.min().y() - 8.0, box.max().y() + 8.0), margin(0.0, 0.1);
            std::uniform_int_distribution<std::size_t> anyBed(0, f->beds().size() - 1), anyVertex(0, poly.size() - 1);
            std::uniform_real_distribution<double> unit(0.0, 1.0), near(-0.6, 0.6);
            for (int i = 0; i < 4000; ++i) {
                Eigen::Vector2d p(x(rng), y(rng));
                if (i % 4 == 1) {  // on or near a bed
                    const Bed& b = f->beds()[anyBed(rng)];
                    const Eigen::Vector2d u = (b.end - b.start).normalized();
                    p = b.start + unit(rng) * (b.end - b.start) + near(rng) * Eigen::Vector2d(-u.y(), u.x());
                } else if (i % 4 == 2) {  // near the boundary
                    const std::size_t v = anyVertex(rng);
                    p = poly[v] + unit(rng) * (poly[(v + 1) % poly.size()] - poly[v]) + Eigen::Vector2d(near(rng), near(rng));
                }
                const double m = margin(rng);
                ASSERT_EQ(f->bedAt(p, m), refBedAt(*f, p, m)) << count << " " << p.transpose();
                ASSERT_EQ(f->bedAt(p), refBedAt(*f, p, 0.0));
                const double c = f->boundaryClearance(p);
                const double d = refDistance(poly, p);
                ASSERT_NEAR(std::abs(c), d, 1e-12) << count << " " << p.transpose();
                if (d > 1e-9) {
                    ASSERT_EQ(c > 0.0, refInside(poly, p)) << count << " " << p.transpose();
                }
                ASSERT_EQ(f->insideField(p), c >= 0.0);
            }
        }
    }
}

TEST(FieldIndex, bedsNearIsExactForTheWidenedRectangle)
{
    std::mt19937 rng(77);
    const auto rows = perturbedRows(20, rng, 3.0, 0.2, 2.0, 25.0);
    const auto f = FieldModel::fromRows(rows, FieldParams{});
    ASSERT_TRUE(f.has_value());
    std::uniform_real_distribution<double> x(-10.0, 80.0), y(-10.0, 40.0), size(0.01, 6.0), margin(0.0, 0.5),
        unit(0.0, 1.0);
    for (int i = 0; i < 3000; ++i) {
        const Eigen::Vector2d lo(x(rng), y(rng));
        const Eigen::AlignedBox2d box(lo, lo + Eigen::Vector2d(size(rng), size(rng)));
        const double m = margin(rng);
        const std::vector<int> near = f->bedsNear(box, m);
        ASSERT_TRUE(std::is_sorted(near.begin(), near.end()));
        const std::set<int> nearSet(near.begin(), near.end());
        // Reference: the widened rectangle as a polygon, tested against the box by corner
        // containment and edge crossings.
        for (std::size_t b = 0; b < f->beds().size(); ++b) {
            const Bed& bed = f->beds()[b];
            const Eigen::Vector2d u = (bed.end - bed.start).normalized(), n(-u.y(), u.x());
            const double hw = bed.width / 2.0 + m;
            const std::vector<Eigen::Vector2d> rect = {bed.start - m * u - hw * n, bed.end + m * u - hw * n,
                                                       bed.end + m * u + hw * n, bed.start - m * u + hw * n};
            const std::vector<Eigen::Vector2d> corners = {box.corner(Eigen::AlignedBox2d::BottomLeft),
                                                          box.corner(Eigen::AlignedBox2d::BottomRight),
                                                          box.corner(Eigen::AlignedBox2d::TopRight),
                                                          box.corner(Eigen::AlignedBox2d::TopLeft)};
            bool meets = false;
            for (const auto& c : rect)
                meets = meets || box.contains(c);
            for (const auto& c : corners)
                meets = meets || refInside(rect, c);
            for (int a = 0; a < 4 && !meets; ++a)
                for (int e = 0; e < 4 && !meets; ++e)
                    meets = segmentsCross(rect[a], rect[(a + 1) % 4], corners[e], corners[(e + 1) % 4]);
            ASSERT_EQ(nearSet.count(static_cast<int>(b)) == 1, meets) << "box " << i << " bed " << b;
        }
        // Conservative for bedAt: a point of the box on a bed (with up to the same margin) finds a
        // bed among them.
        for (int k = 0; k < 5; ++k) {
            const Eigen::Vector2d p = box.min() + Eigen::Vector2d(unit(rng), unit(rng)).cwiseProduct(box.sizes());
            const int at = f->bedAt(p, m * unit(rng));
            if (at >= 0) {
                ASSERT_EQ(nearSet.count(at), 1u);
            }
        }
    }
}

TEST(FieldIndex, boundaryPatchEqualsBoundaryClearance)
{
    std::mt19937 rng(5);
    const auto rows = perturbedRows(30, rng, 1.0, 0.1, 4.0);
    const auto f = FieldModel::fromRows(rows, FieldParams{});
    ASSERT_TRUE(f.has_value());
    std::uniform_real_distribution<double> x(-15.0, 125.0), y(-15.0, 60.0), size(0.1, 12.0), reach(0.0, 4.0),
        spread(-3.0, 3.0), unit(0.0, 1.0);
    for (int i = 0; i < 400; ++i) {
        const Eigen::Vector2d lo(x(rng), y(rng));
        const Eigen::AlignedBox2d box(lo, lo + Eigen::Vector2d(size(rng), size(rng)));
        const BoundaryPatch patch = f->boundaryNear(box, reach(rng));
        for (int k = 0; k < 50; ++k) {
            // Mostly inside the window, some outside it.
            const Eigen::Vector2d p = box.min() + Eigen::Vector2d(unit(rng), unit(rng)).cwiseProduct(box.sizes()) +
                                      (k % 5 == 0 ? Eigen::Vector2d(spread(rng), spread(rng)) : Eigen::Vector2d::Zero());
            ASSERT_EQ(patch.clearance(p), f->boundaryClearance(p)) << p.transpose();
        }
    }
}

TEST(FieldIndex, copiesAndMovesKeepWorking)
{
    testing::FarmFieldSpec spec;
    spec.rows = 8;
    auto made = FieldModel::fromRows(farmRows(spec), FieldParams{});
    ASSERT_TRUE(made.has_value());
    auto original = std::make_unique<FieldModel>(std::move(*made));
    const Eigen::Vector2d onBed(3.597 * 3, 50.0), inHeadland(10.0, 103.0);
    const FieldModel copy = *original;
    FieldModel moved = std::move(*original);
    original.reset();  // the copies own what they need
    EXPECT_EQ(copy.bedAt(onBed), 3);
    EXPECT_EQ(moved.bedAt(onBed), 3);
    EXPECT_NEAR(copy.boundaryClearance(inHeadland), 2.0, 1e-9);
    EXPECT_EQ(moved.boundaryClearance(inHeadland), copy.boundaryClearance(inHeadland));
    EXPECT_EQ(copy.bedsNear(Eigen::AlignedBox2d(onBed, onBed)), std::vector<int>{3});
    FieldModel assigned;
    assigned = copy;
    EXPECT_EQ(assigned.bedAt(onBed), 3);

    const FieldModel empty;
    EXPECT_EQ(empty.bedAt(onBed), -1);
    EXPECT_TRUE(empty.bedsNear(Eigen::AlignedBox2d(onBed, onBed)).empty());
    EXPECT_EQ(empty.boundaryClearance(onBed), -std::numeric_limits<double>::infinity());
    EXPECT_FALSE(empty.insideField(onBed));
}

}  // namespace
}  // namespace sp
