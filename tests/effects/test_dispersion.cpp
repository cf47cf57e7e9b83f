// Spectral transport with a constant IOR (docs/spectral.md): a Cauchy "dispersion" [1.5, 0] makes
// the scene spectral without changing any direction, on a scene where the spectral and the RGB
// answers are equal in expectation (white lights and glass, one coloured diffuse interaction per
// path: the lift round-trips every single colour exactly). The spectral GPU image must agree with
// the RGB GPU image in energy and colour (image means per channel, and per-pixel means over 8x6
// blocks), and the scene must run the spectral kernel while its twin runs the RGB one.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "../gpu/gpu_fixture.h"
#include "core/feature_set.h"
#include "core/import/json_scene.h"
#include "render_support.h"

namespace curtain::test {
namespace {

// dispersion: the glass's "dispersion" value, or "" for none.
std::string sceneText(const std::string& dispersion) {
  return std::string(R"({
  "camera": { "position": [0, 1.2, 4.5], "lookAt": [0, 0.6, 0], "fov": 40 },
  "settings": { "maxDepth": 6 },
  "background": [0.6, 0.6, 0.6],
  "materials": {
    "glass": { "kd": 0, "kr": 1, "kt": 1, "ior": 1.5, "fresnel": true)") +
         (dispersion.empty() ? "" : R"(, "dispersion": )" + dispersion) + R"( },
    "red": { "kd": [0.8, 0.15, 0.1], "normalized": true },
    "green": { "kd": [0.1, 0.7, 0.2], "normalized": true },
    "blue": { "kd": [0.1, 0.2, 0.9], "normalized": true }
  },
  "lights": [ { "type": "point", "position": [2, 4, 3], "intensity": 30 } ],
  "spheres": [
    { "center": [0, 0.7, 0], "radius": 0.7, "material": "glass" },
    { "center": [-1.4, 0.4, -1], "radius": 0.4, "material": "green" },
    { "center": [1.4, 0.4, -1], "radius": 0.4, "material": "blue" }
  ],
  "meshes": [ { "name": "ground", "material": "red",
      "positions": [[-6, 0, -6], [6, 0, -6], [6, 0, 6], [-6, 0, 6]],
      "indices": [0, 2, 1, 0, 3, 2] } ]
})";
}

constexpr const char* kConstantIor = R"({ "cauchy": [1.5, 0] })";

// Worst relative difference of the image means per channel, and of 8 x 6 block sums (relative
// to the block's sum plus 0.05 per pixel, so that dark blocks are not judged by their noise).
struct ImageAgreement {
  double mean = 0.0, block = 0.0;
};
ImageAgreement agreement(const std::vector<glm::dvec3>& a, const std::vector<glm::dvec3>& b,
                         uint32_t width, uint32_t height) {
  ImageAgreement r;
  glm::dvec3 ma(0.0), mb(0.0);
  for (size_t i = 0; i < a.size(); ++i) {
    ma += a[i];
    mb += b[i];
  }
  for (int c = 0; c < 3; ++c) r.mean = std::max(r.mean, std::abs(mb[c] / ma[c] - 1.0));
  for (uint32_t by = 0; by + 6 <= height; by += 6) {
    for (uint32_t bx = 0; bx + 8 <= width; bx += 8) {
      glm::dvec3 sa(0.0), sb(0.0);
      for (uint32_t y = by; y < by + 6; ++y) {
        for (uint32_t x = bx; x < bx + 8; ++x) {
          sa += a[y * width + x];
          sb += b[y * width + x];
        }
      }
      for (int c = 0; c < 3; ++c) {
        r.block = std::max(r.block, std::abs(sb[c] - sa[c]) / std::max(sa[c] + 0.05 * 48, 1e-9));
      }
    }
  }
  return r;
}

std::vector<glm::dvec3> widened(const LinearImage& image) {
  return std::vector<glm::dvec3>(image.pixels.begin(), image.pixels.end());
}

class Dispersion : public GpuTest {};

// The GPU's spectral kernel (hero only through a dispersive refraction, x3) against the oracle's
// spectral mode (every wavelength along its own refraction), same sample tables and wavelengths.
TEST_F(Dispersion, GpuSpectralAgreesWithTheOracle) {
  RenderOptions ro;
  ro.width = 64;
  ro.height = 48;
  ro.maxDepth = 6;
  for (const auto& [name, dispersion] :
       {std::pair{"constant_ior", kConstantIor}, std::pair{"sf11", R"({ "glass": "SF11" })"}}) {
    Result<Scene> scene = parseJsonScene(sceneText(dispersion), "spectral.json", ".");
    ASSERT_TRUE(scene.ok()) << scene.error().message;
    OracleComparison c =
        renderAndCompareWithOracle(ctx(), scene.value(), ro, 32, "Dispersion", name);
    const ImageAgreement a =
        agreement(widened(c.oracle), widened(c.gpu.image), ro.width, ro.height);
    std::printf("%s: GPU vs oracle image means worst relative %.3g, 8x6 blocks worst %.3g\n", name,
                a.mean, a.block);
    EXPECT_LT(a.mean, 0.01) << name;   // measured 1.8e-3 (both scenes), bound 0.01
    EXPECT_LT(a.block, 0.12) << name;  // measured 0.066 (colour noise, 32 spp), bound 0.12
  }
}

TEST_F(Dispersion, ConstantIorSpectralMatchesRgb) {
  Result<Scene> rgbScene = parseJsonScene(sceneText(""), "rgb.json", ".");
  Result<Scene> spectralScene = parseJsonScene(sceneText(kConstantIor), "spectral.json", ".");
  ASSERT_TRUE(rgbScene.ok()) << rgbScene.error().message;
  ASSERT_TRUE(spectralScene.ok()) << spectralScene.error().message;
  EXPECT_FALSE(analyzeScene(rgbScene.value(), 6).has(gpu::FEATURE_SPECTRAL));
  EXPECT_TRUE(analyzeScene(spectralScene.value(), 6).has(gpu::FEATURE_SPECTRAL));
  RenderOptions ro;
  ro.width = 64;
  ro.height = 48;
  ro.maxDepth = 6;
  const uint32_t spp = 64;
  GpuRender rgb = renderGpu(ctx(), rgbScene.value(), ro, spp);
  GpuRender spectral = renderGpu(ctx(), spectralScene.value(), ro, spp);
  saveImage("Dispersion", "constant_ior_rgb", rgb.image);
  saveImage("Dispersion", "constant_ior_spectral", spectral.image);
  glm::dvec3 meanRgb(0.0), meanSpectral(0.0);
  const size_t n = rgb.image.pixels.size();
  for (size_t i = 0; i < n; ++i) {
    meanRgb += glm::dvec3(rgb.image.pixels[i]) / double(n);
    meanSpectral += glm::dvec3(spectral.image.pixels[i]) / double(n);
  }
  double worstMean = 0.0;
  for (int c = 0; c < 3; ++c)
    worstMean = std::max(worstMean, std::abs(meanSpectral[c] / meanRgb[c] - 1.0));
  // Blocks of 8 x 6 pixels: the spectral image's colour noise averages out, edges do not move.
  double worstBlock = 0.0;
  for (uint32_t by = 0; by < ro.height; by += 6) {
    for (uint32_t bx = 0; bx < ro.width; bx += 8) {
      glm::dvec3 a(0.0), b(0.0);
      for (uint32_t y = by; y < by + 6; ++y) {
        for (uint32_t x = bx; x < bx + 8; ++x) {
          a += glm::dvec3(rgb.image.pixels[y * ro.width + x]);
          b += glm::dvec3(spectral.image.pixels[y * ro.width + x]);
        }
      }
      for (int c = 0; c < 3; ++c) {
        worstBlock = std::max(worstBlock, std::abs(b[c] - a[c]) / std::max(a[c] + 0.05 * 48, 1e-9));
      }
    }
  }
  std::printf(
      "image means rgb (%.4f %.4f %.4f) spectral (%.4f %.4f %.4f): worst relative %.3g; "
      "worst 8x6 block %.3g\n",
      meanRgb.x, meanRgb.y, meanRgb.z, meanSpectral.x, meanSpectral.y, meanSpectral.z, worstMean,
      worstBlock);
  EXPECT_LT(worstMean, 5e-3);   // measured 9.7e-4, bound 5e-3
  EXPECT_LT(worstBlock, 0.08);  // measured 0.037 (colour noise of 64 spp), bound 0.08
}

}  // namespace
}  // namespace curtain::test
