#pragma once
#include <cstdint>

namespace hopperlab {

// SplitMix64 (Steele, Lea, Flood 2014): a bijective mixer, used to derive
// independent seeds from (experiment seed, point, sample).
inline std::uint64_t splitMix64(std::uint64_t z) {
    z += 0x9e3779b97f4a7c15ULL;
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
}

// The seed of one sample is a pure function of where it sits in the
// experiment, never of which thread or rank runs it.
inline std::uint64_t sampleSeed(std::uint64_t experimentSeed, std::uint64_t point,
                                std::uint64_t sample) {
    return splitMix64(splitMix64(splitMix64(experimentSeed) ^ point) ^ (sample << 1 | 1));
}

// xoshiro256** (Blackman, Vigna 2018). Our own uniform() keeps sequences
// identical across standard libraries, unlike std::uniform_real_distribution.
class Random {
public:
    explicit Random(std::uint64_t seed) {
        for (auto& s : state_) s = seed = splitMix64(seed);
    }

    std::uint64_t next() {
        const std::uint64_t result = rotl(state_[1] * 5, 7) * 9;
        const std::uint64_t t = state_[1] << 17;
        state_[2] ^= state_[0];
        state_[3] ^= state_[1];
        state_[1] ^= state_[2];
        state_[0] ^= state_[3];
        state_[2] ^= t;
        state_[3] = rotl(state_[3], 45);
        return result;
    }

    // Uniform in [0, 1) with 53 random bits.
    double uniform() { return double(next() >> 11) * 0x1.0p-53; }
    double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
    // Uniform integer in [0, n).
    std::uint64_t below(std::uint64_t n) { return next() % n; }

private:
    static std::uint64_t rotl(std::uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }
    std::uint64_t state_[4];
};

}  // namespace hopperlab
