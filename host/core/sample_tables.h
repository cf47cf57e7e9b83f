// Host-made sample tables (design.md §1) and the per-pixel decorrelation both the trace kernel
// and the oracle use to place a pixel's samples. The GLSL twin is shaders/lib/sampling.glsl;
// tests/gpu checks that the two agree bit for bit.
#pragma once

#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

namespace curtain {

// PCG-based integer hash (Jarzynski & Olano 2020, "Hash Functions for GPU Rendering").
uint32_t pcgHash(uint32_t v);
// The top 24 bits of a hash as a float in [0, 1).
float hashToUnitFloat(uint32_t h);

// A 2D (0,2)-sequence in base 2 (van der Corput and Sobol's second dimension, each digit-scrambled
// by a seed-derived XOR mask, which keeps the (0,2) property): every prefix of length 2^k has one
// point in each elementary interval of area 2^-k, so progressive accumulation stays stratified
// whatever the final sample count.
std::vector<glm::vec2> makeStratified02Table(uint32_t count, uint32_t seed);

// Sub-pixel position of sample `sampleIndex` in pixel (x, y): the table entry, toroidally shifted
// by a per-pixel hash of (x, y, seed) so that neighbouring pixels do not share one pattern.
glm::vec2 pixelSamplePosition(const std::vector<glm::vec2>& table, uint32_t x, uint32_t y,
                              uint32_t sampleIndex, uint32_t seed);

}  // namespace curtain
