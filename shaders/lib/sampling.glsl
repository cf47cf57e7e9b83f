// Sample placement; the GLSL twin of host/core/sample_tables.cpp (bit-exact, tested).
#ifndef CURTAIN_LIB_SAMPLING_GLSL
#define CURTAIN_LIB_SAMPLING_GLSL

// PCG hash (Jarzynski & Olano 2020).
uint pcgHash(uint v) {
  uint state = v * 747796405u + 2891336453u;
  uint word = ((state >> ((state >> 28u) + 4u)) ^ state) * 277803737u;
  return (word >> 22u) ^ word;
}

float hashToUnitFloat(uint h) { return float(h >> 8) * (1.0 / 16777216.0); }

// The table entry of sampleIndex, toroidally shifted per pixel (Cranley-Patterson rotation).
vec2 pixelSamplePosition(vec2 tableEntry, uvec2 pixel, uint seed) {
  uint h = pcgHash(pixel.x + pcgHash(pixel.y + pcgHash(seed)));
  vec2 p = tableEntry + vec2(hashToUnitFloat(h), hashToUnitFloat(pcgHash(h)));
  return p - floor(p);
}
#endif
