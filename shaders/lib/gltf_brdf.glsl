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
// Energy: the single-scattering GGX lobe alone loses what scatters more than once between
// microfacets (a white metal's directional albedo E(n.v) is 0.996, 0.916, 0.627, 0.307 at roughness
// 0.25, 0.5, 0.75, 1 at n.v = 1; tests/oracle/test_gltf_brdf.cpp). The specular part is
// multiplied by the multiple-scattering compensation 1 + F_avg (1 - E(n.v)) / E(n.v) of Kulla &
// Conty 2017 ("Revisiting Physically Based Shading at Imageworks", SIGGRAPH course), in the
// scaled single-scattering form of Turquin 2019 ("Practical multiple scattering compensation for
// microfacet models"): with Fresnel 1 the lobe's albedo becomes exactly 1, and F_avg (the cosine-
// weighted hemispherical average of the Fresnel factor) colours what is added. E(mu, roughness) is
// the fit gltfGgxAlbedo below (docs/gltf_brdf.md). Not reciprocal (the factor depends on v
// only), as in Turquin. The specification's dielectric is not energy conserving toward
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

// E(mu, roughness), the directional albedo of the GGX lobe with Fresnel 1 (height-correlated
// Smith): a least-squares fit (weighted by 1 / E^2) of 7 x 7 Chebyshev polynomials T_a(2 r - 1)
// T_b(2 mu^(1/4) - 1) to the numerical integral at 31 x 32 nodes (tools/gltf_ggx_albedo_table.py
// makes the nodes and the coefficients; docs/gltf_brdf.md). Worst relative error 2.1% (roughness
// 0.1, mu 0.05, where E = 0.977); 1 below the smooth cut. The oracle evaluates the same fit
// (host/oracle/gltf_brdf.cpp ggxDirectionalAlbedo) and checks it against its own integral. A table
// would be exact but a large constant array indexed at run time is far too slow on lavapipe.
float gltfGgxAlbedo(float roughness, float mu) {
  float r = clamp(roughness, 0.0, 1.0);
  if (r * r < GLTF_SMOOTH_ALPHA) return 1.0;
  float x = 2.0 * r - 1.0, y = 2.0 * sqrt(sqrt(clamp(mu, 0.0, 1.0))) - 1.0;
  float tx0 = 1.0, tx1 = x, tx2 = 2.0 * x * tx1 - tx0, tx3 = 2.0 * x * tx2 - tx1;
  float tx4 = 2.0 * x * tx3 - tx2, tx5 = 2.0 * x * tx4 - tx3, tx6 = 2.0 * x * tx5 - tx4;
  float ty0 = 1.0, ty1 = y, ty2 = 2.0 * y * ty1 - ty0, ty3 = 2.0 * y * ty2 - ty1;
  float ty4 = 2.0 * y * ty3 - ty2, ty5 = 2.0 * y * ty4 - ty3, ty6 = 2.0 * y * ty5 - ty4;
  float e = 0.0;
  e += ty0 * (7.315509911e-01 * tx0 + 2.298914084e-01 * tx1 - 3.722145235e-01 * tx2
                + 2.736979760e-01 * tx3 - 2.924239906e-01 * tx4 + 5.256050221e-01 * tx5
                - 4.183278837e-01 * tx6);
  e += ty1 * (1.630846315e-01 * tx0 - 8.663503895e-01 * tx1 + 5.637406936e-01 * tx2
                - 4.937677242e-01 * tx3 + 5.508765627e-01 * tx4 - 9.658978257e-01 * tx5
                + 7.728444720e-01 * tx6);
  e += ty2 * (- 2.404957683e-01 * tx0 + 4.655957791e-01 * tx1 - 5.099271455e-01 * tx2
                + 3.951481993e-01 * tx3 - 4.143274007e-01 * tx4 + 7.485438908e-01 * tx5
                - 6.121037426e-01 * tx6);
  e += ty3 * (1.561896058e-01 * tx0 - 3.047561305e-01 * tx1 + 2.874844862e-01 * tx2
                - 2.399973846e-01 * tx3 + 2.678565305e-01 * tx4 - 4.799684773e-01 * tx5
                + 4.056402185e-01 * tx6);
  e += ty4 * (- 6.352927474e-02 * tx0 + 1.655188275e-01 * tx1 - 1.370104541e-01 * tx2
                + 9.612732912e-02 * tx3 - 1.126234879e-01 * tx4 + 2.379540523e-01 * tx5
                - 2.185538267e-01 * tx6);
  e += ty5 * (1.676770554e-02 * tx0 - 5.158041901e-02 * tx1 + 4.557246769e-02 * tx2
                - 2.580625997e-02 * tx3 + 2.190459190e-02 * tx4 - 7.100659995e-02 * tx5
                + 8.086299618e-02 * tx6);
  e += ty6 * (- 1.997490110e-03 * tx0 + 6.535495019e-03 * tx1 - 6.796201930e-03 * tx2
                + 3.387135941e-03 * tx3 - 2.355865024e-04 * tx4 + 8.467042127e-03 * tx5
                - 1.441689522e-02 * tx6);
  return clamp(e, 0.05, 1.0);
}

// The multiple-scattering factor 1 + F_avg (1 - E(n.v)) / E(n.v) of the specular part (see the
// header), F_avg = mix(specularWeight (F0d + (1 - F0d) / 21), baseColor + (1 - baseColor) / 21,
// metallic): Schlick's average 2 int F(mu) mu dmu = F0 + (1 - F0) / 21. nv in (0, 1].
vec3 gltfMultipleScattering(GltfSurface s, float nv) {
  vec3 f0d = gltfDielectricF0(s);
  vec3 favg = mix(s.specularWeight * (f0d + (1.0 - f0d) / 21.0),
                  s.baseColor + (1.0 - s.baseColor) / 21.0, s.metallic);
  float e = gltfGgxAlbedo(s.roughness, nv);
  return 1.0 + favg * ((1.0 - e) / e);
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

// f_s max(n.l, 0) (compensated: gltfMultipleScattering), zero when gltfIsSmooth (a delta lobe:
// only gltfSampleSpecular reaches it).
vec3 gltfSpecularCos(GltfSurface s, vec3 n, vec3 v, vec3 l) {
  float nv = dot(n, v), nl = dot(n, l);
  if (!(nv > 0.0 && nl > 0.0) || gltfIsSmooth(s)) return vec3(0.0);
  float a2 = gltfAlpha(s) * gltfAlpha(s);
  vec3 h = gltfHalfVector(v, l);
  vec3 nxh = cross(n, h);
  float d = gltfGgxD(a2, dot(n, h), dot(nxh, nxh));
  // V n.l = n.l / (2 (n.l sqrt(a2 + (1-a2) nv^2) + n.v sqrt(a2 + (1-a2) nl^2))): no 1/0 at grazing.
  float vCos = nl / (2.0 * (nl * gltfSmithRadical(a2, nv) + nv * gltfSmithRadical(a2, nl)));
  return gltfSpecularFresnel(s, dot(v, h)) * gltfMultipleScattering(s, nv) * (d * vCos);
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
  vec3 weight;     // f_s n.l / pdf = gltfSpecularFresnel(v.h) gltfMultipleScattering G2 / G1(v);
                   // 0 if n.l <= 0 or n.v <= 0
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
  r.weight = gltfSpecularFresnel(s, vh) * gltfMultipleScattering(s, nv) * g2OverG1;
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
