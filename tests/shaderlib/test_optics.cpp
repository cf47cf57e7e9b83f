// lib/optics.glsl (fresnelDielectric, fresnelSchlick, reflectDir, refractDir) against the oracle's
// double-precision versions (host/oracle/optics.h; Schlick written here, as the oracle's scattering
// code writes it) on the same float inputs: all angles, grazing (cos down to 0 and ~1e-7), total
// internal reflection exactly at and around the critical angle, eta = 1, 4 and 1/4.
//
// Conditioning. Both Fresnel and Snell go through cosT = sqrt(1 - eta^2 (1 - cosI^2)); the radicand
// is known to eps eta^2, so cosT to eps eta^2 / cosT (to sqrt(eps) eta at the critical angle,
// where cosT -> 0). F and the refracted direction are judged in units of
// eps (1 + eta + 1/eta) (1 + eta^2 / max(cosT, sqrt(eps))), bound 64 (a dozen operations; the
// constants of the estimate are loose). A TIR decision that differs is explained when the
// reference radicand is within 8 eps eta^2 of 0. Reflection and Schlick have no such
// amplification: units of eps (|d| + 2 |d.n|) and of eps, bound 8.
#include <gtest/gtest.h>

#include "gpu/gpu_fixture.h"
#include "oracle/optics.h"
#include "unit_inputs.h"
#include "unit_kernel.h"

