#version 460
#extension GL_GOOGLE_include_directive : require
// Shader unit test (tests/shaderlib): slabRay (with safeInverse) and slabEntry of
// lib/ray_box.glsl, exactly as the traversal calls them (slabEntry(slabRay(org, dir), ...)).
// Record in: org, dir, bmin, bmax, tMax, pad (16 words); out: entry (INFINITY on a miss), invDir.
#include "lib/common.glsl"
#include "lib/ray_box.glsl"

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
  SlabRay ray = slabRay(inV(b), inV(b + 3u));
  vec3 inv = ray.invDir;
  float entry = slabEntry(ray, inV(b + 6u), inV(b + 9u), inF(b + 12u));
  uint o = 4u * i;
  outWords[o] = floatBitsToUint(entry);
  outWords[o + 1u] = floatBitsToUint(inv.x);
  outWords[o + 2u] = floatBitsToUint(inv.y);
  outWords[o + 3u] = floatBitsToUint(inv.z);
}
