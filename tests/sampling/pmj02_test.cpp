// PCG32 uniform points and PMJ02: uniformity (chi-square) and the (0,2) stratification of every
// power-of-two prefix (Christensen et al. 2018's defining property).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "core/sampling/pcg32.h"
#include "core/sampling/pmj02.h"
#include "sampling_stats.h"

namespace curtain::sampling {
namespace {

// One coordinate of the point: the chi-square statistic's input.
auto coordinate(uint32_t d) {
  return [d](const float* p) { return double(p[d]); };
}

TEST(Pcg32, MatchesOneillReferenceOutput) {
  // pcg32-demo (O'Neill's reference C code) seeded with pcg32_srandom(42, 54) prints these.
  Pcg32 rng(42u, 54u);
  const uint32_t expected[6] = {0xa15c02b7, 0x7b47f409, 0xba1d3330,
                                0x83d2f293, 0xbfa4784b, 0xcbed606e};
  for (uint32_t e : expected) EXPECT_EQ(rng.nextU32(), e);
}

// 64 bins, 63 degrees of freedom, 0.1% critical value 103.44 per dimension.
TEST(RandomPoints, ChiSquareUniformPerDimension) {
  SampleTable t = randomPoints(4, 4096, 7);
  ASSERT_EQ(t.values.size(), 4u * 4096u);
  for (uint32_t d = 0; d < 4; ++d) {
    EXPECT_LT(test::chiSquareUniform(t, 64, coordinate(d)), test::kChi2Critical999Dof63)
        << "dimension " << d;
  }
}

TEST(RandomPoints, DeterministicGivenSeed) {
  EXPECT_EQ(randomPoints(3, 100, 5).values, randomPoints(3, 100, 5).values);
  EXPECT_NE(randomPoints(3, 100, 5).values, randomPoints(3, 100, 6).values);
}

// Each of the k+1 shapes 2^a x 2^(k-a) of every prefix of length 2^k holds one point per
// interval, k = 0 .. 12 (4096 points), for several seeds.
TEST(Pmj02, EveryPowerOfTwoPrefixIsStratifiedInAllElementaryIntervals) {
  for (uint32_t seed : {1u, 2u, 3u, 1234u}) {
    SampleTable t = pmj02(4096, seed);
    for (uint32_t k = 0; (1u << k) <= t.count; ++k) {
      uint32_t n = 1u << k;
      for (uint32_t a = 0; a <= k; ++a) {
        std::vector<int> hits(n, 0);
        for (uint32_t i = 0; i < n; ++i) {
          uint32_t col = uint32_t(double(t.at(i, 0)) * double(1u << a));
          uint32_t row = uint32_t(double(t.at(i, 1)) * double(1u << (k - a)));
          ASSERT_LT(col, 1u << a);
          ASSERT_LT(row, 1u << (k - a));
          ++hits[(row << a) | col];
        }
        for (uint32_t s = 0; s < n; ++s) {
          ASSERT_EQ(hits[s], 1) << "seed " << seed << " prefix " << n << " shape 2^" << a
                                << " x 2^" << (k - a) << " interval " << s;
        }
      }
    }
  }
}

// Prefixes of length 4^k: one point per cell of the 2^k x 2^k grid (a consequence of the above,
// checked directly because it is what the renderer's progressive accumulation relies on).
TEST(Pmj02, PowerOfFourPrefixesFillTheSquareGrid) {
  SampleTable t = pmj02(4096, 99);
  for (uint32_t side = 1; side * side <= t.count; side *= 2) {
    std::vector<int> hits(side * side, 0);
    for (uint32_t i = 0; i < side * side; ++i) {
      ++hits[uint32_t(t.at(i, 1) * side) * side + uint32_t(t.at(i, 0) * side)];
    }
    for (int h : hits) ASSERT_EQ(h, 1) << "grid " << side;
  }
}

// The balanced odd step: points [2*4^j, 3*4^j) form a (0,2) set by themselves.
TEST(Pmj02, BalancedThirdQuarterIsItselfStratified) {
  SampleTable t = pmj02(4096, 5);
  for (uint32_t j = 1; 4 * (1u << (2 * j)) <= t.count; ++j) {
    uint32_t n = 1u << (2 * j), k = 2 * j;
    for (uint32_t a = 0; a <= k; ++a) {
      std::vector<int> hits(n, 0);
      for (uint32_t i = 2 * n; i < 3 * n; ++i) {
        uint32_t col = uint32_t(double(t.at(i, 0)) * double(1u << a));
        uint32_t row = uint32_t(double(t.at(i, 1)) * double(1u << (k - a)));
        ++hits[(row << a) | col];
      }
      for (int h : hits) ASSERT_EQ(h, 1) << "4^" << j << " shape " << a;
    }
  }
}

TEST(Pmj02, ChiSquareUniformPerDimension) {
  // Stratified sets are far more even than random ones; the test only guards against bias.
  SampleTable t = pmj02Padded(5, 4096, 3);
  for (uint32_t d = 0; d < 5; ++d) {
    EXPECT_LT(test::chiSquareUniform(t, 64, coordinate(d)), test::kChi2Critical999Dof63)
        << "dimension " << d;
  }
}

TEST(Pmj02, NonPowerOfTwoCountIsAPrefixOfTheLongerSequence) {
  SampleTable a = pmj02(1000, 8), b = pmj02(4096, 8);
  for (uint32_t i = 0; i < a.count; ++i) {
    ASSERT_EQ(a.at(i, 0), b.at(i, 0));
    ASSERT_EQ(a.at(i, 1), b.at(i, 1));
  }
}

TEST(Pmj02, PaddedPairsAreStratifiedAndIndependent) {
  SampleTable t = pmj02Padded(4, 256, 11);
  ASSERT_EQ(t.dims, 4u);
  for (uint32_t pair = 0; pair < 2; ++pair) {
    std::vector<int> hits(256, 0);
    for (uint32_t i = 0; i < 256; ++i) {
      ++hits[uint32_t(t.at(i, 2 * pair + 1) * 16) * 16 + uint32_t(t.at(i, 2 * pair) * 16)];
    }
    for (int h : hits) ASSERT_EQ(h, 1) << "pair " << pair;
  }
  // Different pairs come from different sequences.
  EXPECT_NE(t.at(5, 0), t.at(5, 2));
  // Cross pairs (0, 2) are not stratified like a (0,2) pair: with 256 points in a 16x16 grid
  // some cell must be empty (an independent pair leaves about 256/e of them empty).
  std::vector<int> cross(256, 0);
  for (uint32_t i = 0; i < 256; ++i) ++cross[uint32_t(t.at(i, 2) * 16) * 16 + uint32_t(t.at(i, 0) * 16)];
  EXPECT_GT(std::count(cross.begin(), cross.end(), 0), 40);
}

}  // namespace
}  // namespace curtain::sampling
