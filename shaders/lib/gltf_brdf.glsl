// The glTF 2.0 metallic-roughness BRDF (glTF 2.0 specification, Appendix B), with
// KHR_materials_ior and KHR_materials_specular, and GGX visible-normal sampling of its specular
// lobe (Heitz 2018, "Sampling the GGX Distribution of Visible Normals", JCGT 7(4)).
// Double-precision twin, written independently: host/oracle/gltf_brdf.h.
//
// With alpha = roughness^2, h = normalize(v + l), F0d = min(((ior-1)/(ior+1))^2 specularColor, 1),
// frd(h) = Schlick(F0d, F90 = 1, |v.h|) and Fm(h) = Schlick(baseColor, 1, |v.h|):
//   f(v, l) = mix(dielectric, metal, metallic)
//   metal      = Fm D V
//   dielectric = (1 - specularWeight max(frd)) baseColor / pi + specularWeight frd D V
// (the specular extension's fresnel_mix), D = Trowbridge-Reitz (GGX), V = G2 / (4 n.l n.v) with
// the height-correlated Smith G2. Grouped by lobe, as the functions below return it:
//   specular part  f_s = gltfSpecularFresnel(h) D V, gltfSpecularFresnel = mix(specularWeight
//                  frd, Fm, metallic)
//   base part      f_b = gltfBaseShare(h) baseColor / pi, gltfBaseShare = (1 - metallic)
//                  (1 - specularWeight max(frd))
// Transmission (KHR_materials_transmission) replaces the fraction `transmission` of the base
// part's diffuse lobe by a transmission lobe; this file evaluates only the reflected rest,
// (1 - transmission) f_b. The caller traces the transmitted part, whose weight is
// gltfBaseShare(h) transmission (see gltfTransmissionShare).
//
// One-sided: every function is zero unless n.v > 0 and n.l > 0 (the caller flips n to the side of
// v for double-sided surfaces). Smooth surfaces: alpha < GLTF_SMOOTH_ALPHA makes the specular
// part a delta lobe (roughness 0 is a perfect mirror): gltfSpecularCos and gltfSpecularPdf are
// zero, light sampling must not try to reach it (a point, spot or directional light has zero
// size and shows nothing in a mirror; an area light is seen through the mirror ray), and
// gltfSampleSpecular returns the mirror direction with weight gltfSpecularFresnel(n.v).
// Every function returns finite values for every unit input (grazing, n.v <= 0, alpha = 0).
//
// Energy: single scattering only. A white metal's directional albedo at n.v = 1 is 0.996, 0.916,
// 0.627, 0.307 at roughness 0.25, 0.5, 0.75, 1 (0.988, 0.857, 0.663, 0.451 at n.v = 0.5;
// tests/oracle/test_gltf_brdf.cpp prints them): the rest is the multiple scattering Kulla & Conty
// 2017 compensate, not done here. The specification's dielectric is not energy conserving toward
// grazing views: its base is scaled by 1 - F(v.h) per light direction, not by the specular lobe's
// albedo, so a white dielectric reflects 1.13 at roughness 0.25, n.v = 0.3 (1.34 at n.v = 0.1).
#ifndef CURTAIN_LIB_GLTF_BRDF_GLSL
#define CURTAIN_LIB_GLTF_BRDF_GLSL
#include "lib/common.glsl"
#include "lib/optics.glsl"
#include "lib/warps.glsl"

// A glTF material at one surface point, textures applied. Ranges: baseColor, specularColor in
// [0,1]^3 (linear), metallic, roughness, specularWeight, transmission in [0,1], ior >= 1.
struct GltfSurface {
  vec3 baseColor;      // pbrMetallicRoughness.baseColorFactor (rgb) x texture
  float metallic;      // mix weight of the metal BRDF (continuous, not binarised)
  float roughness;     // perceptual roughness; alpha = roughness^2
  float ior;           // KHR_materials_ior (default 1.5)
  float specularWeight;  // KHR_materials_specular specularFactor x texture alpha (default 1)
  vec3 specularColor;  // KHR_materials_specular specularColorFactor x texture (default 1)
  float transmission;  // KHR_materials_transmission weight (default 0): see the header
};

// Below this alpha the specular lobe is a delta (mirror) lobe. At alpha = 1e-3 the GGX lobe's
// half-width is ~0.06 degrees: light sampling could not find it, and D's peak 1 / (pi alpha^2)
// would only make fireflies (the same cut as pbrt-v4's "effectively smooth").
const float GLTF_SMOOTH_ALPHA = 1e-3;

float gltfAlpha(GltfSurface s) {
  float r = clamp(s.roughness, 0.0, 1.0);
  return r * r;
}
bool gltfIsSmooth(GltfSurface s) { return gltfAlpha(s) < GLTF_SMOOTH_ALPHA; }

