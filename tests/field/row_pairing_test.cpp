#include "field/row_pairing.h"

#include "../support/farm_field.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <random>
#include <set>
#include <utility>

namespace sp {
namespace {

using testing::FarmFieldSpec;
using testing::farmLocalAnchors;
using testing::SurveyOrder;

std::string text(const Error& e)
{
    return e.toString().toStdString();
}

LocalAnchor at(double x, double y, const QString& name, int rowFeature = -1)
{
    return LocalAnchor{Eigen::Vector2d(x, y), name, QStringLiteral("test.csv:%1").arg(name), rowFeature};
}

/// The rows as unordered name pairs {smaller, larger}.
std::set<std::pair<QString, QString>> undirected(const RowPairing& p)
{
    std::set<std::pair<QString, QString>> out;
    for (const Row& r : p.rows)
        out.insert(std::minmax(r.startName, r.endName));
    return out;
}

/// Rows ordered across the field: their mid-points' projections across the rows are monotone.
void expectOrderedAcross(const RowPairing& p)
{
    ASSERT_GE(p.rows.size(), 1u);
    const Eigen::Vector2d along = (p.rows.front().end - p.rows.front().start).normalized();
    const Eigen::Vector2d across(-along.y(), along.x());
    std::vector<double> keys;
    for (const Row& r : p.rows)
        keys.push_back(across.dot(0.5 * (r.start + r.end)));
    const bool up = std::is_sorted(keys.begin(), keys.end());
    const bool down = std::is_sorted(keys.rbegin(), keys.rend());
    EXPECT_TRUE(up || down);
}

double distanceToRow(const Eigen::Vector2d& p, const Row& r)
{
    const Eigen::Vector2d d = r.end - r.start;
    const double t = std::clamp((p - r.start).dot(d) / d.squaredNorm(), 0.0, 1.0);
    return (r.start + t * d - p).norm();
}

/// Row 1 is the outer row nearest the first anchor given.
void expectRow1NearestTheFirstAnchor(const RowPairing& p, const std::vector<LocalAnchor>& anchors)
{
    const Eigen::Vector2d first = anchors.front().position;
    EXPECT_LE(distanceToRow(first, p.rows.front()), distanceToRow(first, p.rows.back()));
}

/// Every row starts on the same headland as row 1.
void expectStartsOnOneHeadland(const RowPairing& p)
{
    const Eigen::Vector2d d1 = p.rows.front().end - p.rows.front().start;
    for (const Row& r : p.rows)
        EXPECT_GT((r.end - r.start).dot(d1), 0.0) << r.startName.toStdString();
}

/// The same field's anchors renamed "q<k>" by their position in the list, so that only the
/// geometry can pair them.
std::vector<LocalAnchor> anonymous(std::vector<LocalAnchor> anchors)
{
    for (std::size_t i = 0; i < anchors.size(); ++i)
        anchors[i].name = QStringLiteral("q%1").arg(i + 1);
    return anchors;
}

/// The row pairs of a generated field, by the generator's names, mapped through renaming.
std::set<std::pair<QString, QString>> expectedPairs(const std::vector<LocalAnchor>& original,
                                                    const std::vector<LocalAnchor>& renamed)
{
    std::map<QString, QString> to;
    for (std::size_t i = 0; i < original.size(); ++i)
        to[original[i].name] = renamed[i].name;
    std::set<std::pair<QString, QString>> out;
    for (const LocalAnchor& a : original)
        if (a.name.endsWith(u's'))
            out.insert(std::minmax(to[a.name], to[a.name.chopped(1) + u'e']));
    return out;
}

// --- parseRowEndName ---------------------------------------------------------------------------

TEST(RowEndName, recognisesTheDocumentedMarkers)
{
    struct Case {
        const char* name;
        const char* row;
        int end;
        bool directed;
    };
    const Case cases[] = {
        {"r3s", "r#3", 0, true},
        {"r3e", "r#3", 1, true},
        {"R03 S", "r#3", 0, true},
        {"R03 E", "r#3", 1, true},
        {"row3-start", "row#3", 0, true},
        {"row3-end", "row#3", 1, true},
        {"Row 12 begin", "row#12", 0, true},
        {"3a", "#3", 0, false},
        {"3b", "#3", 1, false},
        {"3-1", "#3", 0, false},
        {"3-2", "#3", 1, false},
        {"B2R7_e", "b2r#7", 1, true},
        {"r10.end", "r#10", 1, true},
    };
    for (const Case& c : cases) {
        const auto n = parseRowEndName(QString::fromLatin1(c.name));
        ASSERT_TRUE(n) << c.name;
        EXPECT_EQ(n->row, QString::fromLatin1(c.row)) << c.name;
        EXPECT_EQ(n->end, c.end) << c.name;
        EXPECT_EQ(n->marksDirection, c.directed) << c.name;
    }
}

TEST(RowEndName, otherNamesMarkNothing)
{
    for (const char* name : {"p1", "p9", "A12", "31", "3", "r3", "r3x", "s3", "start", "", "row-3-12", "r3 north"})
        EXPECT_FALSE(parseRowEndName(QString::fromLatin1(name))) << name;
}

// --- driving order -----------------------------------------------------------------------------

TEST(PairRows, drivingIsConsecutivePairsAsListed)
{
    const auto anchors = farmLocalAnchors(FarmFieldSpec{.rows = 8, .rowLengthM = 60.0});
    auto p = pairRows(anchors, AnchorOrder::Driving);
    ASSERT_TRUE(p) << text(p.error());
    auto rows = rowsFromAnchors(anchors);
    ASSERT_TRUE(rows);
    ASSERT_EQ(p->rows.size(), rows->size());
    for (std::size_t k = 0; k < rows->size(); ++k) {
        EXPECT_EQ(p->rows[k].start, (*rows)[k].start);
        EXPECT_EQ(p->rows[k].end, (*rows)[k].end);
        EXPECT_EQ(p->anchorIndex[k][0], static_cast<int>(2 * k));
        EXPECT_EQ(p->anchorIndex[k][1], static_cast<int>(2 * k + 1));
    }
    EXPECT_EQ(p->lines[1], QStringLiteral("row 2: r2e -> r2s"));
}

TEST(PairRows, drivingKeepsRowsFromAnchorsErrors)
{
    auto anchors = farmLocalAnchors(FarmFieldSpec{.rows = 2, .rowLengthM = 60.0});
    anchors.pop_back();
    auto p = pairRows(anchors, AnchorOrder::Driving);
    auto rows = rowsFromAnchors(anchors);
    ASSERT_FALSE(p);
    ASSERT_FALSE(rows);
    EXPECT_EQ(p.error().toString(), rows.error().toString());
}

// --- every survey order gives the same rows ----------------------------------------------------

struct FarmCase {
    int rows;
    SurveyOrder order;
};

class FarmOrders : public ::testing::TestWithParam<FarmCase> { };

TEST_P(FarmOrders, namedAnchorsGiveTheSameRowsInEveryOrder)
{
    const FarmCase c = GetParam();
    const auto anchors =
        farmLocalAnchors(FarmFieldSpec{.rows = c.rows, .rowLengthM = c.rows == 8 ? 60.0 : 100.0, .order = c.order});
    auto p = pairRows(anchors, AnchorOrder::Geometry);
    ASSERT_TRUE(p) << text(p.error());
    ASSERT_EQ(p->rows.size(), static_cast<std::size_t>(c.rows));
    // The names say start and end: every row runs from r<k>s to r<k>e, rows numbered from the
    // outer row nearest the first anchor.
    const bool fromWest = p->rows.front().startName == u"r1s";
    for (int k = 0; k < c.rows; ++k) {
        const int n = fromWest ? k + 1 : c.rows - k;
        const Row& r = p->rows[static_cast<std::size_t>(k)];
        EXPECT_EQ(r.startName, QStringLiteral("r%1s").arg(n));
        EXPECT_EQ(r.endName, QStringLiteral("r%1e").arg(n));
        EXPECT_EQ(anchors[static_cast<std::size_t>(p->anchorIndex[static_cast<std::size_t>(k)][0])].name, r.startName);
        EXPECT_EQ(p->lines[k], QStringLiteral("row %1: r%2s -> r%2e").arg(k + 1).arg(n));
    }
    if (c.order != SurveyOrder::Shuffled) {
        EXPECT_TRUE(fromWest);  // the file starts with r1s
    }
    expectRow1NearestTheFirstAnchor(*p, anchors);
    expectOrderedAcross(*p);
}

TEST_P(FarmOrders, anonymousAnchorsArePairedByGeometry)
{
    const FarmCase c = GetParam();
    const auto original =
        farmLocalAnchors(FarmFieldSpec{.rows = c.rows, .rowLengthM = c.rows == 8 ? 60.0 : 100.0, .order = c.order});
    const auto anchors = anonymous(original);
    auto p = pairRows(anchors, AnchorOrder::Geometry);
    ASSERT_TRUE(p) << text(p.error());
    EXPECT_EQ(undirected(*p), expectedPairs(original, anchors));
    expectOrderedAcross(*p);
    expectStartsOnOneHeadland(*p);
    // Row 1 is the outer row nearest the first anchor, and its start is its end nearest to it.
    expectRow1NearestTheFirstAnchor(*p, anchors);
    const Eigen::Vector2d first = anchors.front().position;
    EXPECT_LE((p->rows.front().start - first).norm(), (p->rows.front().end - first).norm());
}

INSTANTIATE_TEST_SUITE_P(Farms, FarmOrders,
                         ::testing::Values(FarmCase{8, SurveyOrder::Driving}, FarmCase{8, SurveyOrder::Edges},
                                           FarmCase{8, SurveyOrder::Shuffled}, FarmCase{50, SurveyOrder::Driving},
                                           FarmCase{50, SurveyOrder::Edges}, FarmCase{50, SurveyOrder::Shuffled},
                                           FarmCase{300, SurveyOrder::Driving}, FarmCase{300, SurveyOrder::Edges},
                                           FarmCase{300, SurveyOrder::Shuffled}));

TEST(PairRows, allThreeOrdersGiveIdenticalRows)
{
    for (int rows : {8, 50, 300}) {
        std::vector<RowPairing> results;
        for (SurveyOrder order : {SurveyOrder::Driving, SurveyOrder::Edges, SurveyOrder::Shuffled}) {
            const auto anchors = farmLocalAnchors(FarmFieldSpec{.rows = rows, .order = order, .seed = 3});
            auto p = pairRows(anchors, AnchorOrder::Geometry);
            ASSERT_TRUE(p) << text(p.error());
            // Number from the west whatever the first anchor was, to compare.
            if (p->rows.front().startName != u"r1s")
                std::reverse(p->rows.begin(), p->rows.end());
            results.push_back(std::move(*p));
        }
        for (std::size_t k = 0; k < results[0].rows.size(); ++k)
            for (const RowPairing& r : results) {
                EXPECT_EQ(r.rows[k].start, results[0].rows[k].start) << rows << " rows, row " << k + 1;
                EXPECT_EQ(r.rows[k].end, results[0].rows[k].end) << rows << " rows, row " << k + 1;
            }
    }
}

TEST(PairRows, seededRandomPermutationsWithSurveyNoise)
{
    for (unsigned seed = 1; seed <= 40; ++seed) {
        std::mt19937 rng(seed);
        const int rows = std::uniform_int_distribution<int>(2, 40)(rng);
        // Rows stay at least 22 m long: 30 m and more, staggered by at most 0.2 m per row shorter.
        FarmFieldSpec spec{.rows = rows,
                           .rowLengthM = std::uniform_real_distribution<double>(30.0, 150.0)(rng),
                           .order = SurveyOrder::Shuffled,
                           .noiseM = 0.02,
                           .staggerM = std::uniform_real_distribution<double>(-0.2, 0.5)(rng),
                           .seed = seed};
        const auto original = farmLocalAnchors(spec);
        const auto anchors = anonymous(original);
        auto p = pairRows(anchors, AnchorOrder::Geometry);
        ASSERT_TRUE(p) << "seed " << seed << ": " << text(p.error());
        EXPECT_EQ(undirected(*p), expectedPairs(original, anchors)) << "seed " << seed;
        expectOrderedAcross(*p);
        expectStartsOnOneHeadland(*p);
        // The names too, in a random order.
        auto named = pairRows(original, AnchorOrder::Geometry);
        ASSERT_TRUE(named) << "seed " << seed << ": " << text(named.error());
        for (const Row& r : named->rows)
            EXPECT_EQ(r.endName, r.startName.chopped(1) + u'e');
    }
}

// --- names ----------------------------------------------------------------------------------

TEST(PairRows, namesInAnyStyleAndOrderPairAndDirectTheRows)
{
    // Rows 3.6 m apart and only 4 m long: the names pair them, whatever the geometry says.
    std::vector<LocalAnchor> anchors = {
        at(7.2, 4.0, QStringLiteral("row3-end")), at(0.0, 0.0, QStringLiteral("R01 S")),
        at(3.6, 0.0, QStringLiteral("2b")),       at(7.2, 0.0, QStringLiteral("row3-start")),
        at(3.6, 4.0, QStringLiteral("2a")),       at(0.0, 4.0, QStringLiteral("R01 E")),
    };
    auto p = pairRows(anchors, AnchorOrder::Geometry);
    ASSERT_TRUE(p) << text(p.error());
    ASSERT_EQ(p->rows.size(), 3u);
    // Row 1 is the outer row nearest the first anchor (row3-end); its names give its direction.
    EXPECT_EQ(p->lines, (QStringList{QStringLiteral("row 1: row3-start -> row3-end"), QStringLiteral("row 2: 2b -> 2a"),
                                     QStringLiteral("row 3: R01 S -> R01 E")}));
    // "2a"/"2b" only pair: row 2's start is on the headland of row 1's start.
    EXPECT_EQ(p->anchorIndex[1], (std::array<int, 2>{2, 4}));
}

TEST(PairRows, namesThatMarkStartFollowTheNamesEvenWhenAlternating)
{
    auto anchors = farmLocalAnchors(FarmFieldSpec{.rows = 4, .rowLengthM = 60.0});
    // Name the row ends in driving order: the start of row 2 is in the north.
    for (std::size_t i = 0; i < anchors.size(); ++i)
        anchors[i].name =
            QStringLiteral("r%1%2").arg(i / 2 + 1).arg(i % 2 == 0 ? QStringLiteral("s") : QStringLiteral("e"));
    auto p = pairRows(anchors, AnchorOrder::Geometry);
    ASSERT_TRUE(p) << text(p.error());
    for (std::size_t k = 0; k < 4; ++k) {
        EXPECT_EQ(p->anchorIndex[k][0], static_cast<int>(2 * k));
        EXPECT_EQ(p->anchorIndex[k][1], static_cast<int>(2 * k + 1));
    }
}

TEST(PairRows, duplicateNamesAreNamed)
{
    auto anchors = farmLocalAnchors(FarmFieldSpec{.rows = 4, .rowLengthM = 60.0});
    anchors[4].name = QStringLiteral("r2s");  // was r3s: now two anchors claim row 2's start
    auto p = pairRows(anchors, AnchorOrder::Geometry);
    ASSERT_FALSE(p);
    EXPECT_TRUE(p.error().message.contains(QStringLiteral("r2s (farm.csv:5) and r2s (farm.csv:6)"))) << text(p.error());
    EXPECT_EQ(p.error().file, QStringLiteral("farm.csv"));
    EXPECT_EQ(p.error().line, 6);
    EXPECT_EQ(p.error().feature, QStringLiteral("r2s"));
}

TEST(PairRows, aNamedStartWithoutItsEndIsNamed)
{
    auto anchors = farmLocalAnchors(FarmFieldSpec{.rows = 8, .rowLengthM = 60.0, .order = SurveyOrder::Shuffled});
    std::erase_if(anchors, [](const LocalAnchor& a) { return a.name == u"r7e"; });
    auto p = pairRows(anchors, AnchorOrder::Geometry);
    ASSERT_FALSE(p);
    EXPECT_TRUE(p.error().message.startsWith(QStringLiteral("r7s has no end: no anchor lies across the field from it")))
        << text(p.error());
    EXPECT_EQ(p.error().feature, QStringLiteral("r7s"));
}

TEST(PairRows, anExtraAnchorNearANamedEndIsASecondCandidate)
{
    auto anchors = farmLocalAnchors(FarmFieldSpec{.rows = 20, .order = SurveyOrder::Edges});
    const auto r12e =
        std::find_if(anchors.begin(), anchors.end(), [](const LocalAnchor& a) { return a.name == u"r12e"; });
    ASSERT_NE(r12e, anchors.end());
    LocalAnchor extra = *r12e;
    extra.name = QStringLiteral("r12x");
    extra.position += Eigen::Vector2d(0.3, -0.25);
    anchors.push_back(extra);
    auto p = pairRows(anchors, AnchorOrder::Geometry);
    ASSERT_FALSE(p);
    EXPECT_TRUE(p.error().message.startsWith(
        QStringLiteral("r12e and r12x are both candidates for the end of the row starting at r12s")))
        << text(p.error());
}

// --- rows drawn as lines -------------------------------------------------------------------------

TEST(PairRows, lineFeaturesAreRowsFromFirstToLastVertex)
{
    // Three rows drawn as lines, listed in no order, the west one drawn north to south; and a
    // fourth row of two points paired by geometry only.
    std::vector<LocalAnchor> anchors = {
        at(3.6, 0.0, QStringLiteral("b start"), 1),  at(3.6, 50.0, QStringLiteral("b end"), 1),
        at(0.0, 50.0, QStringLiteral("a start"), 0), at(0.0, 0.0, QStringLiteral("a end"), 0),
        at(7.2, 0.0, QStringLiteral("c start"), 2),  at(7.2, 50.0, QStringLiteral("c end"), 2),
        at(10.8, 50.0, QStringLiteral("p1")),        at(10.8, 0.0, QStringLiteral("p2")),
    };
    auto p = pairRows(anchors, AnchorOrder::Geometry);
    ASSERT_TRUE(p) << text(p.error());
    // Row 1 is the west row, the outer one nearest the first anchor (b start); the lines give
    // their rows' directions, and p1/p2's start is on the headland of row 1's start (north).
    EXPECT_EQ(p->lines,
              (QStringList{QStringLiteral("row 1: a start -> a end"), QStringLiteral("row 2: b start -> b end"),
                           QStringLiteral("row 3: c start -> c end"), QStringLiteral("row 4: p1 -> p2")}))
        << p->lines.join(u"; ").toStdString();
    EXPECT_EQ(p->anchorIndex[0], (std::array<int, 2>{2, 3}));
}

TEST(PairRows, lineRowsAndTheSameFieldAsPointsGiveTheSameRows)
{
    const auto points = farmLocalAnchors(FarmFieldSpec{.rows = 50, .order = SurveyOrder::Shuffled});
    std::vector<LocalAnchor> lines;
    int feature = 0;
    for (const LocalAnchor& a : points) {
        if (!a.name.endsWith(u's'))
            continue;
        const auto e = std::find_if(points.begin(), points.end(),
                                    [&](const LocalAnchor& b) { return b.name == a.name.chopped(1) + u'e'; });
        lines.push_back(LocalAnchor{a.position, a.name.chopped(1) + QStringLiteral(" start"), a.source, feature});
        lines.push_back(LocalAnchor{e->position, a.name.chopped(1) + QStringLiteral(" end"), e->source, feature});
        ++feature;
    }
    auto fromPoints = pairRows(points, AnchorOrder::Geometry);
    auto fromLines = pairRows(lines, AnchorOrder::Geometry);
    ASSERT_TRUE(fromPoints && fromLines);
    ASSERT_EQ(fromPoints->rows.size(), fromLines->rows.size());
    // Row 1 is the outer row nearest each list's first anchor: number both from the west.
    for (RowPairing* p : {&*fromPoints, &*fromLines})
        if (p->rows.front().start.x() > p->rows.back().start.x())
            std::reverse(p->rows.begin(), p->rows.end());
    for (std::size_t k = 0; k < fromPoints->rows.size(); ++k) {
        EXPECT_EQ(fromPoints->rows[k].start, fromLines->rows[k].start) << "row " << k + 1;
        EXPECT_EQ(fromPoints->rows[k].end, fromLines->rows[k].end) << "row " << k + 1;
        EXPECT_EQ(fromPoints->rows[k].startName.chopped(1) + QStringLiteral(" start"), fromLines->rows[k].startName);
    }
}

// --- shapes ------------------------------------------------------------------------------------

TEST(PairRows, staggeredEndsAndUnequalLengths)
{
    // North ends staggered 1.5 m per row and every third row 30 m shorter.
    std::vector<LocalAnchor> original;
    for (int k = 0; k < 30; ++k) {
        const double x = 3.597 * k;
        const double north = 80.0 + 1.5 * k - (k % 3 == 0 ? 30.0 : 0.0);
        original.push_back(at(x, 0.0, QStringLiteral("r%1s").arg(k + 1)));
        original.push_back(at(x + 0.2, north, QStringLiteral("r%1e").arg(k + 1)));
    }
    std::mt19937 rng(11);
    std::shuffle(original.begin(), original.end(), rng);
    const auto anchors = anonymous(original);
    auto p = pairRows(anchors, AnchorOrder::Geometry);
    ASSERT_TRUE(p) << text(p.error());
    EXPECT_EQ(undirected(*p), expectedPairs(original, anchors));
    expectOrderedAcross(*p);
    expectStartsOnOneHeadland(*p);
}

TEST(PairRows, fanShapedRows)
{
    // Rows spreading from 3.6 m apart in the south to 6 m apart in the north (0.8 degrees more
    // per row), surveyed edge by edge, the north edge backwards.
    std::vector<LocalAnchor> original;
    for (int k = 0; k < 25; ++k)
        original.push_back(at(3.6 * k, 0.0, QStringLiteral("r%1s").arg(k + 1)));
    for (int k = 24; k >= 0; --k)
        original.push_back(at(6.0 * k, 100.0, QStringLiteral("r%1e").arg(k + 1)));
    const auto anchors = anonymous(original);
    auto p = pairRows(anchors, AnchorOrder::Geometry);
    ASSERT_TRUE(p) << text(p.error());
    EXPECT_EQ(undirected(*p), expectedPairs(original, anchors));
    EXPECT_EQ(p->lines.front(), QStringLiteral("row 1: q1 -> q50"));
    expectStartsOnOneHeadland(*p);
}

TEST(PairRows, namesForSomeRowsAndGeometryForTheRest)
{
    const auto original =
        farmLocalAnchors(FarmFieldSpec{.rows = 10, .rowLengthM = 60.0, .order = SurveyOrder::Shuffled});
    auto anchors = original;
    for (std::size_t i = 0; i < anchors.size(); ++i)
        if (anchors[i].name.mid(1).chopped(1).toInt() > 4)
            anchors[i].name = QStringLiteral("q%1").arg(i + 1);
    auto p = pairRows(anchors, AnchorOrder::Geometry);
    ASSERT_TRUE(p) << text(p.error());
    EXPECT_EQ(undirected(*p), expectedPairs(original, anchors));
    expectOrderedAcross(*p);
}

TEST(PairRows, oneRow)
{
    const std::vector<LocalAnchor> anchors = {at(0.0, 30.0, QStringLiteral("p1")), at(0.0, 0.0, QStringLiteral("p2"))};
    auto p = pairRows(anchors, AnchorOrder::Geometry);
    ASSERT_TRUE(p) << text(p.error());
    EXPECT_EQ(p->lines, QStringList{QStringLiteral("row 1: p1 -> p2")});
}

TEST(PairRows, thePapersTwoRowsPairByGeometry)
{
    // The demo's anchors (local frame, READING-NOTES §1): rows 4.43 m long, 3.597 m apart.
    const std::vector<LocalAnchor> anchors = {
        at(4.2990, 0.2982, QStringLiteral("p1")), at(4.2990, 4.7273, QStringLiteral("p3")),
        at(7.8963, 4.7178, QStringLiteral("p7")), at(7.8963, 0.2886, QStringLiteral("p9"))};
    auto p = pairRows(anchors, AnchorOrder::Geometry);
    ASSERT_TRUE(p) << text(p.error());
    EXPECT_EQ(p->lines, (QStringList{QStringLiteral("row 1: p1 -> p3"), QStringLiteral("row 2: p9 -> p7")}));
}

// --- what is refused ---------------------------------------------------------------------------

TEST(PairRows, aMissingEndIsNamedFromTheGeometry)
{
    const auto original = farmLocalAnchors(FarmFieldSpec{.rows = 12, .rowLengthM = 60.0, .order = SurveyOrder::Edges});
    auto anchors = anonymous(original);
    // Remove row 5's north end (r5e, listed after the 12 south ends).
    const auto r5e =
        std::find_if(original.begin(), original.end(), [](const LocalAnchor& a) { return a.name == u"r5e"; });
    const auto r5s =
        std::find_if(original.begin(), original.end(), [](const LocalAnchor& a) { return a.name == u"r5s"; });
    const QString startName = anchors[static_cast<std::size_t>(r5s - original.begin())].name;
    anchors.erase(anchors.begin() + (r5e - original.begin()));
    auto p = pairRows(anchors, AnchorOrder::Geometry);
    ASSERT_FALSE(p);
    EXPECT_TRUE(
        p.error().message.startsWith(startName + QStringLiteral(" has no end: no anchor lies across the field")))
        << text(p.error());
    EXPECT_TRUE(p.error().message.contains(QStringLiteral("has 12 anchors"))) << text(p.error());
    EXPECT_EQ(p.error().feature, startName);
}

TEST(PairRows, aMissingOuterEndIsTheOneWithNoAnchorAcross)
{
    // With row 8's end missing, leaving out r1s and pairing the rest one row over is just as
    // smooth as leaving out r8s, but its rows are slanted and longer: r8s (q8) is named.
    auto anchors =
        anonymous(farmLocalAnchors(FarmFieldSpec{.rows = 8, .rowLengthM = 60.0, .order = SurveyOrder::Edges}));
    anchors.pop_back();  // r8e
    auto p = pairRows(anchors, AnchorOrder::Geometry);
    ASSERT_FALSE(p);
    EXPECT_TRUE(p.error().message.startsWith(QStringLiteral("q8 has no end"))) << text(p.error());
}

TEST(PairRows, anExtraAnchorNearAnEndIsASecondCandidateByGeometry)
{
    auto anchors = anonymous(farmLocalAnchors(FarmFieldSpec{.rows = 20, .order = SurveyOrder::Edges}));
    // q32 is r12e (edges order: 20 south ends, then the north ends from r1e).
    LocalAnchor extra = anchors[31];
    extra.name = QStringLiteral("x");
    extra.position += Eigen::Vector2d(0.4, 0.1);
    anchors.push_back(extra);
    auto p = pairRows(anchors, AnchorOrder::Geometry);
    ASSERT_FALSE(p);
    EXPECT_TRUE(p.error().message.startsWith(
        QStringLiteral("q32 and x are both candidates for the end of the row starting at q12")))
        << text(p.error());
}

TEST(PairRows, swappedNamesMakeCrossingRows)
{
    auto anchors = farmLocalAnchors(FarmFieldSpec{.rows = 6, .rowLengthM = 60.0, .order = SurveyOrder::Edges});
    for (LocalAnchor& a : anchors) {
        if (a.name == u"r3e")
            a.name = QStringLiteral("r4e");
        else if (a.name == u"r4e")
            a.name = QStringLiteral("r3e");
    }
    auto p = pairRows(anchors, AnchorOrder::Geometry);
    ASSERT_FALSE(p);
    // Both rows have the same mid-point: which is numbered first is a tie.
    EXPECT_TRUE(p.error().message.contains(QStringLiteral("(r3s -> r3e)"))) << text(p.error());
    EXPECT_TRUE(p.error().message.contains(QStringLiteral("(r4s -> r4e)"))) << text(p.error());
    EXPECT_TRUE(p.error().message.contains(QStringLiteral(" cross each other"))) << text(p.error());
}

TEST(PairRows, farFromParallelNeighboursAreRefused)
{
    // Row 2's north end surveyed 11 m east of where it belongs: 28.8 degrees off its neighbours,
    // and its mid-point now east of row 3's, so it is numbered row 3.
    std::vector<LocalAnchor> anchors;
    for (int k = 0; k < 4; ++k) {
        anchors.push_back(at(3.6 * k, 0.0, QStringLiteral("r%1s").arg(k + 1)));
        anchors.push_back(at(3.6 * k, 20.0, QStringLiteral("r%1e").arg(k + 1)));
    }
    anchors[3].position = Eigen::Vector2d(3.6 + 11.0, 20.0);  // r2e
    auto p = pairRows(anchors, AnchorOrder::Geometry);
    ASSERT_FALSE(p);
    EXPECT_TRUE(p.error().message.contains(
        QStringLiteral("Neighbouring rows 2 (r3s -> r3e) and 3 (r2s -> r2e) differ in direction by 28.8 degrees")))
        << text(p.error());
}

TEST(PairRows, aSquareOfFourAnchorsIsAmbiguous)
{
    const std::vector<LocalAnchor> anchors = {at(0.0, 0.0, QStringLiteral("p1")), at(3.6, 0.0, QStringLiteral("p2")),
                                              at(3.6, 3.62, QStringLiteral("p3")), at(0.0, 3.61, QStringLiteral("p4"))};
    auto p = pairRows(anchors, AnchorOrder::Geometry);
    ASSERT_FALSE(p);
    EXPECT_TRUE(p.error().message.contains(QStringLiteral("do not fall into two headland edges"))) << text(p.error());
}

TEST(PairRows, twoBlocksOfRowsAreRefused)
{
    // Two blocks of four 10 m rows, one 39 m east of the other: the widest gap splits the blocks,
    // not the headlands; the "rows" between them lie on one another.
    std::vector<LocalAnchor> anchors;
    for (int b = 0; b < 2; ++b)
        for (int k = 0; k < 4; ++k) {
            const double x = b * 50.0 + 3.6 * k;
            anchors.push_back(at(x, 0.0, QStringLiteral("q%1").arg(anchors.size() + 1)));
            anchors.push_back(at(x, 10.0, QStringLiteral("q%1").arg(anchors.size() + 1)));
        }
    auto p = pairRows(anchors, AnchorOrder::Geometry);
    ASSERT_FALSE(p);
    EXPECT_TRUE(p.error().message.contains(QStringLiteral("cross each other"))) << text(p.error());
    EXPECT_FALSE(p.error().feature.isEmpty());
}

TEST(PairRows, zeroLengthRowAndNonFiniteAnchor)
{
    std::vector<LocalAnchor> anchors = {at(0.0, 0.0, QStringLiteral("r1s")), at(0.0, 0.0005, QStringLiteral("r1e"))};
    auto p = pairRows(anchors, AnchorOrder::Geometry);
    ASSERT_FALSE(p);
    EXPECT_TRUE(p.error().message.contains(QStringLiteral("zero length"))) << text(p.error());
    anchors[1].position.x() = std::numeric_limits<double>::quiet_NaN();
    p = pairRows(anchors, AnchorOrder::Geometry);
    ASSERT_FALSE(p);
    EXPECT_EQ(p.error().feature, QStringLiteral("r1e"));
}

}  // namespace
}  // namespace sp
