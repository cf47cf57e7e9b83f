// The sample values a path uses, read from the frame's sample tables (docs/distribution.md,
// "Sample tables and sample values"; host twin: host/core/sample_points.cpp samplePoint).
#ifndef CURTAIN_LIB_SAMPLE_VALUES_GLSL
#define CURTAIN_LIB_SAMPLE_VALUES_GLSL
#include "lib/frame.glsl"
#include "lib/sampling.glsl"

uint lightDimension(uint bounce) { return SAMPLE_DIM_LIGHT + min(bounce, SAMPLE_TABLE_BOUNCES - 1u); }
uint glossDimension(uint bounce) { return SAMPLE_DIM_GLOSS + min(bounce, SAMPLE_TABLE_BOUNCES - 1u); }

vec2 samplePoint(uint dim, uint bounce, uint lightIndex, uvec2 pixel, uint s) {
  uint cycle = s / frame.tableSize;
  uint entry = s % frame.tableSize;
  uint key = dim + 16u * bounce + 1024u * lightIndex + 65536u * cycle;
  vec2 shift;
  if (frame.samplerKind == SAMPLER_BLUE_NOISE) {
    uint o = pcgHash(frame.seed ^ pcgHash(key));
    const uint n = BLUE_NOISE_MASK_SIZE, m = BLUE_NOISE_MASK_SIZE - 1u;
    shift.x = blueNoiseMask[((pixel.y + ((o >> 6) & 63u)) & m) * n + ((pixel.x + (o & 63u)) & m)];
    shift.y = blueNoiseMask[((pixel.y + ((o >> 18) & 63u)) & m) * n + ((pixel.x + ((o >> 12) & 63u)) & m)];
  } else {
    uint h = pcgHash(pixel.x + pcgHash(pixel.y + pcgHash(frame.seed + 0x9E3779B9u * key)));
    shift = vec2(hashToUnitFloat(h), hashToUnitFloat(pcgHash(h)));
    // Every stratified dimension but the pixel reads a per-dimension, per-pixel shuffled order.
    if (frame.samplerKind == SAMPLER_STRATIFIED && dim != SAMPLE_DIM_PIXEL) {
      entry = shuffledTableIndex(entry, uint(findLSB(frame.tableSize)), pcgHash(pcgHash(h)));
    }
  }
  vec2 p = sampleTables[frame.tableOffsets[dim] + entry] + shift;
  return p - floor(p);
}
#endif
