#version 460
#extension GL_GOOGLE_include_directive : require
// Shader unit test (tests/shaderlib): intersectSphere of lib/sphere.glsl.
// Record in: org, dir, center, radius, tMax, pad (12 words); out: hit, t (2 words).
#include "lib/common.glsl"
#include "lib/sphere.glsl"

layout(local_size_x = LINEAR_GROUP_SIZE) in;
layout(push_constant) uniform UnitTestBlock { UnitTestPush params; };
layout(std430, binding = 0) readonly buffer InBuffer { uint inWords[]; };
layout(std430, binding = 1) writeonly buffer OutBuffer { uint outWords[]; };
float inF(uint i) { return uintBitsToFloat(inWords[i]); }
vec3 inV(uint i) { return vec3(inF(i), inF(i + 1u), inF(i + 2u)); }

void main() {
  uint i = gl_GlobalInvocationID.x;
  if (i >= params.count) return;
  uint b = 12u * i;
  float t;
  bool hit = intersectSphere(inV(b), inV(b + 3u), inV(b + 6u), inF(b + 9u), inF(b + 10u), t);
  outWords[2u * i] = hit ? 1u : 0u;
  outWords[2u * i + 1u] = floatBitsToUint(t);
}
