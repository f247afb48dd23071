#pragma once

// An in-memory serial link for the protocol tests: two endpoints, each with its own FrameEncoder
// and MavlinkParser, joined by two one-way channels that drop frames, corrupt bytes and delay
// delivery, all from a seeded generator, on a fake millisecond clock.

#include "link/mavlink_messages.h"
#include "link/mavlink_parser.h"

#include <cstdint>
#include <deque>
#include <functional>
#include <random>
#include <utility>

namespace sp::mavlink::test {

struct Faults {
    double dropFrame = 0.0;    ///< probability that a whole frame is lost
    double corruptByte = 0.0;  ///< probability that a byte has one bit flipped
    std::int64_t delayMs = 0;  ///< one-way latency
};

class Channel {
public:
    Channel(Faults f, std::uint32_t seed) : faults_(f), rng_(seed) {}

    void send(Bytes frame, std::int64_t now)
    {
        std::uniform_real_distribution<double> u(0.0, 1.0);
        if (faults_.dropFrame > 0.0 && u(rng_) < faults_.dropFrame)
            return;
        if (faults_.corruptByte > 0.0)
            for (auto& b : frame)
                if (u(rng_) < faults_.corruptByte)
                    b = static_cast<std::uint8_t>(b ^ (1u << (rng_() % 8)));
        queue_.emplace_back(now + faults_.delayMs, std::move(frame));
    }
    /// Hands the due bytes to `parser`.
    void deliver(std::int64_t now, MavlinkParser& parser, const MavlinkParser::FrameHandler& onFrame)
    {
        while (!queue_.empty() && queue_.front().first <= now) {
            const Bytes bytes = std::move(queue_.front().second);
            queue_.pop_front();
            parser.feed(bytes, onFrame);
        }
    }
    [[nodiscard]] bool empty() const { return queue_.empty(); }
    /// The link is cut: nothing more arrives.
    void cut() { cut_ = true; queue_.clear(); }
    [[nodiscard]] bool isCut() const { return cut_; }

private:
    Faults faults_;
    std::mt19937 rng_;
    std::deque<std::pair<std::int64_t, Bytes>> queue_;
    bool cut_ = false;
};

/// Two endpoints: "ground" (sysid 255, compid 190) and "robot" (sysid 1, compid 1).
class Link {
public:
    using Handler = std::function<void(const Message&, std::uint8_t sysid, std::uint8_t compid)>;

    Link(Faults toRobot, Faults toGround, std::uint32_t seed)
        : up_(toRobot, seed * 2654435761u + 1), down_(toGround, seed * 2246822519u + 7)
    {
    }

    std::int64_t now = 0;
    FrameEncoder groundEncoder{255, 190};
    FrameEncoder robotEncoder{1, 1};
    MavlinkParser groundParser;
    MavlinkParser robotParser;
    Handler onGround;  // messages arriving at the ground
    Handler onRobot;   // messages arriving at the robot

    void sendFromGround(const Message& m)
    {
        if (!up_.isCut())
            up_.send(encodeMessage(groundEncoder, m), now);
    }
    void sendFromRobot(const Message& m)
    {
        if (!down_.isCut())
            down_.send(encodeMessage(robotEncoder, m), now);
    }
    /// Advances the clock by `ms` and delivers what is due.
    void advance(std::int64_t ms)
    {
        now += ms;
        up_.deliver(now, robotParser, [this](const Frame& f) {
            if (auto m = decodeMessage(f); m && onRobot)
                onRobot(*m, f.sysid, f.compid);
        });
        down_.deliver(now, groundParser, [this](const Frame& f) {
            if (auto m = decodeMessage(f); m && onGround)
                onGround(*m, f.sysid, f.compid);
        });
    }
    void cut()
    {
        up_.cut();
        down_.cut();
    }

private:
    Channel up_;
    Channel down_;
};

}  // namespace sp::mavlink::test
