// Sample placement without the frame's tables: hashes, the table scramble and the pixel position,
// the GLSL twin of host/core/sample_points.cpp and sample_tables.cpp (bit-exact, tested);
// lib/sample_values.glsl reads the tables. docs/distribution.md, "Sample tables and sample values".
#ifndef CURTAIN_LIB_SAMPLING_GLSL
#define CURTAIN_LIB_SAMPLING_GLSL

// PCG hash (Jarzynski & Olano 2020).
uint pcgHash(uint v) {
  uint state = v * 747796405u + 2891336453u;
  uint word = ((state >> ((state >> 28u) + 4u)) ^ state) * 277803737u;
  return (word >> 22u) ^ word;
}

float hashToUnitFloat(uint h) { return float(h >> 8) * (1.0 / 16777216.0); }

// Nested uniform (Owen) scramble of a sizeLog2-bit table index (Burley 2020 with Vegdahl's 2021
// permutation): every prefix [0, 2^m) goes onto one aligned block of 2^m entries. Host twin:
// shuffledTableIndex in host/core/sample_tables.cpp.
uint shuffledTableIndex(uint index, uint sizeLog2, uint seed) {
  uint shift = 32u - sizeLog2;
  uint v = bitfieldReverse(index << shift);
  v ^= v * 0x3d20adeau;
  v += seed;
  v *= (seed >> 16) | 1u;
  v ^= v * 0x05526c56u;
  v ^= v * 0x53a22864u;
  return bitfieldReverse(v) >> shift;
}

// The foundation's pixel position: the table entry, toroidally shifted per pixel
// (Cranley-Patterson rotation). Equal to samplePoint(SAMPLE_DIM_PIXEL, ...) below for the random
// and stratified samplers.
vec2 pixelSamplePosition(vec2 tableEntry, uvec2 pixel, uint seed) {
  uint h = pcgHash(pixel.x + pcgHash(pixel.y + pcgHash(seed)));
  vec2 p = tableEntry + vec2(hashToUnitFloat(h), hashToUnitFloat(pcgHash(h)));
  return p - floor(p);
}

#endif
