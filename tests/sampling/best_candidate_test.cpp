// Mitchell's best-candidate sets: uniformity on each domain, well-spaced prefixes (the
// progressive property) and the blue-noise spectrum of the toroidal square sets.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/sampling/best_candidate.h"
#include "core/sampling/pcg32.h"
#include "sampling_stats.h"

namespace curtain::sampling {
namespace {

constexpr double kPi = std::numbers::pi;

double azimuth01(const float* p) {
  double a = std::atan2(double(p[1]), double(p[0])) / (2.0 * kPi);
  return a < 0.0 ? std::min(a + 1.0, std::nextafter(1.0, 0.0)) : a;
}

// 32 bins, 31 dof, 0.1% critical value 61.10, with 1024 points (32 per bin). Each domain's
// density is tested through variables that are uniform exactly when it is right: the
// coordinates on the square; r^2 and the azimuth on the disk (uniform by area); (z+1)/2 and the
// azimuth on the sphere (Archimedes); z (uniform) or 1 - z^2 = sin^2(theta) (cosine-weighted,
// Malley) and the azimuth on the hemisphere.
TEST(BestCandidate, ChiSquareUniformOnEachDomain) {
  const double crit = test::kChi2Critical999Dof31;
  SampleTable square = bestCandidateSquare(1024, 1);
  for (uint32_t d = 0; d < 2; ++d) {
    EXPECT_LT(test::chiSquareUniform(square, 32, [d](const float* p) { return double(p[d]); }), crit);
  }
  SampleTable disk = bestCandidateDisk(1024, 2);
  EXPECT_LT(test::chiSquareUniform(disk, 32, [](const float* p) {
              return std::min(double(p[0]) * p[0] + double(p[1]) * p[1], std::nextafter(1.0, 0.0));
            }), crit);
  EXPECT_LT(test::chiSquareUniform(disk, 32, azimuth01), crit);
  SampleTable sphere = bestCandidateSphere(1024, 3);
  for (uint32_t i = 0; i < sphere.count; ++i) {
    double len = std::sqrt(double(sphere.at(i, 0)) * sphere.at(i, 0) +
                           double(sphere.at(i, 1)) * sphere.at(i, 1) +
                           double(sphere.at(i, 2)) * sphere.at(i, 2));
    ASSERT_NEAR(len, 1.0, 1e-6);
  }
  EXPECT_LT(test::chiSquareUniform(sphere, 32, [](const float* p) {
              return std::clamp(0.5 * (double(p[2]) + 1.0), 0.0, std::nextafter(1.0, 0.0));
            }), crit);
  EXPECT_LT(test::chiSquareUniform(sphere, 32, azimuth01), crit);
  SampleTable uniform = bestCandidateHemisphere(1024, 4, HemisphereWeighting::Uniform);
  SampleTable cosine = bestCandidateHemisphere(1024, 4, HemisphereWeighting::Cosine);
  for (const SampleTable* t : {&uniform, &cosine}) {
    for (uint32_t i = 0; i < t->count; ++i) ASSERT_GE(t->at(i, 2), 0.0f);
    EXPECT_LT(test::chiSquareUniform(*t, 32, azimuth01), crit);
  }
  EXPECT_LT(test::chiSquareUniform(uniform, 32, [](const float* p) {
              return std::min(double(p[2]), std::nextafter(1.0, 0.0));
            }), crit);
  EXPECT_LT(test::chiSquareUniform(cosine, 32, [](const float* p) {
              return std::clamp(1.0 - double(p[2]) * p[2], 0.0, std::nextafter(1.0, 0.0));
            }), crit);
  // And the cosine set is not uniform (the test can tell the two apart).
  EXPECT_GT(test::chiSquareUniform(cosine, 32, [](const float* p) {
              return std::min(double(p[2]), std::nextafter(1.0, 0.0));
            }), crit);
}

// Every prefix of n points has minimum distance >= c * sqrt(A / n), A the domain's area. A
// hexagonal packing has 1.07 sqrt(A/n); Mitchell's sets measure 0.70 (square) and 0.67 (sphere)
// over all prefixes, so c = 0.55 leaves a margin; the disk, the square set through the
// concentric map, loses some to the map's distortion (measured 0.505), so c = 0.42 there.
// Random points (expected minimum about sqrt(A / (pi n^2)), far below) fail at once.
double worstPrefixSpacing(const SampleTable& t, double area, bool torus) {
  double prefixMin2 = 1e30, worst = 1e30;
  for (uint32_t n = 1; n < t.count; ++n) {
    for (uint32_t j = 0; j < n; ++j) {
      double d2 = 0.0;
      for (uint32_t d = 0; d < t.dims; ++d) {
        double delta = test::axisDelta(t.at(j, d), t.at(n, d), torus);
        d2 += delta * delta;
      }
      prefixMin2 = std::min(prefixMin2, d2);
    }
    worst = std::min(worst, std::sqrt(prefixMin2) / std::sqrt(area / double(n + 1)));
  }
  return worst;
}

TEST(BestCandidate, EveryPrefixIsWellSpaced) {
  constexpr double c = 0.55, cDisk = 0.42;
  EXPECT_GE(worstPrefixSpacing(bestCandidateSquare(1024, 5), 1.0, true), c);
  EXPECT_GE(worstPrefixSpacing(bestCandidateDisk(512, 6), kPi, false), cDisk);
  EXPECT_GE(worstPrefixSpacing(bestCandidateSphere(512, 7), 4.0 * kPi, false), c);
  EXPECT_GE(worstPrefixSpacing(bestCandidateHemisphere(512, 8, HemisphereWeighting::Uniform),
                               2.0 * kPi, false), c);
  EXPECT_LT(worstPrefixSpacing(randomPoints(2, 1024, 5), 1.0, true), cDisk);
}

// The 1D set (odd table dimensions) is spaced too: prefix n has gaps >= c / n.
TEST(BestCandidate, LineIsWellSpaced) {
  SampleTable t = bestCandidateLine(256, 9);
  std::vector<double> xs;
  for (uint32_t i = 0; i < t.count; ++i) xs.push_back(t.at(i, 0));
  std::sort(xs.begin(), xs.end());
  double minGap = 1.0 - xs.back() + xs.front();
  for (size_t i = 1; i < xs.size(); ++i) minGap = std::min(minGap, xs[i] - xs[i - 1]);
  EXPECT_GT(minGap * t.count, 0.3);
}

// Periodogram over 4 sets of 1024 for 1 <= |k| < 16 (half the ring frequency): measured ~0.08,
// against 1 for random points (see poisson_disk_test.cpp for the threshold's margin).
TEST(BestCandidate, SpectrumLowBelowTheRing) {
  std::vector<SampleTable> sets;
  for (uint32_t seed = 1; seed <= 4; ++seed) sets.push_back(bestCandidateSquare(1024, seed));
  EXPECT_LT(test::meanPeriodogram(sets, 1.0, 0.5 * std::sqrt(1024.0)), 0.5);
  // The prefix of 256 points is blue noise too (progressive): |k| < 8.
  for (auto& s : sets) {
    s.count = 256;
    s.values.resize(512);
  }
  EXPECT_LT(test::meanPeriodogram(sets, 1.0, 0.5 * std::sqrt(256.0)), 0.5);
}

TEST(BestCandidate, DeterministicGivenSeed) {
  EXPECT_EQ(bestCandidateSquare(200, 3).values, bestCandidateSquare(200, 3).values);
  EXPECT_NE(bestCandidateSquare(200, 3).values, bestCandidateSquare(200, 4).values);
  // A shorter run is a prefix of a longer one with the same seed (the candidates of point i
  // do not depend on the final count).
  SampleTable a = bestCandidateSphere(100, 3), b = bestCandidateSphere(300, 3);
  for (uint32_t i = 0; i < 300; ++i) ASSERT_EQ(a.values[i], b.values[i]);
}

}  // namespace
}  // namespace curtain::sampling
