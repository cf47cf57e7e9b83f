// Bridson's Poisson disk sets: the empty-disk property (exact, in the stored floats),
// maximality (the lecture's condition 2, checked on a fine grid), uniformity and the spectrum.
#include <gtest/gtest.h>

#include <cmath>
#include <ostream>

#include "core/sampling/pcg32.h"
#include "core/sampling/poisson_disk.h"
#include "sampling_stats.h"

namespace curtain::sampling {
namespace {

struct Case {
  uint32_t dims;
  double radius;
  bool toroidal;
  uint32_t gridRes;  // maximality probe grid per axis (spacing well under r)
};

void PrintTo(const Case& c, std::ostream* os) {
  *os << c.dims << "D r=" << c.radius << (c.toroidal ? " torus" : " bounded");
}

class PoissonDisk : public ::testing::TestWithParam<Case> {};

// Empty disk: no pair closer than r. Maximality: every probe point (cell centres of a res^d
// grid, spacing r/16 in 2D and r/7 in 3D) is within r * (1 + kGapTolerance) of a sample, the
// bound fillGaps guarantees (poisson_disk.h); on the torus distances wrap, in the bounded cube
// the probes and the samples are all inside [0,1)^d, so the boundary needs no special case.
TEST_P(PoissonDisk, EmptyDiskAndMaximal) {
  const Case& c = GetParam();
  PoissonDiskOptions options;
  options.dims = c.dims;
  options.radius = c.radius;
  options.toroidal = c.toroidal;
  SampleTable t = poissonDisk(options, 17);
  ASSERT_GT(t.count, 100u);
  for (float v : t.values) ASSERT_TRUE(v >= 0.0f && v < 1.0f);
  double r2 = c.radius * c.radius;
  EXPECT_GE(test::minDistance2(t, c.toroidal, 1.01 * c.radius), r2);
  double cover = test::coverageRadius(t, c.toroidal, c.gridRes, 2.0 * c.radius);
  EXPECT_LT(cover, c.radius * (1.0 + kGapTolerance)) << t.count << " samples";
}

INSTANTIATE_TEST_SUITE_P(Sets, PoissonDisk,
                         ::testing::Values(Case{2, 0.03, true, 540}, Case{2, 0.03, false, 540},
                                           Case{3, 0.08, true, 90}, Case{3, 0.08, false, 90}),
                         [](const auto& info) {
                           return std::to_string(info.param.dims) + "D" +
                                  (info.param.toroidal ? "Torus" : "Bounded");
                         });

// Without the gap filling, Bridson's k = 30 tries leave voids: the probe finds points farther
// than r from every sample, which shows the maximality check can fail.
TEST(PoissonDiskPlain, BridsonAloneLeavesVoids) {
  PoissonDiskOptions options;
  options.radius = 0.03;
  options.fillGaps = false;
  SampleTable t = poissonDisk(options, 17);
  EXPECT_GE(test::minDistance2(t, true, 1.01 * options.radius), options.radius * options.radius);
  EXPECT_GT(test::coverageRadius(t, true, 540, 2.0 * options.radius), 1.01 * options.radius);
}

// Each coordinate uniform: 32 bins (31 dof, 0.1% critical value 61.10) for the 4D set of about
// 1700 samples (53 per bin), 64 bins (63 dof, 103.44) for the larger 2D and 3D sets.
TEST(PoissonDiskUniformity, ChiSquarePerDimension) {
  struct Set {
    uint32_t dims;
    double radius;
    uint32_t bins;
    double critical;
  };
  for (Set s : {Set{2, 0.012, 64, test::kChi2Critical999Dof63},
                Set{3, 0.05, 64, test::kChi2Critical999Dof63},
                Set{4, 0.15, 32, test::kChi2Critical999Dof31}}) {
    PoissonDiskOptions options;
    options.dims = s.dims;
    options.radius = s.radius;
    SampleTable t = poissonDisk(options, 3);
    ASSERT_GE(t.count, 5u * s.bins);
    for (uint32_t d = 0; d < s.dims; ++d) {
      double chi2 = test::chiSquareUniform(t, s.bins, [d](const float* p) { return double(p[d]); });
      EXPECT_LT(chi2, s.critical) << s.dims << "D, dimension " << d;
    }
  }
}

TEST(PoissonDiskCount, HitsTheCountKeepsTheRadius) {
  for (uint32_t dims : {2u, 3u, 4u}) {
    PoissonDiskOptions options;
    options.dims = dims;
    SampleTable t = poissonDiskCount(options, 600, 9);
    ASSERT_EQ(t.count, 600u);
    ASSERT_EQ(t.dims, dims);
    // The retries only shrink the radius from the estimate, by a few percent at most.
    double r = 0.9 * poissonRadiusForCount(dims, 600);
    EXPECT_GE(test::minDistance2(t, true, r), r * r) << dims << "D";
  }
}

TEST(PoissonDiskCount, DeterministicGivenSeed) {
  PoissonDiskOptions options;
  EXPECT_EQ(poissonDiskCount(options, 300, 4).values, poissonDiskCount(options, 300, 4).values);
  EXPECT_NE(poissonDiskCount(options, 300, 4).values, poissonDiskCount(options, 300, 5).values);
}

// The periodogram (sampling_stats.h) averaged over 4 toroidal sets of 1024 samples, for
// 1 <= |k| < 0.5 sqrt(N) = 16, about half the ring frequency 1/r ~ 1.1 sqrt(N): a hard-core set
// has almost no power there (measured ~0.1). Random points have expectation 1 at every k != 0
// and the average over ~1600 terms has a standard deviation of ~0.03, so the threshold 0.5 is
// ~15 standard deviations from both.
TEST(PoissonDiskSpectrum, LowPowerBelowTheRing) {
  std::vector<SampleTable> blue, white;
  for (uint32_t seed = 1; seed <= 4; ++seed) {
    blue.push_back(poissonDiskCount(PoissonDiskOptions{}, 1024, seed));
    white.push_back(randomPoints(2, 1024, seed));
  }
  double lo = 1.0, hi = 0.5 * std::sqrt(1024.0);
  EXPECT_LT(test::meanPeriodogram(blue, lo, hi), 0.5);
  double whitePower = test::meanPeriodogram(white, lo, hi);
  EXPECT_GT(whitePower, 0.85);
  EXPECT_LT(whitePower, 1.15);
}

}  // namespace
}  // namespace curtain::sampling
