#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

namespace sp::mavlink {

/// Bytes on the wire.
using Bytes = std::vector<std::uint8_t>;

/// MAVLink 2 packet layout (mavlink-devguide en/guide/serialization.md, "MAVLink 2 Packet Format"):
/// magic 0xFD, len, incompat_flags, compat_flags, seq, sysid, compid, msgid (3 bytes, little
/// endian), payload (len bytes), checksum (2 bytes, little endian), optional 13-byte signature.
inline constexpr std::uint8_t kMagicV2 = 0xFD;
inline constexpr std::size_t kHeaderLen = 10;  ///< magic up to and including the msgid
inline constexpr std::size_t kMaxPayloadLen = 255;
inline constexpr std::size_t kChecksumLen = 2;
inline constexpr std::size_t kSignatureLen = 13;
inline constexpr std::size_t kMaxFrameLen = kHeaderLen + kMaxPayloadLen + kChecksumLen + kSignatureLen;  // 280
/// The only incompatibility flag MAVLink defines: the packet is signed. We do not sign and do not
/// check signatures, so a frame with any incompat flag is dropped (the spec says a receiver must
/// discard a packet whose incompat flags it does not understand).
inline constexpr std::uint8_t kIncompatSigned = 0x01;

/// One CRC-16/MCRF4XX (X.25) step, as MAVLink's checksum.h: polynomial 0x1021 reflected, no final xor.
[[nodiscard]] constexpr std::uint16_t crcAccumulate(std::uint8_t byte, std::uint16_t crc)
{
    std::uint8_t tmp = static_cast<std::uint8_t>(byte ^ static_cast<std::uint8_t>(crc & 0xFF));
    tmp = static_cast<std::uint8_t>(tmp ^ static_cast<std::uint8_t>(tmp << 4));
    return static_cast<std::uint16_t>((crc >> 8) ^ (static_cast<std::uint16_t>(tmp) << 8)
                                      ^ (static_cast<std::uint16_t>(tmp) << 3) ^ (tmp >> 4));
}

inline constexpr std::uint16_t kCrcInit = 0xFFFF;

/// CRC-16/MCRF4XX of `bytes`, continuing from `crc`.
[[nodiscard]] constexpr std::uint16_t crcX25(std::span<const std::uint8_t> bytes, std::uint16_t crc = kCrcInit)
{
    for (std::uint8_t b : bytes)
        crc = crcAccumulate(b, crc);
    return crc;
}

/// A received (or to-be-sent) MAVLink 2 frame. `payload` always holds kMaxPayloadLen bytes: the
/// received bytes, then zeros (MAVLink 2 zero-extension of truncated payloads).
struct Frame {
    std::uint8_t incompatFlags = 0;
    std::uint8_t compatFlags = 0;
    std::uint8_t seq = 0;
    std::uint8_t sysid = 0;
    std::uint8_t compid = 0;
    std::uint32_t msgid = 0;            ///< 24 bits
    std::uint8_t payloadLen = 0;        ///< bytes that were on the wire (after truncation)
    std::array<std::uint8_t, kMaxPayloadLen> payload{};
};

/// Length of `payload` after MAVLink 2 empty-byte truncation: trailing zeros are removed, but the
/// first byte is always kept (serialization.md, "Empty-Byte Payload Truncation").
[[nodiscard]] std::size_t truncatedLength(std::span<const std::uint8_t> payload);

/// Serialises one MAVLink 2 frame: truncates the payload, then checksums len..payload plus
/// `crcExtra`. `payload` must not be longer than kMaxPayloadLen (a programmer error otherwise).
[[nodiscard]] Bytes encodeFrame(std::uint8_t seq, std::uint8_t sysid, std::uint8_t compid, std::uint32_t msgid,
                                std::uint8_t crcExtra, std::span<const std::uint8_t> payload);

/// Frames outgoing messages with our system and component ids and a running sequence number.
/// Defaults: system 255, component 190 (MAV_COMP_ID_MISSIONPLANNER), what ground stations use.
class FrameEncoder {
public:
    FrameEncoder() = default;
    FrameEncoder(std::uint8_t sysid, std::uint8_t compid) : sysid_(sysid), compid_(compid) {}

    void setSystemId(std::uint8_t id) { sysid_ = id; }
    void setComponentId(std::uint8_t id) { compid_ = id; }
    [[nodiscard]] std::uint8_t systemId() const { return sysid_; }
    [[nodiscard]] std::uint8_t componentId() const { return compid_; }
    /// Sequence number the next frame will carry (wraps at 256).
    [[nodiscard]] std::uint8_t nextSequence() const { return seq_; }

    /// One frame with the next sequence number.
    [[nodiscard]] Bytes encode(std::uint32_t msgid, std::uint8_t crcExtra, std::span<const std::uint8_t> payload);

private:
    std::uint8_t sysid_ = 255;
    std::uint8_t compid_ = 190;
    std::uint8_t seq_ = 0;
};

}  // namespace sp::mavlink