// F0 of the dielectric lobe: min(((ior-1)/(ior+1))^2 specularColor, 1).
vec3 gltfDielectricF0(GltfSurface s) {
  float r = (s.ior - 1.0) / (s.ior + 1.0);
  return min(vec3(r * r) * s.specularColor, vec3(1.0));
}

// The Fresnel factor of the whole specular part at |v.h| (metal and dielectric combined):
// mix(specularWeight Schlick(F0d, |v.h|), Schlick(baseColor, |v.h|), metallic).
vec3 gltfSpecularFresnel(GltfSurface s, float vDotH) {
  vec3 dielectric = s.specularWeight * fresnelSchlick(gltfDielectricF0(s), abs(vDotH));
  return mix(dielectric, fresnelSchlick(s.baseColor, abs(vDotH)), s.metallic);
}

// The share of the base (diffuse + transmission) at |v.h|: (1 - metallic)(1 - specularWeight
// max(Schlick(F0d, |v.h|))). Its diffuse part is (1 - transmission) of it, times baseColor / pi.
float gltfBaseShare(GltfSurface s, float vDotH) {
  float fr = maxComponent(fresnelSchlick(gltfDielectricF0(s), abs(vDotH)));
  return (1.0 - s.metallic) * (1.0 - s.specularWeight * fr);
}
// The weight of the transmitted lobe the caller traces (at the same |v.h|).
float gltfTransmissionShare(GltfSurface s, float vDotH) {
  return gltfBaseShare(s, vDotH) * s.transmission;
}

// D(h) = alpha^2 / (pi (cos^2 alpha^2 + sin^2)^2), sin^2 = |n x h|^2 passed in, exact near the
// peak where 1 - cos^2 would cancel. alpha >= GLTF_SMOOTH_ALPHA.
float gltfGgxD(float a2, float cosH, float sin2H) {
  float d = cosH * cosH * a2 + sin2H;
  return a2 / (PI * d * d);
}

// sqrt(alpha^2 + (1 - alpha^2) cos^2): 2 cos / G1 - cos, the Smith term's radical.
float gltfSmithRadical(float a2, float c) { return sqrt(a2 + (1.0 - a2) * c * c); }

vec3 gltfHalfVector(vec3 v, vec3 l) { return normalize(v + l); }

// f_b (1 - transmission) max(n.l, 0): the reflected base (Lambert) part.
vec3 gltfDiffuseCos(GltfSurface s, vec3 n, vec3 v, vec3 l) {
  float nv = dot(n, v), nl = dot(n, l);
  if (!(nv > 0.0 && nl > 0.0)) return vec3(0.0);
  float vh = dot(v, gltfHalfVector(v, l));
  return gltfBaseShare(s, vh) * (1.0 - s.transmission) * s.baseColor * (nl / PI);
}

// f_s max(n.l, 0), zero when gltfIsSmooth (a delta lobe: only gltfSampleSpecular reaches it).
vec3 gltfSpecularCos(GltfSurface s, vec3 n, vec3 v, vec3 l) {
  float nv = dot(n, v), nl = dot(n, l);
  if (!(nv > 0.0 && nl > 0.0) || gltfIsSmooth(s)) return vec3(0.0);
  float a2 = gltfAlpha(s) * gltfAlpha(s);
  vec3 h = gltfHalfVector(v, l);
  vec3 nxh = cross(n, h);
  float d = gltfGgxD(a2, dot(n, h), dot(nxh, nxh));
  // V n.l = n.l / (2 (n.l sqrt(a2 + (1-a2) nv^2) + n.v sqrt(a2 + (1-a2) nl^2))): no 1/0 at grazing.
  float vCos = nl / (2.0 * (nl * gltfSmithRadical(a2, nv) + nv * gltfSmithRadical(a2, nl)));
  return gltfSpecularFresnel(s, dot(v, h)) * (d * vCos);
}

// f(v, l) max(n.l, 0) without the delta lobe: what a light sample adds.
vec3 gltfBrdfCos(GltfSurface s, vec3 n, vec3 v, vec3 l) {
  return gltfDiffuseCos(s, n, v, l) + gltfSpecularCos(s, n, v, l);
}

// Heitz 2018 (JCGT 7(4)), listing 3: a GGX microfacet normal distributed as D_v(h) = G1(v)
// max(v.h, 0) D(h) / v.z, in the frame where the macro normal is +z. v_local unit with z > 0;
// alpha > 0; u in [0,1)^2.
vec3 sampleGgxVisibleNormal(vec3 v_local, float alpha, vec2 u) {
  vec3 vh = normalize(vec3(alpha * v_local.x, alpha * v_local.y, v_local.z));
  float len2 = vh.x * vh.x + vh.y * vh.y;
  vec3 t1 = len2 > 0.0 ? vec3(-vh.y, vh.x, 0.0) * inversesqrt(len2) : vec3(1.0, 0.0, 0.0);
  vec3 t2 = cross(vh, t1);
  float r = sqrt(u.x), phi = 2.0 * PI * u.y;
  float p1 = r * cos(phi), p2 = r * sin(phi);
  float w = 0.5 * (1.0 + vh.z);
  p2 = (1.0 - w) * sqrt(max(0.0, 1.0 - p1 * p1)) + w * p2;
  vec3 nh = p1 * t1 + p2 * t2 + sqrt(max(0.0, 1.0 - p1 * p1 - p2 * p2)) * vh;
  return normalize(vec3(alpha * nh.x, alpha * nh.y, max(0.0, nh.z)));
}

