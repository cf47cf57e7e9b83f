// core/environment/environment_map.h: loading .hdr and .exr maps (each documented failure names the
// file), and the GPU flattening (texels, CDFs laid out as shaders/shared/environment.h says, the
// probabilities equal to the documented weights within float rounding).
// The direction convention and the distribution's statistics are tested on the oracle's
// double version (tests/oracle/test_environment_oracle.cpp); the GLSL against the oracle in
// tests/shaderlib/test_environment.cpp.
#include <gtest/gtest.h>
#include <stb_image_write.h>
#include <tinyexr.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <numbers>

#include "core/environment/environment_map.h"
#include "support/test_support.h"

namespace curtain::test {
namespace {

std::string writeExrFile(const std::string& name, int w, int h, const std::vector<float>& rgb) {
  std::string path = (outputDir("environment_map") / name).string();
  const char* err = nullptr;
  int rc = SaveEXR(rgb.data(), w, h, 3, /*save_as_fp16=*/0, path.c_str(), &err);
  EXPECT_EQ(rc, TINYEXR_SUCCESS) << (err ? err : "");
  if (err) FreeEXRErrorMessage(err);
  return path;
}

std::string writeBytes(const std::string& name, const std::string& bytes) {
  std::string path = (outputDir("environment_map") / name).string();
  std::ofstream(path, std::ios::binary) << bytes;
  return path;
}

// The error's message names the file and contains `reason`.
void expectError(const Result<EnvironmentMap>& r, const std::string& path,
                 const std::string& reason) {
  ASSERT_FALSE(r.ok()) << path;
  EXPECT_NE(r.error().message.find(path), std::string::npos) << r.error().message;
  EXPECT_NE(r.error().message.find(reason), std::string::npos) << r.error().message;
}

TEST(EnvironmentMap, LoadsRadianceHdrRowZeroFirst) {
  // (a, a/2, a/4) with a a power of two is exact in RGBE (mantissas 128, 64, 32 of one exponent),
  // so the texels must come back bit-equal, in file order: row 0 first (the top).
  const int w = 5, h = 3;
  std::vector<float> rgb;
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      float a = std::ldexp(1.0f, x - 2 * y);
      rgb.insert(rgb.end(), {a, a / 2, a / 4});
    }
  }
  std::string path = (outputDir("environment_map") / "exact.hdr").string();
  ASSERT_TRUE(stbi_write_hdr(path.c_str(), w, h, 3, rgb.data()));
  auto map = loadEnvironmentMap(path);
  ASSERT_TRUE(map.ok()) << map.error().message;
  ASSERT_EQ(map->width, 5u);
  ASSERT_EQ(map->height, 3u);
  for (size_t i = 0; i < map->texels.size(); ++i) {
    EXPECT_EQ(map->texels[i], glm::vec3(rgb[3 * i], rgb[3 * i + 1], rgb[3 * i + 2])) << i;
  }
  EXPECT_EQ(map->clampedNegativeComponents, 0u);
}

TEST(EnvironmentMap, LoadsRadianceHdrWithinRgbePrecision) {
  // RGBE keeps 8 mantissa bits of the largest component: every component within 2^-7 of it.
  const int w = 4, h = 2;
  std::vector<float> rgb = {0.1f, 0.7f, 3.3f, 1e3f, 2e3f, 1.0f,  // texels (0, 0), (1, 0)
                            0.0f, 0.0f, 0.0f, 1e-3f, 0.5f, 0.25f,
                            5.0f, 5.0f, 5.0f, 0.3f, 0.2f, 0.1f,
                            7.7f, 0.0f, 1e-2f, 2.0f, 1.0f, 4.0f};
  std::string path = (outputDir("environment_map") / "values.HDR").string();  // upper case too
  ASSERT_TRUE(stbi_write_hdr(path.c_str(), w, h, 3, rgb.data()));
  auto map = loadEnvironmentMap(path);
  ASSERT_TRUE(map.ok()) << map.error().message;
  for (size_t i = 0; i < map->texels.size(); ++i) {
    float top = std::max({rgb[3 * i], rgb[3 * i + 1], rgb[3 * i + 2]});
    for (int c = 0; c < 3; ++c) {
      EXPECT_NEAR(map->texels[i][c], rgb[3 * i + c], top / 128.0f) << i << " " << c;
    }
  }
}

