#include "link/mission_server.h"
#include "link/mission_transfer.h"

#include "link_harness.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <map>
#include <random>

namespace sp::mavlink {
namespace {

using test::Faults;
using test::Link;

std::vector<MissionItemInt> makeItems(int n, std::uint32_t seed)
{
    std::mt19937 rng(seed);
    std::vector<MissionItemInt> items;
    for (int i = 0; i < n; ++i) {
        MissionItemInt it;
        it.seq = static_cast<std::uint16_t>(i);
        if (i > 1 && i % 7 == 0) {
            it.command = MavCmd::DoChangeSpeed;
            it.frame = MavFrame::Mission;
            it.param1 = 1.0F;
            it.param2 = 0.3F + 0.01F * static_cast<float>(rng() % 20);
            it.param3 = -1.0F;
        } else {
            it.x = 226450000 + static_cast<std::int32_t>(rng() % 100000);
            it.y = 1206050000 + static_cast<std::int32_t>(rng() % 100000);
        }
        items.push_back(it);
    }
    return items;
}

bool sameMission(const std::vector<MissionItemInt>& a, const std::vector<MissionItemInt>& b)
{
    if (a.size() != b.size())
        return false;
    for (std::size_t i = 0; i < a.size(); ++i)
        if (!sameMissionItem(a[i], b[i]))
            return false;
    return true;
}

struct UploadRun {
    TransferResult result;
    std::vector<MissionItemInt> robotMission;
    std::vector<std::pair<std::int64_t, std::string>> groundSent;
    std::vector<std::string> robotSent;
    double budget = 0.0;
};

/// Fires once, when `when(server, names of the messages the robot sent)` first holds: the robot
/// reboots (MissionServer::reboot).
using RebootWhen = std::function<bool(const MissionServer&, const std::vector<std::string>&)>;

struct Scenario {
    Faults up;
    Faults down;
    MissionServerConfig server;
    TransferConfig config;
    std::vector<RebootWhen> reboots;            // in order, each once
    std::function<bool(const Message&)> dropDown;  // robot -> ground messages lost on purpose
    bool noRobot = false;
    std::optional<int> cutAfterItems;  // the port vanishes after the robot got this many items
    std::function<void(Message&)> tamperDown;  // edits robot -> ground messages
};

UploadRun runUpload(const std::vector<MissionItemInt>& items, const Scenario& s, std::uint32_t seed)
{
    Link link(s.up, s.down, seed);
    UploadRun run;
    MissionServer server(s.server, [&](const Message& m) {
        Message copy = m;
        if (s.tamperDown)
            s.tamperDown(copy);
        run.robotSent.emplace_back(messageName(copy));
        if (!s.dropDown || !s.dropDown(copy))
            link.sendFromRobot(copy);
    });
    const TransferConfig cfg = s.config;
    MissionUploader up(items, cfg, [&](const Message& m) {
        run.groundSent.emplace_back(link.now, messageName(m));
        link.sendFromGround(m);
    }, [&] { return link.now; });
    link.onRobot = [&](const Message& m, std::uint8_t sys, std::uint8_t comp) {
        if (!s.noRobot)
            server.handle(m, sys, comp);
    };
    link.onGround = [&](const Message& m, std::uint8_t sys, std::uint8_t comp) { up.handle(m, sys, comp); };
    run.budget = MissionUploader::budgetSeconds(static_cast<int>(items.size()), cfg);
    const std::uint64_t crcBefore = link.groundParser.stats().crcErrors;
    up.start();
    bool cut = false;
    std::size_t nextReboot = 0;
    while (!up.finished() && link.now < static_cast<std::int64_t>(run.budget * 1000.0) + 60000) {
        link.advance(5);
        if (nextReboot < s.reboots.size() && s.reboots[nextReboot](server, run.robotSent)) {
            ++nextReboot;
            server.reboot();
        }
        up.setCrcErrors(static_cast<int>(link.groundParser.stats().crcErrors - crcBefore));
        if (s.cutAfterItems && !cut && server.itemsReceived() >= *s.cutAfterItems) {
            cut = true;
            link.cut();
            up.abort(QStringLiteral("The serial port disappeared during the upload."));
        }
        up.poll();
    }
    EXPECT_TRUE(up.finished()) << "seed " << seed;
    if (up.result())
        run.result = *up.result();
    run.robotMission = server.mission();
    return run;
}

std::vector<MissionItemInt> asSent(std::vector<MissionItemInt> items)
{
    for (auto& it : items) {
        it.targetSystem = 1;
        it.targetComponent = 1;
    }
    return items;
}

TEST(MissionTransfer, CleanLinkUploadsReadsBackAndVerifies)
{
    const auto items = makeItems(25, 1);
    const UploadRun run = runUpload(items, {}, 1);
    EXPECT_TRUE(run.result.verified) << run.result.reason.toStdString();
    EXPECT_EQ(run.result.resultName(), QStringLiteral("verified"));
    EXPECT_EQ(run.result.items, 25);
    EXPECT_EQ(run.result.retries, 0);
    EXPECT_EQ(run.result.crcErrors, 0);
    EXPECT_TRUE(sameMission(run.robotMission, items));
    EXPECT_FALSE(run.result.reason.isEmpty());

    // Exactly the mission protocol: COUNT, an ITEM_INT per request, then the read-back.
    std::vector<std::string> expectedGround = {"MISSION_COUNT"};
    std::vector<std::string> expectedRobot;
    for (int i = 0; i < 25; ++i) {
        expectedRobot.emplace_back("MISSION_REQUEST_INT");
        expectedGround.emplace_back("MISSION_ITEM_INT");
    }
    expectedRobot.emplace_back("MISSION_ACK");
    expectedGround.emplace_back("MISSION_REQUEST_LIST");
    expectedRobot.emplace_back("MISSION_COUNT");
    for (int i = 0; i < 25; ++i) {
        expectedGround.emplace_back("MISSION_REQUEST_INT");
        expectedRobot.emplace_back("MISSION_ITEM_INT");
    }
    expectedGround.emplace_back("MISSION_ACK");
    std::vector<std::string> ground;
    for (const auto& [t, name] : run.groundSent)
        ground.push_back(name);
    EXPECT_EQ(ground, expectedGround);
    EXPECT_EQ(run.robotSent, expectedRobot);
}

TEST(MissionTransfer, NoAnswerResendsCountEvery1500MsFiveTimesThenFails)
{
    Scenario s;
    s.noRobot = true;
    const UploadRun run = runUpload(makeItems(10, 2), s, 2);
    EXPECT_FALSE(run.result.verified);
    EXPECT_TRUE(run.result.reason.contains(QStringLiteral("did not answer the mission count"))) << run.result.reason.toStdString();
    EXPECT_EQ(run.result.retries, 5);
    ASSERT_EQ(run.groundSent.size(), 6u);
    for (std::size_t i = 0; i < 6; ++i) {
        EXPECT_EQ(run.groundSent[i].second, "MISSION_COUNT");
        EXPECT_EQ(run.groundSent[i].first, static_cast<std::int64_t>(1500 * i));
    }
    EXPECT_DOUBLE_EQ(run.result.seconds, 9.0);
}

TEST(MissionTransfer, ItemIsResentEvery250MsWhenTheNextRequestDoesNotCome)
{
    // A robot that requests item 0 once and then falls silent.
    std::int64_t now = 0;
    std::vector<std::pair<std::int64_t, Message>> sent;
    MissionUploader up(makeItems(5, 3), {}, [&](const Message& m) { sent.emplace_back(now, m); }, [&] { return now; });
    up.start();
    MissionRequestInt r;
    r.seq = 0;
    r.targetSystem = 255;
    r.targetComponent = 190;
    now = 100;
    up.handle(r, 1, 1);
    while (!up.finished() && now < 100000) {
        now += 1;
        up.poll();
    }
    ASSERT_TRUE(up.result());
    EXPECT_FALSE(up.result()->verified);
    EXPECT_TRUE(up.result()->reason.contains(QStringLiteral("stopped requesting items after item 0 of 5")))
        << up.result()->reason.toStdString();
    std::vector<std::int64_t> itemTimes;
    std::vector<std::int64_t> checkTimes;
    for (const auto& [t, m] : sent) {
        if (std::holds_alternative<MissionItemInt>(m))
            itemTimes.push_back(t);
        if (std::holds_alternative<MissionRequestList>(m))
            checkTimes.push_back(t);
    }
    EXPECT_EQ(itemTimes, (std::vector<std::int64_t>{100, 350, 600, 850, 1100, 1350}));
    // Then it asks whether the robot still holds the upload (it might have rebooted), 6 times.
    EXPECT_EQ(checkTimes, (std::vector<std::int64_t>{1600, 3100, 4600, 6100, 7600, 9100}));
    EXPECT_TRUE(up.result()->reason.contains(QStringLiteral("did not answer 6 mission list requests")))
        << up.result()->reason.toStdString();
    EXPECT_EQ(now, 10600);
    EXPECT_EQ(up.result()->retries, 10);
    EXPECT_EQ(up.result()->restarts, 0);
}

TEST(MissionTransfer, EveryErrorAckAbortsNamingItsResult)
{
    for (int r = 1; r < kMavMissionResultCount; ++r) {
        const auto result = static_cast<MavMissionResult>(r);
        for (std::optional<int> at : {std::optional<int>{}, std::optional<int>{4}}) {
            Scenario s;
            s.server.rejectWith = result;
            s.server.rejectAtItem = at;
            const UploadRun run = runUpload(makeItems(12, 4), s, static_cast<std::uint32_t>(r));
            EXPECT_FALSE(run.result.verified);
            EXPECT_EQ(run.result.rejection, result);
            EXPECT_TRUE(run.result.reason.contains(toString(result))) << run.result.reason.toStdString();
            EXPECT_TRUE(run.result.reason.contains(describe(result))) << run.result.reason.toStdString();
            EXPECT_TRUE(run.robotMission.empty());
        }
    }
}

TEST(MissionTransfer, ReadBackMismatchIsNotVerified)
{
    Scenario s;
    bool readBack = false;
    s.tamperDown = [&](Message& m) {
        if (std::holds_alternative<MissionCount>(m))
            readBack = true;
        if (auto* it = std::get_if<MissionItemInt>(&m); it && readBack && it->seq == 3)
            it->x += 1;
    };
    const UploadRun run = runUpload(makeItems(8, 5), s, 5);
    EXPECT_FALSE(run.result.verified);
    EXPECT_TRUE(run.result.reason.contains(QStringLiteral("Item 3 of 8 read back differs"))) << run.result.reason.toStdString();
    EXPECT_TRUE(run.result.reason.contains(QStringLiteral("latitude"))) << run.result.reason.toStdString();
}

TEST(MissionTransfer, TooLongForTheRobotIsNoSpace)
{
    Scenario s;
    s.server.capacity = 10;
    const UploadRun run = runUpload(makeItems(11, 6), s, 6);
    EXPECT_FALSE(run.result.verified);
    EXPECT_EQ(run.result.rejection, MavMissionResult::NoSpace);
}

TEST(MissionTransfer, CancelTellsTheRobotAndFails)
{
    Link link({}, {}, 7);
    MissionServer server({}, [&](const Message& m) { link.sendFromRobot(m); });
    MissionUploader up(makeItems(30, 7), {}, [&](const Message& m) { link.sendFromGround(m); }, [&] { return link.now; });
    link.onRobot = [&](const Message& m, std::uint8_t a, std::uint8_t b) { server.handle(m, a, b); };
    link.onGround = [&](const Message& m, std::uint8_t a, std::uint8_t b) { up.handle(m, a, b); };
    up.start();
    while (server.itemsReceived() < 5) {
        link.advance(5);
        up.poll();
    }
    EXPECT_TRUE(server.uploading());
    up.cancel();
    link.advance(5);
    ASSERT_TRUE(up.result());
    EXPECT_FALSE(up.result()->verified);
    EXPECT_EQ(up.result()->reason, QStringLiteral("The upload was cancelled."));
    EXPECT_FALSE(server.uploading());
    EXPECT_TRUE(server.mission().empty());
}

TEST(MissionServer, KeepsThePreviousMissionUntilANewOneIsComplete)
{
    const auto first = makeItems(6, 8);
    Scenario ok;
    Link link({}, {}, 8);
    MissionServer server({}, [&](const Message& m) { link.sendFromRobot(m); });
    link.onRobot = [&](const Message& m, std::uint8_t a, std::uint8_t b) { server.handle(m, a, b); };
    {
        MissionUploader up(first, {}, [&](const Message& m) { link.sendFromGround(m); }, [&] { return link.now; });
        link.onGround = [&](const Message& m, std::uint8_t a, std::uint8_t b) { up.handle(m, a, b); };
        up.start();
        while (!up.finished()) {
            link.advance(5);
            up.poll();
        }
        ASSERT_TRUE(up.result()->verified);
    }
    {
        MissionUploader up(makeItems(9, 9), {}, [&](const Message& m) { link.sendFromGround(m); }, [&] { return link.now; });
        link.onGround = [&](const Message& m, std::uint8_t a, std::uint8_t b) { up.handle(m, a, b); };
        up.start();
        while (server.itemsReceived() < 6 + 4) {
            link.advance(5);
            up.poll();
        }
        up.cancel();
        link.advance(5);
    }
    EXPECT_TRUE(sameMission(server.mission(), asSent(first)));
    // A zero count clears it.
    MissionCount zero;
    zero.targetSystem = 1;
    zero.targetComponent = 1;
    EXPECT_TRUE(server.handle(zero, 255, 190));
    EXPECT_TRUE(server.mission().empty());
    // Messages for another system are not ours.
    zero.targetSystem = 9;
    EXPECT_FALSE(server.handle(zero, 255, 190));
    EXPECT_FALSE(server.handle(Heartbeat{}, 255, 190));
}

// The fault matrix in memory: every run ends verified or failed with a reason within its budget,
// and verified only when the robot's mission equals the sent one.
struct Row {
    const char* name;
    Scenario scenario;
    int minVerified;  // of kRuns
};

TEST(MissionTransfer, FaultMatrixInMemory)
{
    constexpr int kRuns = 40;
    constexpr int kItems = 40;
    std::vector<Row> rows;
    rows.push_back({"clean", {}, kRuns});
    {
        Scenario s;
        s.up.dropFrame = s.down.dropFrame = 0.05;
        rows.push_back({"5% dropped frames", s, kRuns * 9 / 10});
    }
    {
        Scenario s;
        s.up.corruptByte = s.down.corruptByte = 0.01;
        rows.push_back({"1% corrupted bytes", s, 0});
    }
    {
        Scenario s;
        s.up.delayMs = s.down.delayMs = 300;
        rows.push_back({"300 ms delay each way", s, kRuns});
    }
    {
        Scenario s;
        s.server.rebootAfterItems = 20;
        rows.push_back({"reboot after 20 items", s, kRuns});  // each restarted once
    }
    {
        Scenario s;
        s.noRobot = true;
        rows.push_back({"no answer", s, 0});
    }
    {
        Scenario s;
        s.cutAfterItems = 15;
        rows.push_back({"port vanishes after 15 items", s, 0});
    }
    for (const Row& row : rows) {
        int verified = 0;
        int retries = 0;
        for (int r = 0; r < kRuns; ++r) {
            const auto seed = static_cast<std::uint32_t>(1000 + r);
            const auto items = makeItems(kItems, seed);
            const UploadRun run = runUpload(items, row.scenario, seed);
            EXPECT_FALSE(run.result.reason.isEmpty()) << row.name << ", seed " << seed;
            EXPECT_LE(run.result.seconds, run.budget) << row.name << ", seed " << seed;
            if (run.result.verified) {
                ++verified;
                EXPECT_TRUE(sameMission(run.robotMission, items)) << row.name << ", seed " << seed;
            }
            retries += run.result.retries;
        }
        EXPECT_GE(verified, row.minVerified) << row.name;
        if (row.minVerified == 0 && std::string(row.name) != "1% corrupted bytes") {
            EXPECT_EQ(verified, 0) << row.name;
        }
        std::printf("fault row \"%s\": %d of %d verified, %d retries in all\n", row.name, verified, kRuns, retries);
    }
}

}  // namespace
}  // namespace sp::mavlink

