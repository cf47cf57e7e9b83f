// The oracle's glTF BRDF (host/oracle/gltf_brdf.h) against properties that do not depend on how it
// is written: reciprocity, energy bounds by stratified quadrature, a chi-square fit of the
// visible-normal sampler to D_v(h) evaluated from its definition, the pdf's normalisation measured
// in direction space (which checks the 1 / (4 v.h) Jacobian), the sample weight against
// f cos / pdf, the white-furnace albedo of a white metal, and the smooth limit.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <random>
#include <vector>

#include "oracle/gltf_brdf.h"
#include "oracle/warps.h"

namespace curtain::oracle {
namespace {

using glm::dvec2;
using glm::dvec3;
constexpr double kPi = std::numbers::pi;

dvec3 randomUnit(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  double z = 2.0 * u(rng) - 1.0, phi = 2.0 * kPi * u(rng);
  double r = std::sqrt(std::max(0.0, 1.0 - z * z));
  return {r * std::cos(phi), r * std::sin(phi), z};
}

// A view direction at cos nv to n = +z (azimuth 0).
dvec3 viewAt(double nv) { return {std::sqrt(std::max(0.0, 1.0 - nv * nv)), 0.0, nv}; }

GltfMaterialPoint material(double roughness, double metallic, dvec3 base = dvec3(1.0)) {
  GltfMaterialPoint m;
  m.baseColor = base;
  m.roughness = roughness;
  m.metallic = metallic;
  return m;
}

// The upper 1e-4 point of chi-square with k degrees of freedom (Wilson & Hilferty 1931:
// (X/k)^(1/3) is nearly normal with mean 1 - 2/(9k) and variance 2/(9k); z(1e-4) = 3.719).
double chiSquareCritical(int k) {
  double s = 2.0 / (9.0 * k);
  return k * std::pow(1.0 - s + 3.719 * std::sqrt(s), 3.0);
}

TEST(GltfBrdf, Reciprocal) {
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const dvec3 n(0, 0, 1);
  double worst = 0.0;
  for (int i = 0; i < 200000; ++i) {
    GltfMaterialPoint m;
    m.baseColor = dvec3(u(rng), u(rng), u(rng));
    m.metallic = u(rng);
    m.roughness = u(rng);
    m.ior = 1.0 + 2.0 * u(rng);
    m.specularWeight = u(rng);
    m.specularColor = dvec3(u(rng), u(rng), u(rng)) * 2.0;
    m.transmission = u(rng);
    dvec3 v = randomUnit(rng), l = randomUnit(rng);
    v.z = std::abs(v.z);
    l.z = std::abs(l.z);
    // The single-scattering BRDF: the multiple-scattering factor K(n.v) is not reciprocal
    // (gltf_brdf.h, Turquin 2019's form), so it is divided out of each direction's specular part.
    GltfBrdfValue fa = gltfBrdf(m, n, v, l), fb = gltfBrdf(m, n, l, v);
    dvec3 a = fa.diffuse + fa.specular / gltfMultipleScattering(m, v.z);
    dvec3 b = fb.diffuse + fb.specular / gltfMultipleScattering(m, l.z);
    for (int k = 0; k < 3; ++k) {
      double scale = std::max(std::abs(a[k]), 1e-300);
      worst = std::max(worst, std::abs(a[k] - b[k]) / scale);
    }
  }
  std::printf("[gltf] reciprocity: worst relative |f(v,l) - f(l,v)| %.2e\n", worst);
  EXPECT_LE(worst, 1e-12);  // measured 2.5e-14 (v + l rounds alike both ways), bound 1e-12
}

TEST(GltfBrdf, FiniteAndZeroBelowTheSurface) {
  const dvec3 n(0, 0, 1);
  size_t bad = 0;
  for (double r : {0.0, 1e-4, 0.0316, 0.0317, 0.5, 1.0}) {
    for (double metal : {0.0, 0.5, 1.0}) {
      for (double ior : {1.0, 1.5, 3.0}) {
        GltfMaterialPoint m = material(r, metal);
        m.ior = ior;
        for (double nv : {-0.5, 0.0, 1e-30, 1e-12, 1e-6, 0.5, 1.0}) {
          for (double nl : {-0.5, 0.0, 1e-30, 1e-12, 1e-6, 0.5, 1.0}) {
            dvec3 v = viewAt(nv);
            dvec3 l = {-std::sqrt(std::max(0.0, 1 - nl * nl)), 0.0, nl};
            dvec3 f = gltfBrdf(m, n, v, l).total();
            double p = gltfSpecularPdf(m, n, v, l);
            GltfSpecularSample s = gltfSampleSpecular(m, n, v, dvec2(0.3, 0.7));
            bool finite = std::isfinite(f.x + f.y + f.z + p + s.pdf + s.weight.x + s.weight.y +
                                        s.weight.z);
            if (!finite || ((nv <= 0 || nl <= 0) && (f != dvec3(0.0) || p != 0.0))) ++bad;
          }
        }
      }
    }
  }
  EXPECT_EQ(bad, 0u);
}

// Directional albedo int f cos dl by stratified cosine-weighted quadrature (res^2 jittered
// strata, estimator f pi), of the whole BRDF and of each part: mean and standard error (from the
// sample variance: conservative for stratified samples). Red channel.
struct Estimate {
  double mean = 0.0, stdError = 0.0;
};
struct Albedo {
  Estimate total, diffuse, specular;
};
Albedo albedo(const GltfMaterialPoint& m, double nv, int res, uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const dvec3 n(0, 0, 1), v = viewAt(nv);
  dvec3 sum(0.0), sum2(0.0);  // total, diffuse, specular
  for (int i = 0; i < res; ++i) {
    for (int j = 0; j < res; ++j) {
      dvec2 d = concentricDisk(dvec2((i + u(rng)) / res, (j + u(rng)) / res));
      double z = std::sqrt(std::max(0.0, 1.0 - glm::dot(d, d)));
      if (z <= 0.0) continue;
      GltfBrdfValue f = gltfBrdf(m, n, v, dvec3(d.x, d.y, z));
      dvec3 e = dvec3(f.total().x, f.diffuse.x, f.specular.x) * kPi;  // f cos / (cos / pi)
      sum += e;
      sum2 += e * e;
    }
  }
  double count = double(res) * res;
  dvec3 mean = sum / count;
  dvec3 se = glm::sqrt(glm::max(sum2 / count - mean * mean, dvec3(0.0)) / count);
  return {{mean.x, se.x}, {mean.y, se.y}, {mean.z, se.z}};
}

TEST(GltfBrdf, EachPartAndEveryMetalReflectAtMostAllEnergy) {
  // White base colour (the brightest case). Bounded by 1 + 3 standard errors: the diffuse part
  // and the specular part separately everywhere, the whole BRDF for metals. The specification's
  // dielectric as a whole is not bounded: fresnel_mix scales the base by 1 - F(v.h) per light
  // direction rather than by the specular lobe's albedo, so toward grazing views the two parts
  // add to more than 1 (measured, printed: roughness 0.25, n.v 0.3: 1.13; n.v 0.1: 1.34).
  size_t over = 0;
  auto check = [&](const Estimate& e, const char* what, double r, double metal, double nv) {
    if (e.mean > 1.0 + 3.0 * e.stdError) {
      ++over;
      ADD_FAILURE() << what << " albedo " << e.mean << " +- " << e.stdError << " at roughness "
                    << r << " metallic " << metal << " n.v " << nv;
    }
  };
  for (double r : {0.25, 0.5, 0.75, 1.0}) {
    for (double metal : {0.0, 0.5, 1.0}) {
      for (double nv : {1.0, 0.7, 0.3, 0.1, 0.02}) {
        Albedo a = albedo(material(r, metal), nv, 384, 7);
        std::printf("[gltf] albedo roughness %.2f metallic %.1f n.v %.2f: %.4f +- %.4f "
                    "(diffuse %.4f, specular %.4f +- %.4f)\n", r, metal, nv, a.total.mean,
                    a.total.stdError, a.diffuse.mean, a.specular.mean, a.specular.stdError);
        check(a.diffuse, "diffuse", r, metal, nv);
        check(a.specular, "specular", r, metal, nv);
        if (metal == 1.0) check(a.total, "metal", r, metal, nv);
      }
    }
  }
  EXPECT_EQ(over, 0u);
}

// Bins of microfacet normals over (w(theta), phi / 2 pi) in [0,1)^2, w = sin^2 / (alpha^2 cos^2 +
// sin^2), the fraction of the projected NDF inside theta (so bins follow the lobe's width).
double thetaOfW(double alpha, double w) { return std::atan(alpha * std::sqrt(w / (1.0 - w))); }
// d theta / d w of that map.
double dThetaDw(double alpha, double w) {
  double t2 = alpha * alpha * w / (1.0 - w);  // tan^2 theta
  double dt2 = alpha * alpha / ((1.0 - w) * (1.0 - w));
  return dt2 / (2.0 * std::sqrt(t2) * (1.0 + t2));
}

void chiSquareOfVisibleNormals(double alpha, double nv) {
  const int thetaBins = 16, phiBins = 32, sub = 12;
  const size_t samples = 1000000;
  const dvec3 v = viewAt(nv);
  // Expected fraction per bin: D_v(h) sin(theta) d theta d phi by the midpoint rule in (w, phi),
  // D_v evaluated from its definition. The last theta bin, up to the horizon, substitutes
  // w = 1 - (1 - w0) t^2: D_v dw has an integrable 1 / sqrt(1 - w) there.
  std::vector<double> expected(thetaBins * phiBins, 0.0);
  double total = 0.0;
  for (int i = 0; i < thetaBins; ++i) {
    double w0 = double(i) / thetaBins, w1 = double(i + 1) / thetaBins;
    bool last = i + 1 == thetaBins;
    for (int j = 0; j < phiBins; ++j) {
      double p0 = 2.0 * kPi * j / phiBins, p1 = 2.0 * kPi * (j + 1) / phiBins;
      double sum = 0.0;
      for (int a = 0; a < sub; ++a) {
        double x = (a + 0.5) / sub, w, jac;
        if (last) {
          w = 1.0 - (1.0 - w0) * x * x;
          jac = 2.0 * (1.0 - w0) * x;  // dw / dx
        } else {
          w = w0 + (w1 - w0) * x;
          jac = w1 - w0;
        }
        double th = thetaOfW(alpha, w), dth = dThetaDw(alpha, w) * jac;
        for (int b = 0; b < sub; ++b) {
          double ph = p0 + (p1 - p0) * (b + 0.5) / sub;
          dvec3 h(std::sin(th) * std::cos(ph), std::sin(th) * std::sin(ph), std::cos(th));
          sum += ggxVisibleNormalDensity(alpha, v, h) * std::sin(th) * dth;
        }
      }
      expected[i * phiBins + j] = sum * (p1 - p0) / (sub * sub);
      total += expected[i * phiBins + j];
    }
  }
  std::vector<double> observed(thetaBins * phiBins, 0.0);
  std::mt19937_64 rng(uint64_t(alpha * 1e6) ^ uint64_t(nv * 1e9));
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (size_t s = 0; s < samples; ++s) {
    dvec3 h = sampleGgxVisibleNormal(v, alpha, dvec2(u(rng), u(rng)));
    double s2 = h.x * h.x + h.y * h.y;
    double w = s2 / (alpha * alpha * h.z * h.z + s2);
    int i = std::min(thetaBins - 1, int(w * thetaBins));
    double phi = std::atan2(h.y, h.x);
    if (phi < 0) phi += 2.0 * kPi;
    int j = std::min(phiBins - 1, int(phi / (2.0 * kPi) * phiBins));
    observed[i * phiBins + j] += 1.0;
  }
  // Pearson's statistic; bins expecting fewer than 5 pooled into one.
  double chi2 = 0.0, pooledE = 0.0, pooledO = 0.0;
  int dof = -1;
  for (size_t k = 0; k < expected.size(); ++k) {
    double e = expected[k] * samples;
    if (e < 5.0) {
      pooledE += e;
      pooledO += observed[k];
      continue;
    }
    chi2 += (observed[k] - e) * (observed[k] - e) / e;
    ++dof;
  }
  if (pooledE >= 5.0) {
    chi2 += (pooledO - pooledE) * (pooledO - pooledE) / pooledE;
    ++dof;
  }
  double crit = chiSquareCritical(dof);
  std::printf("[gltf] VNDF chi2 alpha %.3f n.v %.2f: %.1f (dof %d, 1e-4 critical %.1f), "
              "int D_v dh = %.6f\n", alpha, nv, chi2, dof, crit, total);
  EXPECT_LT(chi2, crit) << "alpha " << alpha << " n.v " << nv;
  // The quadrature of D_v itself: measured |1 - int| <= 2e-4 (alpha 0.02, n.v 0.05), bound 2e-3.
  EXPECT_NEAR(total, 1.0, 2e-3) << "alpha " << alpha << " n.v " << nv;
}

TEST(GltfBrdf, VisibleNormalSamplerFitsItsDensity) {
  for (double alpha : {0.02, 0.1, 0.4, 1.0}) {
    for (double nv : {1.0, 0.8, 0.3, 0.05}) chiSquareOfVisibleNormals(alpha, nv);
  }
}

TEST(GltfBrdf, PdfIntegratesToTheFractionAboveTheSurface) {
  const dvec3 n(0, 0, 1);
  for (double r : {0.2, 0.5, 1.0}) {
    for (double nv : {1.0, 0.5, 0.1}) {
      GltfMaterialPoint m = material(r, 1.0);
      dvec3 v = viewAt(nv);
      dvec3 mirror(-v.x, -v.y, v.z);
      dvec3 t, b;
      orthonormalBasis(mirror, t, b);
      // Quadrature over the whole sphere in polar coordinates about the mirror direction,
      // theta = pi s^2 (dense near the peak), midpoint rule.
      const int ns = 1500, nphi = 600;
      double integral = 0.0;
      for (int i = 0; i < ns; ++i) {
        double s = (i + 0.5) / ns, th = kPi * s * s, dth = 2.0 * kPi * s / ns;
        for (int j = 0; j < nphi; ++j) {
          double ph = 2.0 * kPi * (j + 0.5) / nphi;
          dvec3 l = std::sin(th) * (std::cos(ph) * t + std::sin(ph) * b) + std::cos(th) * mirror;
          integral += gltfSpecularPdf(m, n, v, l) * std::sin(th) * dth * (2.0 * kPi / nphi);
        }
      }
      std::mt19937_64 rng(11);
      std::uniform_real_distribution<double> u(0.0, 1.0);
      const int count = 400000;
      int above = 0;
      for (int k = 0; k < count; ++k) {
        if (glm::dot(gltfSampleSpecular(m, n, v, dvec2(u(rng), u(rng))).direction, n) > 0) ++above;
      }
      double frac = double(above) / count;
      double se = std::sqrt(std::max(frac * (1 - frac), 1.0 / count) / count);
      std::printf("[gltf] int pdf dl roughness %.1f n.v %.1f: %.5f, fraction above %.5f "
                  "(+- %.5f)\n",
                  r, nv, integral, frac, se);
      EXPECT_NEAR(integral, frac, 4.0 * se + 2e-4);  // 4 s.e. + the quadrature's error
    }
  }
}

TEST(GltfBrdf, SampleWeightIsBrdfCosOverPdf) {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  double worst = 0.0;
  size_t compared = 0;
  for (int i = 0; i < 200000; ++i) {
    GltfMaterialPoint m;
    m.baseColor = dvec3(u(rng), u(rng), u(rng));
    m.metallic = u(rng);
    m.roughness = 0.04 + 0.96 * u(rng);
    m.ior = 1.0 + 2.0 * u(rng);
    m.specularWeight = u(rng);
    m.specularColor = dvec3(u(rng), u(rng), u(rng));
    dvec3 n = randomUnit(rng), v = randomUnit(rng);
    if (glm::dot(n, v) < 0) v = -v;
    GltfSpecularSample s = gltfSampleSpecular(m, n, v, dvec2(u(rng), u(rng)));
    double nl = glm::dot(n, s.direction);
    if (!(nl > 0.0) || s.pdf <= 0.0) continue;
    dvec3 expect = gltfBrdf(m, n, v, s.direction).specular * nl / s.pdf;
    double p = gltfSpecularPdf(m, n, v, s.direction);
    worst = std::max(worst, std::abs(p - s.pdf) / s.pdf);
    for (int k = 0; k < 3; ++k) {
      if (expect[k] > 1e-200) {
        worst = std::max(worst, std::abs(s.weight[k] - expect[k]) / expect[k]);
      }
    }
    ++compared;
  }
  std::printf("[gltf] weight F G2/G1 vs f cos / pdf (and sample pdf vs gltfSpecularPdf): "
              "%zu samples, worst relative %.2e\n", compared, worst);
  EXPECT_GT(compared, 100000u);
  EXPECT_LE(worst, 1e-9);  // measured 5.8e-11 (h recomputed as normalize(v + l)), bound 1e-9
}

TEST(GltfBrdf, WhiteFurnaceAlbedoOfAWhiteMetal) {
  // The single-scattering albedo of a white metal (F = 1): mean of the sample weight G2 / G1 over
  // 2^20 visible-normal samples (the weight divided by the compensation K(n.v)), and the
  // stratified quadrature as a cross-check; with K the albedo is 1 (Kulla & Conty 2017).
  const dvec3 n(0, 0, 1);
  for (double nv : {1.0, 0.5}) {
    for (double r : {0.25, 0.5, 0.75, 1.0}) {
      GltfMaterialPoint m = material(r, 1.0);
      std::mt19937_64 rng(3);
      std::uniform_real_distribution<double> u(0.0, 1.0);
      const int count = 1 << 20;
      double sum = 0.0;
      for (int k = 0; k < count; ++k) {
        sum += gltfSampleSpecular(m, n, viewAt(nv), dvec2(u(rng), u(rng))).weight.x;
      }
      const double k = gltfMultipleScattering(m, nv).x;
      double compensated = sum / count, e = compensated / k;
      Estimate q = albedo(m, nv, 512, 9).total;
      std::printf("[gltf] white furnace, white metal, roughness %.2f n.v %.1f: albedo %.4f "
                  "(quadrature %.4f +- %.4f), compensated %.5f\n", r, nv, e, q.mean / k,
                  q.stdError / k, compensated);
      EXPECT_NEAR(compensated, q.mean, 4.0 * q.stdError + 1e-3);
      EXPECT_LE(e, 1.0);
      // Measured worst 2.0e-3 (roughness 0.25, n.v 0.5: noise and the albedo fit), bound 3e-3.
      EXPECT_NEAR(compensated, 1.0, 3e-3);
      if (r == 0.5 && nv == 1.0) {
        // Measured 0.9156 (both estimators agree to 2e-4), bound +- 0.002.
        EXPECT_NEAR(e, 0.9156, 0.002);
      }
    }
  }
}

TEST(GltfBrdf, SmoothLimit) {
  const dvec3 n(0, 0, 1);
  std::mt19937_64 rng(13);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (double nv : {1.0, 0.5, 0.05}) {
    dvec3 v = viewAt(nv), mirror(-v.x, -v.y, v.z);
    // Roughness 1e-3 (alpha 1e-6): below the smooth cut, the exact mirror with weight F(n.v).
    GltfMaterialPoint m = material(1e-3, 1.0, dvec3(0.5));
    GltfSpecularSample s = gltfSampleSpecular(m, n, v, dvec2(0.9, 0.2));
    EXPECT_TRUE(s.isDelta);
    EXPECT_LT(glm::length(s.direction - mirror), 1e-15);
    EXPECT_NEAR(s.weight.x, 0.5 + 0.5 * std::pow(1.0 - nv, 5.0), 1e-15);
    EXPECT_EQ(gltfBrdf(m, n, v, mirror).specular, dvec3(0.0));
    // The sampler itself at alpha 1e-6: directions within a small cone of the mirror. GGX has
    // long tails (tan theta_h ~ alpha sqrt(u / (1 - u))): 1e5 samples reach 1 - u ~ 1e-5.
    std::vector<double> angles;
    for (int k = 0; k < 100000; ++k) {
      dvec3 h = sampleGgxVisibleNormal(v, 1e-6, dvec2(u(rng), u(rng)));
      dvec3 l = 2.0 * glm::dot(v, h) * h - v;
      angles.push_back(std::acos(std::clamp(glm::dot(l, mirror), -1.0, 1.0)));
    }
    std::sort(angles.begin(), angles.end());
    double p99 = angles[angles.size() * 99 / 100], widest = angles.back();
    std::printf("[gltf] alpha 1e-6, n.v %.2f: angle to the mirror, 99%% below %.2e rad, widest "
                "%.2e rad\n", nv, p99, widest);
    EXPECT_LT(p99, 1e-4);    // measured up to 2.0e-5, bound 1e-4
    EXPECT_LT(widest, 1e-2);  // measured up to 6.6e-4 (the tail), bound 1e-2
  }
}

}  // namespace
}  // namespace curtain::oracle
