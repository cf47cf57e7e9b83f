#version 460
#extension GL_GOOGLE_include_directive : require
// Shader unit test (tests/shaderlib): lib/environment.glsl. The Environment struct is binding 2,
// the map's texels and CDFs their own bindings (shared/bindings.h).
// Record in (5 words): direction d, sample value u. Out (9 words): environmentRadiance(d),
//   environmentPdf(d), sampleEnvironment(u)'s direction s and pdf, environmentPdf(s).
#include "lib/common.glsl"
#include "lib/environment.glsl"

layout(local_size_x = LINEAR_GROUP_SIZE) in;
layout(push_constant) uniform UnitTestBlock { UnitTestPush params; };
layout(std430, binding = 0) readonly buffer InBuffer { uint inWords[]; };
layout(std430, binding = 1) writeonly buffer OutBuffer { uint outWords[]; };
layout(scalar, binding = 2) readonly buffer EnvironmentBlock { Environment testEnvironment; };

float inF(uint w) { return uintBitsToFloat(inWords[w]); }

void main() {
  uint i = gl_GlobalInvocationID.x;
  if (i >= params.count) return;
  uint b = 5u * i, o = 9u * i;
  Environment env = testEnvironment;
  vec3 d = vec3(inF(b), inF(b + 1u), inF(b + 2u));
  vec2 u = vec2(inF(b + 3u), inF(b + 4u));
  vec3 l = environmentRadiance(env, d);
  float pdfD = environmentPdf(env, d);
  float pdfS;
  vec3 s = sampleEnvironment(env, u, pdfS);
  float pdfOfS = environmentPdf(env, s);
  for (uint k = 0u; k < 3u; ++k) outWords[o + k] = floatBitsToUint(l[k]);
  outWords[o + 3u] = floatBitsToUint(pdfD);
  for (uint k = 0u; k < 3u; ++k) outWords[o + 4u + k] = floatBitsToUint(s[k]);
  outWords[o + 7u] = floatBitsToUint(pdfS);
  outWords[o + 8u] = floatBitsToUint(pdfOfS);
}
