// lib/gltf_brdf.glsl against the oracle's independent double-precision version
// (host/oracle/gltf_brdf.h) on the same float inputs: the BRDF parts times the cosine, the pdf,
// the sampled direction, weight and pdf, and the visible-normal sampler itself. Inputs: random
// materials with metallic 0 / 0.5 / 1, roughness 0, 1, at and around the smooth cut, ior 1, 1.5
// and 3, specular colours that clip F0; directions at every angle including grazing (cos down to
// 1e-7), exactly tangent and below the surface; axis-aligned normals (+-z included, where the
// orthonormal basis switches branch); sample values 0 and the largest float below 1.
//
// Conditioning. The float half vector h = normalize(v + l) is off by ~eps / |v + l|, and D moves
// by up to ~2 / alpha per radian of h near its peak, so f and the pdf are judged in units of
// eps (1 + 2 / (alpha |v + l|) + 1 / n.l + 1 / n.v) (the float cosines are off by ~eps absolute;
// the diffuse part without the 2 / alpha). A sampled direction goes through the stretched frame
// and the reflection 2 (v.h) h - v, whose conditioning has no simple closed form (the frame turns
// freely at normal incidence, the lift onto the hemisphere cancels at the disk's rim): the
// direction, weight and pdf are judged in units of eps times the oracle's own change when its
// inputs move by one rounding (sampleSensitivity), plus the value itself.
// Bounds are set from the measured figures with a margin written beside each.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "gpu/gpu_fixture.h"
#include "oracle/gltf_brdf.h"
#include "oracle/warps.h"
#include "unit_inputs.h"
#include "unit_kernel.h"

