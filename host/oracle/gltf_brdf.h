// The glTF 2.0 metallic-roughness BRDF in double precision (glTF 2.0 specification, Appendix B,
// with KHR_materials_ior and KHR_materials_specular's fresnel_mix), written from the
// specification and the papers, not from shaders/lib/gltf_brdf.glsl, so that the shader tests
// compare two independent versions. Microfacet terms from Walter et al. 2007 ("Microfacet Models
// for Refraction through Rough Surfaces") and Heitz 2014 ("Understanding the Masking-Shadowing
// Function in Microfacet-Based BRDFs"); sampling from Heitz 2018 ("Sampling the GGX Distribution
// of Visible Normals", JCGT 7(4)).
//
// Model (alpha = roughness^2, h = normalize(v + l), c = |v.h|):
//   f = (1 - m) [ (1 - s max(Fd(c))) (1 - t) baseColor / pi + s Fd(c) D G2 / (4 n.v n.l) K ]
//       + m Fm(c) D G2 / (4 n.v n.l) K,  K = gltfMultipleScattering(n.v)
// with Fd = Schlick(F0 = min(((ior-1)/(ior+1))^2 specularColor, 1), F90 = 1), Fm =
// Schlick(baseColor, 1), m = metallic, s = specularWeight, t = transmission (the transmitted
// fraction t of the base is the caller's). One-sided: zero unless n.v > 0 and n.l > 0. Below
// alpha kGltfSmoothAlpha the specular part is a delta lobe: gltfBrdf leaves it out and
// gltfSampleSpecular returns the mirror direction.
#pragma once

#include <glm/glm.hpp>

namespace curtain::oracle {

// Same fields, ranges and defaults as GltfSurface in shaders/lib/gltf_brdf.glsl.
struct GltfMaterialPoint {
  glm::dvec3 baseColor{1.0};
  double metallic = 1.0;
  double roughness = 1.0;    // perceptual; alpha = roughness^2
  double ior = 1.5;          // KHR_materials_ior, >= 1
  double specularWeight = 1.0;  // KHR_materials_specular specularFactor
  glm::dvec3 specularColor{1.0};  // KHR_materials_specular specularColorFactor
  double transmission = 0.0;  // KHR_materials_transmission factor
};

// Below this alpha the specular lobe is treated as a perfect mirror (GLSL: GLTF_SMOOTH_ALPHA).
inline constexpr double kGltfSmoothAlpha = 1e-3;

double gltfAlpha(const GltfMaterialPoint& m);  // clamp(roughness, 0, 1)^2
bool gltfIsSmooth(const GltfMaterialPoint& m);

// Trowbridge-Reitz (GGX) normal distribution of half-vector elevation cosine cosH, normalised so
// that the projected microfacet area integrates to one: int D(h) (n.h) dh = 1. Zero for cosH <= 0.
double ggxDistribution(double alpha, double cosH);
// Smith's Lambda for GGX: (sqrt(1 + alpha^2 tan^2 theta) - 1) / 2 (Heitz 2014, eq. 72).
double ggxSmithLambda(double alpha, double cosTheta);
// Masking G1 = 1 / (1 + Lambda), and the height-correlated masking-shadowing
// G2 = 1 / (1 + Lambda(v) + Lambda(l)) (Heitz 2014, eq. 99).
double ggxSmithG1(double alpha, double cosTheta);
double ggxSmithG2(double alpha, double cosV, double cosL);
// The distribution of visible normals, D_v(h) = G1(v) max(0, v.h) D(h) / (n.v) (Heitz 2018,
// eq. 1), for unit v and h in the local frame where n = +z.
double ggxVisibleNormalDensity(double alpha, const glm::dvec3& vLocal, const glm::dvec3& hLocal);
// Heitz 2018, section 4 (stretch, sample the projected hemisphere, unstretch): a microfacet
// normal distributed as D_v for unit vLocal with z > 0, alpha > 0, u in [0,1)^2.
glm::dvec3 sampleGgxVisibleNormal(const glm::dvec3& vLocal, double alpha, glm::dvec2 u);

// The directional albedo E(mu) of the GGX lobe with Fresnel 1 (height-correlated Smith) at
// perceptual roughness r, as the fit of shaders/lib/gltf_brdf.glsl gltfGgxAlbedo evaluates it
// (7 x 7 Chebyshev coefficients from tools/gltf_ggx_albedo_table.py; worst relative error 2.1%
// against the integral); 1 where alpha < kGltfSmoothAlpha. And the integral itself: the mean of
// G2 / G1(v) over visible normals by the midpoint rule on a 64 x 64 grid of
// sampleGgxVisibleNormal's unit square.
double ggxDirectionalAlbedoIntegrated(double roughness, double mu);
double ggxDirectionalAlbedo(double roughness, double mu);
// Multiple-scattering compensation of the specular part (Kulla & Conty 2017, in Turquin 2019's
// scaled form): 1 + F_avg (1 - E(n.v)) / E(n.v), F_avg = mix(s (F0d + (1 - F0d) / 21),
// baseColor + (1 - baseColor) / 21, m), the cosine-weighted average of each Schlick term.
glm::dvec3 gltfMultipleScattering(const GltfMaterialPoint& m, double cosV);

// Fresnel of the specular part at c = |v.h|: mix(s Fd(c), Fm(c), m); and the base share
// (1 - m)(1 - s max(Fd(c))), of which (1 - t) is the diffuse lobe and t the transmission.
glm::dvec3 gltfSpecularFresnel(const GltfMaterialPoint& m, double cosVH);
double gltfBaseShare(const GltfMaterialPoint& m, double cosVH);

// The BRDF split by lobe, without the cosine: diffuse = the reflected base (Lambert) part,
// specular = metal and dielectric microfacet parts (zero when smooth). Unit n, v, l (v and l
// pointing away from the surface).
struct GltfBrdfValue {
  glm::dvec3 diffuse{0.0};
  glm::dvec3 specular{0.0};
  glm::dvec3 total() const { return diffuse + specular; }
};
GltfBrdfValue gltfBrdf(const GltfMaterialPoint& m, const glm::dvec3& n, const glm::dvec3& v,
                       const glm::dvec3& l);

// The specular part's reflection sample. Frame: orthonormalBasis(n) of oracle/warps.h (t, b, n),
// the same map of u to directions as the GLSL.
struct GltfSpecularSample {
  glm::dvec3 direction{0.0};  // unit; may be below the surface (then weight 0)
  glm::dvec3 weight{0.0};     // f_specular n.l / pdf = gltfSpecularFresnel(v.h) K G2 / G1(v)
  double pdf = 0.0;           // solid-angle density D_v(h) / (4 v.h); 0 for a delta sample
  bool isDelta = false;       // smooth: the mirror direction, weight gltfSpecularFresnel(n.v)
};
GltfSpecularSample gltfSampleSpecular(const GltfMaterialPoint& m, const glm::dvec3& n,
                                      const glm::dvec3& v, glm::dvec2 u);
// The density of gltfSampleSpecular at l; 0 when smooth, n.v <= 0 or n.l <= 0.
double gltfSpecularPdf(const GltfMaterialPoint& m, const glm::dvec3& n, const glm::dvec3& v,
                       const glm::dvec3& l);

}  // namespace curtain::oracle
