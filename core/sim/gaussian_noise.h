#pragma once

#include <cmath>
#include <cstdint>
#include <random>

namespace sp {

/// A seeded stream of standard normal numbers that is the same on every platform: std::mt19937_64
/// (whose output the standard fixes) turned into doubles and normals here, because
/// std::normal_distribution's algorithm is left to the library. Marsaglia's polar method; the
/// second number of each pair is kept for the next call. Never allocates.
class GaussianNoise {
public:
    /// `stream` separates independent streams drawn from one seed (GNSS, odometry, ...), so that
    /// switching one sensor's noise off does not change the numbers another sensor gets.
    GaussianNoise(std::uint64_t seed, std::uint64_t stream) : engine_(mix(seed, stream)) {}

    /// A draw from N(0, sigma^2); sigma == 0 gives exactly 0 and consumes nothing.
    double operator()(double sigma)
    {
        if (sigma == 0.0)
            return 0.0;
        return sigma * next();
    }

private:
    // SplitMix64 finaliser of seed and stream: neighbouring seeds give unrelated engine states.
    static std::uint64_t mix(std::uint64_t seed, std::uint64_t stream)
    {
        std::uint64_t z = seed + 0x9E3779B97F4A7C15ull * (stream + 1);
        z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
        z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
        return z ^ (z >> 31);
    }

    // Uniform in (-1, 1) from the top 53 bits.
    double uniform() { return static_cast<double>(engine_() >> 11) * 0x1.0p-52 - 1.0; }

    double next()
    {
        if (hasSpare_) {
            hasSpare_ = false;
            return spare_;
        }
        double u, v, s;
        do {
            u = uniform();
            v = uniform();
            s = u * u + v * v;
        } while (s >= 1.0 || s == 0.0);
        const double f = std::sqrt(-2.0 * std::log(s) / s);
        spare_ = v * f;
        hasSpare_ = true;
        return u * f;
    }

    std::mt19937_64 engine_;
    double spare_ = 0.0;
    bool hasSpare_ = false;
};

}  // namespace sp
