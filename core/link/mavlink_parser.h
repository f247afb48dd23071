#pragma once

#include "link/mavlink_frame.h"

#include <array>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <span>

namespace sp::mavlink {

/// What the parser has seen, cumulative since construction or reset().
/// Invariant: bytesIn == bytesSkipped + bytesInFrames + pending().
struct ParserStats {
    std::uint64_t bytesIn = 0;
    std::uint64_t bytesInFrames = 0;   ///< bytes of delivered frames
    std::uint64_t bytesSkipped = 0;    ///< garbage and the bytes of rejected frames
    std::uint64_t frames = 0;          ///< delivered frames
    std::uint64_t crcErrors = 0;       ///< a complete frame whose checksum did not match
    std::uint64_t unknownIds = 0;      ///< msgid without a CRC_EXTRA in our table (cannot be checked)
    std::uint64_t invalidLength = 0;   ///< len 0, or longer than the message's largest payload
    std::uint64_t unsupportedFlags = 0;  ///< incompat flags set (signing), which we do not support
};

/// Streaming MAVLink 2 parser. Feed it byte chunks of any size; it calls `onFrame` for every frame
/// whose checksum (with the message's CRC_EXTRA) matches, and counts everything it drops.
///
/// The candidate frame lives in a fixed 280-byte buffer and is never longer than the header says,
/// which is checked against kMaxFrameLen before a byte is stored, so no input can write or read
/// past it. After a rejected candidate the parser rescans from the byte after its magic, so a
/// good frame that starts inside garbage (or inside a corrupted frame) is still found. A frame of
/// a message we do not know is therefore also rescanned, and its bytes count as skipped.
class MavlinkParser {
public:
    using FrameHandler = std::function<void(const Frame&)>;

    /// Parses `bytes`, calling `onFrame` for each good frame, in order.
    void feed(std::span<const std::uint8_t> bytes, const FrameHandler& onFrame);
    [[nodiscard]] const ParserStats& stats() const { return stats_; }
    /// Bytes held for an incomplete candidate frame.
    [[nodiscard]] std::size_t pending() const { return have_; }
    /// Forgets the pending bytes and the counts.
    void reset();

private:
    /// Examines the buffer: delivers a complete good frame, drops a bad candidate, or waits.
    /// Returns false when it needs more bytes.
    bool step(const FrameHandler& onFrame);
    /// Drops the first `n` buffered bytes and any bytes before the next magic byte, counting the
    /// dropped bytes as skipped when `skipped`.
    void discard(std::size_t n, bool skipped);

    std::array<std::uint8_t, kMaxFrameLen> buf_{};
    std::size_t have_ = 0;
    ParserStats stats_;
};

}  // namespace sp::mavlink
