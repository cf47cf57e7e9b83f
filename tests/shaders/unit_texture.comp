#version 460
#extension GL_GOOGLE_include_directive : require
// Shader unit test (tests/shaderlib): lib/texture.glsl.
// mode 0, sampleTexture. Record in (8 words): texture, u, v, lod, srgb (0 or 1), pad;
//   out (4 words): the sample's r, g, b, a.
// mode 1, triangleLodConstant and rayConeLod. Record in (24 words): p0, p1, p2, t0, t1, t2,
//   width, height, coneWidth, dir, n; out (4 words): lodConstant, rayConeLod, pad.
#include "lib/common.glsl"
#include "lib/texture.glsl"

layout(local_size_x = LINEAR_GROUP_SIZE) in;
layout(push_constant) uniform UnitTestBlock { UnitTestPush params; };
layout(std430, binding = 0) readonly buffer InBuffer { uint inWords[]; };
layout(std430, binding = 1) writeonly buffer OutBuffer { uint outWords[]; };

float inF(uint w) { return uintBitsToFloat(inWords[w]); }
vec3 inV3(uint w) { return vec3(inF(w), inF(w + 1u), inF(w + 2u)); }
vec2 inV2(uint w) { return vec2(inF(w), inF(w + 1u)); }

void main() {
  uint i = gl_GlobalInvocationID.x;
  if (i >= params.count) return;
  uint o = 4u * i;
  if (params.mode == 0u) {
    uint b = 8u * i;
    vec4 c = sampleTexture(inWords[b], inV2(b + 1u), inF(b + 3u), inWords[b + 4u] != 0u);
    for (uint k = 0u; k < 4u; ++k) outWords[o + k] = floatBitsToUint(c[k]);
    return;
  }
  uint b = 24u * i;
  float lodConstant = triangleLodConstant(inV3(b), inV3(b + 3u), inV3(b + 6u), inV2(b + 9u),
                                          inV2(b + 11u), inV2(b + 13u), inWords[b + 15u],
                                          inWords[b + 16u]);
  float lod = rayConeLod(lodConstant, inF(b + 17u), inV3(b + 18u), inV3(b + 21u));
  outWords[o] = floatBitsToUint(lodConstant);
  outWords[o + 1u] = floatBitsToUint(lod);
  outWords[o + 2u] = 0u;
  outWords[o + 3u] = 0u;
}
