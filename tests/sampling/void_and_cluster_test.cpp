// Void-and-cluster masks: a permutation of the ranks, and blue-noise thresholds.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <vector>

#include "core/sampling/void_and_cluster.h"
#include "sampling_stats.h"

namespace curtain::sampling {
namespace {

TEST(VoidAndCluster, EveryRankExactlyOnce) {
  for (auto [w, h] : {std::pair{64u, 64u}, std::pair{32u, 48u}}) {
    BlueNoiseMask mask = voidAndCluster(w, h, 1);
    ASSERT_EQ(mask.ranks.size(), size_t(w) * h);
    std::vector<int> seen(w * h, 0);
    for (uint32_t r : mask.ranks) {
      ASSERT_LT(r, w * h);
      ++seen[r];
    }
    for (int s : seen) ASSERT_EQ(s, 1);
    for (uint32_t y = 0; y < h; ++y) {
      for (uint32_t x = 0; x < w; ++x) {
        float v = mask.value(x, y);
        ASSERT_TRUE(v >= 0.0f && v < 1.0f);
        ASSERT_EQ(uint32_t(v * float(w * h)), mask.rank(x, y));
      }
    }
  }
}

// The pixels below a threshold (n of them, at pixel centres on the unit torus) are blue noise.
// A random n of the N lattice pixels (drawn without replacement) has E[P(k)] = 1 - n/N at the
// lattice's frequencies k != 0 (mod the size), so the bar is scaled by that: the periodogram for
// 1 <= |k| < 0.5 sqrt(n) must average below 0.5 (1 - n/N), for n = N/8, N/4, N/2 of a 64x64
// mask (|k| < 23 < 32, the Nyquist limit). White-noise ranks (a shuffled mask) fail it.
SampleTable thresholdPoints(const BlueNoiseMask& mask, uint32_t n) {
  SampleTable t = makeEmptyTable(2, n);
  uint32_t i = 0;
  for (uint32_t y = 0; y < mask.height; ++y) {
    for (uint32_t x = 0; x < mask.width; ++x) {
      if (mask.rank(x, y) < n) {
        t.at(i, 0) = (x + 0.5f) / mask.width;
        t.at(i, 1) = (y + 0.5f) / mask.height;
        ++i;
      }
    }
  }
  EXPECT_EQ(i, n);
  return t;
}

TEST(VoidAndCluster, ThresholdsHaveLowPowerAtLowFrequencies) {
  BlueNoiseMask mask = voidAndCluster(64, 64, 2);
  BlueNoiseMask white = mask;
  // A fixed pseudo-random permutation of the ranks: same ranks, no spatial structure.
  for (uint32_t i = uint32_t(white.ranks.size()) - 1; i > 0; --i) {
    uint32_t j = (i * 2654435761u + 12345u) % (i + 1);
    std::swap(white.ranks[i], white.ranks[j]);
  }
  for (uint32_t n : {512u, 1024u, 2048u}) {
    double hi = 0.5 * std::sqrt(double(n)), randomLevel = 1.0 - double(n) / 4096.0;
    double blue = test::meanPeriodogram({thresholdPoints(mask, n)}, 1.0, hi);
    double noise = test::meanPeriodogram({thresholdPoints(white, n)}, 1.0, hi);
    EXPECT_LT(blue, 0.5 * randomLevel) << n;
    EXPECT_GT(noise, 0.8 * randomLevel) << n;
    RecordProperty("power_" + std::to_string(n), std::to_string(blue / randomLevel));
  }
}

TEST(VoidAndCluster, DeterministicGivenSeed) {
  EXPECT_EQ(voidAndCluster(32, 32, 4).ranks, voidAndCluster(32, 32, 4).ranks);
  EXPECT_NE(voidAndCluster(32, 32, 4).ranks, voidAndCluster(32, 32, 5).ranks);
}

// The budget: 128x128 in well under 5 s (release); generous for sanitizer/debug runs.
TEST(VoidAndCluster, LargeMaskIsFast) {
  auto start = std::chrono::steady_clock::now();
  BlueNoiseMask mask = voidAndCluster(128, 128, 3);
  double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_EQ(mask.ranks.size(), 128u * 128u);
  EXPECT_LT(seconds, 15.0);
  RecordProperty("seconds", std::to_string(seconds));
}

}  // namespace
}  // namespace curtain::sampling
