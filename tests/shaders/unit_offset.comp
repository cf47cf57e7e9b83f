#version 460
#extension GL_GOOGLE_include_directive : require
// Shader unit test (tests/shaderlib): offsetRayOrigin of lib/offset.glsl.
// Record in: p, pError, n, pad (12 words); out: the offset point, pad (4 words).
#include "lib/common.glsl"
#include "lib/offset.glsl"

layout(local_size_x = LINEAR_GROUP_SIZE) in;
layout(push_constant) uniform UnitTestBlock { UnitTestPush params; };
layout(std430, binding = 0) readonly buffer InBuffer { uint inWords[]; };
layout(std430, binding = 1) writeonly buffer OutBuffer { uint outWords[]; };
float inF(uint i) { return uintBitsToFloat(inWords[i]); }
vec3 inV(uint i) { return vec3(inF(i), inF(i + 1u), inF(i + 2u)); }

void main() {
  uint i = gl_GlobalInvocationID.x;
  if (i >= params.count) return;
  vec3 q = offsetRayOrigin(inV(12u * i), inV(12u * i + 3u), inV(12u * i + 6u));
  outWords[4u * i] = floatBitsToUint(q.x);
  outWords[4u * i + 1u] = floatBitsToUint(q.y);
  outWords[4u * i + 2u] = floatBitsToUint(q.z);
  outWords[4u * i + 3u] = 0u;
}
