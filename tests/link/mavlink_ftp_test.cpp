#include "link/mavlink_ftp.h"

#include "link_harness.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <random>
#include <string_view>

namespace sp::mavlink::ftp {
namespace {

using test::Faults;
using test::Link;

TEST(MavlinkFtp, PacketLayoutFollowsTheSpec)
{
    Packet p;
    p.seq = 0x0102;
    p.session = 3;
    p.opcode = Opcode::WriteFile;
    p.reqOpcode = Opcode::CreateFile;
    p.burstComplete = 1;
    p.offset = 0x0A0B0C0D;
    const std::array<std::uint8_t, 3> d = {7, 8, 9};
    p.setData(d);
    const auto b = p.encode();
    EXPECT_EQ(b[0], 0x02);
    EXPECT_EQ(b[1], 0x01);
    EXPECT_EQ(b[2], 3);
    EXPECT_EQ(b[3], 7);
    EXPECT_EQ(b[4], 3);
    EXPECT_EQ(b[5], 6);
    EXPECT_EQ(b[6], 1);
    EXPECT_EQ(b[7], 0);
    EXPECT_EQ(b[8], 0x0D);
    EXPECT_EQ(b[11], 0x0A);
    EXPECT_EQ(b[12], 7);
    EXPECT_EQ(b[14], 9);
    EXPECT_EQ(Packet::decode(b), p);
    EXPECT_EQ(kMaxData, 239u);
}

TEST(MavlinkFtp, Crc32StartsAtZeroWithoutFinalXor)
{
    // zlib's CRC-32 of "123456789" is 0xCBF43926 (init and final xor 0xFFFFFFFF); MAVLink's,
    // starting at 0 with no final xor, is 0x2DFD2D88 (computed with zlib, crc32(d, ~0) ^ ~0).
    constexpr std::string_view text = "123456789";
    const std::span<const std::uint8_t> d(reinterpret_cast<const std::uint8_t*>(text.data()), text.size());
    EXPECT_EQ(crc32(d), 0x2DFD2D88u);
    // Running CRC over two parts equals the CRC of the whole.
    EXPECT_EQ(crc32(d.subspan(4), crc32(d.first(4))), crc32(d));
    EXPECT_EQ(crc32({}), 0u);
}

Bytes randomContent(std::size_t n, std::uint32_t seed)
{
    std::mt19937 rng(seed);
    Bytes b(n);
    for (auto& x : b)
        x = static_cast<std::uint8_t>(rng());
    return b;
}

struct FtpRun {
    FtpResult result;
    std::optional<Bytes> robotFile;
    std::vector<Packet> commands;
};

struct FtpScenario {
    Faults up;
    Faults down;
    bool noRobot = false;
    std::optional<int> rebootAfterWrites;
    std::function<void(Packet&)> tamperCommand;
};

const QString kPath = QStringLiteral("/strippilot/mission.spmission");

FtpRun runFtp(const Bytes& content, const FtpScenario& s, std::uint32_t seed)
{
    Link link(s.up, s.down, seed);
    FtpRun run;
    FtpServer server({}, [&](const Message& m) { link.sendFromRobot(m); });
    FtpUploader up(kPath, content, {}, [&](const Message& m) {
        auto ftp = std::get<FileTransferProtocol>(m);
        Packet p = Packet::decode(ftp.payload);
        run.commands.push_back(p);
        if (s.tamperCommand) {
            s.tamperCommand(p);
            ftp.payload = p.encode();
        }
        link.sendFromGround(ftp);
    }, [&] { return link.now; });
    int writes = 0;
    link.onRobot = [&](const Message& m, std::uint8_t a, std::uint8_t b) {
        if (s.noRobot)
            return;
        if (const auto* f = std::get_if<FileTransferProtocol>(&m);
            f && Packet::decode(f->payload).opcode == Opcode::WriteFile && s.rebootAfterWrites
            && ++writes == *s.rebootAfterWrites + 1)
            server.reboot();
        server.handle(m, a, b);
    };
    link.onGround = [&](const Message& m, std::uint8_t a, std::uint8_t b) { up.handle(m, a, b); };
    up.start();
    while (!up.finished() && link.now < 600000) {
        link.advance(5);
        up.poll();
    }
    EXPECT_TRUE(up.finished());
    if (up.result())
        run.result = *up.result();
    if (const auto f = server.files().find(kPath); f != server.files().end())
        run.robotFile = f->second;
    return run;
}

TEST(MavlinkFtp, CleanUploadCreatesWritesChecksAndCloses)
{
    const Bytes content = randomContent(5000, 1);
    const FtpRun run = runFtp(content, {}, 1);
    ASSERT_TRUE(run.result.verified) << run.result.reason.toStdString();
    ASSERT_TRUE(run.robotFile);
    EXPECT_EQ(*run.robotFile, content);
    EXPECT_EQ(run.result.crc, crc32(content));
    EXPECT_EQ(run.result.retries, 0);
    ASSERT_EQ(run.commands.size(), 1u + 21u + 2u);  // ceil(5000 / 239) = 21 chunks
    EXPECT_EQ(run.commands.front().opcode, Opcode::CreateFile);
    for (std::size_t i = 0; i < 21; ++i) {
        const Packet& w = run.commands[1 + i];
        EXPECT_EQ(w.opcode, Opcode::WriteFile);
        EXPECT_EQ(w.offset, 239u * i);
        EXPECT_EQ(w.size, i < 20 ? 239 : 5000 - 20 * 239);
        EXPECT_EQ(w.seq, i + 1);
    }
    EXPECT_EQ(run.commands[22].opcode, Opcode::CalcFileCRC32);
    EXPECT_EQ(run.commands[23].opcode, Opcode::TerminateSession);
    EXPECT_TRUE(run.result.reason.contains(kPath));
}

TEST(MavlinkFtp, CancelClosesTheOpenSession)
{
    Link link({}, {}, 9);
    FtpServer server({}, [&](const Message& m) { link.sendFromRobot(m); });
    std::vector<Packet> commands;
    std::vector<Packet> answers;
    FtpUploader up(kPath, randomContent(3000, 9), {}, [&](const Message& m) {
        commands.push_back(Packet::decode(std::get<FileTransferProtocol>(m).payload));
        link.sendFromGround(m);
    }, [&] { return link.now; });
    link.onRobot = [&](const Message& m, std::uint8_t a, std::uint8_t b) { server.handle(m, a, b); };
    link.onGround = [&](const Message& m, std::uint8_t a, std::uint8_t b) {
        if (const auto* f = std::get_if<FileTransferProtocol>(&m))
            answers.push_back(Packet::decode(f->payload));
        up.handle(m, a, b);
    };
    up.start();
    while (up.bytesDone() < 3 * static_cast<int>(kMaxData)) {
        link.advance(5);
        up.poll();
    }
    const std::uint8_t session = commands.at(1).session;  // the first WriteFile's
    up.cancel();
    ASSERT_TRUE(up.result());
    EXPECT_FALSE(up.result()->verified);
    EXPECT_EQ(up.result()->reason, QStringLiteral("The upload was cancelled."));
    ASSERT_FALSE(commands.empty());
    EXPECT_EQ(commands.back().opcode, Opcode::TerminateSession);
    EXPECT_EQ(commands.back().session, session);
    const std::size_t sent = commands.size();
    for (int i = 0; i < 400; ++i) {
        link.advance(5);
        up.poll();
    }
    // The robot closed it, and nothing more was sent: no resend, no second TerminateSession.
    ASSERT_FALSE(answers.empty());
    EXPECT_EQ(answers.back().reqOpcode, Opcode::TerminateSession);
    EXPECT_EQ(answers.back().opcode, Opcode::Ack);
    up.cancel();
    EXPECT_EQ(commands.size(), sent);

    // Before the robot opened a session there is nothing to close.
    std::vector<Packet> early;
    FtpUploader first(kPath, randomContent(100, 10), {}, [&](const Message& m) {
        early.push_back(Packet::decode(std::get<FileTransferProtocol>(m).payload));
    }, [&] { return link.now; });
    first.start();
    first.cancel();
    ASSERT_EQ(early.size(), 1U);
    EXPECT_EQ(early.front().opcode, Opcode::CreateFile);
    EXPECT_EQ(first.result()->reason, QStringLiteral("The upload was cancelled."));
}

TEST(MavlinkFtp, EmptyFileIsCreatedAndChecked)
{
    const FtpRun run = runFtp({}, {}, 2);
    EXPECT_TRUE(run.result.verified) << run.result.reason.toStdString();
    ASSERT_TRUE(run.robotFile);
    EXPECT_TRUE(run.robotFile->empty());
}

TEST(MavlinkFtp, NoAnswerFailsAfterSixTries)
{
    FtpScenario s;
    s.noRobot = true;
    const FtpRun run = runFtp(randomContent(100, 3), s, 3);
    EXPECT_FALSE(run.result.verified);
    EXPECT_TRUE(run.result.reason.contains(QStringLiteral("did not answer CreateFile"))) << run.result.reason.toStdString();
    EXPECT_EQ(run.result.retries, 5);
    EXPECT_EQ(run.commands.size(), 6u);
    for (const Packet& p : run.commands)
        EXPECT_EQ(p.seq, 0);  // resent with the same sequence number
    EXPECT_NEAR(run.result.seconds, 6.0, 0.01);
}

TEST(MavlinkFtp, RebootLosesTheSessionAndTheNakIsNamed)
{
    FtpScenario s;
    s.rebootAfterWrites = 5;
    const FtpRun run = runFtp(randomContent(3000, 4), s, 4);
    EXPECT_FALSE(run.result.verified);
    EXPECT_TRUE(run.result.reason.contains(QStringLiteral("refused WriteFile")));
    EXPECT_TRUE(run.result.reason.contains(QStringLiteral("InvalidSession"))) << run.result.reason.toStdString();
    EXPECT_TRUE(run.result.reason.contains(QStringLiteral("at byte 1195"))) << run.result.reason.toStdString();
}

TEST(MavlinkFtp, CorruptedContentIsCaughtByTheCrc32)
{
    // A chunk altered before framing passes the MAVLink checksum; only the file CRC32 sees it.
    FtpScenario s;
    s.tamperCommand = [](Packet& p) {
        if (p.opcode == Opcode::WriteFile && p.offset == 239)
            p.data[10] ^= 0x40;
    };
    const FtpRun run = runFtp(randomContent(1000, 5), s, 5);
    EXPECT_FALSE(run.result.verified);
    EXPECT_TRUE(run.result.reason.contains(QStringLiteral("CRC32"))) << run.result.reason.toStdString();
}

TEST(MavlinkFtp, ServerAnswersARepeatedRequestWithoutRunningItAgain)
{
    std::vector<Packet> replies;
    FtpServer server({}, [&](const Message& m) {
        replies.push_back(Packet::decode(std::get<FileTransferProtocol>(m).payload));
    });
    const auto send = [&](const Packet& p) {
        FileTransferProtocol m;
        m.targetSystem = 1;
        m.targetComponent = 1;
        m.payload = p.encode();
        return server.handle(m, 255, 190);
    };
    Packet create;
    create.opcode = Opcode::CreateFile;
    const QByteArray path = QByteArrayLiteral("/a.txt");
    create.setData(std::span(reinterpret_cast<const std::uint8_t*>(path.constData()), 6));
    create.seq = 10;
    ASSERT_TRUE(send(create));
    ASSERT_TRUE(send(create));  // a retry: same answer, the same session, no second file
    ASSERT_EQ(replies.size(), 2u);
    EXPECT_EQ(replies[0], replies[1]);
    EXPECT_EQ(replies[0].seq, 11);
    EXPECT_EQ(replies[0].opcode, Opcode::Ack);
    Packet bad;
    bad.opcode = Opcode::WriteFile;
    bad.session = 99;
    bad.seq = 12;
    send(bad);
    EXPECT_EQ(replies.back().opcode, Opcode::Nak);
    EXPECT_EQ(static_cast<ErrorCode>(replies.back().data[0]), ErrorCode::InvalidSession);
    Packet unknown;
    unknown.opcode = Opcode::Rename;
    unknown.seq = 13;
    send(unknown);
    EXPECT_EQ(static_cast<ErrorCode>(replies.back().data[0]), ErrorCode::UnknownCommand);
    FileTransferProtocol other;
    other.targetSystem = 7;
    EXPECT_FALSE(server.handle(other, 255, 190));
}

TEST(MavlinkFtp, FaultMatrixInMemory)
{
    constexpr int kRuns = 30;
    struct Row {
        const char* name;
        FtpScenario s;
        int minVerified;
    };
    std::vector<Row> rows;
    rows.push_back({"clean", {}, kRuns});
    {
        FtpScenario s;
        s.up.dropFrame = s.down.dropFrame = 0.05;
        rows.push_back({"5% dropped frames", s, kRuns * 9 / 10});
    }
    {
        FtpScenario s;
        s.up.corruptByte = s.down.corruptByte = 0.01;
        rows.push_back({"1% corrupted bytes", s, 0});
    }
    {
        FtpScenario s;
        s.up.delayMs = s.down.delayMs = 300;
        rows.push_back({"300 ms delay each way", s, kRuns});
    }
    for (const Row& row : rows) {
        int verified = 0;
        for (int r = 0; r < kRuns; ++r) {
            const auto seed = static_cast<std::uint32_t>(500 + r);
            const Bytes content = randomContent(4000 + 37 * static_cast<std::size_t>(r), seed);
            const FtpRun run = runFtp(content, row.s, seed);
            EXPECT_FALSE(run.result.reason.isEmpty());
            if (run.result.verified) {
                ++verified;
                ASSERT_TRUE(run.robotFile) << row.name;
                EXPECT_EQ(*run.robotFile, content) << row.name << ", seed " << seed;
            }
        }
        EXPECT_GE(verified, row.minVerified) << row.name;
        std::printf("ftp fault row \"%s\": %d of %d verified\n", row.name, verified, kRuns);
    }
}

}  // namespace
}  // namespace sp::mavlink::ftp
