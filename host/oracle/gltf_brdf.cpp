#include "gltf_brdf.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "warps.h"

namespace curtain::oracle {
namespace {

constexpr double kPi = std::numbers::pi;

// Schlick 1994 with F90 = 1: F0 + (1 - F0)(1 - c)^5.
glm::dvec3 schlick(const glm::dvec3& f0, double c) {
  const double w = std::pow(1.0 - std::clamp(c, 0.0, 1.0), 5.0);
  return f0 * (1.0 - w) + glm::dvec3(w);
}

glm::dvec3 dielectricF0(const GltfMaterialPoint& m) {
  const double r = (m.ior - 1.0) / (m.ior + 1.0);
  return glm::min(r * r * m.specularColor, glm::dvec3(1.0));
}

// D from its definition in spherical terms, D = 1 / (pi alpha^2 cos^4 (1 + tan^2 / alpha^2)^2),
// multiplied out as 1 / (pi alpha^2 (cos^2 + sin^2 / alpha^2)^2) so that cos = 0 is finite.
// sin2 is passed separately: near the peak 1 - cos^2 would lose the digits that matter.
double ggxFromCosSin(double alpha, double cos2, double sin2) {
  const double a2 = alpha * alpha;
  const double q = cos2 + sin2 / a2;
  return 1.0 / (kPi * a2 * q * q);
}

// (x, y, z) of w in the frame (t, b, n).
glm::dvec3 toLocal(const glm::dvec3& w, const glm::dvec3& t, const glm::dvec3& b,
                   const glm::dvec3& n) {
  return {glm::dot(w, t), glm::dot(w, b), glm::dot(w, n)};
}

constexpr int kAlbedoQuad = 64;

// E at one node: the midpoint rule over the visible-normal sampler's unit square.
double albedoAtNode(double roughness, double mu) {
  const double alpha = roughness * roughness;
  if (alpha < kGltfSmoothAlpha) return 1.0;
  const glm::dvec3 v(std::sqrt(std::max(0.0, 1.0 - mu * mu)), 0.0, mu);
  double sum = 0.0;
  for (int a = 0; a < kAlbedoQuad; ++a) {
    for (int b = 0; b < kAlbedoQuad; ++b) {
      const glm::dvec2 u((a + 0.5) / kAlbedoQuad, (b + 0.5) / kAlbedoQuad);
      const glm::dvec3 h = sampleGgxVisibleNormal(v, alpha, u);
      const double lz = 2.0 * glm::dot(v, h) * h.z - v.z;
      if (lz > 0.0) sum += ggxSmithG2(alpha, mu, lz) / ggxSmithG1(alpha, mu);
    }
  }
  return sum / (kAlbedoQuad * kAlbedoQuad);
}

}  // namespace

double ggxDirectionalAlbedoIntegrated(double roughness, double mu) {
  return albedoAtNode(std::clamp(roughness, 0.0, 1.0), std::clamp(mu, 1e-6, 1.0));
}

double ggxDirectionalAlbedo(double roughness, double mu) {
  const double r = std::clamp(roughness, 0.0, 1.0);
  if (r * r < kGltfSmoothAlpha) return 1.0;
  // Chebyshev polynomials T_k of x = 2 r - 1 and y = 2 mu^(1/4) - 1 by their recurrence.
  const double x = 2.0 * r - 1.0, y = 2.0 * std::pow(std::clamp(mu, 0.0, 1.0), 0.25) - 1.0;
  double tx[7] = {1.0, x}, ty[7] = {1.0, y};
  for (int k = 2; k < 7; ++k) {
    tx[k] = 2.0 * x * tx[k - 1] - tx[k - 2];
    ty[k] = 2.0 * y * ty[k - 1] - ty[k - 2];
  }
  // kFit[a][b] multiplies T_a(x) T_b(y) (tools/gltf_ggx_albedo_table.py).
  static constexpr double kFit[7][7] = {
      {7.315509911e-01, 1.630846315e-01, -2.404957683e-01, 1.561896058e-01, -6.352927474e-02,
       1.676770554e-02, -1.997490110e-03},
      {2.298914084e-01, -8.663503895e-01, 4.655957791e-01, -3.047561305e-01, 1.655188275e-01,
       -5.158041901e-02, 6.535495019e-03},
      {-3.722145235e-01, 5.637406936e-01, -5.099271455e-01, 2.874844862e-01, -1.370104541e-01,
       4.557246769e-02, -6.796201930e-03},
      {2.736979760e-01, -4.937677242e-01, 3.951481993e-01, -2.399973846e-01, 9.612732912e-02,
       -2.580625997e-02, 3.387135941e-03},
      {-2.924239906e-01, 5.508765627e-01, -4.143274007e-01, 2.678565305e-01, -1.126234879e-01,
       2.190459190e-02, -2.355865024e-04},
      {5.256050221e-01, -9.658978257e-01, 7.485438908e-01, -4.799684773e-01, 2.379540523e-01,
       -7.100659995e-02, 8.467042127e-03},
      {-4.183278837e-01, 7.728444720e-01, -6.121037426e-01, 4.056402185e-01, -2.185538267e-01,
       8.086299618e-02, -1.441689522e-02},
  };
  double e = 0.0;
  for (int a = 0; a < 7; ++a) {
    for (int b = 0; b < 7; ++b) e += kFit[a][b] * tx[a] * ty[b];
  }
  return std::clamp(e, 0.05, 1.0);
}

glm::dvec3 gltfMultipleScattering(const GltfMaterialPoint& m, double cosV) {
  const glm::dvec3 f0d = dielectricF0(m);
  const glm::dvec3 dielectricAvg = m.specularWeight * (f0d + (1.0 - f0d) / 21.0);
  const glm::dvec3 metalAvg = m.baseColor + (1.0 - m.baseColor) / 21.0;
  const glm::dvec3 fAvg = (1.0 - m.metallic) * dielectricAvg + m.metallic * metalAvg;
  const double e = ggxDirectionalAlbedo(m.roughness, cosV);
  return 1.0 + fAvg * ((1.0 - e) / e);
}

double gltfAlpha(const GltfMaterialPoint& m) {
  const double r = std::clamp(m.roughness, 0.0, 1.0);
  return r * r;
}

bool gltfIsSmooth(const GltfMaterialPoint& m) { return gltfAlpha(m) < kGltfSmoothAlpha; }

double ggxDistribution(double alpha, double cosH) {
  if (!(cosH > 0.0)) return 0.0;
  const double c2 = std::min(cosH * cosH, 1.0);
  return ggxFromCosSin(alpha, c2, 1.0 - c2);
}

double ggxSmithLambda(double alpha, double cosTheta) {
  const double c = std::abs(cosTheta);
  if (c == 0.0) return std::numeric_limits<double>::infinity();
  // x = alpha^2 tan^2; (sqrt(1 + x) - 1) / 2 written as x / (2 (sqrt(1 + x) + 1)).
  const double x = alpha * alpha * std::max(0.0, 1.0 - c * c) / (c * c);
  return x / (2.0 * (std::sqrt(1.0 + x) + 1.0));
}

double ggxSmithG1(double alpha, double cosTheta) {
  return 1.0 / (1.0 + ggxSmithLambda(alpha, cosTheta));
}

double ggxSmithG2(double alpha, double cosV, double cosL) {
  return 1.0 / (1.0 + ggxSmithLambda(alpha, cosV) + ggxSmithLambda(alpha, cosL));
}

double ggxVisibleNormalDensity(double alpha, const glm::dvec3& vLocal, const glm::dvec3& hLocal) {
  if (!(vLocal.z > 0.0) || !(hLocal.z > 0.0)) return 0.0;
  const double vh = glm::dot(vLocal, hLocal);
  if (!(vh > 0.0)) return 0.0;
  const double d =
      ggxFromCosSin(alpha, hLocal.z * hLocal.z, hLocal.x * hLocal.x + hLocal.y * hLocal.y);
  return ggxSmithG1(alpha, vLocal.z) * vh * d / vLocal.z;
}

glm::dvec3 sampleGgxVisibleNormal(const glm::dvec3& vLocal, double alpha, glm::dvec2 u) {
  // 1. The view direction in the stretched configuration (x, y scaled by alpha), where the GGX
  //    microsurface becomes the unit hemisphere.
  const glm::dvec3 vHemi = glm::normalize(glm::dvec3(alpha * vLocal.x, alpha * vLocal.y, vLocal.z));
  // 2. A frame around it: first axis horizontal and perpendicular to it.
  const glm::dvec3 horizontal = glm::cross(glm::dvec3(0.0, 0.0, 1.0), vHemi);
  const double hl = glm::length(horizontal);
  const glm::dvec3 axis1 = hl > 0.0 ? horizontal / hl : glm::dvec3(1.0, 0.0, 0.0);
  const glm::dvec3 axis2 = glm::cross(vHemi, axis1);
  // 3. A uniform point of the unit disk (polar map); the hemisphere seen from vHemi projects onto
  //    the disk's upper half plus the half-ellipse of height vHemi.z below it, so the lower half
  //    is squashed onto that ellipse: y -> lerp(sqrt(1 - x^2), y, (1 + vHemi.z) / 2).
  const double radius = std::sqrt(u.x);
  const double angle = 2.0 * kPi * u.y;
  const double x = radius * std::cos(angle);
  const double yDisk = radius * std::sin(angle);
  const double blend = 0.5 * (1.0 + vHemi.z);
  const double y = (1.0 - blend) * std::sqrt(std::max(0.0, 1.0 - x * x)) + blend * yDisk;
  // 4. Lift the disk point onto the hemisphere along vHemi.
  const double lift = std::sqrt(std::max(0.0, 1.0 - x * x - y * y));
  const glm::dvec3 nHemi = x * axis1 + y * axis2 + lift * vHemi;
  // 5. Back to the GGX configuration (normals transform with the inverse transpose).
  return glm::normalize(glm::dvec3(alpha * nHemi.x, alpha * nHemi.y, std::max(0.0, nHemi.z)));
}

glm::dvec3 gltfSpecularFresnel(const GltfMaterialPoint& m, double cosVH) {
  const double c = std::abs(cosVH);
  const glm::dvec3 metal = schlick(m.baseColor, c);
  const glm::dvec3 dielectric = m.specularWeight * schlick(dielectricF0(m), c);
  return (1.0 - m.metallic) * dielectric + m.metallic * metal;
}

double gltfBaseShare(const GltfMaterialPoint& m, double cosVH) {
  const glm::dvec3 fr = schlick(dielectricF0(m), std::abs(cosVH));
  const double frMax = std::max(fr.x, std::max(fr.y, fr.z));
  return (1.0 - m.metallic) * (1.0 - m.specularWeight * frMax);
}

GltfBrdfValue gltfBrdf(const GltfMaterialPoint& m, const glm::dvec3& n, const glm::dvec3& v,
                       const glm::dvec3& l) {
  GltfBrdfValue f;
  const double nv = glm::dot(n, v), nl = glm::dot(n, l);
  if (!(nv > 0.0) || !(nl > 0.0)) return f;
  const glm::dvec3 h = glm::normalize(v + l);
  const double c = std::abs(glm::dot(v, h));
  f.diffuse = gltfBaseShare(m, c) * (1.0 - m.transmission) * m.baseColor / kPi;
  if (gltfIsSmooth(m)) return f;
  const double alpha = gltfAlpha(m);
  const glm::dvec3 nxh = glm::cross(n, h);
  const double nh = glm::dot(n, h);
  const double d = ggxFromCosSin(alpha, nh * nh, glm::dot(nxh, nxh));
  const double g2 = ggxSmithG2(alpha, nv, nl);
  f.specular =
      gltfSpecularFresnel(m, c) * gltfMultipleScattering(m, nv) * (d * g2 / (4.0 * nv * nl));
  return f;
}

GltfSpecularSample gltfSampleSpecular(const GltfMaterialPoint& m, const glm::dvec3& n,
                                      const glm::dvec3& v, glm::dvec2 u) {
  GltfSpecularSample s;
  const double nv = glm::dot(n, v);
  if (gltfIsSmooth(m) || !(nv > 0.0)) {
    s.direction = 2.0 * nv * n - v;
    s.isDelta = gltfIsSmooth(m);
    if (s.isDelta && nv > 0.0) s.weight = gltfSpecularFresnel(m, nv);
    return s;
  }
  const double alpha = gltfAlpha(m);
  glm::dvec3 t, b;
  orthonormalBasis(n, t, b);
  const glm::dvec3 vLocal = toLocal(v, t, b, n);
  const glm::dvec3 hLocal = sampleGgxVisibleNormal(vLocal, alpha, u);
  const glm::dvec3 h = glm::normalize(hLocal.x * t + hLocal.y * b + hLocal.z * n);
  const double vh = glm::dot(v, h);
  s.direction = glm::normalize(2.0 * vh * h - v);
  s.pdf = ggxVisibleNormalDensity(alpha, vLocal, hLocal) / (4.0 * vh);
  const double nl = glm::dot(n, s.direction);
  if (nl > 0.0) {
    s.weight = gltfSpecularFresnel(m, vh) * gltfMultipleScattering(m, nv) *
               (ggxSmithG2(alpha, nv, nl) / ggxSmithG1(alpha, nv));
  }
  return s;
}

double gltfSpecularPdf(const GltfMaterialPoint& m, const glm::dvec3& n, const glm::dvec3& v,
                       const glm::dvec3& l) {
  const double nv = glm::dot(n, v), nl = glm::dot(n, l);
  if (gltfIsSmooth(m) || !(nv > 0.0) || !(nl > 0.0)) return 0.0;
  glm::dvec3 t, b;
  orthonormalBasis(n, t, b);
  const glm::dvec3 h = glm::normalize(v + l);
  const double vh = glm::dot(v, h);
  return ggxVisibleNormalDensity(gltfAlpha(m), toLocal(v, t, b, n), toLocal(h, t, b, n)) /
         (4.0 * vh);
}

}  // namespace curtain::oracle
