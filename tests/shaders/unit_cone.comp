#version 460
#extension GL_GOOGLE_include_directive : require
// Shader unit test (tests/shaderlib): intersectCone (mode 0) and coneNormal (mode 1) of
// lib/cone.glsl. Record in: org (mode 1: the surface point), dir, base, baseRadius, apex,
// apexRadius, tMax, pad (16 words); out: mode 0 hit, t; mode 1 the normal (4 words).
#include "lib/common.glsl"
#include "lib/cone.glsl"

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
  Cone cone = Cone(inV(b + 6u), inF(b + 9u), inV(b + 10u), inF(b + 13u), 0u, 0u);
  uint o = 4u * i;
  if (params.mode == 0u) {
    float t;
    bool hit = intersectCone(inV(b), inV(b + 3u), cone, inF(b + 14u), t);
    outWords[o] = hit ? 1u : 0u;
    outWords[o + 1u] = floatBitsToUint(t);
  } else {
    vec3 n = coneNormal(cone, inV(b));
    outWords[o] = floatBitsToUint(n.x);
    outWords[o + 1u] = floatBitsToUint(n.y);
    outWords[o + 2u] = floatBitsToUint(n.z);
  }
}
