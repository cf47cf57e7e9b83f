// The sample tables of one render and the value of any sample dimension at any pixel and sample
// index (docs/distribution.md, "Sample tables and sample values"). The GLSL twin is
// samplePoint() in shaders/lib/sampling.glsl; the oracle calls this one, so both place every
// sample identically.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "feature_set.h"
#include "sampling/sample_table.h"

namespace curtain {

struct SampleTables {
  sampling::SamplerKind sampler = sampling::SamplerKind::Stratified;
  uint32_t seed = 1;
  uint32_t tableSize = 0;
  std::vector<glm::vec2> values;  // every table made, back to back
  std::array<uint32_t, gpu::SAMPLE_DIM_COUNT> offsets{};  // INVALID_INDEX: dimension not made
  std::vector<float> blueNoiseMask;  // BLUE_NOISE_MASK_SIZE^2 values in [0,1), bluenoise only
  double buildSeconds = 0.0;

  bool has(uint32_t dim) const { return offsets[dim] != gpu::INVALID_INDEX; }
  // Number of tables made, for `curtain info` and --stats.
  uint32_t tableCount() const;
  // The pixel table alone (the foundation's pixelSamplePosition() takes it).
  std::vector<glm::vec2> table(uint32_t dim) const;
};

// The dimensions a FeatureSet needs (pixel always; lens with depth of field; time with motion
// blur; light tables for area lights and gloss tables for glossy materials, one per bounce up
// to the useful depth).
std::vector<uint32_t> neededDimensions(const FeatureSet& features);

SampleTables makeSampleTables(sampling::SamplerKind sampler, uint32_t seed,
                              const std::vector<uint32_t>& dimensions);

// The table dimension used at a bounce (0 = camera ray's hit): the per-bounce tables of light and
// gloss, with deeper bounces reusing the last.
uint32_t lightDimension(uint32_t bounce);
uint32_t glossDimension(uint32_t bounce);

// Where a sample value comes from: entry `entry` (0 <= entry < tableSize) of the dimension's
// table, toroidally shifted by `shift`. For the stratified sampler every dimension but the pixel
// reads its table in a per-dimension, per-pixel shuffled order (shuffledTableIndex), so that
// stratum k of one dimension no longer always pairs with stratum k of another.
struct SampleLookup {
  uint32_t entry = 0;
  glm::vec2 shift{0.0f};
};
SampleLookup sampleLookup(const SampleTables& tables, uint32_t dim, uint32_t bounce,
                          uint32_t lightIndex, uint32_t x, uint32_t y, uint32_t s);

// The sample value of `dim` at `bounce`, for light `lightIndex` (0 otherwise), pixel (x, y) and
// sample index `s`: fract(table entry + shift) of sampleLookup. The dimension must have been made.
glm::vec2 samplePoint(const SampleTables& tables, uint32_t dim, uint32_t bounce, uint32_t lightIndex,
                      uint32_t x, uint32_t y, uint32_t s);

}  // namespace curtain
