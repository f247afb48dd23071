#include "field/row.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>

namespace sp {
namespace {

LocalAnchor anchor(double x, double y, const char* name, const char* source)
{
    return {Eigen::Vector2d(x, y), QString::fromLatin1(name), QString::fromLatin1(source)};
}

TEST(Row, headingIsDirectionOfTravel)
{
    Row up{{4.299, 0.2982}, {4.299, 4.7273}, {}, {}, {}, {}};
    EXPECT_NEAR(up.heading(), std::numbers::pi / 2.0, 1e-12);
    EXPECT_NEAR(up.length(), 4.7273 - 0.2982, 1e-12);
    Row down{{7.8963, 4.7178}, {7.8963, 0.2886}, {}, {}, {}, {}};
    EXPECT_NEAR(down.heading(), -std::numbers::pi / 2.0, 1e-12);
    Row west{{0.0, 0.0}, {-3.0, 0.0}, {}, {}, {}, {}};
    EXPECT_NEAR(std::abs(west.heading()), std::numbers::pi, 1e-12);
    Row diagonal{{1.0, 1.0}, {2.0, 2.0}, {}, {}, {}, {}};
    EXPECT_NEAR(diagonal.heading(), std::numbers::pi / 4.0, 1e-12);
}

TEST(RowsFromAnchors, pairsInDrivingOrder)
{
    const LocalAnchor a[] = {anchor(4.299, 0.2982, "p1", "a.csv:2"), anchor(4.299, 4.7273, "p3", "a.csv:3"),
                             anchor(7.8963, 4.7178, "p7", "a.csv:4"), anchor(7.8963, 0.2886, "p9", "a.csv:5")};
    const auto rows = rowsFromAnchors(a);
    ASSERT_TRUE(rows.has_value()) << rows.error().toString().toStdString();
    ASSERT_EQ(rows->size(), 2u);
    EXPECT_EQ((*rows)[0].startName, QStringLiteral("p1"));
    EXPECT_EQ((*rows)[0].endName, QStringLiteral("p3"));
    EXPECT_EQ((*rows)[1].startName, QStringLiteral("p7"));
    EXPECT_EQ((*rows)[1].endSource, QStringLiteral("a.csv:5"));
    EXPECT_EQ((*rows)[1].start, Eigen::Vector2d(7.8963, 4.7178));
    EXPECT_EQ((*rows)[1].end, Eigen::Vector2d(7.8963, 0.2886));
}

TEST(RowsFromAnchors, fewerThanTwoAnchorsFails)
{
    EXPECT_FALSE(rowsFromAnchors({}).has_value());
    const LocalAnchor one[] = {anchor(0, 0, "p1", "a.csv:2")};
    const auto r = rowsFromAnchors(one);
    ASSERT_FALSE(r.has_value());
    EXPECT_EQ(r.error().kind, Error::Kind::Invalid);
    EXPECT_TRUE(r.error().message.contains(QStringLiteral("1 given"))) << r.error().message.toStdString();
}

TEST(RowsFromAnchors, oddCountNamesTheLoneAnchorAndItsSource)
{
    const LocalAnchor a[] = {anchor(0, 0, "p1", "anchors.csv:2"), anchor(0, 10, "p3", "anchors.csv:3"),
                             anchor(3.6, 10, "p7", "anchors.csv:4")};
    const auto r = rowsFromAnchors(a);
    ASSERT_FALSE(r.has_value());
    EXPECT_EQ(r.error().feature, QStringLiteral("p7"));
    EXPECT_EQ(r.error().file, QStringLiteral("anchors.csv"));
    EXPECT_EQ(r.error().line, 4);
    EXPECT_TRUE(r.error().message.contains(QStringLiteral("p7")));
    EXPECT_TRUE(r.error().message.contains(QStringLiteral("row 2")));
    EXPECT_EQ(r.error().toString().left(16), QStringLiteral("anchors.csv:4: p"));

    // A source without a line number is kept whole.
    const LocalAnchor g[] = {anchor(0, 0, "a", "track.gpx: waypoint 1"), anchor(0, 10, "b", "track.gpx: waypoint 2"),
                             anchor(3.6, 10, "c", "track.gpx: waypoint 3")};
    const auto rg = rowsFromAnchors(g);
    ASSERT_FALSE(rg.has_value());
    EXPECT_EQ(rg.error().file, QStringLiteral("track.gpx: waypoint 3"));
    EXPECT_EQ(rg.error().line, -1);
    EXPECT_EQ(rg.error().feature, QStringLiteral("c"));
}

TEST(RowsFromAnchors, zeroLengthRowFails)
{
    const LocalAnchor a[] = {anchor(0, 0, "p1", "a.csv:2"), anchor(0, 10, "p3", "a.csv:3"),
                             anchor(3.6, 10, "p7", "a.csv:4"), anchor(3.6, 10, "p9", "a.csv:5")};
    const auto r = rowsFromAnchors(a);
    ASSERT_FALSE(r.has_value());
    EXPECT_EQ(r.error().feature, QStringLiteral("p9"));
    EXPECT_EQ(r.error().line, 5);
    EXPECT_TRUE(r.error().message.contains(QStringLiteral("Row 2"))) << r.error().message.toStdString();
    EXPECT_TRUE(r.error().message.contains(QStringLiteral("p7")));
}

TEST(RowsFromAnchors, nonFiniteAnchorFails)
{
    const LocalAnchor a[] = {anchor(0, 0, "p1", "a.csv:2"),
                             anchor(std::numeric_limits<double>::quiet_NaN(), 10, "p3", "a.csv:3")};
    const auto r = rowsFromAnchors(a);
    ASSERT_FALSE(r.has_value());
    EXPECT_EQ(r.error().feature, QStringLiteral("p3"));
}

TEST(AnchorInputError, namesTheAnchorAndSplitsItsSource)
{
    const Error e = anchorInputError(anchor(1.0, 2.0, "r3s", "farm.csv:7"), QStringLiteral("r3s has no end."));
    EXPECT_EQ(e.kind, Error::Kind::Invalid);
    EXPECT_EQ(e.file, QStringLiteral("farm.csv"));
    EXPECT_EQ(e.line, 7);
    EXPECT_EQ(e.feature, QStringLiteral("r3s"));
    // The message names the anchor first: not "r3s: r3s has no end." (issue 11, item 4).
    EXPECT_EQ(e.toString(), QStringLiteral("farm.csv:7: r3s has no end."));
    const Error other = anchorInputError(anchor(1.0, 2.0, "r3s", "farm.csv:7"), QStringLiteral("duplicate of r4s."));
    EXPECT_EQ(other.toString(), QStringLiteral("farm.csv:7: r3s: duplicate of r4s."));
    // A name that only begins like the feature's is not it.
    const Error prefix = anchorInputError(anchor(1.0, 2.0, "r3", "farm.csv:7"), QStringLiteral("r3s is too close."));
    EXPECT_EQ(prefix.toString(), QStringLiteral("farm.csv:7: r3: r3s is too close."));
    // A source without a line number stays whole.
    const Error f = anchorInputError(anchor(1.0, 2.0, "row 1 end", "rows.kml: placemark 1 (row 1), last vertex"),
                                     QStringLiteral("x"));
    EXPECT_EQ(f.file, QStringLiteral("rows.kml: placemark 1 (row 1), last vertex"));
    EXPECT_EQ(f.line, -1);
}

}  // namespace
}  // namespace sp