TEST(EnvironmentMap, LoadsExrExactlyRowZeroFirst) {
  const int w = 3, h = 2;
  std::vector<float> rgb = {1, 2, 3, 4,    5,    6,    0.5f, 1e-4f, 100,  // row 0
                            7, 8, 9, 0.1f, 0.2f, 0.3f, 1e5f, 0,     2};   // row 1
  std::string path = writeExrFile("exact.exr", w, h, rgb);
  auto map = loadEnvironmentMap(path);
  ASSERT_TRUE(map.ok()) << map.error().message;
  ASSERT_EQ(map->width, 3u);
  ASSERT_EQ(map->height, 2u);
  for (size_t i = 0; i < map->texels.size(); ++i) {
    EXPECT_EQ(map->texels[i], glm::vec3(rgb[3 * i], rgb[3 * i + 1], rgb[3 * i + 2])) << i;
  }
}

TEST(EnvironmentMap, NegativeComponentsBecomeZeroAndAreCounted) {
  std::vector<float> rgb = {-0.5f, 1, 2, 3, -0.0f, 4};
  auto map = loadEnvironmentMap(writeExrFile("negative.exr", 2, 1, rgb));
  ASSERT_TRUE(map.ok()) << map.error().message;
  EXPECT_EQ(map->texels[0], glm::vec3(0, 1, 2));
  EXPECT_EQ(map->texels[1], glm::vec3(3, 0, 4));
  EXPECT_FALSE(std::signbit(map->texels[1].g));
  EXPECT_EQ(map->clampedNegativeComponents, 2u);
}

TEST(EnvironmentMap, NonFiniteOrHugeTexelsAreRefusedWithTheirPlace) {
  const float bad[] = {std::numeric_limits<float>::quiet_NaN(),
                       std::numeric_limits<float>::infinity(), 2e30f};
  for (float b : bad) {
    std::vector<float> rgb(3 * 4 * 2, 1.0f);
    rgb[3 * (1 * 4 + 2) + 1] = b;  // texel (2, 1), green
    std::string path = writeExrFile("nonfinite.exr", 4, 2, rgb);
    expectError(loadEnvironmentMap(path), path, "texel (2, 1)");
  }
}

TEST(EnvironmentMap, MissingFileFolderAndBadExtensionNameTheFile) {
  std::string dir = outputDir("environment_map").string();
  expectError(loadEnvironmentMap(dir + "/absent.hdr"), dir + "/absent.hdr", "no such file");
  expectError(loadEnvironmentMap(dir), dir, "folder");
  std::string png = writeBytes("sky.png", "not really");
  expectError(loadEnvironmentMap(png), png, "unsupported environment map extension '.png'");
  std::string none = writeBytes("sky", "no extension");
  expectError(loadEnvironmentMap(none), none, "unsupported environment map extension ''");
}

TEST(EnvironmentMap, CorruptFilesNameTheFile) {
  std::string hdr = writeBytes("garbage.hdr", std::string(300, 'x'));
  expectError(loadEnvironmentMap(hdr), hdr, "not a Radiance HDR");
  std::string exr = writeBytes("garbage.exr", std::string(300, 'x'));
  expectError(loadEnvironmentMap(exr), exr, "not an OpenEXR file");

  // A real EXR cut short: the last rows' pixel data is missing.
  std::string whole = writeExrFile("whole.exr", 64, 64, std::vector<float>(3 * 64 * 64, 0.5f));
  std::ifstream in(whole, std::ios::binary);
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::string cut = writeBytes("truncated.exr", bytes.substr(0, bytes.size() - 200));
  expectError(loadEnvironmentMap(cut), cut, "cannot decode the OpenEXR file");

  // An 8-bit PNG under a .hdr name: stbi_loadf would gamma-decode it, so it is refused.
  std::string ldr = (outputDir("environment_map") / "ldr.hdr").string();
  unsigned char px[12] = {255, 0, 0, 0, 255, 0, 0, 0, 255, 9, 9, 9};
  ASSERT_TRUE(stbi_write_png(ldr.c_str(), 2, 2, 3, px, 6));
  expectError(loadEnvironmentMap(ldr), ldr, "not a Radiance HDR");

  // A Radiance header that declares no texels.
  std::string empty = writeBytes("empty.hdr", "#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n-Y 0 +X 0\n");
  auto r = loadEnvironmentMap(empty);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find(empty), std::string::npos) << r.error().message;
}

