#include "link/mavlink_messages.h"
#include "link/mavlink_parser.h"

#include <gtest/gtest.h>

#include <random>
#include <vector>

namespace sp::mavlink {
namespace {

struct Collected {
    std::vector<Frame> frames;
    MavlinkParser::FrameHandler handler()
    {
        return [this](const Frame& f) { frames.push_back(f); };
    }
};

void expectAccountingHolds(const MavlinkParser& p)
{
    const ParserStats& s = p.stats();
    EXPECT_EQ(s.bytesIn, s.bytesSkipped + s.bytesInFrames + p.pending());
}

Bytes someFrames(FrameEncoder& enc, int count, std::mt19937& rng, std::vector<Message>* sent = nullptr)
{
    Bytes out;
    for (int i = 0; i < count; ++i) {
        Message m;
        switch (rng() % 4) {
        case 0: m = Heartbeat{}; break;
        case 1: {
            MissionItemInt it;
            it.seq = static_cast<std::uint16_t>(rng());
            it.x = static_cast<std::int32_t>(rng());
            it.y = static_cast<std::int32_t>(rng());
            m = it;
            break;
        }
        case 2: {
            MissionRequestInt r;
            r.seq = static_cast<std::uint16_t>(rng() % 700);
            m = r;
            break;
        }
        default: {
            FileTransferProtocol ftp;
            for (auto& b : ftp.payload)
                b = static_cast<std::uint8_t>(rng());
            m = ftp;
            break;
        }
        }
        if (sent)
            sent->push_back(m);
        const Bytes f = encodeMessage(enc, m);
        out.insert(out.end(), f.begin(), f.end());
    }
    return out;
}

TEST(MavlinkParser, GarbageBeforeAndBetweenFramesIsSkippedAndCounted)
{
    FrameEncoder enc(1, 1);
    const Bytes a = encodeMessage(enc, Heartbeat{});
    const Bytes b = encodeMessage(enc, MissionRequestInt{});
    Bytes stream = {0x00, 0x11, 0xFE, 0x42};  // 0xFE is MAVLink 1's magic: not ours
    stream.insert(stream.end(), a.begin(), a.end());
    stream.insert(stream.end(), {0x55, 0x66, 0x77});
    stream.insert(stream.end(), b.begin(), b.end());
    MavlinkParser p;
    Collected c;
    p.feed(stream, c.handler());
    ASSERT_EQ(c.frames.size(), 2u);
    EXPECT_EQ(c.frames[0].msgid, Heartbeat::kId);
    EXPECT_EQ(c.frames[1].msgid, MissionRequestInt::kId);
    EXPECT_EQ(p.stats().bytesSkipped, 7u);
    EXPECT_EQ(p.stats().crcErrors, 0u);
    expectAccountingHolds(p);
}

TEST(MavlinkParser, BadCrcIsDroppedAndTheNextFrameStillFound)
{
    FrameEncoder enc(1, 1);
    Bytes bad = encodeMessage(enc, Heartbeat{});
    bad[12] ^= 0x01;  // a payload byte
    const Bytes good = encodeMessage(enc, Heartbeat{});
    Bytes stream = bad;
    stream.insert(stream.end(), good.begin(), good.end());
    MavlinkParser p;
    Collected c;
    p.feed(stream, c.handler());
    ASSERT_EQ(c.frames.size(), 1u);
    EXPECT_EQ(c.frames[0].seq, 1);
    EXPECT_EQ(p.stats().crcErrors, 1u);
    EXPECT_EQ(p.stats().bytesSkipped, bad.size());
    expectAccountingHolds(p);
}

TEST(MavlinkParser, WrongCrcExtraCountsAsCrcError)
{
    // A sender with a different MISSION_ITEM_INT definition (other CRC_EXTRA) is not understood.
    const Bytes payload = encodePayload(MissionItemInt{});
    const Bytes f = encodeFrame(0, 1, 1, MissionItemInt::kId, static_cast<std::uint8_t>(MissionItemInt::kCrcExtra + 1),
                                payload);
    MavlinkParser p;
    Collected c;
    p.feed(f, c.handler());
    EXPECT_TRUE(c.frames.empty());
    EXPECT_EQ(p.stats().crcErrors, 1u);
}

TEST(MavlinkParser, UnknownIdSignedFrameAndOversizedLengthAreCountedNotDelivered)
{
    MavlinkParser p;
    Collected c;
    // Unknown message id 1 (SYS_STATUS: not in our table, so its CRC cannot be checked).
    const Bytes unknown = encodeFrame(0, 1, 1, 1, 124, Bytes(31, 7));
    p.feed(unknown, c.handler());
    EXPECT_EQ(p.stats().unknownIds, 1u);
    // A signed HEARTBEAT: incompat flag 0x01 plus 13 signature bytes.
    Bytes signedFrame = encodeFrame(1, 1, 1, Heartbeat::kId, Heartbeat::kCrcExtra, encodePayload(Heartbeat{}));
    signedFrame[2] = kIncompatSigned;
    signedFrame.insert(signedFrame.end(), 13, 0xAB);
    p.feed(signedFrame, c.handler());
    EXPECT_EQ(p.stats().unsupportedFlags, 1u);
    // A MISSION_ACK header claiming 200 bytes (its largest payload is 8).
    Bytes oversized = {kMagicV2, 200, 0, 0, 0, 1, 1, MissionAck::kId, 0, 0};
    p.feed(oversized, c.handler());
    EXPECT_EQ(p.stats().invalidLength, 1u);
    EXPECT_TRUE(c.frames.empty());
    // A zero-length payload with a wrong CRC is a CRC error, not a frame.
    Bytes empty = {kMagicV2, 0, 0, 0, 0, 1, 1, 0, 0, 0, 0x12, 0x34};
    const auto crcBefore = p.stats().crcErrors;
    p.feed(empty, c.handler());
    EXPECT_EQ(p.stats().crcErrors, crcBefore + 1);
    EXPECT_EQ(p.stats().invalidLength, 1u);
    EXPECT_TRUE(c.frames.empty());
    // Still in sync afterwards.
    FrameEncoder enc(1, 1);
    p.feed(encodeMessage(enc, Heartbeat{}), c.handler());
    EXPECT_EQ(c.frames.size(), 1u);
    expectAccountingHolds(p);
}

TEST(MavlinkParser, ZeroLengthPayloadDecodesAsAllZeros)
{
    // MISSION_ITEM_REACHED seq 0 as node-mavlink sends it: the all-zero payload truncated to
    // nothing (the reference C parser accepts this too), with a correct CRC.
    Bytes f = {kMagicV2, 0, 0, 0, 7, 1, 1, MissionItemReached::kId, 0, 0};
    std::uint16_t crc = crcX25(std::span<const std::uint8_t>(f.data() + 1, f.size() - 1));
    crc = crcAccumulate(MissionItemReached::kCrcExtra, crc);
    f.push_back(static_cast<std::uint8_t>(crc & 0xFF));
    f.push_back(static_cast<std::uint8_t>(crc >> 8));
    MavlinkParser p;
    Collected c;
    p.feed(f, c.handler());
    ASSERT_EQ(c.frames.size(), 1u);
    EXPECT_EQ(c.frames[0].payloadLen, 0);
    EXPECT_EQ(p.stats().invalidLength, 0u);
    EXPECT_EQ(p.stats().crcErrors, 0u);
    const auto m = decodeMessage(c.frames[0]);
    ASSERT_TRUE(m);
    ASSERT_TRUE(std::holds_alternative<MissionItemReached>(*m));
    EXPECT_EQ(std::get<MissionItemReached>(*m).seq, 0);
}

TEST(MavlinkParser, FramesSplitAtEveryByteBoundaryAreReassembled)
{
    std::mt19937 rng(7);
    FrameEncoder enc(2, 1);
    std::vector<Message> sent;
    const Bytes stream = someFrames(enc, 6, rng, &sent);
    for (std::size_t cut = 0; cut <= stream.size(); ++cut) {
        MavlinkParser p;
        Collected c;
        p.feed(std::span<const std::uint8_t>(stream).first(cut), c.handler());
        p.feed(std::span<const std::uint8_t>(stream).subspan(cut), c.handler());
        ASSERT_EQ(c.frames.size(), sent.size()) << "cut at " << cut;
        for (std::size_t i = 0; i < sent.size(); ++i)
            EXPECT_TRUE(decodeMessage(c.frames[i]) == sent[i]) << "cut at " << cut << ", frame " << i;
        EXPECT_EQ(p.stats().bytesSkipped, 0u);
    }
    // One byte at a time.
    MavlinkParser p;
    Collected c;
    for (std::uint8_t b : stream)
        p.feed(std::span<const std::uint8_t>(&b, 1), c.handler());
    EXPECT_EQ(c.frames.size(), sent.size());
}

TEST(MavlinkParser, TruncatedFramesNeverDeliverAndDoNotHideTheNext)
{
    std::mt19937 rng(11);
    FrameEncoder enc(1, 1);
    const Bytes whole = someFrames(enc, 1, rng);
    const Bytes next = encodeMessage(enc, Heartbeat{});
    for (std::size_t keep = 1; keep < whole.size(); ++keep) {
        MavlinkParser p;
        Collected c;
        Bytes stream(whole.begin(), whole.begin() + static_cast<std::ptrdiff_t>(keep));
        // The next frame arrives where the rest of the cut frame should have been: the cut frame's
        // checksum is checked over the wrong bytes and fails, then the rescan finds the heartbeat
        // (or, if the cut frame's length swallows all of it, a later copy).
        stream.insert(stream.end(), next.begin(), next.end());
        for (int i = 0; i < 30; ++i)
            stream.insert(stream.end(), next.begin(), next.end());
        p.feed(stream, c.handler());
        ASSERT_FALSE(c.frames.empty()) << "kept " << keep;
        for (const Frame& f : c.frames)
            EXPECT_EQ(f.msgid, Heartbeat::kId) << "kept " << keep;
        EXPECT_GE(c.frames.size(), 29u) << "kept " << keep;
        expectAccountingHolds(p);
    }
}

TEST(MavlinkParser, SeededRandomBytesNeverCrashAndAreAllAccounted)
{
    for (std::uint32_t seed = 1; seed <= 200; ++seed) {
        std::mt19937 rng(seed);
        MavlinkParser p;
        Collected c;
        Bytes noise(4096);
        for (auto& b : noise) {
            // Bias towards the magic byte and small lengths so the header paths are exercised.
            const auto r = rng() % 16;
            b = r == 0 ? kMagicV2 : static_cast<std::uint8_t>(rng());
        }
        std::size_t at = 0;
        while (at < noise.size()) {
            const std::size_t n = std::min<std::size_t>(noise.size() - at, 1 + rng() % 300);
            p.feed(std::span<const std::uint8_t>(noise).subspan(at, n), c.handler());
            at += n;
        }
        expectAccountingHolds(p);
        EXPECT_LE(p.pending(), kMaxFrameLen);
        // Random bytes pass a 16-bit CRC about once in 65536 candidates.
        EXPECT_LE(c.frames.size(), 2u) << "seed " << seed;
    }
}

TEST(MavlinkParser, FramesInsideNoiseAreAllFoundWithCountsThatAddUp)
{
    for (std::uint32_t seed = 1; seed <= 50; ++seed) {
        std::mt19937 rng(seed);
        FrameEncoder enc(1, 1);
        std::vector<Message> sent;
        Bytes stream;
        for (int i = 0; i < 40; ++i) {
            const Bytes noise = [&] {
                Bytes n(rng() % 40);
                for (auto& b : n)
                    b = (rng() % 8 == 0) ? kMagicV2 : static_cast<std::uint8_t>(rng());
                return n;
            }();
            stream.insert(stream.end(), noise.begin(), noise.end());
            const Bytes f = someFrames(enc, 1, rng, &sent);
            stream.insert(stream.end(), f.begin(), f.end());
        }
        MavlinkParser p;
        Collected c;
        p.feed(stream, c.handler());
        // Every sent frame is found in order; noise may very rarely produce an extra frame.
        std::size_t found = 0;
        for (const Frame& f : c.frames)
            if (found < sent.size() && decodeMessage(f) == sent[found])
                ++found;
        EXPECT_EQ(found, sent.size()) << "seed " << seed;
        expectAccountingHolds(p);
    }
}

TEST(MavlinkParser, OversizedLengthsAtEveryValue)
{
    // For every message and every len beyond its largest payload, the header is rejected at once.
    for (const MessageInfo& info : messageTable()) {
        for (int len = info.maxLen + 1; len <= 255; ++len) {
            MavlinkParser p;
            Collected c;
            Bytes f = {kMagicV2, static_cast<std::uint8_t>(len), 0, 0, 0, 1, 1,
                       static_cast<std::uint8_t>(info.id & 0xFF), static_cast<std::uint8_t>(info.id >> 8), 0};
            p.feed(f, c.handler());
            EXPECT_EQ(p.stats().invalidLength, 1u) << info.name << " len " << len;
            // Only a later magic byte inside the rejected header (len or msgid 0xFD) stays, as
            // the start of a new candidate.
            std::size_t firstMagic = 1;
            while (firstMagic < f.size() && f[firstMagic] != kMagicV2)
                ++firstMagic;
            EXPECT_EQ(p.pending(), f.size() - firstMagic) << info.name << " len " << len;
        }
    }
}

}  // namespace
}  // namespace sp::mavlink
