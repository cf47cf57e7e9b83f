// The order in which samplePoint reads each dimension's table (docs/distribution.md, "Sample
// tables and sample values"): the stratified sampler shuffles every dimension but the pixel with
// a nested uniform scramble of the index (shuffledTableIndex), so that the dimensions are no
// longer paired stratum for stratum, while every power-of-two prefix stays stratified.
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdio>
#include <functional>
#include <set>
#include <vector>

#include "core/sample_points.h"
#include "core/sample_tables.h"

namespace curtain {
namespace {

using sampling::SamplerKind;

std::vector<uint32_t> everyDimension() {
  std::vector<uint32_t> dims;
  for (uint32_t d = 0; d < gpu::SAMPLE_DIM_GLOSS + gpu::SAMPLE_TABLE_BOUNCES; ++d)
    dims.push_back(d);
  return dims;
}

// A permutation of [0, 2^bits) whose every prefix [0, 2^m) is one aligned block of 2^m indices:
// the property that keeps a (0,2)-sequence's prefixes nets.
TEST(ShuffledTableIndex, PermutesAndMapsEveryPrefixOntoAnAlignedBlock) {
  for (uint32_t bits : {1u, 4u, 10u, 12u}) {
    for (uint32_t seed : {0u, 1u, 0x9E3779B9u, pcgHash(5u)}) {
      const uint32_t n = 1u << bits;
      std::vector<uint32_t> order(n);
      for (uint32_t i = 0; i < n; ++i) order[i] = shuffledTableIndex(i, bits, seed);
      EXPECT_EQ(std::set<uint32_t>(order.begin(), order.end()).size(), n) << bits << " " << seed;
      for (uint32_t i = 0; i < n; ++i) ASSERT_LT(order[i], n);
      for (uint32_t m = 0; m <= bits; ++m) {
        for (uint32_t i = 0; i < (1u << m); ++i) {
          ASSERT_EQ(order[i] >> m, order[0] >> m)
              << "bits " << bits << " seed " << seed << " prefix 2^" << m;
        }
      }
    }
  }
}

// Different seeds give different orders, down to the first entry (a shuffle that left index 0 in
// place for most seeds would pair every dimension's first point).
TEST(ShuffledTableIndex, SeedsSpreadTheFirstEntry) {
  std::vector<uint32_t> firstQuarter(4, 0);
  for (uint32_t seed = 0; seed < 4096; ++seed)
    ++firstQuarter[shuffledTableIndex(0, 12, pcgHash(seed)) >> 10];
  for (uint32_t c : firstQuarter) EXPECT_NEAR(double(c), 1024.0, 160.0);  // 5 sigma of binomial
}

// Every power-of-two prefix of every stratified dimension, at several pixels and in the second
// cycle of the table, reads entries that form a (0,m,2)-net (one per elementary interval of every
// shape), before the per-pixel shift.
TEST(StratifiedSampleOrder, EveryPowerOfTwoPrefixIsANet) {
  const SampleTables t = makeSampleTables(SamplerKind::Stratified, 3, everyDimension());
  ASSERT_EQ(t.tableSize, 4096u);
  const uint32_t levels = uint32_t(std::countr_zero(t.tableSize));
  for (uint32_t dim : everyDimension()) {
    for (glm::uvec2 px : {glm::uvec2(0, 0), glm::uvec2(1, 0), glm::uvec2(37, 91)}) {
      for (uint32_t first : {0u, t.tableSize}) {
        for (uint32_t m = 0; m <= levels; ++m) {
          const uint32_t n = 1u << m;
          for (uint32_t a = 0; a <= m; ++a) {
            std::vector<uint8_t> hit(n, 0);
            for (uint32_t s = first; s < first + n; ++s) {
              const glm::vec2 p =
                  t.values[t.offsets[dim] + sampleLookup(t, dim, 0, 0, px.x, px.y, s).entry];
              const uint32_t col = uint32_t(p.x * float(1u << a)),
                             row = uint32_t(p.y * float(1u << (m - a)));
              ASSERT_EQ(hit[(row << a) | col]++, 0)
                  << "dim " << dim << " prefix 2^" << m << " shape " << a;
            }
          }
        }
      }
    }
  }
}

// How far two dimensions are from independent: over `pixels` pixels, the 4x4 cell counts of
// (value(dimA).i, value(dimB).j) for N = 256 samples and every coordinate pair i, j, as the mean
// Pearson chi-square against N/16 per cell. Each coordinate alone is stratified (64 per column
// and per row), so an independent random pairing gives the hypergeometric table's chi-square,
// about 9 in expectation; a pairing fixed by index (stratum k with stratum k) gives hundreds.
double pairingChiSquare(
    const std::function<glm::vec2(uint32_t dim, uint32_t x, uint32_t y, uint32_t s)>& value,
    uint32_t dimA, uint32_t dimB) {
  constexpr uint32_t kSamples = 256, kSide = 8;
  double sum = 0.0;
  uint32_t tables = 0;
  for (uint32_t y = 0; y < kSide; ++y) {
    for (uint32_t x = 0; x < kSide; ++x) {
      std::vector<glm::vec2> a(kSamples), b(kSamples);
      for (uint32_t s = 0; s < kSamples; ++s)
        a[s] = value(dimA, x, y, s), b[s] = value(dimB, x, y, s);
      for (int i = 0; i < 2; ++i) {
        for (int j = 0; j < 2; ++j) {
          std::vector<uint32_t> cells(16, 0);
          for (uint32_t s = 0; s < kSamples; ++s)
            ++cells[uint32_t(a[s][i] * 4.0f) * 4 + uint32_t(b[s][j] * 4.0f)];
          for (uint32_t c : cells) sum += (double(c) - 16.0) * (double(c) - 16.0) / 16.0;
          ++tables;
        }
      }
    }
  }
  return sum / tables;
}

struct DimensionPair {
  uint32_t a, b;
  const char* name;
};
// Pixel against the others, and pairs among the others (light and gloss at one bounce, the
// bounces' light tables, lens and time).
const DimensionPair kPairs[] = {
    {gpu::SAMPLE_DIM_PIXEL, gpu::SAMPLE_DIM_LIGHT, "pixel-light0"},
    {gpu::SAMPLE_DIM_PIXEL, gpu::SAMPLE_DIM_LENS, "pixel-lens"},
    {gpu::SAMPLE_DIM_PIXEL, gpu::SAMPLE_DIM_GLOSS, "pixel-gloss0"},
    {gpu::SAMPLE_DIM_LIGHT, gpu::SAMPLE_DIM_GLOSS, "light0-gloss0"},
    {gpu::SAMPLE_DIM_LIGHT, gpu::SAMPLE_DIM_LIGHT + 1, "light0-light1"},
    {gpu::SAMPLE_DIM_LENS, gpu::SAMPLE_DIM_TIME, "lens-time"},
};

// What samplePoint's per-dimension index shuffle (docs/distribution.md) prevents: read in table
// order (with the same shifts), the stratified tables pair their strata and the chi-square is far
// above independence; read through samplePoint it is near the independent value of ~9 for every
// pair. The bound, 12, is above the mean of 256 tables of expectation 9 (standard deviation about
// 0.3) by far, and below the table-order values by far (printed).
TEST(StratifiedSampleOrder, DimensionsArePairedIndependently) {
  const SampleTables t = makeSampleTables(SamplerKind::Stratified, 3, everyDimension());
  auto shuffled = [&](uint32_t dim, uint32_t x, uint32_t y, uint32_t s) {
    return samplePoint(t, dim, 0, 0, x, y, s);
  };
  auto tableOrder = [&](uint32_t dim, uint32_t x, uint32_t y, uint32_t s) {
    glm::vec2 p =
        t.values[t.offsets[dim] + s % t.tableSize] + sampleLookup(t, dim, 0, 0, x, y, s).shift;
    return p - glm::floor(p);
  };
  for (const DimensionPair& pair : kPairs) {
    const double fixed = pairingChiSquare(tableOrder, pair.a, pair.b);
    const double now = pairingChiSquare(shuffled, pair.a, pair.b);
    std::printf("%-14s chi-square per 4x4 table: table order %.1f, samplePoint %.1f\n", pair.name,
                fixed, now);
    EXPECT_LT(now, 12.0) << pair.name;
  }
  // Sensitivity: the statistic sees the defect the shuffle removes.
  EXPECT_GT(pairingChiSquare(tableOrder, gpu::SAMPLE_DIM_PIXEL, gpu::SAMPLE_DIM_LIGHT), 30.0);
}

// What table-order pairing does to an estimate (on the soft-shadow scene the stratified error
// stops falling past about 1024 spp), on a 2D integrand whose integral is known:
// f(pixel.x, light.x) = [pixel.x + light.x < 1], mean 1/2, an edge across both dimensions like a
// penumbra's. RMSE over 256 pixels of the per-pixel estimate. Paired by index (table order) the
// estimate is biased per pixel, so the error stops falling; independently paired, the interaction
// part of f converges at least like random points, N^-1/2: 4x the samples, at least 2x less error
// in expectation (1.6 allows the 256 pixels' spread, about 5% per RMSE).
TEST(StratifiedSampleOrder, ErrorKeepsFallingPast1024Samples) {
  const SampleTables t = makeSampleTables(SamplerKind::Stratified, 3, everyDimension());
  auto rmse = [&](uint32_t n, bool tableOrder) {
    double sum = 0.0;
    for (uint32_t y = 0; y < 16; ++y) {
      for (uint32_t x = 0; x < 16; ++x) {
        uint32_t inside = 0;
        for (uint32_t s = 0; s < n; ++s) {
          const float u = samplePoint(t, gpu::SAMPLE_DIM_PIXEL, 0, 0, x, y, s).x;
          glm::vec2 l = samplePoint(t, gpu::SAMPLE_DIM_LIGHT, 0, 0, x, y, s);
          if (tableOrder) {
            l = t.values[t.offsets[gpu::SAMPLE_DIM_LIGHT] + s % t.tableSize] +
                sampleLookup(t, gpu::SAMPLE_DIM_LIGHT, 0, 0, x, y, s).shift;
            l -= glm::floor(l);
          }
          inside += u + l.x < 1.0f;
        }
        const double e = double(inside) / n - 0.5;
        sum += e * e;
      }
    }
    return std::sqrt(sum / 256.0);
  };
  const double order1024 = rmse(1024, true), order4096 = rmse(4096, true);
  const double at256 = rmse(256, false), at1024 = rmse(1024, false), at4096 = rmse(4096, false);
  std::printf(
      "[u + v < 1] RMSE at 1024, 4096 spp: table order %.3g, %.3g; samplePoint %.3g (256), %.3g, "
      "%.3g\n",
      order1024, order4096, at256, at1024, at4096);
  EXPECT_GT(at256 / at1024, 1.6);
  EXPECT_GT(at1024 / at4096, 1.6);
  EXPECT_LT(at4096, order4096);
}

// The random sampler's PCG32 tables and the blue-noise sampler's best-candidate tables are
// independent runs per dimension, so table order already pairs them independently (blue noise
// keeps table order: its shuffled blocks would not be well spaced, only its prefixes are).
TEST(SampleOrder, RandomAndBlueNoiseDimensionsArePairedIndependently) {
  for (SamplerKind kind : {SamplerKind::Random, SamplerKind::BlueNoise}) {
    const SampleTables t = makeSampleTables(kind, 3, everyDimension());
    auto value = [&](uint32_t dim, uint32_t x, uint32_t y, uint32_t s) {
      return samplePoint(t, dim, 0, 0, x, y, s);
    };
    for (const DimensionPair& pair : kPairs) {
      const double c = pairingChiSquare(value, pair.a, pair.b);
      std::printf("%-10s %-14s chi-square per 4x4 table %.1f\n",
                  std::string(sampling::samplerKindName(kind)).c_str(), pair.name, c);
      // Independent pairing: ~9 with stratified margins, ~15 with random ones; all pixels shift
      // one shared table, which moves the mean by a few (measured 12.8 to 17.2 for random, 8.5
      // to 11.8 for blue noise). Paired by index it is 75 to 122 (the stratified table order).
      EXPECT_LT(c, 25.0) << sampling::samplerKindName(kind) << " " << pair.name;
    }
  }
}

// The pixel dimension keeps table order (it is the foundation's pixelSamplePosition) and the
// random and blue-noise samplers read every table in order.
TEST(SampleOrder, OnlyStratifiedNonPixelDimensionsAreShuffled) {
  for (SamplerKind kind : {SamplerKind::Random, SamplerKind::Stratified, SamplerKind::BlueNoise}) {
    const SampleTables t = makeSampleTables(kind, 3, everyDimension());
    for (uint32_t dim : everyDimension()) {
      uint32_t inOrder = 0;
      for (uint32_t s = 0; s < 2 * t.tableSize; s += 7)
        inOrder += sampleLookup(t, dim, 0, 0, 5, 9, s).entry == s % t.tableSize;
      const bool shuffled = kind == SamplerKind::Stratified && dim != gpu::SAMPLE_DIM_PIXEL;
      if (shuffled) {
        EXPECT_LT(inOrder, 20u) << dim;  // a random order leaves ~1 of 1171 in place
      } else {
        EXPECT_EQ(inOrder, (2 * t.tableSize + 6) / 7)
            << sampling::samplerKindName(kind) << " " << dim;
      }
    }
  }
  const SampleTables t = makeSampleTables(SamplerKind::Stratified, 3, everyDimension());
  const std::vector<glm::vec2> pixelTable = t.table(gpu::SAMPLE_DIM_PIXEL);
  for (uint32_t s = 0; s < 300; ++s) {
    const glm::vec2 a = samplePoint(t, gpu::SAMPLE_DIM_PIXEL, 0, 0, 11, 4, s),
                    b = pixelSamplePosition(pixelTable, 11, 4, s, 3);
    ASSERT_EQ(a, b) << s;
  }
}

// Per pixel and per cycle of the table: neighbouring pixels, and the second pass over the table,
// read the light table in other orders.
TEST(StratifiedSampleOrder, OrderDiffersPerPixelAndPerCycle) {
  const SampleTables t = makeSampleTables(SamplerKind::Stratified, 3, everyDimension());
  auto order = [&](uint32_t x, uint32_t y, uint32_t first) {
    std::vector<uint32_t> o;
    for (uint32_t s = first; s < first + 64; ++s)
      o.push_back(sampleLookup(t, gpu::SAMPLE_DIM_LIGHT, 0, 0, x, y, s).entry);
    return o;
  };
  EXPECT_NE(order(0, 0, 0), order(1, 0, 0));
  EXPECT_NE(order(0, 0, 0), order(0, 1, 0));
  EXPECT_NE(order(0, 0, 0), order(0, 0, t.tableSize));
  // Light 1 and bounce 1 are other keys, so other orders too.
  std::vector<uint32_t> light1, bounce1;
  for (uint32_t s = 0; s < 64; ++s) {
    light1.push_back(sampleLookup(t, gpu::SAMPLE_DIM_LIGHT, 0, 1, 0, 0, s).entry);
    bounce1.push_back(sampleLookup(t, gpu::SAMPLE_DIM_LIGHT + 1, 1, 0, 0, 0, s).entry);
  }
  EXPECT_NE(order(0, 0, 0), light1);
  EXPECT_NE(order(0, 0, 0), bounce1);
}

}  // namespace
}  // namespace curtain
