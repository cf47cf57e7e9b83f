// The SampleTable factory and the sampler names.
#include <gtest/gtest.h>

#include "core/sampling/sample_table.h"

namespace curtain::sampling {
namespace {

TEST(SamplerKind, ParsesEveryName) {
  for (SamplerKind kind : {SamplerKind::Random, SamplerKind::Stratified, SamplerKind::BlueNoise}) {
    Result<SamplerKind> parsed = parseSamplerKind(samplerKindName(kind));
    ASSERT_TRUE(parsed.ok());
    EXPECT_EQ(parsed.value(), kind);
  }
}

TEST(SamplerKind, UnknownNameListsTheValidOnes) {
  Result<SamplerKind> parsed = parseSamplerKind("sobol");
  ASSERT_FALSE(parsed.ok());
  EXPECT_EQ(parsed.error().message,
            "sampler: unknown sampler 'sobol' (valid: random, stratified, bluenoise)");
  EXPECT_FALSE(parseSamplerKind("").ok());
  EXPECT_FALSE(parseSamplerKind("Random").ok());  // names are exact
}

TEST(SampleTable, EveryKindMakesDeterministicTablesInTheUnitCube) {
  for (SamplerKind kind : {SamplerKind::Random, SamplerKind::Stratified, SamplerKind::BlueNoise}) {
    for (uint32_t dims : {1u, 2u, 3u, 5u}) {
      SampleTable t = makeSampleTable(kind, dims, 100, 42);
      ASSERT_EQ(t.dims, dims);
      ASSERT_EQ(t.count, 100u);
      ASSERT_EQ(t.values.size(), 100u * dims);
      for (float v : t.values) ASSERT_TRUE(v >= 0.0f && v < 1.0f) << samplerKindName(kind);
      EXPECT_EQ(t.values, makeSampleTable(kind, dims, 100, 42).values);
      EXPECT_NE(t.values, makeSampleTable(kind, dims, 100, 43).values);
      EXPECT_EQ(t.at(7, dims - 1), t.values[7 * dims + dims - 1]);
    }
  }
}

// Stratified tables: each pair (2j, 2j+1) keeps the 4^k-prefix grid stratification.
TEST(SampleTable, StratifiedPairsAreStratified) {
  SampleTable t = makeSampleTable(SamplerKind::Stratified, 4, 64, 1);
  for (uint32_t pair = 0; pair < 2; ++pair) {
    std::vector<int> hits(64, 0);
    for (uint32_t i = 0; i < 64; ++i) {
      ++hits[uint32_t(t.at(i, 2 * pair + 1) * 8) * 8 + uint32_t(t.at(i, 2 * pair) * 8)];
    }
    for (int h : hits) EXPECT_EQ(h, 1);
  }
}

}  // namespace
}  // namespace curtain::sampling
