#version 460
#extension GL_GOOGLE_include_directive : require
// Shader unit test (tests/shaderlib): lib/sampling.glsl, compared bit for bit with
// host/core/sample_tables.cpp. Record in: value, tableEntry (2 floats), pixel (2), seed, index,
// sizeLog2 (8 words); out: pcgHash(value), hashToUnitFloat(value), pixelSamplePosition,
// shuffledTableIndex(index, sizeLog2, seed) (5 words).
#include "lib/common.glsl"
#include "lib/sampling.glsl"

layout(local_size_x = LINEAR_GROUP_SIZE) in;
layout(push_constant) uniform UnitTestBlock { UnitTestPush params; };
layout(std430, binding = 0) readonly buffer InBuffer { uint inWords[]; };
layout(std430, binding = 1) writeonly buffer OutBuffer { uint outWords[]; };

void main() {
  uint i = gl_GlobalInvocationID.x;
  if (i >= params.count) return;
  uint b = 8u * i;
  uint v = inWords[b];
  vec2 entry = vec2(uintBitsToFloat(inWords[b + 1u]), uintBitsToFloat(inWords[b + 2u]));
  vec2 p = pixelSamplePosition(entry, uvec2(inWords[b + 3u], inWords[b + 4u]), inWords[b + 5u]);
  uint o = 5u * i;
  outWords[o] = pcgHash(v);
  outWords[o + 1u] = floatBitsToUint(hashToUnitFloat(v));
  outWords[o + 2u] = floatBitsToUint(p.x);
  outWords[o + 3u] = floatBitsToUint(p.y);
  outWords[o + 4u] = shuffledTableIndex(inWords[b + 6u], inWords[b + 7u], inWords[b + 5u]);
}
