#version 460
#extension GL_GOOGLE_include_directive : require
// Shader unit test (tests/shaderlib/test_gltf_brdf.cpp): lib/gltf_brdf.glsl.
// Record in (24 words): GltfSurface (baseColor 3, metallic, roughness, ior, specularWeight,
// specularColor 3, transmission), n 3, v 3, l 3, u 2, pad 2.
// Out (8 words): mode 0: gltfDiffuseCos 3, gltfSpecularCos 3, gltfSpecularPdf, and
// gltfSpecularProbability; mode 1: gltfSampleSpecular direction 3, weight 3, pdf, isDelta;
// mode 2: sampleGgxVisibleNormal(v, roughness as alpha, u) 3, then 0.
#include "lib/common.glsl"
#include "lib/gltf_brdf.glsl"

layout(local_size_x = LINEAR_GROUP_SIZE) in;
layout(push_constant) uniform UnitTestBlock { UnitTestPush params; };
layout(std430, binding = 0) readonly buffer InBuffer { uint inWords[]; };
layout(std430, binding = 1) writeonly buffer OutBuffer { uint outWords[]; };
float inF(uint i) { return uintBitsToFloat(inWords[i]); }
vec3 inV(uint i) { return vec3(inF(i), inF(i + 1u), inF(i + 2u)); }

void main() {
  uint i = gl_GlobalInvocationID.x;
  if (i >= params.count) return;
  uint b = 24u * i;
  GltfSurface s;
  s.baseColor = inV(b);
  s.metallic = inF(b + 3u);
  s.roughness = inF(b + 4u);
  s.ior = inF(b + 5u);
  s.specularWeight = inF(b + 6u);
  s.specularColor = inV(b + 7u);
  s.transmission = inF(b + 10u);
  vec3 n = inV(b + 11u), v = inV(b + 14u), l = inV(b + 17u);
  vec2 u = vec2(inF(b + 20u), inF(b + 21u));
  float r[8];
  if (params.mode == 0u) {
    vec3 d = gltfDiffuseCos(s, n, v, l), sp = gltfSpecularCos(s, n, v, l);
    r = float[8](d.x, d.y, d.z, sp.x, sp.y, sp.z, gltfSpecularPdf(s, n, v, l),
                 gltfSpecularProbability(s, n, v));
  } else if (params.mode == 1u) {
    GltfSpecularSample g = gltfSampleSpecular(s, n, v, u);
    r = float[8](g.direction.x, g.direction.y, g.direction.z, g.weight.x, g.weight.y, g.weight.z,
                 g.pdf, g.isDelta ? 1.0 : 0.0);
  } else {
    vec3 h = sampleGgxVisibleNormal(v, s.roughness, u);
    r = float[8](h.x, h.y, h.z, 0.0, 0.0, 0.0, 0.0, 0.0);
  }
  uint o = 8u * i;
  for (uint k = 0u; k < 8u; ++k) outWords[o + k] = floatBitsToUint(r[k]);
}