namespace sp::mavlink {
namespace {

TEST(MissionTransfer, HomeReplacedByTheRobotIsAcceptedOnlyWhenAskedFor)
{
    // ArduPilot answers item 0 with its own home position.
    Scenario s;
    s.tamperDown = [](Message& m) {
        if (auto* it = std::get_if<MissionItemInt>(&m); it && it->seq == 0)
            it->x += 250;
    };
    const auto items = makeItems(6, 40);
    const UploadRun strict = runUpload(items, s, 40);
    EXPECT_FALSE(strict.result.verified);
    EXPECT_TRUE(strict.result.reason.contains(QStringLiteral("Item 0 of 6"))) << strict.result.reason.toStdString();

    Link link({}, {}, 41);
    MissionServer server({}, [&](const Message& m) {
        Message copy = m;
        s.tamperDown(copy);
        link.sendFromRobot(copy);
    });
    TransferConfig cfg;
    cfg.compareHomePosition = false;
    MissionUploader up(items, cfg, [&](const Message& m) { link.sendFromGround(m); }, [&] { return link.now; });
    link.onRobot = [&](const Message& m, std::uint8_t a, std::uint8_t b) { server.handle(m, a, b); };
    link.onGround = [&](const Message& m, std::uint8_t a, std::uint8_t b) { up.handle(m, a, b); };
    up.start();
    while (!up.finished()) {
        link.advance(5);
        up.poll();
    }
    EXPECT_TRUE(up.result()->verified) << up.result()->reason.toStdString();
}

TEST(MissionTransfer, NoItemsFailsAtStart)
{
    std::int64_t now = 0;
    int sent = 0;
    MissionUploader up({}, {}, [&](const Message&) { ++sent; }, [&] { return now; });
    up.start();
    ASSERT_TRUE(up.result());
    EXPECT_FALSE(up.result()->verified);
    EXPECT_EQ(up.result()->reason, QStringLiteral("There are no mission items to upload."));
    EXPECT_EQ(sent, 0);
}

TEST(MissionTransfer, SixHundredItemsVerifyOnACleanAndALossyLink)
{
    const auto items = makeItems(600, 31);
    const UploadRun clean = runUpload(items, {}, 31);
    EXPECT_TRUE(clean.result.verified) << clean.result.reason.toStdString();
    EXPECT_TRUE(sameMission(clean.robotMission, items));
    Scenario lossy;
    lossy.up.dropFrame = lossy.down.dropFrame = 0.05;
    const UploadRun run = runUpload(items, lossy, 32);
    EXPECT_TRUE(run.result.verified) << run.result.reason.toStdString();
    EXPECT_GT(run.result.retries, 0);
    EXPECT_LE(run.result.seconds, run.budget);
}

}  // namespace
}  // namespace sp::mavlink

