// A small portable pseudo-random generator: the same seed gives the same numbers on every
// platform and library version (std:: distributions do not promise that).
// SplitMix64 (Steele, Lea & Flood, OOPSLA 2014) expands a seed; xoshiro256** (Blackman &
// Vigna, ACM TOMS 2021) generates the stream; uniform() maps 53 bits to [0, 1).
#pragma once

#include <cstdint>

namespace trackbed::contact {

/// SplitMix64: used to turn one 64-bit seed into well-mixed state words.
class SplitMix64 {
public:
    explicit SplitMix64(std::uint64_t seed) : state_(seed) {}
    std::uint64_t next() {
        std::uint64_t z = (state_ += 0x9E3779B97F4A7C15ull);
        z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
        z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
        return z ^ (z >> 31);
    }

private:
    std::uint64_t state_;
};

/// xoshiro256**: one independent stream per (seed, stream id).
class RandomStream {
public:
    RandomStream(std::uint64_t seed, std::uint64_t streamId) {
        // Mix the stream id in with an odd constant so neighbouring ids start far apart.
        SplitMix64 mix(seed ^ (0xD1B54A32D192ED03ull * (streamId + 1)));
        for (auto& w : s_) w = mix.next();
    }
    std::uint64_t next() {
        const std::uint64_t result = rotl(s_[1] * 5, 7) * 9;
        const std::uint64_t t = s_[1] << 17;
        s_[2] ^= s_[0];
        s_[3] ^= s_[1];
        s_[1] ^= s_[2];
        s_[0] ^= s_[3];
        s_[2] ^= t;
        s_[3] = rotl(s_[3], 45);
        return result;
    }
    /// Uniform on [0, 1) with 53 random bits (exactly representable doubles).
    double uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }

private:
    static std::uint64_t rotl(std::uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }
    std::uint64_t s_[4];
};

} // namespace trackbed::contact
