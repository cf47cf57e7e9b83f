#include "sample_table.h"

#include <string>

#include "best_candidate.h"
#include "pcg32.h"
#include "pmj02.h"

namespace curtain::sampling {

SampleTable makeEmptyTable(uint32_t dims, uint32_t count) {
  CURTAIN_CHECK(dims > 0);
  SampleTable table;
  table.dims = dims;
  table.count = count;
  table.values.assign(size_t(dims) * count, 0.0f);
  return table;
}

std::string_view samplerKindName(SamplerKind kind) {
  switch (kind) {
    case SamplerKind::Random: return "random";
    case SamplerKind::Stratified: return "stratified";
    case SamplerKind::BlueNoise: return "bluenoise";
  }
  return "?";
}

Result<SamplerKind> parseSamplerKind(std::string_view name) {
  for (SamplerKind kind : {SamplerKind::Random, SamplerKind::Stratified, SamplerKind::BlueNoise}) {
    if (name == samplerKindName(kind)) return kind;
  }
  return makeError("sampler", "unknown sampler '" + std::string(name) +
                                  "' (valid: random, stratified, bluenoise)");
}

SampleTable makeSampleTable(SamplerKind kind, uint32_t dims, uint32_t count, uint32_t seed) {
  CURTAIN_CHECK(dims > 0 && count > 0);
  switch (kind) {
    case SamplerKind::Random: return randomPoints(dims, count, seed);
    case SamplerKind::Stratified: return pmj02Padded(dims, count, seed);
    case SamplerKind::BlueNoise: return bestCandidatePadded(dims, count, seed);
  }
  CURTAIN_CHECK(false);
  return {};
}

}  // namespace curtain::sampling