// A robot that reboots loses the upload (or the mission) and falls silent: the uploader checks with
// MISSION_REQUEST_LIST, sees that the robot no longer holds the upload, and starts again from
// MISSION_COUNT, at most TransferConfig::maxRestarts times.
namespace sp::mavlink {
namespace {

int countOf(const std::vector<std::string>& names, const std::string& name)
{
    return static_cast<int>(std::count(names.begin(), names.end(), name));
}

int groundSentCount(const UploadRun& run, const std::string& name)
{
    int n = 0;
    for (const auto& [t, m] : run.groundSent)
        n += m == name ? 1 : 0;
    return n;
}

RebootWhen afterItemsReceived(int items)
{
    return [items](const MissionServer& server, const std::vector<std::string>&) { return server.itemsReceived() >= items; };
}

/// Once the robot has sent `items` items on read-back.
RebootWhen afterItemsReadBack(int items)
{
    return [items](const MissionServer&, const std::vector<std::string>& sent) {
        return countOf(sent, "MISSION_ITEM_INT") >= items;
    };
}

TEST(MissionTransfer, RebootMidUploadRestartsFromCountAndVerifies)
{
    constexpr int kItems = 40;
    const auto items = makeItems(kItems, 50);
    // After the first item, early, in the middle, before the last and at the last (no ACK comes).
    for (int after : {1, 2, 13, 39, 40}) {
        Scenario s;
        s.server.rebootAfterItems = after;
        const UploadRun run = runUpload(items, s, static_cast<std::uint32_t>(after));
        EXPECT_TRUE(run.result.verified) << "reboot after " << after << ": " << run.result.reason.toStdString();
        EXPECT_EQ(run.result.restarts, 1) << after;
        EXPECT_TRUE(sameMission(run.robotMission, items)) << after;
        EXPECT_TRUE(run.result.reason.contains(QStringLiteral("after restarting the upload once"))) << run.result.reason.toStdString();
        EXPECT_TRUE(run.result.reason.contains(QStringLiteral("rebooted"))) << run.result.reason.toStdString();
        EXPECT_TRUE(run.result.reason.contains(QStringLiteral("after item %1 of 40").arg(after - 1)))
            << run.result.reason.toStdString();
        // Two uploads: the first up to the reboot, then the whole mission again, after one check.
        EXPECT_EQ(groundSentCount(run, "MISSION_COUNT"), 2) << after;
        EXPECT_EQ(groundSentCount(run, "MISSION_REQUEST_LIST"), 2) << after;  // the check, the read-back
        EXPECT_LE(run.result.seconds, run.budget) << after;
        EXPECT_EQ(run.budget, MissionUploader::budgetSeconds(kItems, TransferConfig{}));
    }
}

TEST(MissionTransfer, RebootDuringReadBackRestartsAndVerifies)
{
    constexpr int kItems = 30;
    const auto items = makeItems(kItems, 51);
    // Right after the ACK (the read-back COUNT is 0), and after 1, 17 and 29 items read back (the
    // next request is answered MAV_MISSION_INVALID_SEQUENCE, then the check finds no mission).
    std::vector<std::pair<const char*, RebootWhen>> cases;
    cases.emplace_back("after the ACK", [](const MissionServer&, const std::vector<std::string>& sent) {
        return countOf(sent, "MISSION_ACK") >= 1;
    });
    for (int k : {1, 17, 29})
        cases.emplace_back("during the read-back", afterItemsReadBack(k));
    for (const auto& [name, when] : cases) {
        Scenario s;
        s.reboots = {when};
        const UploadRun run = runUpload(items, s, 51);
        EXPECT_TRUE(run.result.verified) << name << ": " << run.result.reason.toStdString();
        EXPECT_EQ(run.result.restarts, 1) << name;
        EXPECT_TRUE(sameMission(run.robotMission, items)) << name;
        EXPECT_TRUE(run.result.reason.contains(QStringLiteral("mission was empty on read-back")))
            << run.result.reason.toStdString();
        EXPECT_EQ(groundSentCount(run, "MISSION_COUNT"), 2) << name;
        EXPECT_LE(run.result.seconds, run.budget) << name;
    }
}

TEST(MissionTransfer, MoreRebootsThanMaxRestartsFailNamingTheReboot)
{
    constexpr int kItems = 40;
    const auto items = makeItems(kItems, 52);
    Scenario twice;
    // At item 10 of the first upload and item 20 of the second (10 + 20 items received).
    twice.reboots = {afterItemsReceived(10), afterItemsReceived(30)};
    const UploadRun run = runUpload(items, twice, 52);
    EXPECT_FALSE(run.result.verified);
    EXPECT_EQ(run.result.resultName(), QStringLiteral("failed"));
    EXPECT_EQ(run.result.restarts, 1);
    EXPECT_TRUE(run.result.reason.contains(QStringLiteral("The robot appears to have rebooted again")))
        << run.result.reason.toStdString();
    EXPECT_TRUE(run.result.reason.contains(QStringLiteral("maxRestarts 1"))) << run.result.reason.toStdString();
    EXPECT_TRUE(run.robotMission.empty());
    EXPECT_LE(run.result.seconds, run.budget);
    EXPECT_EQ(groundSentCount(run, "MISSION_COUNT"), 2);

    // Allowed two restarts, the same robot is carried through.
    twice.config.maxRestarts = 2;
    const UploadRun two = runUpload(items, twice, 52);
    EXPECT_TRUE(two.result.verified) << two.result.reason.toStdString();
    EXPECT_EQ(two.result.restarts, 2);
    EXPECT_TRUE(two.result.reason.contains(QStringLiteral("after restarting the upload 2 times")))
        << two.result.reason.toStdString();
    EXPECT_TRUE(sameMission(two.robotMission, items));
    EXPECT_LE(two.result.seconds, two.budget);

    // With restarting off, one reboot fails, saying so.
    Scenario once;
    once.server.rebootAfterItems = 25;
    once.config.maxRestarts = 0;
    const UploadRun off = runUpload(items, once, 53);
    EXPECT_FALSE(off.result.verified);
    EXPECT_EQ(off.result.restarts, 0);
    EXPECT_TRUE(off.result.reason.contains(QStringLiteral("The robot appears to have rebooted:")))
        << off.result.reason.toStdString();
    EXPECT_TRUE(off.result.reason.contains(QStringLiteral("restarting the upload is off"))) << off.result.reason.toStdString();
    EXPECT_EQ(groundSentCount(off, "MISSION_COUNT"), 1);
}

TEST(MissionTransfer, ASilentRobotStillReceivingIsNotRestarted)
{
    // The robot's requests from item 5 on are lost, but it keeps the upload open: the check is
    // refused (MAV_MISSION_DENIED), and that is a failure of the link, not a reboot.
    Scenario s;
    s.dropDown = [](const Message& m) {
        const auto* r = std::get_if<MissionRequestInt>(&m);
        return r != nullptr && r->seq >= 5;
    };
    const UploadRun run = runUpload(makeItems(12, 54), s, 54);
    EXPECT_FALSE(run.result.verified);
    EXPECT_EQ(run.result.restarts, 0);
    EXPECT_EQ(run.result.rejection, MavMissionResult::Denied);
    EXPECT_TRUE(run.result.reason.contains(QStringLiteral("stopped requesting items after item 4 of 12")))
        << run.result.reason.toStdString();
    EXPECT_TRUE(run.result.reason.contains(QStringLiteral("still holds the upload open"))) << run.result.reason.toStdString();
    EXPECT_TRUE(run.result.reason.contains(QStringLiteral("MAV_MISSION_DENIED"))) << run.result.reason.toStdString();
    EXPECT_EQ(groundSentCount(run, "MISSION_COUNT"), 1);
}

TEST(MissionTransfer, LostFinalAckGoesOnToTheReadBack)
{
    // Every ACK of the upload is lost; the check finds the robot holding all the items.
    Scenario s;
    s.dropDown = [](const Message& m) { return std::holds_alternative<MissionAck>(m); };
    const auto items = makeItems(10, 55);
    const UploadRun run = runUpload(items, s, 55);
    EXPECT_TRUE(run.result.verified) << run.result.reason.toStdString();
    EXPECT_EQ(run.result.restarts, 0);
    EXPECT_EQ(groundSentCount(run, "MISSION_COUNT"), 1);
    EXPECT_TRUE(sameMission(run.robotMission, items));
}

TEST(MissionTransfer, RequestsAheadOfTheUploadAreIgnored)
{
    // The robot asks for item k + 1 only after item k, so a request further ahead is a late one from
    // an attempt before a restart, and is not answered.
    std::int64_t now = 0;
    std::vector<MissionItemInt> sentItems;
    MissionUploader up(makeItems(10, 56), {}, [&](const Message& m) {
        if (const auto* it = std::get_if<MissionItemInt>(&m))
            sentItems.push_back(*it);
    }, [&] { return now; });
    up.start();
    const auto request = [&](int seq) {
        MissionRequestInt r;
        r.seq = static_cast<std::uint16_t>(seq);
        up.handle(r, 1, 1);
    };
    request(0);
    request(5);
    request(1);
    ASSERT_EQ(sentItems.size(), 2U);
    EXPECT_EQ(sentItems[0].seq, 0);
    EXPECT_EQ(sentItems[1].seq, 1);
    EXPECT_EQ(up.progress().done, 1);
}

TEST(MissionTransfer, BudgetCoversEveryAttemptAndItsChecks)
{
    // 6 tries x (COUNT, 39 item waits, the ACK, REQUEST_LIST, 40 read-back items, two checks),
    // for the first attempt and the one restart.
    TransferConfig c;
    EXPECT_DOUBLE_EQ(MissionUploader::budgetSeconds(40, c), 2 * 6 * (5 * 1.5 + 79 * 0.25));
    c.maxRestarts = 0;
    EXPECT_DOUBLE_EQ(MissionUploader::budgetSeconds(40, c), 6 * (5 * 1.5 + 79 * 0.25));
    c.maxRestarts = 2;
    EXPECT_DOUBLE_EQ(MissionUploader::budgetSeconds(600, c), 3 * 6 * (5 * 1.5 + 1199 * 0.25));
}

}  // namespace
}  // namespace sp::mavlink
