#include "heightfield_generators.h"

#include <cmath>

namespace curtain {

namespace {

// A 32-bit integer hash with good avalanche (Chris Wellons' "lowbias32", from hash-prospector).
uint32_t hash32(uint32_t x) {
  x ^= x >> 16;
  x *= 0x7feb352du;
  x ^= x >> 15;
  x *= 0x846ca68bu;
  x ^= x >> 16;
  return x;
}

float latticeValue(int32_t x, int32_t z, uint32_t seed) {
  uint32_t h = hash32(uint32_t(x) ^ hash32(uint32_t(z) ^ hash32(seed)));
  return float(h >> 8) * (1.0f / 16777216.0f);
}

float fade(float t) { return t * t * t * (t * (t * 6.0f - 15.0f) + 10.0f); }

float valueNoise(float x, float z, uint32_t seed) {
  const float fx = std::floor(x), fz = std::floor(z);
  const int32_t ix = int32_t(fx), iz = int32_t(fz);
  const float u = fade(x - fx), v = fade(z - fz);
  const float a = latticeValue(ix, iz, seed), b = latticeValue(ix + 1, iz, seed);
  const float c = latticeValue(ix, iz + 1, seed), d = latticeValue(ix + 1, iz + 1, seed);
  return (a * (1.0f - u) + b * u) * (1.0f - v) + (c * (1.0f - u) + d * u) * v;
}

}  // namespace

Result<HeightSamples> generateHeightfield(const HeightfieldGenerator& g) {
  HeightSamples out;
  if (g.type == "single-cell") {
    out.width = out.height = 2;
    out.heights.assign(g.corners.begin(), g.corners.end());
    return out;
  }
  if (g.type != "fbm" && g.type != "sine" && g.type != "flat") {
    return Error{"unknown generator type \"" + g.type +
                 "\" (expected \"fbm\", \"sine\", \"flat\" or \"single-cell\")"};
  }
  if (g.width < 2 || g.height < 2 || g.width > kMaxHeightfieldSide || g.height > kMaxHeightfieldSide) {
    return Error{"resolution " + std::to_string(g.width) + " x " + std::to_string(g.height) +
                 " is out of range (2.." + std::to_string(kMaxHeightfieldSide) + " per side)"};
  }
  if (g.type == "fbm" && (g.octaves == 0 || g.octaves > 16)) {
    return Error{"octaves must be 1..16, got " + std::to_string(g.octaves)};
  }
  out.width = g.width;
  out.height = g.height;
  out.heights.resize(size_t(g.width) * g.height);
  constexpr double kTwoPi = 6.283185307179586;
  for (uint32_t z = 0; z < g.height; ++z) {
    for (uint32_t x = 0; x < g.width; ++x) {
      // The unit square, so that a generator's look does not depend on its resolution.
      const float sx = float(x) / float(g.width - 1), sz = float(z) / float(g.height - 1);
      float h = g.value;
      if (g.type == "sine") {
        h = float(0.5 + 0.5 * std::sin(kTwoPi * g.frequency * sx) * std::cos(kTwoPi * g.frequency * sz));
      } else if (g.type == "fbm") {
        float sum = 0.0f, amplitude = 1.0f, norm = 0.0f, f = g.frequency;
        for (uint32_t o = 0; o < g.octaves; ++o) {
          sum += amplitude * valueNoise(f * sx, f * sz, g.seed + 977u * o);
          norm += amplitude;
          amplitude *= g.gain;
          f *= g.lacunarity;
        }
        h = norm > 0.0f ? sum / norm : 0.0f;
      }
      out.heights[size_t(z) * g.width + x] = h;
    }
  }
  return out;
}

}  // namespace curtain
