// lib/media.glsl against the oracle's double-precision media (host/oracle/media.h) on the same
// float inputs: phase functions (and their normalisation by quadrature of the GPU's own values),
// the equiangular sampler's inverse CDF and pdf, truncated exponential sampling, and the ball
// interval and transmittance of a global medium, planet-sized balls included.
//
// Conditioning (float eps, in the units reportAndCheck prints):
// - phase: relative error, scale 1 + 3 g^2 / (1 + g^2 - 2 g c) (the (1 + g^2 - 2gc)^1.5 factor
//   cancels for c -> 1 at g -> 1; its relative error is |d ln den / d c| eps |c| ~ 2|g| / den).
// - equiangular: the GPU's t judged through the double CDF, |CDF(t_gpu) - u|, scale
//   (|thetaA| + |thetaB| + 1) / (thetaB - thetaA) (the angles' rounding over the range they span);
//   pdf: relative, scale 1 + (|thetaA| + |thetaB|) / (thetaB - thetaA) + 2 |x| eT / (D^2 + x^2).
// - exponential: |CDF(t_gpu) - u| with the double CDF, scale 1 + sigma |t|; pdf relative, scale
//   1 + sigma (|t| + ta).
// - ball interval: absolute error of t0, t1 in units of eps (|f| + r) (f = o - centre; the inputs'
//   own rounding at that magnitude, as in test_sphere.cpp) plus the grazing term r (|f| + r) /
//   sqrt(disc); transmittance: absolute, scale 1 + sigma (|f| + r) T.
#include <gtest/gtest.h>

#include <numbers>

#include "gpu/gpu_fixture.h"
#include "oracle/media.h"
#include "unit_inputs.h"
#include "unit_kernel.h"

