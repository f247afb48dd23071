#include "link/mavlink_frame.h"
#include "link/mavlink_messages.h"

#include <gtest/gtest.h>

#include <string_view>

namespace sp::mavlink {
namespace {

TEST(MavlinkCrc, Mcrf4xxCheckValue)
{
    // The catalogue check value of CRC-16/MCRF4XX: "123456789" -> 0x6F91.
    constexpr std::string_view text = "123456789";
    const std::span<const std::uint8_t> bytes(reinterpret_cast<const std::uint8_t*>(text.data()), text.size());
    EXPECT_EQ(crcX25(bytes), 0x6F91);
    static_assert(crcX25(std::span<const std::uint8_t>{}) == kCrcInit);
}

TEST(MavlinkFrame, HeartbeatGoldenBytes)
{
    // Computed independently (Python) from the serialization spec: sysid 1, compid 1, seq 7,
    // custom_mode 0, type GROUND_ROVER, autopilot GENERIC, base_mode 0x81, ACTIVE, version 3.
    Heartbeat hb;
    hb.type = MavType::GroundRover;
    hb.autopilot = MavAutopilot::Generic;
    hb.baseMode = 0x81;
    hb.systemStatus = MavState::Active;
    const Bytes payload = encodePayload(hb);
    const Bytes frame = encodeFrame(7, 1, 1, Heartbeat::kId, Heartbeat::kCrcExtra, payload);
    const Bytes expected = {0xFD, 0x09, 0x00, 0x00, 0x07, 0x01, 0x01, 0x00, 0x00, 0x00, 0x00,
                            0x00, 0x00, 0x00, 0x0A, 0x00, 0x81, 0x04, 0x03, 0x48, 0x68};
    EXPECT_EQ(frame, expected);
}

TEST(MavlinkFrame, AllZeroPayloadKeepsItsFirstByte)
{
    FrameEncoder enc;  // ground station ids 255/190
    const Bytes frame = encodeMessage(enc, MissionAck{});
    const Bytes expected = {0xFD, 0x01, 0x00, 0x00, 0x00, 0xFF, 0xBE, 0x2F, 0x00, 0x00, 0x00, 0xEA, 0xD3};
    EXPECT_EQ(frame, expected);
}

TEST(MavlinkFrame, TrailingZerosAreTruncatedInteriorZerosKept)
{
    const Bytes p = {1, 0, 2, 0, 0, 0};
    EXPECT_EQ(truncatedLength(p), 3u);
    const Bytes zeros(9, 0);
    EXPECT_EQ(truncatedLength(zeros), 1u);
    const Bytes full = {1, 2, 3};
    EXPECT_EQ(truncatedLength(full), 3u);
}

TEST(MavlinkFrame, EncoderCountsSequenceAndUsesSettableIds)
{
    FrameEncoder enc(42, 7);
    enc.setSystemId(3);
    enc.setComponentId(1);
    EXPECT_EQ(enc.systemId(), 3);
    EXPECT_EQ(enc.componentId(), 1);
    for (int i = 0; i < 300; ++i) {
        const Bytes f = encodeMessage(enc, Heartbeat{});
        ASSERT_GE(f.size(), kHeaderLen);
        EXPECT_EQ(f[4], static_cast<std::uint8_t>(i));  // wraps at 256
        EXPECT_EQ(f[5], 3);
        EXPECT_EQ(f[6], 1);
    }
    EXPECT_EQ(enc.nextSequence(), static_cast<std::uint8_t>(300));
}

TEST(MavlinkFrame, TwentyFourBitMessageIdIsLittleEndian)
{
    const Bytes payload = {5};
    const Bytes f = encodeFrame(0, 1, 1, 0x123456, 0, payload);
    EXPECT_EQ(f[7], 0x56);
    EXPECT_EQ(f[8], 0x34);
    EXPECT_EQ(f[9], 0x12);
}

}  // namespace
}  // namespace sp::mavlink
