#include "sample_points.h"

#include <bit>
#include <chrono>

#include "error.h"
#include "sample_tables.h"
#include "sampling/void_and_cluster.h"

namespace curtain {

uint32_t SampleTables::tableCount() const {
  uint32_t n = 0;
  for (uint32_t o : offsets) n += o != gpu::INVALID_INDEX;
  return n;
}

std::vector<glm::vec2> SampleTables::table(uint32_t dim) const {
  CURTAIN_CHECK(has(dim));
  return std::vector<glm::vec2>(values.begin() + offsets[dim], values.begin() + offsets[dim] + tableSize);
}

uint32_t lightDimension(uint32_t bounce) {
  return gpu::SAMPLE_DIM_LIGHT + std::min(bounce, gpu::SAMPLE_TABLE_BOUNCES - 1);
}

uint32_t glossDimension(uint32_t bounce) {
  return gpu::SAMPLE_DIM_GLOSS + std::min(bounce, gpu::SAMPLE_TABLE_BOUNCES - 1);
}

std::vector<uint32_t> neededDimensions(const FeatureSet& f) {
  std::vector<uint32_t> dims{gpu::SAMPLE_DIM_PIXEL};
  if (f.has(gpu::FEATURE_DEPTH_OF_FIELD)) dims.push_back(gpu::SAMPLE_DIM_LENS);
  if (f.has(gpu::FEATURE_MOTION_BLUR)) dims.push_back(gpu::SAMPLE_DIM_TIME);
  if (f.has(gpu::FEATURE_SPECTRAL)) dims.push_back(gpu::SAMPLE_DIM_WAVELENGTH);
  const uint32_t bounces = std::min(f.maxUsefulDepth, gpu::SAMPLE_TABLE_BOUNCES);
  // Area lights and the environment each take one point per bounce from the light tables.
  if (f.has(gpu::FEATURE_AREA_LIGHTS) || f.has(gpu::FEATURE_ENVIRONMENT)) {
    for (uint32_t b = 0; b < bounces; ++b) dims.push_back(lightDimension(b));
  }
  // A glossy reflection is spawned at bounce b only when depth b + 2 is reachable.
  if (f.has(gpu::FEATURE_GLOSSY) && f.maxUsefulDepth > 1) {
    for (uint32_t b = 0; b < std::min(f.maxUsefulDepth - 1, gpu::SAMPLE_TABLE_BOUNCES); ++b) {
      dims.push_back(glossDimension(b));
    }
  }
  return dims;
}

SampleTables makeSampleTables(sampling::SamplerKind sampler, uint32_t seed,
                              const std::vector<uint32_t>& dimensions) {
  auto start = std::chrono::steady_clock::now();
  SampleTables t;
  t.sampler = sampler;
  t.seed = seed;
  // Best candidate costs O(q N^2): 1024 points build in well under a second.
  t.tableSize = sampler == sampling::SamplerKind::BlueNoise ? 1024u : gpu::SAMPLE_TABLE_SIZE;
  // A power of two: the stratified sampler shuffles indices within the table's base-2 blocks.
  CURTAIN_CHECK(std::has_single_bit(t.tableSize));
  t.offsets.fill(gpu::INVALID_INDEX);
  for (uint32_t dim : dimensions) {
    if (t.has(dim)) continue;
    t.offsets[dim] = uint32_t(t.values.size());
    if (dim == gpu::SAMPLE_DIM_PIXEL && sampler == sampling::SamplerKind::Stratified) {
      // The pixel dimension of the stratified sampler is the (0,2)-sequence of the foundation
      // (Sobol, digit-scrambled); the other dimensions use PMJ02 (both are (0,2)-sequences).
      for (const glm::vec2& p : makeStratified02Table(t.tableSize, seed)) t.values.push_back(p);
      continue;
    }
    sampling::SampleTable st = sampling::makeSampleTable(sampler, 2, t.tableSize, pcgHash(seed * 131u + dim));
    for (uint32_t i = 0; i < st.count; ++i) t.values.push_back({st.at(i, 0), st.at(i, 1)});
  }
  if (sampler == sampling::SamplerKind::BlueNoise) {
    sampling::BlueNoiseMask mask = sampling::voidAndCluster(gpu::BLUE_NOISE_MASK_SIZE,
                                                            gpu::BLUE_NOISE_MASK_SIZE, seed);
    t.blueNoiseMask.resize(size_t(mask.width) * mask.height);
    for (uint32_t y = 0; y < mask.height; ++y) {
      for (uint32_t x = 0; x < mask.width; ++x) t.blueNoiseMask[size_t(y) * mask.width + x] = mask.value(x, y);
    }
  }
  t.buildSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return t;
}

SampleLookup sampleLookup(const SampleTables& t, uint32_t dim, uint32_t bounce,
                          uint32_t lightIndex, uint32_t x, uint32_t y, uint32_t s) {
  CURTAIN_CHECK(t.has(dim));
  const uint32_t cycle = s / t.tableSize;
  const uint32_t key = dim + 16u * bounce + 1024u * lightIndex + 65536u * cycle;
  SampleLookup l;
  l.entry = s % t.tableSize;
  if (t.sampler == sampling::SamplerKind::BlueNoise) {
    // Not shuffled: only a best-candidate table's prefixes are well spaced, not its other aligned
    // blocks; its dimensions are independent best-candidate runs, not one index-to-stratum map.
    const uint32_t o = pcgHash(t.seed ^ pcgHash(key));
    const uint32_t n = gpu::BLUE_NOISE_MASK_SIZE, m = n - 1;
    l.shift.x = t.blueNoiseMask[((y + ((o >> 6) & 63u)) & m) * n + ((x + (o & 63u)) & m)];
    l.shift.y = t.blueNoiseMask[((y + ((o >> 18) & 63u)) & m) * n + ((x + ((o >> 12) & 63u)) & m)];
    return l;
  }
  const uint32_t h = pcgHash(x + pcgHash(y + pcgHash(t.seed + 0x9E3779B9u * key)));
  l.shift = glm::vec2(hashToUnitFloat(h), hashToUnitFloat(pcgHash(h)));
  // The pixel dimension keeps the table order (it stays the foundation's pixelSamplePosition);
  // shuffling every other one with its own seed decorrelates all pairs. PCG32 points need none.
  if (t.sampler == sampling::SamplerKind::Stratified && dim != gpu::SAMPLE_DIM_PIXEL) {
    const uint32_t sizeLog2 = uint32_t(std::countr_zero(t.tableSize));
    l.entry = shuffledTableIndex(l.entry, sizeLog2, pcgHash(pcgHash(h)));
  }
  return l;
}

glm::vec2 samplePoint(const SampleTables& t, uint32_t dim, uint32_t bounce, uint32_t lightIndex,
                      uint32_t x, uint32_t y, uint32_t s) {
  const SampleLookup l = sampleLookup(t, dim, bounce, lightIndex, x, y, s);
  glm::vec2 p = t.values[t.offsets[dim] + l.entry] + l.shift;
  return p - glm::floor(p);
}

}  // namespace curtain