TEST(EnvironmentMap, OversizedMapIsRefusedBeforeDecoding) {
  std::string path = writeExrFile("wide.exr", 16385, 1, std::vector<float>(3 * 16385, 1.0f));
  expectError(loadEnvironmentMap(path), path,
              "16385 x 1 texels, larger than the limit 16384 x 8192");
}

// ---- GPU flattening -----------------------------------------------------------------------

// A strongly non-uniform 16 x 8 map: a gradient, a sun 1e4 times brighter, a black row, and black
// texels beside bright ones.
EnvironmentMap testMap() {
  EnvironmentMap m{16, 8, std::vector<glm::vec3>(16 * 8)};
  for (uint32_t y = 0; y < 8; ++y) {
    for (uint32_t x = 0; x < 16; ++x) {
      m.texels[y * 16 + x] = glm::vec3(0.1f + 0.05f * x, 0.2f + 0.1f * y, 0.3f);
    }
  }
  m.texels[2 * 16 + 5] = glm::vec3(3e3f, 2.5e3f, 2e3f);                    // the sun
  for (uint32_t x = 0; x < 16; ++x) m.texels[6 * 16 + x] = glm::vec3(0.0f);  // a black row
  m.texels[3 * 16 + 0] = m.texels[3 * 16 + 9] = glm::vec3(0.0f);             // black texels
  m.texels[4 * 16 + 7] = glm::vec3(0.0f, 0.0f, 1e-3f);                     // blue only
  return m;
}

// Checks a CDF of n + 1 entries: exactly 0 and 1 at the ends, strictly increasing.
void expectCdf(const float* cdf, uint32_t n, const std::string& what) {
  EXPECT_EQ(cdf[0], 0.0f) << what;
  EXPECT_EQ(cdf[n], 1.0f) << what;
  for (uint32_t k = 0; k < n; ++k) EXPECT_LT(cdf[k], cdf[k + 1]) << what << " step " << k;
}

TEST(EnvironmentGpuData, LayoutOfTexelsAndCdfs) {
  EnvironmentMap m = testMap();
  EnvironmentGpuData d = makeEnvironmentGpuData(m, glm::vec3(2.0f, 1.0f, 0.5f), 0.25f);
  EXPECT_EQ(d.params.kind, gpu::ENV_MAP);
  EXPECT_EQ(d.params.width, 16u);
  EXPECT_EQ(d.params.height, 8u);
  EXPECT_EQ(d.params.rotationRadians, 0.25f);
  EXPECT_EQ(d.params.radiance, glm::vec3(2.0f, 1.0f, 0.5f));
  EXPECT_EQ(d.texels, m.texels);  // unscaled; the shader multiplies
  ASSERT_EQ(d.cdf.size(), size_t(8 + 1) + 8 * (16 + 1));
  expectCdf(d.cdf.data(), 8, "marginal");
  for (uint32_t y = 0; y < 8; ++y) {
    expectCdf(&d.cdf[9 + y * 17], 16, "row " + std::to_string(y));
  }
}

