// Display transforms from linear scene radiance (after exposure) to linear display values in
// [0, 1], which lib/color.glsl then encodes as sRGB. EXR and PFM output never pass through here.
#ifndef CURTAIN_LIB_TONEMAP_GLSL
#define CURTAIN_LIB_TONEMAP_GLSL
#include "lib/common.glsl"

// Khronos PBR Neutral (Khronos 3D Commerce, "PBR Neutral Specification", 2024): identity below
// the compression start 0.76 apart from a small toe, then a hyperbolic shoulder that desaturates
// toward white.
vec3 tonemapPbrNeutral(vec3 c) {
  const float startCompression = 0.8 - 0.04;
  const float desaturation = 0.15;
  float x = min(c.r, min(c.g, c.b));
  float offset = x < 0.08 ? x - 6.25 * x * x : 0.04;
  c -= offset;
  float peak = max(c.r, max(c.g, c.b));
  if (peak < startCompression) return c;
  const float d = 1.0 - startCompression;
  float newPeak = 1.0 - d * d / (peak + d - startCompression);
  c *= newPeak / peak;
  float g = 1.0 - 1.0 / (desaturation * (peak - newPeak) + 1.0);
  return mix(c, vec3(newPeak), g);
}

// ACES filmic: Stephen Hill's fit of the ACES reference rendering and sRGB output transforms
// (sRGB primaries to the RRT's working space, a rational fit of RRT + ODT, and back).
vec3 tonemapAces(vec3 c) {
  const mat3 toRrt = mat3(0.59719, 0.07600, 0.02840, 0.35458, 0.90834, 0.13383, 0.04823, 0.01566,
                          0.83777);
  const mat3 fromOdt = mat3(1.60475, -0.10208, -0.00327, -0.53108, 1.10813, -0.07276, -0.07367,
                            -0.00605, 1.07602);
  vec3 v = toRrt * c;
  v = (v * (v + 0.0245786) - 0.000090537) / (v * (0.983729 * v + 0.4329510) + 0.238081);
  return clamp(fromOdt * v, 0.0, 1.0);
}

// AgX (Troy Sobotka), in its common minimal form: an inset matrix, log2 encoding over
// [-12.47393, 4.026069] EV, a sixth-order polynomial fit of the sigmoid, the outset matrix and
// the 2.2 power that returns display-linear values.
vec3 tonemapAgx(vec3 c) {
  const mat3 inset = mat3(0.842479062253094, 0.0423282422610123, 0.0423756549057051,
                          0.0784335999999992, 0.878468636469772, 0.0784336, 0.0792237451477643,
                          0.0791661274605434, 0.879142973793104);
  const mat3 outset = mat3(1.19687900512017, -0.0528968517574562, -0.0529716355144438,
                           -0.0980208811401368, 1.15190312990417, -0.0980434501171241,
                           -0.0990297440797205, -0.0989611768448433, 1.15107367264116);
  const float minEv = -12.47393, maxEv = 4.026069;
  vec3 v = inset * max(c, vec3(1e-10));
  v = (clamp(log2(v), minEv, maxEv) - minEv) / (maxEv - minEv);
  vec3 v2 = v * v, v4 = v2 * v2;
  v = 15.5 * v4 * v2 - 40.14 * v4 * v + 31.96 * v4 - 6.868 * v2 * v + 0.4298 * v2 + 0.1191 * v -
      0.00232;
  return pow(clamp(outset * v, 0.0, 1.0), vec3(2.2));
}

// Exposure (a factor 2^EV) then the chosen transform (TONEMAP_* of shared/push_constants.h).
vec3 displayTransform(vec3 radiance, float exposureScale, uint tonemap) {
  vec3 c = max(radiance * exposureScale, vec3(0.0));
  if (tonemap == TONEMAP_PBR_NEUTRAL) return tonemapPbrNeutral(c);
  if (tonemap == TONEMAP_ACES) return tonemapAces(c);
  if (tonemap == TONEMAP_AGX) return tonemapAgx(c);
  return c;  // TONEMAP_CLAMP: the sRGB encoder clamps to [0, 1]
}
#endif