namespace curtain::test {
namespace {

using glm::dvec3;

struct Case {
  oracle::GltfMaterialPoint m;  // the float values, widened
  glm::vec3 n, v, l;
  glm::vec2 u;
};

constexpr uint32_t kInWords = 24, kOutWords = 8;

float pickRoughness(InputRng& rng) {
  const float cut = std::sqrt(float(oracle::kGltfSmoothAlpha));
  switch (rng.index(10)) {
    case 0: return 0.0f;
    case 1: return 1.0f;
    case 2: return cut * float(1.0 + (rng.chance(0.5) ? 1 : -1) * rng.logUniform(1e-6, 1e-2));
    case 3: return float(rng.logUniform(1e-3, 0.1));
    default: return float(rng.uniform());
  }
}

// A cosine for a direction against the normal: uniform, grazing, 0, 1, below.
double pickCos(InputRng& rng) {
  switch (rng.index(10)) {
    case 0: return rng.logUniform(1e-7, 1e-2);
    case 1: return rng.chance(0.5) ? 0.0 : 1.0;
    case 2: return -rng.uniform();
    default: return rng.uniform();
  }
}

glm::dvec3 directionAt(InputRng& rng, const dvec3& n, double c) {
  dvec3 t = rng.perpendicular(n);
  return c * n + std::sqrt(std::max(0.0, 1.0 - c * c)) * t;
}

float pickU(InputRng& rng) {
  switch (rng.index(12)) {
    case 0: return 0.0f;
    case 1: return std::nextafter(1.0f, 0.0f);
    default: return float(rng.uniform());
  }
}

std::vector<Case> makeCases(size_t count, uint64_t seed) {
  InputRng rng(seed);
  std::vector<Case> cases;
  for (size_t i = 0; i < count; ++i) {
    Case c;
    glm::vec3 base(rng.uniform(), rng.uniform(), rng.uniform());
    if (rng.chance(0.2)) base = glm::vec3(rng.chance(0.5) ? 1.0f : 0.0f);
    const float metals[] = {0.0f, 0.5f, 1.0f, float(rng.uniform())};
    const float iors[] = {1.0f, 1.5f, 3.0f, float(rng.uniform(1.0, 3.0))};
    glm::vec3 spec(1.0f);
    if (rng.chance(0.3)) spec = glm::vec3(rng.uniform(0, 4), rng.uniform(0, 4), rng.uniform(0, 4));
    c.m.baseColor = base;
    c.m.metallic = metals[rng.index(4)];
    c.m.roughness = pickRoughness(rng);
    c.m.ior = iors[rng.index(4)];
    c.m.specularWeight = rng.chance(0.6) ? 1.0f : float(rng.uniform());
    c.m.specularColor = spec;
    c.m.transmission = rng.chance(0.7) ? 0.0f : float(rng.uniform());
    dvec3 n = rng.unitVector();
    if (rng.chance(0.2)) {
      n = dvec3(0.0);
      n[rng.index(3)] = rng.chance(0.5) ? 1.0 : -1.0;
    }
    c.n = unitFloat(n);
    dvec3 nd = toDouble(c.n);
    c.v = unitFloat(directionAt(rng, nd, pickCos(rng)));
    c.l = rng.chance(0.2) ? unitFloat(glm::reflect(-toDouble(c.v), nd))  // at the peak
                          : unitFloat(directionAt(rng, nd, pickCos(rng)));
    c.u = {pickU(rng), pickU(rng)};
    cases.push_back(c);
  }
  return cases;
}

std::vector<uint32_t> pack(const std::vector<Case>& cases) {
  std::vector<uint32_t> in;
  RecordWriter w{in};
  for (const Case& c : cases) {
    w.v3(glm::vec3(c.m.baseColor));
    w.f(float(c.m.metallic)); w.f(float(c.m.roughness)); w.f(float(c.m.ior));
    w.f(float(c.m.specularWeight));
    w.v3(glm::vec3(c.m.specularColor));
    w.f(float(c.m.transmission));
    w.v3(c.n); w.v3(c.v); w.v3(c.l);
    w.f(c.u.x); w.f(c.u.y);
    w.pad(kInWords);
  }
  return in;
}

double out(const std::vector<uint32_t>& o, size_t i, int k) {
  return asFloat(o[kOutWords * i + k]);
}
bool finite8(const std::vector<uint32_t>& o, size_t i) {
  for (int k = 0; k < 8; ++k) {
    if (!std::isfinite(out(o, i, k))) return false;
  }
  return true;
}

// A decision (n.v > 0, n.l > 0, smooth) that float and double may take differently: the float
// dot product is within 4 eps of 0, or alpha within 4 eps (relative) of the cut.
bool nearSideBoundary(double cosine) { return std::abs(cosine) <= 4.0 * kFloatEps; }
bool nearSmoothCut(double roughness) {
  return std::abs(roughness * roughness - oracle::kGltfSmoothAlpha) <=
         4.0 * kFloatEps * oracle::kGltfSmoothAlpha;
}

// How far the oracle's sample moves when its inputs move by one float rounding (u.x, u.y
// relative; v and n by eps across): the empirical condition of the sampling map, per eps. The
// visible-normal frame turns with v's tangential part, arbitrarily so at normal incidence, and
// the disk-to-hemisphere lift cancels at the disk's rim: no closed form covers every case.
struct Sensitivity {
  double direction = 0.0, weight = 0.0, pdf = 0.0;
  bool sideFlips = false;  // some perturbation puts the direction on the other side
};
Sensitivity sampleSensitivity(const oracle::GltfMaterialPoint& m, const dvec3& n, const dvec3& v,
                              glm::dvec2 u, const oracle::GltfSpecularSample& ref) {
  Sensitivity s;
  const double e = kFloatEps;
  dvec3 t, b;
  oracle::orthonormalBasis(n, t, b);
  auto add = [&](const dvec3& nn, const dvec3& vv, glm::dvec2 uu) {
    oracle::GltfSpecularSample p = oracle::gltfSampleSpecular(m, nn, vv, uu);
    s.direction = std::max(s.direction, glm::length(p.direction - ref.direction) / e);
    s.weight = std::max(s.weight, glm::length(p.weight - ref.weight) / e);
    s.pdf = std::max(s.pdf, std::abs(p.pdf - ref.pdf) / e);
    if ((glm::dot(nn, p.direction) > 0.0) != (glm::dot(n, ref.direction) > 0.0)) {
      s.sideFlips = true;
    }
  };
  for (double sign : {1.0, -1.0}) {
    add(n, v, {u.x * (1.0 + sign * e), u.y});
    add(n, v, {u.x, u.y * (1.0 + sign * e)});
    add(n, glm::normalize(v + sign * e * t), u);
    add(n, glm::normalize(v + sign * e * b), u);
    add(glm::normalize(n + sign * e * t), v, u);
    add(glm::normalize(n + sign * e * b), v, u);
  }
  return s;
}

class ShaderLibGltfBrdf : public GpuTest {};

TEST_F(ShaderLibGltfBrdf, EvaluationAndPdf) {
  const size_t n = size_t(1) << 20;
  std::vector<Case> cases = makeCases(n, 21);
  std::vector<uint32_t> o = runUnitKernel(ctx(), "unit_gltf_brdf", pack(cases), kInWords,
                                          kOutWords, 0);
  ASSERT_EQ(o.size(), n * kOutWords);
  FunctionFigures diffuse{"gltfDiffuseCos"}, specular{"gltfSpecularCos"}, pdf{"gltfSpecularPdf"};
  diffuse.boundUlps = 64;   // measured 0.9, bound 64
  specular.boundUlps = 64;  // measured 1.4, bound 64 (a 1e-4 relative fault: 3.3e5 unexplained)
  pdf.boundUlps = 64;       // measured 24.9, bound 64
  size_t nonFinite = 0, badProbability = 0;
  for (size_t i = 0; i < n; ++i) {
    const Case& c = cases[i];
    dvec3 nn = toDouble(c.n), v = toDouble(c.v), l = toDouble(c.l);
    double nv = glm::dot(nn, v), nl = glm::dot(nn, l);
    if (!finite8(o, i)) {
      ++nonFinite;
      ++diffuse.unexplained;
      continue;
    }
    double p = out(o, i, 7);
    if (!(p >= 0.0 && p <= 1.0)) ++badProbability;
    oracle::GltfBrdfValue f = oracle::gltfBrdf(c.m, nn, v, l);
    double refPdf = oracle::gltfSpecularPdf(c.m, nn, v, l);
    // Decisions the float inputs do not determine: a side of the surface, the smooth cut, and
    // whether v.h > 0 when v and l are opposite to rounding (|v + l|^2 <= 8 eps).
    double vl = glm::length(v + l);
    bool decisionNear = nearSideBoundary(nv) || nearSideBoundary(nl) ||
                        nearSmoothCut(c.m.roughness) || vl * vl <= 8.0 * kFloatEps;
    double alpha = std::max(oracle::gltfAlpha(c.m), oracle::kGltfSmoothAlpha);
    // The float cosines are off by ~eps absolute: relative eps / n.l and eps / n.v.
    double cosCond = 1.0 / std::max(std::abs(nl), 1e-30) + 1.0 / std::max(std::abs(nv), 1e-30);
    double cond = 1.0 + 2.0 / (alpha * std::max(vl, 1e-30)) + cosCond;
    // Errors below 1e-30 are float's subnormal range (flushed); `scale` already holds |ref|.
    auto judge = [&](FunctionFigures& fig, double gpu, double ref, double scale) {
      double err = std::abs(gpu - ref);
      if (err <= 1e-30) {
        fig.ulps(0.0, 1.0);
        return;
      }
      bool zeroDiffers = (gpu == 0.0) != (ref == 0.0);
      if (zeroDiffers || err > fig.boundUlps * kFloatEps * scale) {
        ++fig.disagreements;
        if (decisionNear) return;
        if (++fig.unexplained <= 5) {
          ADD_FAILURE() << fig.name << " input " << i << ": gpu " << gpu << " ref " << ref
                        << " n.v " << nv << " n.l " << nl << " roughness " << c.m.roughness;
        }
        return;
      }
      // Worst relative error over the well-conditioned inputs only (cosines and |v + l| >= 1e-2).
      if (std::abs(ref) > 1e-30 && cosCond <= 200.0 && vl >= 1e-2) fig.relative(gpu, ref);
      fig.ulps(err, scale);
    };
    // Schlick's (1 - |v.h|)^5 is off by up to ~5 eps absolute (1 - |v.h| cancels): an absolute
    // term, the Fresnel-free lobe (D V cos, from a white metal; the base colour / pi cos) times 5.
    oracle::GltfMaterialPoint white = c.m;
    white.metallic = 1.0;
    white.baseColor = dvec3(1.0);
    double lobe = oracle::gltfBrdf(white, nn, v, l).specular.x * std::max(nl, 0.0);
    for (int k = 0; k < 3; ++k) {
      double d = f.diffuse[k] * std::max(nl, 0.0);
      double baseCos = (1.0 - c.m.metallic) * (1.0 - c.m.transmission) * c.m.baseColor[k] *
                       std::max(nl, 0.0) / M_PI;
      judge(diffuse, out(o, i, k), d,
            std::abs(d) * (1.0 + 1.0 / std::max(vl, 1e-30) + cosCond) + 5.0 * baseCos);
      double sp = f.specular[k] * std::max(nl, 0.0);
      judge(specular, out(o, i, 3 + k), sp, std::abs(sp) * cond + 5.0 * lobe);
    }
    judge(pdf, out(o, i, 6), refPdf, refPdf * cond);
  }
  for (FunctionFigures* fig : {&diffuse, &specular, &pdf}) fig->inputs = n;
  char note[160];
  std::snprintf(note, sizeof note, "%zu non-finite outputs; %zu probabilities outside [0,1]; "
                "units eps (1 + 2/(alpha |v+l|) + 1/n.l + 1/n.v) relative", nonFinite,
                badProbability);
  specular.note = note;
  EXPECT_EQ(nonFinite, 0u);
  EXPECT_EQ(badProbability, 0u);
  reportAndCheck(diffuse);
  reportAndCheck(specular);
  reportAndCheck(pdf);
}

TEST_F(ShaderLibGltfBrdf, SampledDirectionWeightAndPdf) {
  const size_t n = size_t(1) << 20;
  std::vector<Case> cases = makeCases(n, 22);
  std::vector<uint32_t> o = runUnitKernel(ctx(), "unit_gltf_brdf", pack(cases), kInWords,
                                          kOutWords, 1);
  ASSERT_EQ(o.size(), n * kOutWords);
  FunctionFigures dir{"gltfSampleSpecular direction"}, weight{"gltfSampleSpecular weight"},
      pdf{"gltfSampleSpecular pdf"};
  dir.boundUlps = 64;     // measured 8.3, bound 64
  weight.boundUlps = 64;  // measured 20.8, bound 64
  pdf.boundUlps = 64;     // measured 1.2, bound 64
  size_t nonFinite = 0, deltaMismatch = 0, deltas = 0;
  for (size_t i = 0; i < n; ++i) {
    const Case& c = cases[i];
    dvec3 nn = toDouble(c.n), v = toDouble(c.v);
    double nv = glm::dot(nn, v);
    if (!finite8(o, i)) {
      ++nonFinite;
      ++dir.unexplained;
      continue;
    }
    oracle::GltfSpecularSample ref = oracle::gltfSampleSpecular(c.m, nn, v, glm::dvec2(c.u));
    dvec3 g(out(o, i, 0), out(o, i, 1), out(o, i, 2));
    dvec3 gw(out(o, i, 3), out(o, i, 4), out(o, i, 5));
    double gp = out(o, i, 6);
    bool gDelta = out(o, i, 7) != 0.0;
    if (gDelta != ref.isDelta) {
      ++deltaMismatch;
      ++dir.disagreements;
      if (!nearSmoothCut(c.m.roughness)) ++dir.unexplained;
      continue;
    }
    if (ref.isDelta) ++deltas;
    if (nearSideBoundary(nv)) continue;  // n.v > 0 decided either way
    Sensitivity sens = sampleSensitivity(c.m, nn, v, glm::dvec2(c.u), ref);
    double dErr = glm::length(g - ref.direction);
    double dirScale = 1.0 + sens.direction;
    if (dErr > dir.boundUlps * kFloatEps * dirScale) {
      ++dir.disagreements;
      if (++dir.unexplained <= 5) {
        ADD_FAILURE() << "direction input " << i << ": |gpu - ref| " << dErr << " n.v " << nv
                      << " roughness " << c.m.roughness << " u " << c.u.x << " " << c.u.y
                      << " sensitivity " << sens.direction;
      }
    } else {
      if (sens.direction < 1e3) dir.relative(1.0 + dErr, 1.0);
      dir.ulps(dErr, dirScale);
    }
    // A side of the surface the perturbed inputs decide both ways, or within the direction's
    // error bound of the horizon: the weights may differ (one of them 0).
    double nl = glm::dot(nn, ref.direction);
    if (sens.sideFlips || std::abs(nl) <= dir.boundUlps * kFloatEps * dirScale) {
      ++weight.disagreements;
      continue;
    }
    for (int k = 0; k < 3; ++k) {
      double err = std::abs(gw[k] - ref.weight[k]);
      // Schlick's (1 - |v.h|)^5 is off by ~5 eps absolute (1 - |v.h| cancels): G2 / G1 <= 1.
      double scale = std::abs(ref.weight[k]) + sens.weight + 5.0;
      if (err > weight.boundUlps * kFloatEps * scale) {
        ++weight.disagreements;
        if (++weight.unexplained <= 5) {
          ADD_FAILURE() << "weight input " << i << ": gpu " << gw[k] << " ref " << ref.weight[k]
                        << " n.v " << nv << " roughness " << c.m.roughness;
        }
        continue;
      }
      if (ref.weight[k] > 1e-3 && sens.weight < 1e3) weight.relative(gw[k], ref.weight[k]);
      weight.ulps(err, scale);
    }
    double pErr = std::abs(gp - ref.pdf);
    // The float half vector is rounded inside the kernel too, which input perturbations do not
    // show: D moves by up to ~2 / alpha per radian of h near its peak (as in EvaluationAndPdf).
    double alpha = std::max(oracle::gltfAlpha(c.m), oracle::kGltfSmoothAlpha);
    double pScale = ref.pdf * (1.0 + 2.0 / alpha) + sens.pdf;
    if (pErr > pdf.boundUlps * kFloatEps * pScale) {
      ++pdf.disagreements;
      if (++pdf.unexplained <= 5) {
        ADD_FAILURE() << "pdf input " << i << ": gpu " << gp << " ref " << ref.pdf
                      << " sensitivity " << sens.pdf;
      }
    } else {
      if (ref.pdf > 0.0 && sens.pdf < 1e3 * ref.pdf) pdf.relative(gp, ref.pdf);
      pdf.ulps(pErr, pScale);
    }
  }
  for (FunctionFigures* fig : {&dir, &weight, &pdf}) fig->inputs = n;
  char note[200];
  std::snprintf(note, sizeof note, "%zu delta (smooth) samples; %zu delta decisions differ (at "
                "the cut); %zu non-finite; direction: absolute; units eps (value + the oracle's "
                "change per eps of input)", deltas,
                deltaMismatch, nonFinite);
  dir.note = note;
  weight.note = "sides of the surface decided within the direction's error are the disagreements";
  EXPECT_EQ(nonFinite, 0u);
  reportAndCheck(dir);
  reportAndCheck(weight);
  reportAndCheck(pdf);
}

TEST_F(ShaderLibGltfBrdf, VisibleNormalSampler) {
  // sampleGgxVisibleNormal alone, v in the local frame (z > 0), alpha from 1e-3 to 1.
  const size_t n = size_t(1) << 20;
  InputRng rng(23);
  std::vector<Case> cases;
  for (size_t i = 0; i < n; ++i) {
    Case c;
    double z = rng.chance(0.2) ? rng.logUniform(1e-7, 1e-2) : rng.uniform(1e-7, 1.0);
    if (i % 50 == 0) z = 1.0;
    double phi = rng.uniform(0.0, 2.0 * M_PI), s = std::sqrt(std::max(0.0, 1.0 - z * z));
    c.v = unitFloat(dvec3(s * std::cos(phi), s * std::sin(phi), z));
    c.m.roughness = float(rng.chance(0.3) ? rng.logUniform(1e-3, 1.0) : rng.uniform(1e-3, 1.0));
    if (i % 37 == 0) c.m.roughness = 1.0f;
    c.u = {pickU(rng), pickU(rng)};
    cases.push_back(c);
  }
  std::vector<uint32_t> o = runUnitKernel(ctx(), "unit_gltf_brdf", pack(cases), kInWords,
                                          kOutWords, 2);
  FunctionFigures fig{"sampleGgxVisibleNormal"};
  fig.boundUlps = 64;  // measured 7.9, bound 64
  for (size_t i = 0; i < n; ++i) {
    const Case& c = cases[i];
    dvec3 v = toDouble(c.v);
    dvec3 ref = oracle::sampleGgxVisibleNormal(v, c.m.roughness, glm::dvec2(c.u));
    dvec3 g(out(o, i, 0), out(o, i, 1), out(o, i, 2));
    double err = glm::length(g - ref);
    // The oracle's change per eps when u or v moves by one rounding (see sampleSensitivity).
    double sens = 0.0;
    dvec3 t, b;
    oracle::orthonormalBasis(dvec3(0, 0, 1), t, b);
    for (double sign : {1.0, -1.0}) {
      glm::dvec2 u(c.u);
      for (glm::dvec2 up : {glm::dvec2(u.x * (1 + sign * kFloatEps), u.y),
                            glm::dvec2(u.x, u.y * (1 + sign * kFloatEps))}) {
        dvec3 h = oracle::sampleGgxVisibleNormal(v, c.m.roughness, up);
        sens = std::max(sens, glm::length(h - ref) / kFloatEps);
      }
      for (dvec3 vp : {glm::normalize(v + sign * kFloatEps * t),
                       glm::normalize(v + sign * kFloatEps * b)}) {
        dvec3 h = oracle::sampleGgxVisibleNormal(vp, c.m.roughness, u);
        sens = std::max(sens, glm::length(h - ref) / kFloatEps);
      }
    }
    double scale = 1.0 + sens;
    if (!std::isfinite(err)) ++fig.unexplained;
    if (err > fig.boundUlps * kFloatEps * scale) {
      ++fig.disagreements;
      if (++fig.unexplained <= 5) {
        ADD_FAILURE() << "input " << i << ": |gpu - ref| " << err << " v.z " << v.z
                      << " alpha " << c.m.roughness;
      }
      continue;
    }
    if (sens < 1e3) fig.relative(1.0 + err, 1.0);
    fig.ulps(err, scale);
  }
  fig.inputs = n;
  fig.note = "error = |h_gpu - h_ref|, units eps (1 + the oracle's change per eps of input)";
  reportAndCheck(fig);
}

}  // namespace
}  // namespace curtain::test
