#include "link/mavlink_frame.h"

#include <cassert>

namespace sp::mavlink {

std::size_t truncatedLength(std::span<const std::uint8_t> payload)
{
    std::size_t n = payload.size();
    while (n > 1 && payload[n - 1] == 0)
        --n;
    return n;
}

Bytes encodeFrame(std::uint8_t seq, std::uint8_t sysid, std::uint8_t compid, std::uint32_t msgid,
                  std::uint8_t crcExtra, std::span<const std::uint8_t> payload)
{
    assert(payload.size() <= kMaxPayloadLen);
    const std::size_t len = truncatedLength(payload);
    Bytes out;
    out.reserve(kHeaderLen + len + kChecksumLen);
    out.push_back(kMagicV2);
    out.push_back(static_cast<std::uint8_t>(len));
    out.push_back(0);  // incompat_flags: unsigned
    out.push_back(0);  // compat_flags
    out.push_back(seq);
    out.push_back(sysid);
    out.push_back(compid);
    out.push_back(static_cast<std::uint8_t>(msgid & 0xFF));
    out.push_back(static_cast<std::uint8_t>((msgid >> 8) & 0xFF));
    out.push_back(static_cast<std::uint8_t>((msgid >> 16) & 0xFF));
    out.insert(out.end(), payload.begin(), payload.begin() + static_cast<std::ptrdiff_t>(len));
    // The checksum covers everything after the magic byte, then CRC_EXTRA (serialization.md, "Checksum").
    std::uint16_t crc = crcX25(std::span<const std::uint8_t>(out).subspan(1));
    crc = crcAccumulate(crcExtra, crc);
    out.push_back(static_cast<std::uint8_t>(crc & 0xFF));
    out.push_back(static_cast<std::uint8_t>(crc >> 8));
    return out;
}

Bytes FrameEncoder::encode(std::uint32_t msgid, std::uint8_t crcExtra, std::span<const std::uint8_t> payload)
{
    Bytes out = encodeFrame(seq_, sysid_, compid_, msgid, crcExtra, payload);
    seq_ = static_cast<std::uint8_t>(seq_ + 1);
    return out;
}

}  // namespace sp::mavlink
