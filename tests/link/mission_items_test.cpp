#include "link/mavlink_parser.h"
#include "link/mission_items.h"
#include "link/mission_server.h"
#include "link/mission_transfer.h"

#include "../control/reverse_path.h"
#include "geo/crs.h"
#include "mission/demo.h"

#include <gtest/gtest.h>

#include <QRegularExpression>

#include <memory>

#include <cmath>
#include <random>

namespace sp::mavlink {
namespace {

CubicSpline randomSpline(std::uint32_t seed, int knots)
{
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> step(0.5, 3.0);
    std::uniform_real_distribution<double> turn(-1.2, 1.2);
    std::uniform_real_distribution<double> time(2.0, 10.0);
    std::vector<Eigen::Vector2d> p{Eigen::Vector2d::Zero()};
    std::vector<double> T;
    double heading = 0.0;
    for (int i = 1; i < knots; ++i) {
        heading += turn(rng);
        p.push_back(p.back() + step(rng) * Eigen::Vector2d(std::cos(heading), std::sin(heading)));
        T.push_back(time(rng));
    }
    auto s = CubicSpline::fitClamped(p, T, Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero());
    EXPECT_TRUE(s.has_value());
    return *s;
}

const LocalFrame kDemoFrame{Projected{209516.828, 2505192.376}};

// The bound, proved by a check 20x denser than the sampler's: the true distance of the spline to
// each chord is at most the dense maximum plus half its spacing, tolerance / 400.
void expectWithinTolerance(const CubicSpline& spline, const PathSampling& s, double tol)
{
    ASSERT_GE(s.times.size(), 2u);
    EXPECT_DOUBLE_EQ(s.times.front(), 0.0);
    EXPECT_DOUBLE_EQ(s.times.back(), spline.duration());
    for (std::size_t i = 0; i + 1 < s.times.size(); ++i) {
        ASSERT_LT(s.times[i], s.times[i + 1]);
        const double dense = chordDeviation(spline, s.times[i], s.times[i + 1], tol / 200.0);
        EXPECT_LE(dense + tol / 400.0, tol) << "leg " << i;
    }
    EXPECT_LE(s.maxDeviationM, tol);
}

TEST(MissionItems, PolylineStaysWithinTheToleranceOfTheDemoSpline)
{
    auto m = demoMission();
    ASSERT_TRUE(m) << m.error().toString().toStdString();
    for (double tol : {0.005, 0.02, 0.1}) {
        const PathSampling s = samplePath(m->path.spline, tol);
        expectWithinTolerance(m->path.spline, s, tol);
    }
}

TEST(MissionItems, PolylineStaysWithinTheToleranceOfRandomSplines)
{
    for (std::uint32_t seed = 1; seed <= 6; ++seed) {
        const CubicSpline spline = randomSpline(seed, 8);
        const PathSampling s = samplePath(spline, 0.02);
        expectWithinTolerance(spline, s, 0.02);
    }
}

TEST(MissionItems, NoSampleCanBeDropped)
{
    // Local minimality: the chord that skips any one interior sample leaves the tolerance.
    for (std::uint32_t seed = 1; seed <= 6; ++seed) {
        const CubicSpline spline = randomSpline(seed, 6);
        const double tol = 0.02;
        const PathSampling s = samplePath(spline, tol);
        for (std::size_t i = 1; i + 1 < s.times.size(); ++i)
            EXPECT_GT(chordDeviation(spline, s.times[i - 1], s.times[i + 1], tol / 10.0), 0.95 * tol)
                << "seed " << seed << ", sample " << i;
    }
}

TEST(MissionItems, NoMoreSamplesThanTheOptimumOnAGrid)
{
    // Exact minimum by dynamic programming over 100 candidate times, with the same admissibility
    // test; the greedy sampler may use any time, so it must never need more.
    for (std::uint32_t seed = 21; seed <= 24; ++seed) {
        const CubicSpline spline = randomSpline(seed, 4);
        const double tol = 0.02;
        const int n = 100;
        std::vector<double> grid(n + 1);
        for (int i = 0; i <= n; ++i)
            grid[static_cast<std::size_t>(i)] = spline.duration() * i / n;
        std::vector<int> best(n + 1, 1 << 20);
        best[0] = 1;
        for (int j = 1; j <= n; ++j)
            for (int i = j - 1; i >= 0; --i) {
                const double d = chordDeviation(spline, grid[static_cast<std::size_t>(i)],
                                                grid[static_cast<std::size_t>(j)], tol / 10.0, 0.95 * tol);
                if (d <= 0.95 * tol)
                    best[static_cast<std::size_t>(j)] = std::min(best[static_cast<std::size_t>(j)], best[static_cast<std::size_t>(i)] + 1);
            }
        const PathSampling s = samplePath(spline, tol);
        EXPECT_LE(static_cast<int>(s.times.size()), best[static_cast<std::size_t>(n)]) << "seed " << seed;
    }
}

TEST(MissionItems, StraightPathIsTwoWaypointsAndOneSpeed)
{
    const std::vector<Eigen::Vector2d> p = {{0, 0}, {3, 1}, {9, 3}, {12, 4}};
    const std::vector<double> T = {10, 15, 8};
    auto spline = CubicSpline::fitClamped(p, T, Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero());
    ASSERT_TRUE(spline);
    auto items = itemsFromSpline(*spline, kDemoFrame, kEpsgTwd97Tm2);
    ASSERT_TRUE(items) << items.error().toString().toStdString();
    EXPECT_EQ(items->waypoints, 2);
    EXPECT_EQ(items->speedChanges, 1);
    ASSERT_EQ(items->items.size(), 4u);
    EXPECT_EQ(items->items[2].command, MavCmd::DoChangeSpeed);
    EXPECT_NEAR(items->items[2].param2, std::hypot(12.0, 4.0) / 33.0, 1e-3);
}

TEST(MissionItems, DemoItemsHomeWaypointsAndSpeeds)
{
    auto m = demoMission();
    ASSERT_TRUE(m);
    auto items = missionToItems(*m);
    ASSERT_TRUE(items) << items.error().toString().toStdString();
    const auto& it = items->items;
    ASSERT_GE(it.size(), 4u);
    EXPECT_EQ(static_cast<int>(it.size()), 1 + items->waypoints + items->speedChanges);
    EXPECT_LE(static_cast<int>(it.size()), 700);

    // Home and the first waypoint are the path's first point: p1 in WGS-84.
    auto crs = CrsTransformer::forEpsg(kEpsgTwd97Tm2);
    ASSERT_TRUE(crs);
    auto g = crs->inverse(m->frame().toProjected(m->path.points.front().position));
    ASSERT_TRUE(g);
    for (int i : {0, 1}) {
        EXPECT_EQ(it[static_cast<std::size_t>(i)].command, MavCmd::NavWaypoint);
        EXPECT_EQ(it[static_cast<std::size_t>(i)].frame, MavFrame::GlobalRelativeAltInt);
        EXPECT_EQ(it[static_cast<std::size_t>(i)].x, static_cast<std::int32_t>(std::lround(g->latDeg * 1e7)));
        EXPECT_EQ(it[static_cast<std::size_t>(i)].y, static_cast<std::int32_t>(std::lround(g->lonDeg * 1e7)));
    }
    EXPECT_EQ(it.back().command, MavCmd::NavWaypoint);

    double commanded = -1.0;
    for (std::size_t i = 0; i < it.size(); ++i) {
        EXPECT_EQ(it[i].seq, i);
        EXPECT_EQ(it[i].autocontinue, 1);
        EXPECT_EQ(it[i].current, 0);
        if (it[i].command == MavCmd::DoChangeSpeed) {
            EXPECT_EQ(it[i].frame, MavFrame::Mission);
            EXPECT_EQ(it[i].param1, 1.0F);  // SPEED_TYPE_GROUNDSPEED
            EXPECT_EQ(it[i].param3, -1.0F);
            EXPECT_GE(it[i].param2, 0.05F);
            EXPECT_LT(it[i].param2, 1.0F);
            if (commanded >= 0.0) {
                EXPECT_GT(std::abs(it[i].param2 - commanded), 0.05);
            }
            commanded = it[i].param2;
            EXPECT_EQ(it[i - 1].command, MavCmd::NavWaypoint);  // a speed change follows a waypoint
        } else {
            // Waypoints near the experiment site (22.6 N, 120.6 E).
            EXPECT_NEAR(it[i].x / 1e7, 22.64, 0.05);
            EXPECT_NEAR(it[i].y / 1e7, 120.60, 0.05);
            EXPECT_EQ(it[i].z, 0.0F);
        }
    }
    EXPECT_GE(items->speedChanges, 1);
    // Figures for docs/robot-link.md.
    std::printf("demo at 0.02 m: %zu items (%d waypoints, %d speed changes), max deviation %.4f m\n", it.size(),
                items->waypoints, items->speedChanges, items->sampling.maxDeviationM);
}

TEST(MissionItems, SpeedChangesEnteringAndLeavingATurn)
{
    // A 10 m row at 0.5 m/s, a half circle of radius 1.5 m at about 0.2 m/s, a row back at 0.5 m/s.
    std::vector<Eigen::Vector2d> p = {{0, 0}, {5, 0}, {10, 0}};
    std::vector<double> T = {10, 10};
    for (int k = 1; k <= 6; ++k) {
        const double a = -M_PI / 2 + M_PI * k / 6;
        p.emplace_back(10 + 1.5 * std::cos(a), 1.5 + 1.5 * std::sin(a));
        T.push_back(M_PI * 1.5 / 6 / 0.2);
    }
    p.emplace_back(5, 3);
    p.emplace_back(0, 3);
    T.push_back(10);
    T.push_back(10);
    auto spline = CubicSpline::fitClamped(p, T, Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero());
    ASSERT_TRUE(spline);
    auto items = itemsFromSpline(*spline, kDemoFrame, kEpsgTwd97Tm2);
    ASSERT_TRUE(items) << items.error().toString().toStdString();
    std::vector<float> speeds;
    for (const MissionItemInt& it : items->items)
        if (it.command == MavCmd::DoChangeSpeed)
            speeds.push_back(it.param2);
    ASSERT_GE(speeds.size(), 3u);
    const auto [lo, hi] = std::minmax_element(speeds.begin(), speeds.end());
    EXPECT_NEAR(*hi, 0.5, 0.08);
    EXPECT_LT(*lo, 0.3);
}

TEST(MissionItems, TooManyItemsNamesTheCountAndAToleranceThatFits)
{
    auto m = demoMission();
    ASSERT_TRUE(m);
    MissionItemsOptions o;
    o.itemLimit = 12;
    auto items = missionToItems(*m, o);
    ASSERT_FALSE(items);
    const QString msg = items.error().message;
    std::printf("%s\n", qPrintable(msg));  // quoted in docs/robot-link.md
    EXPECT_TRUE(msg.contains(QStringLiteral("limit of 12 items"))) << msg.toStdString();
    EXPECT_TRUE(msg.contains(QStringLiteral("0.020 m"))) << msg.toStdString();
    const auto match = QRegularExpression(QStringLiteral("a tolerance of ([0-9.]+) m would fit \\(([0-9]+) items\\)")).match(msg);
    ASSERT_TRUE(match.hasMatch()) << msg.toStdString();
    o.chordToleranceM = match.captured(1).toDouble();
    auto fits = missionToItems(*m, o);
    ASSERT_TRUE(fits) << fits.error().toString().toStdString();
    EXPECT_LE(static_cast<int>(fits->items.size()), 12);
    EXPECT_EQ(static_cast<int>(fits->items.size()), match.captured(2).toInt());
    // One millimetre less would not have fitted (the suggestion is the smallest in mm).
    o.chordToleranceM -= 0.001;
    EXPECT_FALSE(missionToItems(*m, o).has_value());
}

TEST(MissionItems, InvalidOptionsAndEmptyPathAreErrors)
{
    auto m = demoMission();
    ASSERT_TRUE(m);
    MissionItemsOptions o;
    o.chordToleranceM = 0.0;
    EXPECT_FALSE(missionToItems(*m, o));
    o = {};
    o.itemLimit = 2;
    EXPECT_FALSE(missionToItems(*m, o));
    auto empty = itemsFromSpline(CubicSpline{}, kDemoFrame, kEpsgTwd97Tm2);
    ASSERT_FALSE(empty);
    EXPECT_TRUE(empty.error().message.contains(QStringLiteral("no path")));
}

}  // namespace
}  // namespace sp::mavlink

