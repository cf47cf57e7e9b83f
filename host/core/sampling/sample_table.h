// Host-made sample tables (design.md §1): point sets indexed by sample number, made once per
// scene and sampler and uploaded to the GPU. Every generator in host/core/sampling returns its
// points in this one sample-major layout, so tests, benchmarks and the upload read them alike.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string_view>
#include <vector>

#include "../error.h"

namespace curtain::sampling {

// `count` points of `dims` floats each; point i occupies values[i*dims, (i+1)*dims).
struct SampleTable {
  uint32_t dims = 0;
  uint32_t count = 0;
  std::vector<float> values;  // count * dims, sample-major

  float at(uint32_t i, uint32_t d) const { return values[size_t(i) * dims + d]; }
  float& at(uint32_t i, uint32_t d) { return values[size_t(i) * dims + d]; }
  const float* point(uint32_t i) const { return values.data() + size_t(i) * dims; }
};

// A table with room for `count` points of `dims` floats, all zero.
SampleTable makeEmptyTable(uint32_t dims, uint32_t count);

enum class SamplerKind {
  Random,      // PCG32 uniform points (pcg32.h)
  Stratified,  // progressive multi-jittered (0,2) pairs (pmj02.h)
  BlueNoise,   // Mitchell best-candidate pairs on the torus (best_candidate.h)
};

// The lower-case name the command line and scene files use: "random", "stratified", "bluenoise".
std::string_view samplerKindName(SamplerKind kind);

// Parses a sampler name; the error lists the valid names.
Result<SamplerKind> parseSamplerKind(std::string_view name);

// A table of `count` points in [0,1)^dims, deterministic given `seed`, whose every prefix is as
// well distributed as the kind allows (progressive accumulation never knows the final count).
// dims > 2 pairs independent 2D sets (dimensions 2j and 2j+1 come from the j-th set, made with a
// seed derived from `seed` and j), because a 2D set is what both PMJ02 and best-candidate
// stratify; an odd last dimension takes the first coordinate of one more 2D set.
SampleTable makeSampleTable(SamplerKind kind, uint32_t dims, uint32_t count, uint32_t seed);

}  // namespace curtain::sampling