namespace curtain::test {
namespace {

float pickEta(InputRng& rng) {
  switch (rng.index(8)) {
    case 0: return 1.0f;
    case 1: return 4.0f;
    case 2: return 0.25f;
    case 3: return 1.5f;
    case 4: return 1.0f / 1.5f;
    default: return float(rng.logUniform(0.2, 5.0));
  }
}

// cos of incidence: uniform, grazing, exactly 0 or 1, around the critical angle, out of range.
float pickCos(InputRng& rng, float eta) {
  switch (rng.index(8)) {
    case 0: return float(rng.logUniform(1e-10, 1e-3));  // grazing, cos ~ 1e-7 included
    case 1: return rng.chance(0.5) ? 0.0f : 1.0f;
    case 2: case 3: {
      if (eta <= 1.0f) return float(rng.uniform());
      double crit = std::sqrt(1.0 - 1.0 / (double(eta) * eta));
      if (rng.chance(0.2)) return float(crit);  // the float nearest the critical angle
      return float(crit * (1.0 + (rng.chance(0.5) ? 1 : -1) * rng.logUniform(1e-9, 1e-2)));
    }
    case 4: return float(rng.uniform(-0.5, 1.5));
    default: return float(rng.uniform());
  }
}

double cosTransmitted(double cosI, double eta) {
  cosI = std::clamp(cosI, 0.0, 1.0);
  return std::sqrt(std::max(0.0, 1.0 - eta * eta * (1.0 - cosI * cosI)));
}

double snellScale(double eta, double cosT) {
  return (1.0 + eta + 1.0 / eta) * (1.0 + eta * eta / std::max(cosT, std::sqrt(kFloatEps)));
}

class ShaderLibOptics : public GpuTest {};

TEST_F(ShaderLibOptics, FresnelDielectric) {
  const size_t n = size_t(1) << 20;
  InputRng rng(1);
  std::vector<uint32_t> in;
  RecordWriter w{in};
  std::vector<glm::vec2> cases;
  for (size_t i = 0; i < n; ++i) {
    float eta = pickEta(rng), c = pickCos(rng, eta);
    cases.push_back({c, eta});
    w.f(c); w.f(eta); w.pad(8);
  }
  std::vector<uint32_t> out = runUnitKernel(ctx(), "unit_optics", in, 8, 4, 0);
  ASSERT_EQ(out.size(), n * 4);
  FunctionFigures fig{"fresnelDielectric"};
  fig.boundUlps = 64;
  size_t tir = 0, nonFinite = 0;
  // An index-matched object must vanish: F(eta = 1) ~ 0 at every angle. The shader computes
  // cos^2 of the transmitted angle as (1 - eta^2) + eta^2 cos^2, exact at eta = 1, so cosT
  // equals cos to an ulp and F ~ eps^2 even at grazing incidence (the direct form
  // 1 - eta^2 (1 - cos^2) cancelled to 0 once cos < 2.4e-4 and reported TIR, F = 1: a bright
  // ring at the silhouettes of an IOR-1 object). Checked for cos >= 0.1 (F < 1e-9) and for
  // 0 < cos < 1e-3 (no input with F > 0.5).
  double worstAtEtaOne = 0.0;
  size_t grazingAtEtaOne = 0;
  for (size_t i = 0; i < n; ++i) {
    double c = cases[i].x, eta = cases[i].y;
    double ref = oracle::fresnelDielectric(c, eta);
    double g = asFloat(out[4 * i]);
    if (!std::isfinite(g) || g < 0.0 || g > 1.0 + 1e-6) {
      ++nonFinite;
      ++fig.unexplained;
      continue;
    }
    double cc = std::clamp(c, 0.0, 1.0);
    double radicand = 1.0 - eta * eta * (1.0 - cc * cc);
    if (ref == 1.0 && radicand < 0.0) ++tir;
    double scale = snellScale(eta, cosTransmitted(c, eta));
    if (ref >= 1e-6) fig.relative(g, ref);  // near F = 0 (eta ~ 1) only the absolute error means much
    if (eta == 1.0 && c >= 0.1) worstAtEtaOne = std::max(worstAtEtaOne, g);
    if (eta == 1.0 && c > 0.0 && c < 1e-3 && g > 0.5) ++grazingAtEtaOne;
    double err = std::abs(g - ref);
    if (err > 64 * kFloatEps * scale) {
      // A different TIR decision right at the critical angle?
      ++fig.disagreements;
      if (std::abs(radicand) <= 8 * kFloatEps * eta * eta) continue;
      if (++fig.unexplained <= 5) {
        ADD_FAILURE() << "cos " << c << " eta " << eta << ": gpu " << g << " ref " << ref;
      }
      continue;
    }
    fig.ulps(err, scale);
  }
  fig.inputs = n;
  char note[200];
  std::snprintf(note, sizeof note, "%zu inputs in TIR; %zu non-finite or out of [0,1]; eta = 1: "
                "largest F %.1e for cos >= 0.1, F = 1 at %zu inputs with 0 < cos < 1e-3 "
                "(must be 0); relative error over F >= 1e-6", tir, nonFinite,
                worstAtEtaOne, grazingAtEtaOne);
  fig.note = note;
  EXPECT_LE(worstAtEtaOne, 1e-9) << "eta = 1 must reflect (almost) nothing";
  EXPECT_EQ(grazingAtEtaOne, 0u) << "eta = 1 must not turn grazing rays into TIR";
  reportAndCheck(fig);
}

TEST_F(ShaderLibOptics, FresnelSchlick) {
  const size_t n = size_t(1) << 20;
  InputRng rng(2);
  std::vector<uint32_t> in;
  RecordWriter w{in};
  std::vector<glm::vec4> cases;
  for (size_t i = 0; i < n; ++i) {
    glm::vec3 f0(rng.uniform(), rng.uniform(), rng.uniform());
    if (i % 7 == 0) f0 = glm::vec3(i % 2 ? 1.0f : 0.0f);
    float c = pickCos(rng, 1.0f);
    cases.push_back({f0, c});
    w.v3(f0); w.f(c); w.pad(8);
  }
  std::vector<uint32_t> out = runUnitKernel(ctx(), "unit_optics", in, 8, 4, 1);
  FunctionFigures fig{"fresnelSchlick"};
  fig.boundUlps = 8;
  for (size_t i = 0; i < n; ++i) {
    double m = 1.0 - std::clamp(double(cases[i].w), 0.0, 1.0);
    for (int k = 0; k < 3; ++k) {
      double f0 = cases[i][k];
      double ref = f0 + (1.0 - f0) * std::pow(m, 5.0);
      double g = asFloat(out[4 * i + k]);
      if (!std::isfinite(g)) ++fig.unexplained;
      fig.relative(g, ref);
      fig.ulps(std::abs(g - ref), 1.0);
    }
  }
  fig.inputs = n;
  fig.note = "per channel; value in [0, 1], absolute ulps";
  reportAndCheck(fig);
}

// Unit float directions d toward a unit normal n (dot(d, n) <= 0), at every angle.
void makeDirectionPair(InputRng& rng, float eta, glm::vec3& d, glm::vec3& n) {
  glm::dvec3 nn = rng.unitVector();
  if (rng.chance(0.2)) {  // axis-aligned normals: zero components
    nn = glm::dvec3(0.0);
    nn[rng.index(3)] = rng.chance(0.5) ? 1.0 : -1.0;
  }
  double c = std::clamp(double(pickCos(rng, eta)), 0.0, 1.0);
  glm::dvec3 t = rng.perpendicular(nn);
  glm::dvec3 dd = -c * nn + std::sqrt(1.0 - c * c) * t;
  n = unitFloat(nn);
  d = unitFloat(dd);
}

TEST_F(ShaderLibOptics, ReflectDir) {
  const size_t n = size_t(1) << 20;
  InputRng rng(3);
  std::vector<uint32_t> in;
  RecordWriter w{in};
  std::vector<std::pair<glm::vec3, glm::vec3>> cases;
  for (size_t i = 0; i < n; ++i) {
    glm::vec3 d, nn;
    makeDirectionPair(rng, 1.0f, d, nn);
    cases.push_back({d, nn});
    w.v3(d); w.v3(nn); w.pad(8);
  }
  std::vector<uint32_t> out = runUnitKernel(ctx(), "unit_optics", in, 8, 4, 2);
  FunctionFigures fig{"reflectDir"};
  fig.boundUlps = 8;
  for (size_t i = 0; i < n; ++i) {
    glm::dvec3 d = toDouble(cases[i].first), nn = toDouble(cases[i].second);
    glm::dvec3 ref = oracle::reflect(d, nn);
    glm::dvec3 g(asFloat(out[4 * i]), asFloat(out[4 * i + 1]), asFloat(out[4 * i + 2]));
    double err = glm::length(g - ref);
    if (!std::isfinite(err)) ++fig.unexplained;
    fig.relative(glm::length(g - ref) + glm::length(ref), glm::length(ref));
    fig.ulps(err, glm::length(d) + 2.0 * std::abs(glm::dot(d, nn)) * glm::length(nn));
  }
  fig.inputs = n;
  fig.note = "error = |r_gpu - r_ref|";
  reportAndCheck(fig);
}

TEST_F(ShaderLibOptics, RefractDir) {
  const size_t n = size_t(1) << 20;
  InputRng rng(4);
  std::vector<uint32_t> in;
  RecordWriter w{in};
  struct C {
    glm::vec3 d, n;
    float eta;
  };
  std::vector<C> cases;
  for (size_t i = 0; i < n; ++i) {
    float eta = pickEta(rng);
    C c;
    makeDirectionPair(rng, eta, c.d, c.n);
    c.eta = eta;
    cases.push_back(c);
    w.v3(c.d); w.v3(c.n); w.f(eta); w.pad(8);
  }
  std::vector<uint32_t> out = runUnitKernel(ctx(), "unit_optics", in, 8, 4, 3);
  FunctionFigures fig{"refractDir"};
  fig.boundUlps = 64;
  size_t tir = 0;
  for (size_t i = 0; i < n; ++i) {
    glm::dvec3 d = toDouble(cases[i].d), nn = toDouble(cases[i].n);
    double eta = cases[i].eta;
    auto ref = oracle::refract(d, nn, eta);
    bool ok = asFloat(out[4 * i]) != 0.0f;
    glm::dvec3 g(asFloat(out[4 * i + 1]), asFloat(out[4 * i + 2]), asFloat(out[4 * i + 3]));
    double cosI = glm::dot(nn, d);
    double k = 1.0 - eta * eta * (1.0 - cosI * cosI);
    if (!ref) ++tir;
    if (ok != bool(ref)) {
      ++fig.disagreements;
      if (std::abs(k) > 8 * kFloatEps * eta * eta && ++fig.unexplained <= 5) {
        ADD_FAILURE() << "TIR decision: gpu " << ok << " ref " << bool(ref) << " k " << k;
      }
      continue;
    }
    if (!ok) continue;
    glm::dvec3 r = glm::normalize(*ref);
    double err = glm::length(g - r);
    if (!std::isfinite(err)) ++fig.unexplained;
    fig.relative(err + 1.0, 1.0);
    fig.ulps(err, snellScale(eta, std::sqrt(std::max(k, 0.0))));
  }
  fig.inputs = n;
  fig.note = std::to_string(tir) + " inputs in TIR; error = |t_gpu - normalize(t_ref)|";
  reportAndCheck(fig);
}

}  // namespace
}  // namespace curtain::test