// The solid-angle density of gltfSampleSpecular's direction l: D_v(h) / (4 v.h) =
// G1(v) D(h) / (4 n.v) = D(h) / (2 (n.v + sqrt(a2 + (1-a2) n.v^2))). Zero when smooth or when
// n.v <= 0 or n.l <= 0 (the sampler's directions below the surface carry no weight).
float gltfSpecularPdf(GltfSurface s, vec3 n, vec3 v, vec3 l) {
  float nv = dot(n, v), nl = dot(n, l);
  if (!(nv > 0.0 && nl > 0.0) || gltfIsSmooth(s)) return 0.0;
  float a2 = gltfAlpha(s) * gltfAlpha(s);
  vec3 h = gltfHalfVector(v, l);
  vec3 nxh = cross(n, h);
  return gltfGgxD(a2, dot(n, h), dot(nxh, nxh)) / (2.0 * (nv + gltfSmithRadical(a2, nv)));
}

struct GltfSpecularSample {
  vec3 direction;  // unit l, reflected about the sampled microfacet normal (may be below n)
  vec3 weight;     // f_s n.l / pdf = gltfSpecularFresnel(v.h) G2 / G1(v); 0 if n.l <= 0 or n.v <= 0
  float pdf;       // solid-angle density of `direction` (gltfSpecularPdf); 0 for a delta sample
  bool isDelta;    // the mirror direction of a smooth surface: not to be weighed by MIS
};

// The specular part's reflection ray for unit n and v (pointing away from the surface). Local
// frame: orthonormalBasis(n) of lib/warps.glsl, (t, b, n).
GltfSpecularSample gltfSampleSpecular(GltfSurface s, vec3 n, vec3 v, vec2 u) {
  GltfSpecularSample r;
  float nv = dot(n, v);
  r.isDelta = gltfIsSmooth(s);
  if (r.isDelta) {
    r.direction = reflectDir(-v, n);
    r.weight = nv > 0.0 ? gltfSpecularFresnel(s, nv) : vec3(0.0);
    r.pdf = 0.0;
    return r;
  }
  if (!(nv > 0.0)) {
    r.direction = reflectDir(-v, n);
    r.weight = vec3(0.0);
    r.pdf = 0.0;
    return r;
  }
  float alpha = gltfAlpha(s), a2 = alpha * alpha;
  vec3 t, b;
  orthonormalBasis(n, t, b);
  vec3 hl = sampleGgxVisibleNormal(vec3(dot(v, t), dot(v, b), nv), alpha, u);
  vec3 h = normalize(hl.x * t + hl.y * b + hl.z * n);
  float vh = dot(v, h);
  r.direction = normalize(2.0 * vh * h - v);
  float nl = dot(n, r.direction);
  float sv = gltfSmithRadical(a2, nv);
  vec3 nxh = cross(n, h);
  r.pdf = gltfGgxD(a2, dot(n, h), dot(nxh, nxh)) / (2.0 * (nv + sv));
  if (!(nl > 0.0)) {
    r.weight = vec3(0.0);
    return r;
  }
  // G2 / G1(v) = (1 + L(v)) / (1 + L(v) + L(l)), Smith L(c) = (sqrt(a2 + (1-a2) c^2) / c - 1) / 2,
  // times n.v n.l above and below: no division by a grazing cosine.
  float g2OverG1 = nl * (nv + sv) / (nl * sv + nv * gltfSmithRadical(a2, nl));
  r.weight = gltfSpecularFresnel(s, vh) * g2OverG1;
  return r;
}

// A probability of choosing the specular part over the base part (diffuse or transmission) for
// the reflection ray: their Fresnel estimates at v.h = n.v, specular max(gltfSpecularFresnel)
// against base gltfBaseShare max(baseColor) (transmission counted as base, weight 1). In [0, 1];
// 1 when the base is black, 0 only when the specular part is zero. A heuristic: any choice with
// p > 0 wherever the lobe is nonzero is unbiased.
float gltfSpecularProbability(GltfSurface s, vec3 n, vec3 v) {
  float nv = clamp(dot(n, v), 0.0, 1.0);
  float spec = maxComponent(gltfSpecularFresnel(s, nv));
  float base = gltfBaseShare(s, nv) *
               mix(maxComponent(s.baseColor), 1.0, clamp(s.transmission, 0.0, 1.0));
  return spec + base > 0.0 ? spec / (spec + base) : 1.0;
}
#endif
