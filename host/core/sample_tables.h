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

// Nested uniform (Owen) scramble of a `sizeLog2`-bit table index (1 <= sizeLog2 <= 32, index <
// 2^sizeLog2): Burley 2020, "Practical Hash-based Owen Scrambling" (JCGT 9(4)),
// nested_uniform_scramble, with Vegdahl's 2021 permutation ("Building a Better LK Hash") in place
// of Laine-Karras. Each index bit is flipped by a hash of the seed and the bits above it, so it is
// a permutation of [0, 2^sizeLog2) that maps every prefix [0, 2^m) onto one aligned block
// [c 2^m, (c+1) 2^m). Every aligned block of 2^m points of a (0,2)-sequence is a (0,m,2)-net, so
// the shuffled order keeps the prefix property while its pairing with another dimension's order
// is random.
uint32_t shuffledTableIndex(uint32_t index, uint32_t sizeLog2, uint32_t seed);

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
