#version 460
#extension GL_GOOGLE_include_directive : require
// Shader unit test (tests/shaderlib): lib/optics.glsl. mode 0 fresnelDielectric(in0, in1);
// mode 1 fresnelSchlick(in0..2, in3); mode 2 reflectDir(in0..2, in3..5); mode 3
// refractDir(in0..2, in3..5, in6). Record in: 8 words; out: 4 words (mode 3: ok, direction).
#include "lib/common.glsl"
#include "lib/optics.glsl"

layout(local_size_x = LINEAR_GROUP_SIZE) in;
layout(push_constant) uniform UnitTestBlock { UnitTestPush params; };
layout(std430, binding = 0) readonly buffer InBuffer { uint inWords[]; };
layout(std430, binding = 1) writeonly buffer OutBuffer { uint outWords[]; };
float inF(uint i) { return uintBitsToFloat(inWords[i]); }
vec3 inV(uint i) { return vec3(inF(i), inF(i + 1u), inF(i + 2u)); }

void main() {
  uint i = gl_GlobalInvocationID.x;
  if (i >= params.count) return;
  uint b = 8u * i;
  vec4 r = vec4(0.0);
  if (params.mode == 0u) {
    r.x = fresnelDielectric(inF(b), inF(b + 1u));
  } else if (params.mode == 1u) {
    r.xyz = fresnelSchlick(inV(b), inF(b + 3u));
  } else if (params.mode == 2u) {
    r.xyz = reflectDir(inV(b), inV(b + 3u));
  } else {
    vec3 t;
    bool ok = refractDir(inV(b), inV(b + 3u), inF(b + 6u), t);
    r = vec4(ok ? 1.0 : 0.0, t);
  }
  uint o = 4u * i;
  for (uint k = 0u; k < 4u; ++k) outWords[o + k] = floatBitsToUint(r[k]);
}