// The probabilities the float CDFs give against the documented weights, recomputed here in double.
// Each stored entry is the double value rounded to float, so a step is off by at most one ulp of
// [0.5, 1): 2^-24 absolute (a proven bound, not a measured one).
void expectDocumentedWeights(const EnvironmentMap& m, glm::dvec3 scale) {
  EnvironmentGpuData d = makeEnvironmentGpuData(m, glm::vec3(scale), 0.0f);
  const uint32_t W = m.width, H = m.height;
  const double eps = 1.0 / 64.0;
  std::vector<double> lum(W * H);
  double total = 0.0;
  for (size_t i = 0; i < lum.size(); ++i) {
    glm::dvec3 c = scale * glm::dvec3(m.texels[i]);
    lum[i] = 0.2126 * c.r + 0.7152 * c.g + 0.0722 * c.b;
    total += lum[i];
  }
  if (total == 0.0) lum.assign(lum.size(), 1.0);
  // The cell average of the bilinear luminance: weights 9/16 (itself), 3/32 (the four beside),
  // 1/64 (the four corners), u wrapping, v clamped.
  std::vector<double> avg(W * H, 0.0);
  for (uint32_t y = 0; y < H; ++y) {
    for (uint32_t x = 0; x < W; ++x) {
      for (int dy = -1; dy <= 1; ++dy) {
        for (int dx = -1; dx <= 1; ++dx) {
          int yy = std::clamp(int(y) + dy, 0, int(H) - 1), xx = (int(x) + dx + int(W)) % int(W);
          double k = (dx == 0 ? 0.75 : 0.125) * (dy == 0 ? 0.75 : 0.125);
          avg[y * W + x] += k * lum[yy * W + xx];
        }
      }
    }
  }
  lum = avg;
  std::vector<double> rows(H);
  double worst = 0.0, smallestStep = 1.0;
  for (uint32_t y = 0; y < H; ++y) {
    double sum = 0.0;
    for (uint32_t x = 0; x < W; ++x) sum += lum[y * W + x];
    rows[y] = std::sin(std::numbers::pi * (y + 0.5) / H) * sum;
    for (uint32_t x = 0; x < W; ++x) {
      double wgt = sum > 0.0 ? lum[y * W + x] + eps * sum / W : 1.0;
      double norm = sum > 0.0 ? sum * (1.0 + eps) : double(W);
      const float* row = &d.cdf[H + 1 + y * (W + 1)];
      double step = double(row[x + 1]) - double(row[x]);
      worst = std::max(worst, std::abs(step - wgt / norm));
      smallestStep = std::min(smallestStep, step);
    }
  }
  double mean = 0.0;
  for (double r : rows) mean += r / H;
  for (uint32_t y = 0; y < H; ++y) {
    double step = double(d.cdf[y + 1]) - double(d.cdf[y]);
    worst = std::max(worst, std::abs(step - (rows[y] + eps * mean) / (mean * H * (1.0 + eps))));
  }
  std::printf("[environment] %ux%u map: worst step error %.2e (bound 2^-24 = 5.96e-8), smallest "
              "conditional step %.3e (floor gives >= %.3e)\n",
              W, H, worst, smallestStep, eps / ((1.0 + eps) * W));
  EXPECT_LE(worst, std::ldexp(1.0, -24));
  EXPECT_GE(smallestStep, eps / ((1.0 + eps) * W) - std::ldexp(1.0, -24));
}

TEST(EnvironmentGpuData, ProbabilitiesAreTheDocumentedWeights) {
  expectDocumentedWeights(testMap(), glm::dvec3(1.0));
  expectDocumentedWeights(testMap(), glm::dvec3(0.0, 0.0, 3.0));  // scale enters the luminance
  // Black everywhere: sampled as luminance 1 (marginal ~ sin(theta), conditionals uniform).
  expectDocumentedWeights(EnvironmentMap{7, 5, std::vector<glm::vec3>(35, glm::vec3(0.0f))},
                          glm::dvec3(1.0));
  expectDocumentedWeights(testMap(), glm::dvec3(0.0));
}

TEST(EnvironmentGpuData, WidestMapKeepsEveryStepAboveFloatResolution) {
  // 16384 x 2 with one texel per row 1e30 times brighter than the rest: without the floor the dim
  // texels' steps would round to 0. makeEnvironmentGpuData CURTAIN_CHECKs every step > 0 itself.
  EnvironmentMap m{kEnvironmentMaxWidth, 2,
                   std::vector<glm::vec3>(size_t(kEnvironmentMaxWidth) * 2, glm::vec3(1e-20f))};
  m.texels[100] = m.texels[kEnvironmentMaxWidth + 7] = glm::vec3(1e10f);
  expectDocumentedWeights(m, glm::dvec3(1.0));
}

TEST(EnvironmentGpuData, ConstantAndNoneHavePlaceholderBuffers) {
  EnvironmentGpuData c = makeConstantEnvironmentGpuData(glm::vec3(1.0f));
  EXPECT_EQ(c.params.kind, gpu::ENV_CONSTANT);
  EXPECT_EQ(c.params.radiance, glm::vec3(1.0f));
  EXPECT_EQ(c.params.width, 0u);
  EXPECT_EQ(c.texels.size(), 1u);
  EXPECT_EQ(c.cdf, (std::vector<float>{0.0f, 1.0f}));
  EnvironmentGpuData n = makeNoEnvironmentGpuData();
  EXPECT_EQ(n.params.kind, gpu::ENV_NONE);
  EXPECT_EQ(n.params.radiance, glm::vec3(0.0f));
  EXPECT_EQ(n.texels.size(), 1u);
  EXPECT_EQ(n.cdf.size(), 2u);
}

}  // namespace
}  // namespace curtain::test
