// Participating media on the GPU and in the oracle (docs/media.md): transmittance against
// Beer-Lambert, single scattering of a point light in an infinite homogeneous medium against the
// closed-form airlight integral of Sun, Ramamoorthi, Narasimhan & Nayar 2005, the planet
// atmosphere of scenes/atmosphere.json (blue zenith) and scenes/sunset.json (red low sun), and a
// scattering interior lit from outside through its own boundary, GPU against the oracle.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>
#include <numbers>

#include "../gpu/gpu_fixture.h"
#include "core/feature_set.h"
#include "core/import/json_scene.h"
#include "core/scene_loader.h"
#include "oracle/camera.h"
#include "oracle/oracle.h"
#include "render_support.h"
#include "support/test_support.h"

namespace curtain::test {
namespace {

constexpr double kPi = std::numbers::pi;

// Adaptive Simpson quadrature in double (tolerance absolute).
double simpson(const std::function<double(double)>& f, double a, double b, double fa, double fm,
               double fb, double whole, double tol, int depth) {
  const double m = 0.5 * (a + b), lm = 0.5 * (a + m), rm = 0.5 * (m + b);
  const double flm = f(lm), frm = f(rm);
  const double left = (m - a) / 6.0 * (fa + 4.0 * flm + fm);
  const double right = (b - m) / 6.0 * (fm + 4.0 * frm + fb);
  if (depth <= 0 || std::abs(left + right - whole) <= 15.0 * tol) {
    return left + right + (left + right - whole) / 15.0;
  }
  return simpson(f, a, m, fa, flm, fm, left, tol / 2, depth - 1) +
         simpson(f, m, b, fm, frm, fb, right, tol / 2, depth - 1);
}
double integrate(const std::function<double(double)>& f, double a, double b, double tol) {
  const double fa = f(a), fb = f(b), fm = f(0.5 * (a + b));
  return simpson(f, a, b, fa, fm, fb, (b - a) / 6.0 * (fa + 4.0 * fm + fb), tol, 50);
}

// The airlight of Sun et al. 2005 (eq. 6 with its F(u, v) = int_0^v exp(-u tan xi) dxi), derived
// again here: a point light of intensity I0 at distance D from the eye, seen at angle gamma from
// the view ray, in a medium of extinction = scattering beta with an isotropic phase 1 / (4 pi).
// The ray point at x is r(x) from the light, L = int_0^inf beta / (4 pi) I0 / r^2
// e^(-beta (x + r)) dx; with x = D cos(gamma) + h tan(theta), h = D sin(gamma), r = h / cos(theta),
// dx / r^2 = dtheta / h, and x + r = D cos(gamma) + h tan(pi / 4 + theta / 2), so with
// xi = pi / 4 + theta / 2 running from gamma / 2 to pi / 2:
//   L = beta I0 e^(-beta D cos gamma) / (2 pi h) [F(beta h, pi / 2) - F(beta h, gamma / 2)].
// F is evaluated by adaptive Simpson quadrature in double (not by Sun et al.'s tabulation).
double airlight(double beta, double intensity, const glm::dvec3& eye, const glm::dvec3& dir,
                const glm::dvec3& light) {
  const glm::dvec3 v = light - eye;
  const double dist = glm::length(v);
  const double cosG = glm::dot(v, dir) / dist;
  const double gamma = std::acos(std::clamp(cosG, -1.0, 1.0));
  const double h = dist * std::sin(gamma);
  const double u = beta * h;
  const double f = integrate([&](double xi) { return xi >= kPi / 2 ? 0.0 : std::exp(-u * std::tan(xi)); },
                             gamma / 2, kPi / 2, 1e-13);
  return beta * intensity * std::exp(-beta * dist * cosG) / (2.0 * kPi * h) * f;
}

// A camera at the origin looking down -z, one point light, a small black sphere behind the eye
// (outside the view and away from every shadow ray), and a global medium.
Scene mediumScene(const gpu::Medium& medium, glm::vec3 light, float intensity) {
  Scene s;
  s.source = "<test: medium>";
  s.materials.push_back(makeDiffuseMaterial(glm::vec3(0.0f), true));
  s.spheres.push_back(SphereDesc{glm::vec3(0.0f, -0.5f, 30.0f), 0.1f, 0});
  s.lights.push_back(makePointLight(light, glm::vec3(intensity), true));
  s.camera.position = glm::vec3(0.0f);
  s.camera.target = glm::vec3(0.0f, 0.0f, -1.0f);
  s.camera.verticalFovRadians = 1.0f;
  s.hasCamera = true;
  s.media.global = medium;
  return s;
}

class Media : public GpuTest {};

TEST_F(Media, TransmittanceIsBeerLambert) {
  // The eye at the centre of an absorbing ball of radius R in front of a background of radiance
  // 1: every camera ray crosses exactly R of it, so every pixel is e^(-sigmaA R).
  gpu::Medium m{};
  m.sigmaA = glm::vec3(0.1f, 0.5f, 2.0f);
  m.radius = 1.5f;
  Scene scene = mediumScene(m, glm::vec3(0.0f, 3.0f, -2.0f), 1.0f);
  scene.background = glm::vec3(1.0f);
  RenderOptions ro;
  ro.width = 32;
  ro.height = 24;
  ro.maxDepth = 1;
  GpuRender gpu = renderGpu(ctx(), scene, ro, 2);
  ASSERT_FALSE(gpu.image.pixels.empty());
  oracle::Oracle o(scene);
  double worstGpu = 0.0, worstOracle = 0.0;
  for (const glm::vec3& p : gpu.image.pixels) {
    for (int c = 0; c < 3; ++c) {
      const double exact = std::exp(-double(m.sigmaA[c]) * m.radius);
      worstGpu = std::max(worstGpu, std::abs(p[c] - exact) / exact);
    }
  }
  const oracle::Ray ray{glm::dvec3(0.0), glm::normalize(glm::dvec3(0.3, -0.2, -1.0))};
  oracle::TraceOptions to;
  to.maxDepth = 1;
  const glm::dvec3 l = o.radiance(ray, to);
  for (int c = 0; c < 3; ++c) {
    const double exact = std::exp(-double(m.sigmaA[c]) * m.radius);
    worstOracle = std::max(worstOracle, std::abs(l[c] - exact) / exact);
  }
  std::printf("[media] Beer-Lambert e^(-sigma R), R = 1.5, sigma (0.1, 0.5, 2): worst relative "
              "error GPU %.2e, oracle %.2e\n", worstGpu, worstOracle);
  // Float: the ball's exit distance (~4 ulps of R) and exp: measured 1.9e-7, bound 2e-6.
  EXPECT_LT(worstGpu, 2e-6);
  EXPECT_LT(worstOracle, 1e-14);  // double: measured 0
}

TEST_F(Media, PointLightAirlightMatchesSunEtAl2005) {
  const float beta = 0.25f, intensity = 10.0f;
  const glm::vec3 lightPos(0.6f, 0.3f, -2.5f);
  gpu::Medium m{};
  m.sigmaS = glm::vec3(beta);
  m.phase = gpu::PHASE_ISOTROPIC;
  const Scene scene = mediumScene(m, lightPos, intensity);
  // One ray per pixel through the corners of a 15 x 11 film (no sub-pixel jitter), so that each
  // pixel is one known ray and every sample draws a new distance along it.
  RenderOptions ro;
  ro.width = 16;
  ro.height = 12;
  ro.maxDepth = 1;
  ro.cornerRays = true;
  const uint32_t spp = 1024;
  GpuRender gpu = renderGpu(ctx(), scene, ro, spp, 256);
  ASSERT_FALSE(gpu.image.pixels.empty());
  Result<oracle::PinholeCamera> cam = oracle::makePinholeCamera(scene.camera, ro.width - 1, ro.height - 1);
  ASSERT_TRUE(cam.ok());
  oracle::Oracle o(scene);
  oracle::TraceOptions to;
  to.maxDepth = 1;
  double worstGpu = 0.0, worstOracle = 0.0, meanGpu = 0.0;
  for (uint32_t y = 0; y < ro.height; ++y) {
    for (uint32_t x = 0; x < ro.width; ++x) {
      const oracle::Ray ray = oracle::cameraRay(cam.value(), x, y, glm::dvec2(0.0));
      const double exact = airlight(beta, intensity, ray.origin, ray.direction, glm::dvec3(lightPos));
      const double g = gpu.image.pixels[y * ro.width + x].g;
      const double q = o.radiance(ray, to).g;
      worstGpu = std::max(worstGpu, std::abs(g - exact) / exact);
      meanGpu += (g - exact) / exact;
      worstOracle = std::max(worstOracle, std::abs(q - exact) / exact);
      if (x % 5 == 0 && y % 5 == 0) {
        std::printf("[media] airlight pixel (%2u, %2u): closed form %.6f  oracle %.6f  GPU %.6f\n",
                    x, y, exact, q, g);
      }
    }
  }
  meanGpu /= double(ro.width * ro.height);
  std::printf("[media] airlight, %ux%u rays: worst relative error oracle %.2e, GPU %.2e (%u spp, "
              "mean signed %.2e)\n", ro.width, ro.height, worstOracle, worstGpu, spp, meanGpu);
  // Oracle: 256 midpoints in the equiangular angle, where the integrand is smooth: measured
  // 5.2e-6, bound 1e-4.
  EXPECT_LT(worstOracle, 1e-4);
  // GPU: one equiangular sample per light and sample (hash-random), so its error is noise:
  // at 256 spp measured worst 1.29e-1 per pixel (a pixel far from the light, where most samples
  // land far out along the ray), mean signed 7.0e-5; at 1024 spp worst 6.3e-2, mean signed
  // 1.7e-3 (the noise of a mean over 192 pixels of ~3% each is ~2e-3). Bounds: worst 0.1, and
  // the mean signed error, which tests the bias (a dropped-sample bug gave -0.21), 3e-3 (the
  // seed is fixed, so this is deterministic).
  EXPECT_LT(worstGpu, 0.1);
  EXPECT_LT(std::abs(meanGpu), 3e-3);
}

// The mean colour of the pixels within `radius` pixels of (cx, cy).
glm::dvec3 regionMean(const LinearImage& im, double cx, double cy, double radius) {
  glm::dvec3 sum(0.0);
  int n = 0;
  for (uint32_t y = 0; y < im.height; ++y) {
    for (uint32_t x = 0; x < im.width; ++x) {
      if (std::hypot(x + 0.5 - cx, y + 0.5 - cy) > radius) continue;
      sum += glm::dvec3(im.pixels[y * im.width + x]);
      ++n;
    }
  }
  return n ? sum / double(n) : sum;
}

TEST_F(Media, DaytimeAtmosphereHasABlueZenith) {
  Result<Scene> loaded = loadScene(sourceDir() / "scenes" / "atmosphere.json");
  ASSERT_TRUE(loaded.ok()) << loaded.error().message;
  const Scene& scene = loaded.value();
  RenderOptions ro;
  ro.width = 64;
  ro.height = 64;
  ro.maxDepth = 1;
  const uint32_t spp = 16;
  OracleComparison c = renderAndCompareWithOracle(ctx(), scene, ro, spp, "Media", "atmosphere");
  ASSERT_FALSE(c.gpu.image.pixels.empty());
  ASSERT_FALSE(c.oracle.pixels.empty());
  // The fisheye's image circle (radius 32 pixels for 90 degrees): the centre is the zenith.
  const glm::dvec3 gpu = regionMean(c.gpu.image, 32, 32, 3);
  const glm::dvec3 oracle = regionMean(c.oracle, 32, 32, 3);
  std::printf("[media] daytime zenith  GPU (%.4f %.4f %.4f)  oracle (%.4f %.4f %.4f)\n", gpu.r,
              gpu.g, gpu.b, oracle.r, oracle.g, oracle.b);
  // Measured: GPU (0.1444 0.3037 0.6316), oracle (0.1448 0.3046 0.6341).
  for (const glm::dvec3& z : {gpu, oracle}) {
    // Blue, not grey: b > g > r and b / r >= 2 (measured 4.37 GPU, 4.38 oracle; bound 2).
    EXPECT_GT(z.b, z.g);
    EXPECT_GT(z.g, z.r);
    EXPECT_GE(z.b, 2.0 * z.r);
  }
  // GPU (16 spp of one distance sample per light, lib/media_transport.glsl
  // channelMixtureSample) against the oracle (256 quadrature nodes per segment, the same camera
  // samples): measured 0.3%, 0.3%, 0.4%, bound 10% per channel.
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(gpu[k], oracle[k], 0.1 * oracle[k]) << k;
}

TEST_F(Media, SunsetIsOrangeRedTowardTheLowSun) {
  Result<Scene> loaded = loadScene(sourceDir() / "scenes" / "sunset.json");
  ASSERT_TRUE(loaded.ok()) << loaded.error().message;
  const Scene& scene = loaded.value();
  RenderOptions ro;
  ro.width = 64;
  ro.height = 48;
  ro.maxDepth = 1;
  const uint32_t spp = 16;
  OracleComparison c = renderAndCompareWithOracle(ctx(), scene, ro, spp, "Media", "sunset");
  ASSERT_FALSE(c.gpu.image.pixels.empty());
  ASSERT_FALSE(c.oracle.pixels.empty());
  // The camera looks 8 degrees up with a 30-degree vertical field: the horizon lies near row
  // 36.6 (24 + 24 tan 8 / tan 15); rows 33 to 36 of the middle columns look about 0.4 to 2.4
  // degrees above it, toward the sun (1 degree up, straight ahead).
  const glm::dvec3 gpu = regionMean(c.gpu.image, 32, 35, 2);
  const glm::dvec3 oracle = regionMean(c.oracle, 32, 35, 2);
  std::printf("[media] sunset sky at the horizon toward the sun  GPU (%.4f %.4f %.4f)  oracle "
              "(%.4f %.4f %.4f)\n", gpu.r, gpu.g, gpu.b, oracle.r, oracle.g, oracle.b);
  // Measured: GPU (0.6028 0.1507 0.0110), oracle (0.6318 0.1552 0.0113).
  for (const glm::dvec3& h : {gpu, oracle}) {
    // Orange-red: r > g > b and r / b >= 3 (measured 55 GPU, 56 oracle; bound 3).
    EXPECT_GT(h.r, h.g);
    EXPECT_GT(h.g, h.b);
    EXPECT_GE(h.r, 3.0 * h.b);
  }
  // GPU against the oracle as above: measured 4.6% (red), 2.9% (green) at 16 spp (1.4%, 1.5%
  // at 256 spp), bound 10%; blue, a sixtieth of red, against red's scale (measured 4.4e-4 r,
  // bound 5e-3 r). Sampling by the mean extinction instead (19.7e-6 per metre over 320 km: a
  // weight 545 times larger at the far end) came out 9.7% and 10.6% low.
  for (int k = 0; k < 2; ++k) EXPECT_NEAR(gpu[k], oracle[k], 0.1 * oracle[k]) << k;
  EXPECT_NEAR(gpu.b, oracle.b, 5e-3 * oracle.r);
  const glm::dvec3 rel = glm::abs(gpu - oracle) / oracle;
  std::printf("[media] sunset GPU vs oracle relative (%.3f %.3f %.3f), blue / oracle red %.2e\n",
              rel.r, rel.g, rel.b, std::abs(gpu.b - oracle.b) / oracle.r);
}

TEST_F(Media, SpectralDaytimeSkyAgreesWithTheOracleAndStaysBlue) {
  // scenes/atmosphere.json plus a small SF11 glass sphere 50 m below the camera, out of the
  // fisheye's upper hemisphere: the dispersive material makes the scene run the spectral kernel,
  // whose media take Rayleigh's lambda^-4 per wavelength and lifted absorption and sun.
  std::ifstream in(sourceDir() / "scenes" / "atmosphere.json");
  std::stringstream text;
  text << in.rdbuf();
  std::string json = text.str();
  const std::string materials = R"("materials": {)";
  const std::string spheres = R"("spheres": [)";
  ASSERT_NE(json.find(materials), std::string::npos);
  ASSERT_NE(json.find(spheres), std::string::npos);
  json.insert(json.find(materials) + materials.size(),
              R"( "glass": { "kd": 0, "kt": 1, "ior": 1.78, "dispersion": {"glass": "SF11"} },)");
  json.insert(json.find(spheres) + spheres.size(),
              R"( { "center": [0, 50, 0], "radius": 1, "material": "glass" },)");
  Result<Scene> loaded = parseJsonScene(json, "spectral_atmosphere.json", ".");
  ASSERT_TRUE(loaded.ok()) << loaded.error().message;
  const Scene& scene = loaded.value();
  ASSERT_TRUE(analyzeScene(scene, 1).has(gpu::FEATURE_SPECTRAL));
  RenderOptions ro;
  ro.width = 64;
  ro.height = 64;
  ro.maxDepth = 1;
  OracleComparison c =
      renderAndCompareWithOracle(ctx(), scene, ro, 16, "Media", "atmosphere_spectral");
  ASSERT_FALSE(c.gpu.image.pixels.empty());
  ASSERT_FALSE(c.oracle.pixels.empty());
  const glm::dvec3 gpu = regionMean(c.gpu.image, 32, 32, 3);
  const glm::dvec3 oracle = regionMean(c.oracle, 32, 32, 3);
  const glm::dvec3 rel = glm::abs(gpu - oracle) / oracle;
  std::printf("[media] spectral daytime zenith  GPU (%.4f %.4f %.4f)  oracle (%.4f %.4f %.4f)  "
              "relative (%.3f %.3f %.3f)\n", gpu.r, gpu.g, gpu.b, oracle.r, oracle.g, oracle.b,
              rel.r, rel.g, rel.b);
  // Measured: GPU (0.1669 0.3140 0.6116), oracle (0.1675 0.3146 0.6170); the RGB kernel's
  // zenith of the same sky is (0.1444 0.3037 0.6316) (DaytimeAtmosphereHasABlueZenith).
  for (const glm::dvec3& z : {gpu, oracle}) {
    // Still blue: b > g > r, b / r >= 2 (measured 3.67 GPU, 3.68 oracle; bound 2).
    EXPECT_GT(z.b, z.g);
    EXPECT_GT(z.g, z.r);
    EXPECT_GE(z.b, 2.0 * z.r);
  }
  // GPU against the oracle, the same camera samples and wavelengths (16 spp, three wavelengths
  // each): measured 0.4%, 0.2%, 0.9%, bound 10% per channel.
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(gpu[k], oracle[k], 0.1 * oracle[k]) << k;
}

TEST_F(Media, ScatteringInsideAClosedSphereSeesTheLightOutside) {
  // An index-matched (ior 1, kt 1) sphere whose interior scatters and absorbs, a point light
  // outside: light reaches the inside through the sphere's own boundary, which is clear for
  // shadow rays from inside it (docs/media.md), so the sphere glows; GPU against the oracle.
  Scene s;
  s.source = "<test: scattering sphere>";
  Material glass = makeDiffuseMaterial(glm::vec3(0.0f), true);
  glass.transmission = glm::vec3(1.0f);
  glass.ior = 1.0f;
  glass.absorption = glm::vec3(0.2f, 0.1f, 0.05f);
  s.materials.push_back(glass);
  s.spheres.push_back(SphereDesc{glm::vec3(0.0f), 1.0f, 0});
  s.lights.push_back(makePointLight(glm::vec3(2.0f, 2.0f, 2.0f), glm::vec3(10.0f), true));
  s.camera.position = glm::vec3(0.0f, 0.0f, 4.0f);
  s.camera.target = glm::vec3(0.0f);
  s.camera.verticalFovRadians = 0.6f;
  s.hasCamera = true;
  gpu::Medium inside{};
  inside.sigmaS = glm::vec3(0.5f, 1.0f, 1.5f);
  inside.phase = gpu::PHASE_HENYEY_GREENSTEIN;
  inside.g = 0.4f;
  s.media.interior.push_back(inside);
  RenderOptions ro;
  ro.width = 24;
  ro.height = 24;
  ro.maxDepth = 3;
  OracleComparison c = renderAndCompareWithOracle(ctx(), s, ro, 64, "Media", "scattering_sphere");
  ASSERT_FALSE(c.gpu.image.pixels.empty());
  ASSERT_FALSE(c.oracle.pixels.empty());
  const glm::dvec3 g = regionMean(c.gpu.image, 12, 12, 8), o = regionMean(c.oracle, 12, 12, 8);
  const glm::dvec3 rel = glm::abs(g - o) / o;
  std::printf("[media] scattering sphere mean over the disc  GPU (%.5f %.5f %.5f)  oracle (%.5f "
              "%.5f %.5f)  relative difference (%.1e %.1e %.1e)\n", g.r, g.g, g.b, o.r, o.g, o.b,
              rel.r, rel.g, rel.b);
  for (int k = 0; k < 3; ++k) {
    // Not black: measured oracle (0.0102 0.0143 0.0155); a boundary that blocked the shadow
    // rays from inside would give 0.
    EXPECT_GT(o[k], 2e-3) << k;
    EXPECT_GT(g[k], 2e-3) << k;
    // 64 spp of one distance sample per segment and light against 256 quadrature nodes:
    // measured (3.2e-4 3.0e-4 1.2e-5), bound 5e-3.
    EXPECT_LT(rel[k], 5e-3) << k;
  }
}

}  // namespace
}  // namespace curtain::test
