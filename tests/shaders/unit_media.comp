#version 460
#extension GL_GOOGLE_include_directive : require
// Shader unit test (tests/shaderlib/test_media.cpp): lib/media.glsl. Records of 16 words in,
// 4 words out, by mode:
//   0 phase:         in  cos, g, phase kind                      out p
//   1 equiangular:   in  o.xyz, d.xyz, light.xyz, ta, tb, u       out t, pdf, pdf(t) recomputed
//   2 exponential:   in  sigma, ta, tb, u                         out t, pdf
//   3 transmittance: in  o.xyz, d.xyz, centre.xyz, radius, sigmaT.xyz, tEnd
//                    out t0, t1 (or -1, -1 when empty), luminance-free T.r, T.b
#include "lib/common.glsl"
#include "lib/media.glsl"

layout(local_size_x = LINEAR_GROUP_SIZE) in;
layout(push_constant) uniform UnitTestBlock { UnitTestPush params; };
layout(std430, binding = 0) readonly buffer InBuffer { uint inWords[]; };
layout(std430, binding = 1) writeonly buffer OutBuffer { uint outWords[]; };

float inF(uint b, uint k) { return uintBitsToFloat(inWords[b + k]); }
vec3 inV(uint b, uint k) { return vec3(inF(b, k), inF(b, k + 1u), inF(b, k + 2u)); }

void main() {
  uint i = gl_GlobalInvocationID.x;
  if (i >= params.count) return;
  uint b = 16u * i;
  vec4 r = vec4(0.0);
  if (params.mode == 0u) {
    Medium m = Medium(vec3(0.0), inWords[b + 2u], vec3(1.0), inF(b, 1u), vec3(0.0), 0.0);
    r.x = mediumPhase(m, inF(b, 0u));
  } else if (params.mode == 1u) {
    Equiangular e = equiangularSetup(inV(b, 0u), inV(b, 3u), inV(b, 6u), inF(b, 9u), inF(b, 10u));
    float pdf;
    r.x = equiangularSample(e, inF(b, 11u), pdf);
    r.y = pdf;
    r.z = equiangularPdf(e, r.x);
  } else if (params.mode == 2u) {
    float pdf;
    r.x = exponentialSample(inF(b, 0u), inF(b, 1u), inF(b, 2u), inF(b, 3u), pdf);
    r.y = pdf;
  } else {
    Medium m = Medium(inV(b, 10u), PHASE_ISOTROPIC, vec3(0.0), 0.0, inV(b, 6u), inF(b, 9u));
    float t0, t1;
    vec3 o = inV(b, 0u), d = inV(b, 3u);
    float tEnd = inF(b, 13u);
    bool some = mediumInterval(m, o, d, tEnd, t0, t1);
    vec3 tr = mediumTransmittance(m, o, d, tEnd);
    r = vec4(some ? t0 : -1.0, some ? t1 : -1.0, tr.r, tr.b);
  }
  uint ob = 4u * i;
  outWords[ob] = floatBitsToUint(r.x);
  outWords[ob + 1u] = floatBitsToUint(r.y);
  outWords[ob + 2u] = floatBitsToUint(r.z);
  outWords[ob + 3u] = floatBitsToUint(r.w);
}
