// lib/spectrum.glsl and lib/dispersion.glsl against their double twins (host/core/spectral/),
// and the prism deviation traced with the kernel's refraction against Snell's law
// (docs/spectral.md).
//
// Bounds (float against double): wavelength inverse CDF in nm, pdf, lift, illuminant and CMF
// relative to the function's own scale (they interpolate float tables: the double reads the same
// float nodes), XYZ -> RGB, the per-sample conversion, Sellmeier/Cauchy IOR, and the RGB ->
// spectrum -> RGB round trip of the GPU's own Simpson integral within 1e-3 on an 11^3 grid of the
// sRGB gamut. Each figure is printed; the bounds carry the measured value in their comment.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "../../shaders/shared/bindings.h"
#include "core/spectral/dispersion.h"
#include "core/spectral/spectral_buffer.h"
#include "core/spectral/spectrum.h"
#include "gpu/gpu_fixture.h"
#include "unit_inputs.h"
#include "unit_kernel.h"

namespace curtain::test {
namespace {

class ShaderLibSpectrum : public GpuTest {};

// The kernel reads the tables from the spectral buffer (BINDING_DISPERSION), as the trace kernel.
std::vector<uint32_t> runSpectrumKernel(vk::Context& ctx, const std::vector<uint32_t>& in,
                                        uint32_t mode) {
  std::vector<glm::vec4> data = makeSpectralGpuData({}, 0);
  std::vector<uint32_t> words(data.size() * 4);
  std::memcpy(words.data(), data.data(), words.size() * 4);
  return runUnitKernel(ctx, "unit_spectrum", in, 8, 12, mode,
                       {UnitBuffer{gpu::BINDING_DISPERSION, words}});
}

double maxAbs(const glm::dvec3& v) {
  return std::max({std::abs(v.x), std::abs(v.y), std::abs(v.z)});
}

TEST_F(ShaderLibSpectrum, SamplingLiftAndConversion) {
  const size_t n = 1 << 16;
  InputRng rng(21);
  std::vector<uint32_t> in;
  RecordWriter w{in};
  struct Case {
    float u, lambda;
    glm::vec3 rgb, xyz;
  };
  std::vector<Case> cases;
  for (size_t i = 0; i < n; ++i) {
    Case c;
    c.u = i < 2 ? float(i) * std::nextafter(1.0f, 0.0f) : float(rng.uniform());
    c.lambda = float(i % 7 == 0 ? 360.0 + 5.0 * rng.index(95) : rng.uniform(360.0, 830.0));
    c.rgb = glm::vec3(rng.uniform(), rng.uniform(), rng.uniform());
    c.xyz = glm::vec3(rng.uniform(), rng.uniform(), rng.uniform());
    cases.push_back(c);
    w.f(c.u);
    w.f(c.lambda);
    w.v3(c.rgb);
    w.v3(c.xyz);
    w.pad(8);
  }
  std::vector<uint32_t> out = runSpectrumKernel(ctx(), in, 0);
  ASSERT_EQ(out.size(), n * 12);
  double lambdaErr = 0, pdfErr = 0, liftErr = 0, illumErr = 0, cmfErr = 0, rgbErr = 0, convErr = 0;
  for (size_t i = 0; i < n; ++i) {
    const Case& c = cases[i];
    const float* o = reinterpret_cast<const float*>(&out[12 * i]);
    lambdaErr = std::max(lambdaErr, std::abs(o[0] - spectral::sampleWavelength(c.u)));
    const double pdf = spectral::wavelengthPdf(c.lambda);
    pdfErr = std::max(pdfErr, std::abs(o[1] - pdf) / pdf);
    liftErr =
        std::max(liftErr, std::abs(o[2] - spectral::liftReflectance(glm::dvec3(c.rgb), c.lambda)));
    illumErr = std::max(illumErr, std::abs(o[3] - spectral::illuminantAt(c.lambda)));
    cmfErr = std::max(cmfErr, maxAbs(glm::dvec3(o[4], o[5], o[6]) - spectral::cmfAt(c.lambda)));
    rgbErr = std::max(rgbErr, maxAbs(glm::dvec3(o[7], o[8], o[9]) - spectral::xyzToRgb(c.xyz)));
    const glm::dvec3 conv =
        spectral::spectralSampleToRgb(glm::dvec3(c.rgb), spectral::heroWavelengths(c.u));
    convErr = std::max(convErr, std::max(std::abs(o[10] - conv.x), std::abs(o[11] - conv.y)) /
                                    std::max(1.0, maxAbs(conv)));
  }
  std::printf(
      "sampleWavelength worst %.3g nm; pdf relative %.3g; lift %.3g; illuminant %.3g; "
      "cmf %.3g; xyzToRgb %.3g; sample to rgb relative %.3g\n",
      lambdaErr, pdfErr, liftErr, illumErr, cmfErr, rgbErr, convErr);
  EXPECT_LT(lambdaErr, 2e-3);  // measured 1.98e-4 nm, bound 2e-3
  EXPECT_LT(pdfErr, 1e-5);     // measured 6.4e-7, bound 1e-5
  EXPECT_LT(liftErr, 1e-6);    // measured 2.3e-7, bound 1e-6
  EXPECT_LT(illumErr, 1e-7);   // measured 3.4e-9, bound 1e-7
  EXPECT_LT(cmfErr, 1e-6);     // measured 3.1e-7, bound 1e-6
  EXPECT_LT(rgbErr, 1e-5);     // measured 3.6e-7, bound 1e-5
  EXPECT_LT(convErr, 5e-5);    // measured 4.5e-6, bound 5e-5
}

TEST_F(ShaderLibSpectrum, RoundTripOnTheSrgbGamut) {
  std::vector<uint32_t> in;
  RecordWriter w{in};
  std::vector<glm::dvec3> grid;
  for (int r = 0; r <= 10; ++r)
    for (int g = 0; g <= 10; ++g)
      for (int b = 0; b <= 10; ++b) {
        grid.push_back(glm::dvec3(r, g, b) / 10.0);
        w.v3(glm::vec3(grid.back()));
        w.pad(8);
      }
  std::vector<uint32_t> out = runSpectrumKernel(ctx(), in, 2);
  ASSERT_EQ(out.size(), grid.size() * 12);
  double gpuErr = 0, hostErr = 0, minLift = 1, maxLift = 0;
  for (size_t i = 0; i < grid.size(); ++i) {
    const float* o = reinterpret_cast<const float*>(&out[12 * i]);
    gpuErr = std::max(gpuErr, maxAbs(glm::dvec3(o[0], o[1], o[2]) - grid[i]));
    hostErr = std::max(hostErr, maxAbs(spectral::reflectanceRoundTrip(grid[i]) - grid[i]));
    for (double l = 360.0; l <= 830.0; l += 2.5) {
      const double s = spectral::liftReflectance(grid[i], l);
      minLift = std::min(minLift, s);
      maxLift = std::max(maxLift, s);
    }
  }
  std::printf(
      "rgb -> spectrum -> rgb on 11^3 grid: host double worst %.3g, gpu float worst %.3g; "
      "lifted reflectances in [%.3g, %.3g]\n",
      hostErr, gpuErr, minLift, maxLift);
  EXPECT_LT(hostErr, 1e-6);  // measured 2.2e-8 (the float tables), bound 1e-6
  EXPECT_LT(gpuErr, 1e-3);   // measured 1.6e-6, bound 1e-3 (the figure)
  EXPECT_GE(minLift, 0.0);
  EXPECT_LE(maxLift, 1.0 + 1e-6);
}

TEST_F(ShaderLibSpectrum, DispersiveIor) {
  std::vector<gpu::MaterialDispersion> models;
  for (const std::string& g : spectral::namedGlassNames())
    models.push_back(*spectral::namedGlass(g));
  models.push_back(spectral::abbeDispersion(1.5, 20.0 / 0.5));
  gpu::MaterialDispersion cauchy{};
  cauchy.model = gpu::DISPERSION_CAUCHY;
  cauchy.b = {1.45f, 0.0035f, 0.0001f};
  models.push_back(cauchy);
  models.push_back(gpu::MaterialDispersion{});  // constant: the kernel passes 1.5
  std::vector<uint32_t> in;
  RecordWriter w{in};
  struct Case {
    size_t model;
    float lambda;
  };
  std::vector<Case> cases;
  InputRng rng(5);
  for (size_t i = 0; i < 4096; ++i) {
    Case c{i % models.size(), float(rng.uniform(360.0, 830.0))};
    cases.push_back(c);
    const gpu::MaterialDispersion& d = models[c.model];
    w.u(d.model);
    w.v3(d.b);
    w.v3(d.c);
    w.f(c.lambda);
  }
  std::vector<uint32_t> out = runSpectrumKernel(ctx(), in, 1);
  double worst = 0;
  for (size_t i = 0; i < cases.size(); ++i) {
    const double ref = spectral::dispersiveIor(models[cases[i].model], 1.5, cases[i].lambda);
    worst = std::max(worst, std::abs(asFloat(out[12 * i]) - ref) / ref);
  }
  std::printf("dispersiveIor (Sellmeier, Cauchy, Abbe, constant) worst relative %.3g\n", worst);
  EXPECT_LT(worst, 1e-6);  // measured 1.1e-7, bound 1e-6
}

// The prism: the deviation of 450, 550 and 650 nm through a 60-degree N-BK7 prism, traced
// with the kernel's refractDir and dispersiveIor, against Snell's law with Sellmeier in double.
TEST_F(ShaderLibSpectrum, PrismDeviationAgainstSnell) {
  const double apex = M_PI / 3.0;
  const double lambdas[] = {450.0, 550.0, 650.0};
  const double incidences[] = {0.6, 0.8, 1.0};
  std::vector<uint32_t> in;
  RecordWriter w{in};
  for (double t1 : incidences)
    for (double l : lambdas) {
      w.f(float(apex));
      w.f(float(t1));
      w.f(float(l));
      w.pad(8);
    }
  std::vector<uint32_t> out = runSpectrumKernel(ctx(), in, 3);
  const gpu::MaterialDispersion bk7 = *spectral::namedGlass("BK7");
  double worst = 0;
  size_t k = 0;
  for (double t1 : incidences) {
    for (double l : lambdas) {
      const double n = spectral::dispersiveIor(bk7, 1.5, l);
      const double t2 = std::asin(std::sin(double(float(t1))) / n);
      const double t4 = std::asin(n * std::sin(double(float(apex)) - t2));
      const double deviation = double(float(t1)) + t4 - double(float(apex));
      const float* o = reinterpret_cast<const float*>(&out[12 * k++]);
      EXPECT_EQ(o[1], 1.0f) << "total internal reflection at " << l << " nm";
      std::printf("  t1 %.2f rad, %3.0f nm: n %.6f, deviation traced %.6f, Snell %.6f rad\n", t1, l,
                  n, o[0], deviation);
      worst = std::max(worst, std::abs(o[0] - deviation));
    }
  }
  std::printf("prism deviation worst |traced - Snell| %.3g rad\n", worst);
  EXPECT_LT(worst, 1e-4);  // measured 1.7e-6 rad, bound 1e-4 (the issue's)
}

// Published indices: N-BK7 n_d 1.5168, SF11 1.78472, fused silica 1.4585, diamond 2.4175 (n_d at
// 587.56 nm), and KHR_materials_dispersion's Abbe form reproducing V_d.
TEST(SpectralIor, PublishedValues) {
  const std::pair<const char*, double> published[] = {
      {"BK7", 1.5168}, {"SF11", 1.78472}, {"fused-silica", 1.4585}, {"diamond", 2.4175}};
  for (const auto& [name, nd] : published) {
    const double n =
        spectral::dispersiveIor(*spectral::namedGlass(name), 1.0, spectral::kLambdaDNm);
    std::printf("%-13s n_d %.6f (published %.5f)\n", name, n, nd);
    EXPECT_NEAR(n, nd, 1e-4) << name;  // measured worst 3.6e-5 (fused silica), bound 1e-4
  }
  const gpu::MaterialDispersion abbe = spectral::abbeDispersion(1.5, 40.0);
  const double nd = spectral::dispersiveIor(abbe, 1.0, spectral::kLambdaDNm);
  const double vd = (nd - 1.0) / (spectral::dispersiveIor(abbe, 1.0, spectral::kLambdaFNm) -
                                  spectral::dispersiveIor(abbe, 1.0, spectral::kLambdaCNm));
  std::printf("abbe 40 at ior 1.5: n_d %.7f, V_d %.5f\n", nd, vd);
  EXPECT_NEAR(nd, 1.5, 5e-6);   // measured 5e-7 (float coefficients), bound 5e-6
  EXPECT_NEAR(vd, 40.0, 1e-3);  // measured 5e-5 (the spec's rounded 523655), bound 1e-3
}

}  // namespace
}  // namespace curtain::test
