#version 460
#extension GL_GOOGLE_include_directive : require
// Shader unit test (tests/shaderlib): intersectTriangle of lib/triangle.glsl on a batch of
// inputs. Record in: org, dir, v0, v1, v2, tMax (16 words); out: hit, t, b1, b2 (4 words).
#include "lib/common.glsl"
#include "lib/triangle.glsl"

layout(local_size_x = LINEAR_GROUP_SIZE) in;
layout(push_constant) uniform UnitTestBlock { UnitTestPush params; };
layout(std430, binding = 0) readonly buffer InBuffer { uint inWords[]; };
layout(std430, binding = 1) writeonly buffer OutBuffer { uint outWords[]; };
float inF(uint i) { return uintBitsToFloat(inWords[i]); }
vec3 inV(uint i) { return vec3(inF(i), inF(i + 1u), inF(i + 2u)); }

void main() {
  uint i = gl_GlobalInvocationID.x;
  if (i >= params.count) return;
  uint b = 16u * i;
  float t, b1, b2;
  bool hit = intersectTriangle(inV(b), inV(b + 3u), inV(b + 6u), inV(b + 9u), inV(b + 12u),
                               inF(b + 15u), t, b1, b2);
  uint o = 4u * i;
  outWords[o] = hit ? 1u : 0u;
  outWords[o + 1u] = floatBitsToUint(t);
  outWords[o + 2u] = floatBitsToUint(b1);
  outWords[o + 3u] = floatBitsToUint(b2);
}