namespace curtain::test {
namespace {

constexpr uint32_t kIn = 16, kOut = 4;
// The angle range below which the range's own rounding stops mattering (the addition-theorem
// form of lib/media.glsl never forms the angles, so only a range this wide inherits their
// eps |theta| rounding).
constexpr double kGap = 1.0;

class ShaderLibMedia : public GpuTest {};

TEST_F(ShaderLibMedia, PhaseFunctionsAndTheirNormalisation) {
  struct Family {
    uint32_t phase;
    float g;
  };
  const std::vector<Family> families = {
      {gpu::PHASE_ISOTROPIC, 0.0f},         {gpu::PHASE_RAYLEIGH, 0.0f},
      {gpu::PHASE_HENYEY_GREENSTEIN, 0.0f}, {gpu::PHASE_HENYEY_GREENSTEIN, 0.3f},
      {gpu::PHASE_HENYEY_GREENSTEIN, 0.76f}, {gpu::PHASE_HENYEY_GREENSTEIN, -0.5f},
      {gpu::PHASE_HENYEY_GREENSTEIN, 0.9f}, {gpu::PHASE_CORNETTE_SHANKS, 0.0f},
      {gpu::PHASE_CORNETTE_SHANKS, 0.76f},  {gpu::PHASE_CORNETTE_SHANKS, -0.3f},
      {gpu::PHASE_CORNETTE_SHANKS, 0.9f}};
  const size_t perFamily = size_t(1) << 17;  // midpoints in cos over [-1, 1]
  std::vector<uint32_t> in;
  RecordWriter w{in};
  for (const Family& f : families) {
    for (size_t i = 0; i < perFamily; ++i) {
      w.f(float(-1.0 + 2.0 * (i + 0.5) / perFamily));
      w.f(f.g);
      w.u(f.phase);
      w.pad(kIn);
    }
  }
  std::vector<uint32_t> out = runUnitKernel(ctx(), "unit_media", in, kIn, kOut, 0);
  ASSERT_EQ(out.size(), families.size() * perFamily * kOut);
  FunctionFigures values{"mediumPhase"}, norm{"mediumPhase integral"};
  double worstQuadrature = 0.0;  // the same quadrature of the double reference
  values.boundUlps = 32;  // measured 4.6
  // The GPU's values integrated in double by the midpoint rule over 2^17 nodes, whose own error
  // (the same sum of the double reference) is 2.7e-7 = 4.5 eps for HG at g = 0.9: measured
  // 9.7 eps, bound 32.
  norm.boundUlps = 32;
  for (size_t f = 0; f < families.size(); ++f) {
    double integral = 0.0, refIntegral = 0.0;
    const double g = families[f].g;
    for (size_t i = 0; i < perFamily; ++i) {
      const size_t k = f * perFamily + i;
      const float c = asFloat(in[kIn * k]);
      const double ref = oracle::phaseFunction(families[f].phase, g, c);
      const double gpuValue = asFloat(out[kOut * k]);
      values.relative(gpuValue, ref);
      const double den = 1.0 + g * g - 2.0 * g * c;
      values.ulps(std::abs(gpuValue - ref) / ref, 1.0 + 3.0 * g * g / den);
      integral += gpuValue * (2.0 / perFamily);
      refIntegral += ref * (2.0 / perFamily);
    }
    integral *= 2.0 * std::numbers::pi;
    refIntegral *= 2.0 * std::numbers::pi;
    worstQuadrature = std::max(worstQuadrature, std::abs(refIntegral - 1.0));
    norm.ulps(std::abs(integral - 1.0), 1.0);
    norm.relative(integral, 1.0);
  }
  values.inputs = norm.inputs = families.size() * perFamily;
  values.note = "isotropic, Rayleigh, HG g in {0, .3, .76, -.5, .9}, Cornette-Shanks g in {0, .76, -.3, .9}";
  char q[64];
  std::snprintf(q, sizeof q, "%.2e", worstQuadrature);
  norm.note = "2 pi * sum of GPU p over 2^17 midpoints in cos, per family; worst |integral - 1|; "
              "the double reference's own quadrature error " + std::string(q);
  reportAndCheck(values);
  reportAndCheck(norm);
}

TEST_F(ShaderLibMedia, EquiangularInverseCdfAndPdf) {
  const size_t n = size_t(1) << 20;
  InputRng rng(21);
  std::vector<uint32_t> in;
  RecordWriter w{in};
  struct Case {
    glm::vec3 o, d, p;
    float ta, tb, u;
  };
  std::vector<Case> cases;
  for (size_t i = 0; i < n; ++i) {
    Case c;
    c.o = glm::vec3(rng.inBox(10.0));
    c.d = glm::vec3(glm::normalize(rng.unitVector()));
    // Lights from 1e-3 to 1e2 off the ray's line.
    c.p = glm::vec3(glm::dvec3(c.o) + rng.uniform(-20.0, 20.0) * glm::dvec3(c.d) +
                    rng.logUniform(1e-3, 1e2) * rng.perpendicular(glm::dvec3(c.d)));
    c.ta = float(rng.uniform(0.0, 10.0));
    c.tb = rng.chance(0.2) ? INFINITY : float(c.ta + rng.logUniform(1e-2, 1e3));
    c.u = float(rng.uniform());
    cases.push_back(c);
    w.v3(c.o); w.v3(c.d); w.v3(c.p); w.f(c.ta); w.f(c.tb); w.f(c.u); w.pad(kIn);
  }
  std::vector<uint32_t> out = runUnitKernel(ctx(), "unit_media", in, kIn, kOut, 1);
  ASSERT_EQ(out.size(), n * kOut);
  FunctionFigures cdf{"equiangularSample"}, pdf{"equiangularPdf"};
  // Measured 156 (CDF) and 643 (pdf): lavapipe's tan and atan2 are far from correctly rounded
  // (Vulkan bounds atan only to 4096 ulp, sin and cos to 2^-11 absolute); the pdf's range
  // atan2(D (tb - ta), D^2 + xa xb) carries ~4e-5 relative in the second quadrant (a segment that
  // starts before the light's foot point and runs to infinity), the sample ~2e-5 through tan.
  // Bounds 256 and 1024: an error of the density at the 1e-4 level, far below any render's noise
  // (the airlight test's mean error is 1.7e-3, bound 3e-3).
  cdf.boundUlps = 256;
  pdf.boundUlps = 1024;
  size_t notEqual = 0;
  for (size_t i = 0; i < n; ++i) {
    const Case& c = cases[i];
    const oracle::EquiangularReference ref(oracle::Ray{glm::dvec3(c.o), glm::dvec3(c.d)},
                                           glm::dvec3(c.p), c.ta, c.tb);
    const double t = asFloat(out[kOut * i]);
    // Every u < 1 gives a finite t in the segment (up to its rounding).
    if (!std::isfinite(t) || t < c.ta * (1 - 1e-6) || t > double(c.tb) * (1 + 1e-6)) {
      if (++cdf.unexplained <= 5) ADD_FAILURE() << "t " << t << " outside [" << c.ta << ", " << c.tb << "]";
      continue;
    }
    const double span = ref.thetaB - ref.thetaA;
    const double u = (std::atan2(t - ref.delta, ref.dist) - ref.thetaA) / span;
    const double pRef = ref.pdf(t);
    const double cdfScale = 1.0 + (std::abs(ref.thetaA) + std::abs(ref.thetaB)) *
                                      std::min(1.0, kGap / span) + pRef * std::abs(t);
    cdf.ulps(std::abs(u - c.u), cdfScale);
    cdf.relative(u, c.u);
    const double x = t - ref.delta;
    const double errT = kFloatEps * (std::abs(t) + std::abs(ref.delta) +
                                     (ref.dist * ref.dist + x * x) / ref.dist);
    pdf.relative(asFloat(out[kOut * i + 1]), pRef);
    pdf.ulps(std::abs(asFloat(out[kOut * i + 1]) - pRef) / pRef,
             1.0 + (std::abs(ref.thetaA) + std::abs(ref.thetaB)) / span +
                 2.0 * std::abs(x) * errT / kFloatEps / (ref.dist * ref.dist + x * x));
    const double pAt = asFloat(out[kOut * i + 2]);
    if (std::abs(pAt - pRef) > 1e-3 * pRef) ++notEqual;
  }
  cdf.inputs = pdf.inputs = n;
  cdf.note = "|CDF_double(t_gpu) - u|";
  pdf.note = std::to_string(notEqual) + " equiangularPdf(t) off the reference by > 1e-3";
  reportAndCheck(cdf);
  reportAndCheck(pdf);
}

TEST_F(ShaderLibMedia, ExponentialSamplingTruncatedToTheSegment) {
  const size_t n = size_t(1) << 20;
  InputRng rng(22);
  std::vector<uint32_t> in;
  RecordWriter w{in};
  struct Case {
    float sigma, ta, tb, u;
  };
  std::vector<Case> cases;
  for (size_t i = 0; i < n; ++i) {
    Case c;
    c.sigma = float(rng.logUniform(1e-6, 1e2));
    c.ta = float(rng.uniform(0.0, 10.0));
    c.tb = rng.chance(0.2) ? INFINITY : float(c.ta + rng.logUniform(1e-3, 1e4));
    c.u = float(rng.uniform());
    cases.push_back(c);
    w.f(c.sigma); w.f(c.ta); w.f(c.tb); w.f(c.u); w.pad(kIn);
  }
  std::vector<uint32_t> out = runUnitKernel(ctx(), "unit_media", in, kIn, kOut, 2);
  ASSERT_EQ(out.size(), n * kOut);
  FunctionFigures cdf{"exponentialSample"}, pdf{"exponentialPdf"};
  cdf.boundUlps = 32;  // measured 10.7
  pdf.boundUlps = 64;  // measured 25.1 (exp near sigma L ~ 0.1, lavapipe's exp)
  size_t outside = 0;
  for (size_t i = 0; i < n; ++i) {
    const Case& c = cases[i];
    const double t = asFloat(out[kOut * i]);
    if (!(t >= c.ta && t <= c.tb)) ++outside;
    const double s = c.sigma, len = double(c.tb) - c.ta;
    const double mass = std::isinf(len) ? 1.0 : -std::expm1(-s * len);
    const double u = -std::expm1(-s * (t - c.ta)) / mass;
    const double pAt = oracle::exponentialPdfReference(s, c.ta, c.tb, t);
    const double scale = 1.0 + s * std::abs(t) + pAt * std::abs(t);
    cdf.ulps(std::abs(u - c.u), scale);
    cdf.relative(u, c.u);
    const double pRef = oracle::exponentialPdfReference(s, c.ta, c.tb, t);
    pdf.relative(asFloat(out[kOut * i + 1]), pRef);
    pdf.ulps(std::abs(asFloat(out[kOut * i + 1]) - pRef) / pRef, 1.0 + s * (std::abs(t) + c.ta));
  }
  EXPECT_EQ(outside, 0u);
  cdf.inputs = pdf.inputs = n;
  cdf.note = "|CDF_double(t_gpu) - u|; sigma 1e-6..1e2, L 1e-3..1e4 or infinite";
  reportAndCheck(cdf);
  reportAndCheck(pdf);
}

TEST_F(ShaderLibMedia, BallIntervalAndTransmittance) {
  const size_t n = size_t(1) << 20;
  InputRng rng(23);
  std::vector<uint32_t> in;
  RecordWriter w{in};
  struct Case {
    glm::vec3 o, d, c;
    float r;
    glm::vec3 sigma;
    float tEnd;
  };
  std::vector<Case> cases;
  for (size_t i = 0; i < n; ++i) {
    Case k;
    if (i % 4 == 0) {  // a camera near the ground of a planet-sized ball (scenes/atmosphere.json)
      const double h = rng.logUniform(1.0, 1e4);
      k.c = glm::vec3(0.0f, float(-6.36e6 - h), 0.0f);
      k.r = 6.368e6f;
      k.o = glm::vec3(rng.inBox(1.0));
      k.d = glm::vec3(rng.unitVector());
      k.sigma = glm::vec3(5.8e-6f, 13.5e-6f, 33.1e-6f);
    } else {
      k.r = float(rng.logUniform(1e-2, 1e3));
      k.c = glm::vec3(rng.inBox(10.0));
      k.o = glm::vec3(glm::dvec3(k.c) + rng.unitVector() * (k.r * rng.uniform(0.0, 3.0)));
      k.d = glm::vec3(rng.unitVector());
      k.sigma = glm::vec3(float(rng.logUniform(1e-3, 1e1)), 0.0f, float(rng.logUniform(1e-3, 1e1)));
    }
    k.tEnd = rng.chance(0.5) ? INFINITY : float(rng.logUniform(1e-2, 1e7));
    cases.push_back(k);
    w.v3(k.o); w.v3(k.d); w.v3(k.c); w.f(k.r); w.v3(k.sigma); w.f(k.tEnd); w.pad(kIn);
  }
  std::vector<uint32_t> out = runUnitKernel(ctx(), "unit_media", in, kIn, kOut, 3);
  ASSERT_EQ(out.size(), n * kOut);
  FunctionFigures span{"mediumInterval"}, tr{"mediumTransmittance"};
  span.boundUlps = 16;  // measured 1.9
  tr.boundUlps = 16;    // measured 3.0
  for (size_t i = 0; i < n; ++i) {
    const Case& k = cases[i];
    gpu::Medium m{};
    m.sigmaA = k.sigma;
    m.center = k.c;
    m.radius = k.r;
    const oracle::Ray ray{glm::dvec3(k.o), glm::dvec3(k.d)};
    const std::optional<glm::dvec2> ref = oracle::mediumSpan(m, ray, k.tEnd);
    const double t0 = asFloat(out[kOut * i]), t1 = asFloat(out[kOut * i + 1]);
    const glm::dvec3 f = glm::dvec3(k.o) - glm::dvec3(k.c);
    const double fl = glm::length(f), b = glm::dot(f, glm::dvec3(k.d));
    const double disc = double(k.r) * k.r - (glm::dot(f, f) - b * b);
    const double scale = fl + k.r + k.r * (fl + k.r) / std::sqrt(std::max(disc, 1e-300));
    const bool gpuSome = t0 >= 0.0;
    if (gpuSome != ref.has_value()) {
      ++span.disagreements;
      // Explained when the span is within rounding of empty (grazing, or ending at tEnd ~ t0).
      const double len = ref ? ref->y - ref->x : t1 - t0;
      if (!(len <= 64 * kFloatEps * scale)) ++span.unexplained;
    } else if (ref) {
      span.ulps(std::max(std::abs(t0 - ref->x), std::abs(t1 - ref->y)), scale);
      span.relative(t1, ref->y);
    }
    const glm::dvec3 tRef = oracle::mediumTransmittance(m, ray, k.tEnd);
    for (int c : {0, 2}) {
      const double g = asFloat(out[kOut * i + 2 + c / 2]);
      tr.ulps(std::abs(g - tRef[c]), 1.0 + k.sigma[c] * scale * tRef[c]);
    }
    if (asFloat(out[kOut * i + 2]) != asFloat(out[kOut * i + 2])) ++tr.unexplained;  // NaN
  }
  span.inputs = tr.inputs = n;
  span.note = "t0, t1 absolute; a quarter of the rays from the ground of a 6.368e6 ball";
  tr.note = "per channel r, b (g has sigma 0: 1 exactly), absolute";
  reportAndCheck(span);
  reportAndCheck(tr);
}

}  // namespace
}  // namespace curtain::test