namespace sp::mavlink {
namespace {

TEST(MissionItems, DemoMissionUploadsToTheServerAndVerifies)
{
    // The whole chain in memory: mission -> items -> frames -> parser -> server -> read-back.
    auto m = demoMission();
    ASSERT_TRUE(m);
    auto items = missionToItems(*m);
    ASSERT_TRUE(items);
    FrameEncoder groundEnc(255, 190);
    FrameEncoder robotEnc(1, 1);
    MavlinkParser groundParser;
    MavlinkParser robotParser;
    std::int64_t now = 0;
    std::unique_ptr<MissionUploader> up;
    MissionServer server({}, [&](const Message& msg) {
        groundParser.feed(encodeMessage(robotEnc, msg), [&](const Frame& f) {
            if (auto d = decodeMessage(f))
                up->handle(*d, f.sysid, f.compid);
        });
    });
    up = std::make_unique<MissionUploader>(items->items, TransferConfig{}, [&](const Message& msg) {
        robotParser.feed(encodeMessage(groundEnc, msg), [&](const Frame& f) {
            if (auto d = decodeMessage(f))
                server.handle(*d, f.sysid, f.compid);
        });
    }, [&] { return now; });
    up->start();
    while (!up->finished() && now < 100000) {
        now += 10;
        up->poll();
    }
    ASSERT_TRUE(up->result());
    EXPECT_TRUE(up->result()->verified) << up->result()->reason.toStdString();
    ASSERT_EQ(server.mission().size(), items->items.size());
    for (std::size_t i = 0; i < items->items.size(); ++i)
        EXPECT_TRUE(sameMissionItem(server.mission()[i], items->items[i])) << "item " << i;
}

// Reverse legs (docs/robot-link.md, "Reverse legs"): the forward-reverse-forward path of
// tests/control/reverse_path.h, 5 m north-east of the demo frame's origin.
struct ReverseItems {
    test::ReversePath path;
    MissionItems items;
};

ReverseItems reverseItems(const std::vector<bool>& flip = {})
{
    ReverseItems r{test::reversePath(0.3, {5.0, 5.0}, 0.3), {}};
    std::vector<bool> reverse = r.path.reverse;
    for (std::size_t i = 0; i < flip.size() && i < reverse.size(); ++i)
        reverse[i] = flip[i];
    auto items = itemsFromSpline(r.path.spline, kDemoFrame, kEpsgTwd97Tm2, {}, reverse);
    EXPECT_TRUE(items) << items.error().toString().toStdString();
    if (items)
        r.items = *items;
    return r;
}

// Each DO_SET_REVERSE: (the sampling time of the waypoint it follows, its param1).
std::vector<std::pair<double, float>> reverseCommands(const MissionItems& items)
{
    std::vector<std::pair<double, float>> out;
    int waypoint = -1;  // index into the sampling times; item 0 (home) is not one of them
    for (std::size_t i = 1; i < items.items.size(); ++i) {
        const MissionItemInt& it = items.items[i];
        if (it.command == MavCmd::NavWaypoint) {
            ++waypoint;
        } else if (it.command == MavCmd::DoSetReverse) {
            EXPECT_EQ(items.items[i - 1].command, MavCmd::NavWaypoint) << "item " << i;
            EXPECT_EQ(it.frame, MavFrame::Mission);
            EXPECT_EQ(it.param2, 0.0F);
            EXPECT_EQ(it.param3, 0.0F);
            EXPECT_EQ(it.param4, 0.0F);
            EXPECT_EQ(it.x, 0);
            EXPECT_EQ(it.y, 0);
            EXPECT_EQ(it.z, 0.0F);
            EXPECT_EQ(it.autocontinue, 1);
            out.emplace_back(items.sampling.times[static_cast<std::size_t>(waypoint)], it.param1);
        }
    }
    return out;
}

TEST(MissionItems, ReverseLegStartsAndEndsWithDoSetReverseOnItsCusps)
{
    const ReverseItems r = reverseItems();
    EXPECT_EQ(static_cast<int>(MavCmd::DoSetReverse), 194);  // common.xml MAV_CMD_DO_SET_REVERSE
    const auto cmds = reverseCommands(r.items);
    ASSERT_EQ(cmds.size(), 2u);
    EXPECT_EQ(r.items.directionChanges, 2);
    // The cusps are waypoints, and the direction changes there: 1 = reverse, then 0 = forward.
    EXPECT_EQ(cmds[0].first, r.path.cuspTimes[0]);
    EXPECT_EQ(cmds[0].second, 1.0F);
    EXPECT_EQ(cmds[1].first, r.path.cuspTimes[1]);
    EXPECT_EQ(cmds[1].second, 0.0F);
    expectWithinTolerance(r.path.spline, r.items.sampling, 0.02);
    // Speeds stay positive; the direction is DO_SET_REVERSE's.
    for (const MissionItemInt& it : r.items.items) {
        if (it.command == MavCmd::DoChangeSpeed) {
            EXPECT_GT(it.param2, 0.0F);
        }
    }
    for (std::size_t i = 0; i < r.items.items.size(); ++i)
        EXPECT_EQ(r.items.items[i].seq, i);
    EXPECT_EQ(static_cast<int>(r.items.items.size()),
              1 + r.items.waypoints + r.items.speedChanges + r.items.directionChanges);
}

TEST(MissionItems, PathStartingOrEndingBackwardsSetsTheDirectionAtItsEnds)
{
    // Backwards first: DO_SET_REVERSE 1 after the first waypoint (the start).
    const ReverseItems first = reverseItems({true, true, true, true, true, true, true, true, true});
    const auto a = reverseCommands(first.items);
    ASSERT_FALSE(a.empty());
    EXPECT_EQ(a.front().first, 0.0);
    EXPECT_EQ(a.front().second, 1.0F);
    // Backwards last: the robot is handed back driving forwards after the last waypoint.
    std::vector<bool> flip = test::reversePath(0.3, {5.0, 5.0}, 0.3).reverse;
    const std::size_t lastLeg = static_cast<std::size_t>(
        std::find(flip.rbegin(), flip.rend(), true) - flip.rbegin());  // segments of the last leg
    for (std::size_t i = flip.size() - lastLeg; i < flip.size(); ++i)
        flip[i] = true;
    const ReverseItems last = reverseItems(flip);
    const auto b = reverseCommands(last.items);
    ASSERT_FALSE(b.empty());
    EXPECT_EQ(b.back().first, last.path.spline.duration());
    EXPECT_EQ(b.back().second, 0.0F);
    EXPECT_EQ(last.items.items.back().command, MavCmd::DoSetReverse);
}

TEST(MissionItems, ForwardPathsHaveNoDoSetReverse)
{
    auto m = demoMission();
    ASSERT_TRUE(m);
    auto items = missionToItems(*m);
    ASSERT_TRUE(items);
    EXPECT_EQ(items->directionChanges, 0);
    EXPECT_TRUE(reverseCommands(*items).empty());
    const std::vector<bool> allForward(m->path.spline.segmentCount(), false);
    auto same = itemsFromSpline(m->path.spline, m->frame(), *m->settings.epsg, {}, allForward);
    ASSERT_TRUE(same);
    ASSERT_EQ(same->items.size(), items->items.size());
}

TEST(MissionItems, ReverseItemsUploadToTheServerAndVerify)
{
    const ReverseItems r = reverseItems();
    FrameEncoder groundEnc(255, 190);
    FrameEncoder robotEnc(1, 1);
    MavlinkParser groundParser;
    MavlinkParser robotParser;
    std::int64_t now = 0;
    std::unique_ptr<MissionUploader> up;
    MissionServer server({}, [&](const Message& msg) {
        groundParser.feed(encodeMessage(robotEnc, msg), [&](const Frame& f) {
            if (auto d = decodeMessage(f))
                up->handle(*d, f.sysid, f.compid);
        });
    });
    up = std::make_unique<MissionUploader>(r.items.items, TransferConfig{}, [&](const Message& msg) {
        robotParser.feed(encodeMessage(groundEnc, msg), [&](const Frame& f) {
            if (auto d = decodeMessage(f))
                server.handle(*d, f.sysid, f.compid);
        });
    }, [&] { return now; });
    up->start();
    while (!up->finished() && now < 100000) {
        now += 10;
        up->poll();
    }
    ASSERT_TRUE(up->result());
    EXPECT_TRUE(up->result()->verified) << up->result()->reason.toStdString();
    ASSERT_EQ(server.mission().size(), r.items.items.size());
    int reverse = 0;
    for (std::size_t i = 0; i < r.items.items.size(); ++i) {
        EXPECT_TRUE(sameMissionItem(server.mission()[i], r.items.items[i])) << "item " << i;
        reverse += server.mission()[i].command == MavCmd::DoSetReverse ? 1 : 0;
    }
    EXPECT_EQ(reverse, 2);
}

}  // namespace
}  // namespace sp::mavlink
