#include "sample_tables.h"

#include <cmath>

#include "error.h"

namespace curtain {

uint32_t pcgHash(uint32_t v) {
  uint32_t state = v * 747796405u + 2891336453u;
  uint32_t word = ((state >> ((state >> 28u) + 4u)) ^ state) * 277803737u;
  return (word >> 22u) ^ word;
}

float hashToUnitFloat(uint32_t h) { return float(h >> 8) * (1.0f / 16777216.0f); }

namespace {

uint32_t reverseBits(uint32_t v) {
  v = ((v >> 1) & 0x55555555u) | ((v & 0x55555555u) << 1);
  v = ((v >> 2) & 0x33333333u) | ((v & 0x33333333u) << 2);
  v = ((v >> 4) & 0x0F0F0F0Fu) | ((v & 0x0F0F0F0Fu) << 4);
  v = ((v >> 8) & 0x00FF00FFu) | ((v & 0x00FF00FFu) << 8);
  return (v >> 16) | (v << 16);
}

// Sobol's second dimension: direction numbers v_k = 2^(31-k) XOR-accumulated (Pascal matrix).
uint32_t sobolSecondDimension(uint32_t index) {
  uint32_t result = 0;
  for (uint32_t v = 1u << 31; index != 0; index >>= 1, v ^= v >> 1) {
    if (index & 1u) result ^= v;
  }
  return result;
}

float bitsToUnitFloat(uint32_t bits) { return float(bits >> 8) * (1.0f / 16777216.0f); }

// Owen scramble of a bit-reversed word (Vegdahl 2021): output bit k depends on the seed and input
// bits 0..k only (additions and multiplications carry upwards), so on the reversed index each bit
// is flipped by a function of the more significant index bits: a nested uniform scramble.
uint32_t reversedBitOwen(uint32_t v, uint32_t seed) {
  v ^= v * 0x3d20adeau;
  v += seed;
  v *= (seed >> 16) | 1u;
  v ^= v * 0x05526c56u;
  v ^= v * 0x53a22864u;
  return v;
}

}  // namespace

uint32_t shuffledTableIndex(uint32_t index, uint32_t sizeLog2, uint32_t seed) {
  // The index as the top sizeLog2 bits of a 32-bit word: scrambled there, the bits below it
  // cannot reach it (they sit below in the unreversed word), so the result stays in range.
  const uint32_t shift = 32u - sizeLog2;
  return reverseBits(reversedBitOwen(reverseBits(index << shift), seed)) >> shift;
}

std::vector<glm::vec2> makeStratified02Table(uint32_t count, uint32_t seed) {
  CURTAIN_CHECK(count > 0);
  uint32_t scrambleX = pcgHash(seed * 2u + 1u);
  uint32_t scrambleY = pcgHash(seed * 2u + 2u);
  std::vector<glm::vec2> table(count);
  for (uint32_t i = 0; i < count; ++i) {
    table[i] = glm::vec2(bitsToUnitFloat(reverseBits(i) ^ scrambleX),
                         bitsToUnitFloat(sobolSecondDimension(i) ^ scrambleY));
  }
  return table;
}

glm::vec2 pixelSamplePosition(const std::vector<glm::vec2>& table, uint32_t x, uint32_t y,
                              uint32_t sampleIndex, uint32_t seed) {
  uint32_t h = pcgHash(x + pcgHash(y + pcgHash(seed)));
  glm::vec2 shift(hashToUnitFloat(h), hashToUnitFloat(pcgHash(h)));
  glm::vec2 p = table[sampleIndex % table.size()] + shift;
  return p - glm::floor(p);
}

}  // namespace curtain
