// PCG32 (O'Neill 2014, "PCG: A Family of Simple Fast Space-Efficient Statistically Good
// Algorithms for Random Number Generation", the XSH-RR 64/32 member): a 64-bit LCG state with a
// permuted 32-bit output. Small, fast, passes TestU01's BigCrush, and has independent streams
// (the odd increment), which the generators use to give each 2D pair its own sequence.
#pragma once

#include <cstdint>

#include "sample_table.h"

namespace curtain::sampling {

class Pcg32 {
 public:
  // O'Neill's pcg32_srandom_r: state and stream both derived from the seed words.
  explicit Pcg32(uint64_t seed = 0x853c49e6748fea9bull, uint64_t stream = 0xda3e39cb94b95bdbull) {
    inc_ = (stream << 1u) | 1u;
    nextU32();
    state_ += seed;
    nextU32();
  }

  uint32_t nextU32() {
    uint64_t old = state_;
    state_ = old * 6364136223846793005ull + inc_;
    uint32_t xorshifted = uint32_t(((old >> 18u) ^ old) >> 27u);
    uint32_t rot = uint32_t(old >> 59u);
    return (xorshifted >> rot) | (xorshifted << ((32u - rot) & 31u));
  }

  // Uniform in [0, bound) without modulo bias (O'Neill's threshold rejection).
  uint32_t bounded(uint32_t bound) {
    uint32_t threshold = (0u - bound) % bound;
    for (;;) {
      uint32_t r = nextU32();
      if (r >= threshold) return r % bound;
    }
  }

  // 24 random bits as a float in [0, 1): every value is exactly representable, so it is < 1.
  float nextFloat() { return float(nextU32() >> 8) * (1.0f / 16777216.0f); }
  // 53 random bits as a double in [0, 1).
  double nextDouble() {
    uint64_t bits = (uint64_t(nextU32()) << 21) ^ (nextU32() >> 11);
    return double(bits & ((1ull << 53) - 1)) * (1.0 / 9007199254740992.0);
  }

 private:
  uint64_t state_ = 0;
  uint64_t inc_ = 1;
};

// The generator every sampling routine starts from for (seed, stream): distinct streams give
// statistically independent sequences for one user seed.
inline Pcg32 makeRng(uint32_t seed, uint32_t stream) {
  return Pcg32(0x9E3779B97F4A7C15ull ^ (uint64_t(seed) << 1), uint64_t(stream) * 2654435761u + 1u);
}

// A seed for the index-th sub-generator of `seed` (e.g. the j-th 2D set of a padded table).
inline uint32_t pcgSeedMix(uint32_t seed, uint32_t index) {
  return makeRng(seed, 0x5EEDu + index).nextU32();
}

// `count` independent uniform points in [0,1)^dims from PCG32 (a stream of its own per seed).
SampleTable randomPoints(uint32_t dims, uint32_t count, uint32_t seed);

}  // namespace curtain::sampling
