#pragma once

#include <Eigen/Core>

#include <bit>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace sp {

/// A cache key of exact values: doubles by their bits (with -0 as +0), so that two keys are equal
/// only when every input is identical, without tolerance. For caches whose entry must be exactly
/// what computing it again would give (the straight-rows leg layouts, the path checks' pieces).
struct ExactKey {
    std::vector<std::uint64_t> words;

    void add(double v) { words.push_back(std::bit_cast<std::uint64_t>(v == 0.0 ? 0.0 : v)); }
    void add(std::int64_t v) { words.push_back(static_cast<std::uint64_t>(v)); }
    void add(bool v) { words.push_back(v ? 1u : 0u); }
    void add(const Eigen::Vector2d& v)
    {
        add(v.x());
        add(v.y());
    }

    friend bool operator==(const ExactKey&, const ExactKey&) = default;
};

/// Word-wise hash of an ExactKey (splitmix64 finaliser per word): about a nanosecond a word, so
/// that keying 35 000 spline segments costs well under a millisecond.
struct ExactKeyHash {
    [[nodiscard]] std::size_t operator()(const ExactKey& k) const noexcept
    {
        std::uint64_t h = 0x9e3779b97f4a7c15ull ^ k.words.size();
        for (std::uint64_t w : k.words) {
            std::uint64_t z = w + 0x9e3779b97f4a7c15ull + (h << 6) + (h >> 2);
            z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
            z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
            h ^= z ^ (z >> 31);
        }
        return static_cast<std::size_t>(h);
    }
};

}  // namespace sp
