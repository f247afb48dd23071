#include "link/mavlink_parser.h"

#include "link/mavlink_messages.h"

#include <algorithm>
#include <cstring>

namespace sp::mavlink {

void MavlinkParser::reset()
{
    have_ = 0;
    stats_ = {};
}

void MavlinkParser::feed(std::span<const std::uint8_t> bytes, const FrameHandler& onFrame)
{
    for (std::uint8_t b : bytes) {
        ++stats_.bytesIn;
        if (have_ == 0 && b != kMagicV2) {
            ++stats_.bytesSkipped;
            continue;
        }
        // step() leaves at most one byte short of a complete candidate, and a candidate is at
        // most kMaxFrameLen long, so there is always room here.
        buf_[have_++] = b;
        while (have_ > 0 && step(onFrame)) {
        }
    }
}

void MavlinkParser::discard(std::size_t n, bool skipped)
{
    n = std::min(n, have_);
    std::size_t next = n;
    while (next < have_ && buf_[next] != kMagicV2)
        ++next;
    if (skipped)
        stats_.bytesSkipped += next;
    else
        stats_.bytesSkipped += next - n;
    std::memmove(buf_.data(), buf_.data() + next, have_ - next);
    have_ -= next;
}

bool MavlinkParser::step(const FrameHandler& onFrame)
{
    if (have_ < kHeaderLen)
        return false;
    const std::uint8_t len = buf_[1];
    const std::uint8_t incompat = buf_[2];
    const std::uint32_t msgid = static_cast<std::uint32_t>(buf_[7]) | (static_cast<std::uint32_t>(buf_[8]) << 8)
        | (static_cast<std::uint32_t>(buf_[9]) << 16);
    // Judge the header before waiting for the body: a bad candidate is dropped at once instead of
    // swallowing up to 270 following bytes.
    if (incompat != 0) {
        ++stats_.unsupportedFlags;
        discard(1, true);
        return true;
    }
    const MessageInfo* info = findMessage(msgid);
    if (info == nullptr) {
        ++stats_.unknownIds;
        discard(1, true);
        return true;
    }
    // len 0 is accepted: serialization.md says a sender keeps the first byte, but the reference C
    // parser (and node-mavlink as a sender) treat an all-zero payload truncated to nothing as valid,
    // and the CRC still covers the header. It decodes as all zeros.
    if (len > info->maxLen) {
        ++stats_.invalidLength;
        discard(1, true);
        return true;
    }
    const std::size_t total = kHeaderLen + len + kChecksumLen;  // <= kMaxFrameLen: len <= 255, unsigned
    if (have_ < total)
        return false;
    std::uint16_t crc = crcX25(std::span<const std::uint8_t>(buf_.data() + 1, kHeaderLen - 1 + len));
    crc = crcAccumulate(info->crcExtra, crc);
    const std::uint16_t got = static_cast<std::uint16_t>(buf_[kHeaderLen + len])
        | static_cast<std::uint16_t>(buf_[kHeaderLen + len + 1] << 8);
    if (crc != got) {
        ++stats_.crcErrors;
        discard(1, true);
        return true;
    }
    Frame f;
    f.incompatFlags = incompat;
    f.compatFlags = buf_[3];
    f.seq = buf_[4];
    f.sysid = buf_[5];
    f.compid = buf_[6];
    f.msgid = msgid;
    f.payloadLen = len;
    std::memcpy(f.payload.data(), buf_.data() + kHeaderLen, len);
    ++stats_.frames;
    stats_.bytesInFrames += total;
    discard(total, false);
    onFrame(f);
    return true;
}

}  // namespace sp::mavlink
