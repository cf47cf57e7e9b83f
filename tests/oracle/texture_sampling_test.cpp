// The oracle's texture sampler (host/oracle/texture_sampling.h) on small known images: each wrap
// mode at u = -0.25, 1.25, exactly 0 and 1; bilinear at texel centres returns the texel;
// trilinear at integer lods equals that level; sRGB decoding before filtering; and the ray-cone
// lod on a known quad.
#include <gtest/gtest.h>

#include <cmath>

#include "oracle/texture_sampling.h"

namespace curtain {
namespace {

// A 4 x 2 linear texture whose red channel is 10 * (x + 1) + 100 * y and green, blue, alpha 255.
Scene fourByTwo(uint32_t wrapS, uint32_t magFilter, uint32_t mipmap = gpu::TEXTURE_MIPMAP_LINEAR) {
  Scene scene;
  scene.source = "t.gltf";
  Texture t;
  t.name = "4x2";
  t.width = 4;
  t.height = 2;
  for (uint32_t y = 0; y < 2; ++y) {
    for (uint32_t x = 0; x < 4; ++x) {
      t.rgba.insert(t.rgba.end(), {uint8_t(10 * (x + 1) + 100 * y), 255, 255, 255});
    }
  }
  t.sampler.wrapS = wrapS;
  t.sampler.wrapT = gpu::TEXTURE_WRAP_CLAMP_TO_EDGE;
  t.sampler.magFilter = magFilter;
  t.sampler.minFilter = magFilter;
  t.sampler.mipmap = mipmap;
  scene.textures.push_back(t);
  return scene;
}

TextureGpuData gpuData(const Scene& scene) {
  Result<TextureGpuData> data = makeTextureGpuData(scene);
  EXPECT_TRUE(data.ok()) << data.error().message;
  return data.ok() ? std::move(data.value()) : TextureGpuData{};
}

// Red byte of a nearest sample at (u, row 0 centre).
int nearestRed(const TextureGpuData& data, double u) {
  return int(std::lround(oracle::sampleTexture(data, 0, {u, 0.25}, 0.0, false).r * 255.0));
}

TEST(OracleTextureSampling, WrapModesNearest) {
  // Columns 0..3 hold 10, 20, 30, 40. u = -0.25 is texel -1, u = 1.25 texel 5, u = 1 texel 4.
  const TextureGpuData repeat = gpuData(fourByTwo(gpu::TEXTURE_WRAP_REPEAT, gpu::TEXTURE_FILTER_NEAREST));
  EXPECT_EQ(nearestRed(repeat, -0.25), 40);
  EXPECT_EQ(nearestRed(repeat, 1.25), 20);
  EXPECT_EQ(nearestRed(repeat, 0.0), 10);
  EXPECT_EQ(nearestRed(repeat, 1.0), 10);
  const TextureGpuData clamp =
      gpuData(fourByTwo(gpu::TEXTURE_WRAP_CLAMP_TO_EDGE, gpu::TEXTURE_FILTER_NEAREST));
  EXPECT_EQ(nearestRed(clamp, -0.25), 10);
  EXPECT_EQ(nearestRed(clamp, 1.25), 40);
  EXPECT_EQ(nearestRed(clamp, 0.0), 10);
  EXPECT_EQ(nearestRed(clamp, 1.0), 40);
  const TextureGpuData mirror =
      gpuData(fourByTwo(gpu::TEXTURE_WRAP_MIRRORED_REPEAT, gpu::TEXTURE_FILTER_NEAREST));
  EXPECT_EQ(nearestRed(mirror, -0.25), 10);  // texel -1 mirrors to 0
  EXPECT_EQ(nearestRed(mirror, 1.25), 30);   // texel 5 mirrors to 2
  EXPECT_EQ(nearestRed(mirror, 0.0), 10);
  EXPECT_EQ(nearestRed(mirror, 1.0), 40);    // texel 4 mirrors to 3
  EXPECT_EQ(oracle::wrapTexel(-9, 4, gpu::TEXTURE_WRAP_MIRRORED_REPEAT), 0);  // -9 mod 8 = 7 -> 0
}

TEST(OracleTextureSampling, WrapModesBilinearAtTheEdge) {
  // Bilinear at u = 0 blends texel -1 and texel 0 half and half.
  auto red = [](const TextureGpuData& d, double u) {
    return oracle::sampleTexture(d, 0, {u, 0.25}, 0.0, false).r * 255.0;
  };
  const TextureGpuData repeat = gpuData(fourByTwo(gpu::TEXTURE_WRAP_REPEAT, gpu::TEXTURE_FILTER_LINEAR));
  const TextureGpuData clamp =
      gpuData(fourByTwo(gpu::TEXTURE_WRAP_CLAMP_TO_EDGE, gpu::TEXTURE_FILTER_LINEAR));
  const TextureGpuData mirror =
      gpuData(fourByTwo(gpu::TEXTURE_WRAP_MIRRORED_REPEAT, gpu::TEXTURE_FILTER_LINEAR));
  EXPECT_NEAR(red(repeat, 0.0), 25.0, 1e-9);  // (40 + 10) / 2; measured 0, bound 1e-9
  EXPECT_NEAR(red(clamp, 0.0), 10.0, 1e-9);
  EXPECT_NEAR(red(mirror, 0.0), 10.0, 1e-9);
  EXPECT_NEAR(red(repeat, 1.0), 25.0, 1e-9);
  EXPECT_NEAR(red(clamp, 1.0), 40.0, 1e-9);
  EXPECT_NEAR(red(mirror, 1.0), 40.0, 1e-9);
  // u = -0.25: x = -1.5, texels -2 and -1 half each.
  EXPECT_NEAR(red(repeat, -0.25), 35.0, 1e-9);  // (30 + 40) / 2
  EXPECT_NEAR(red(clamp, -0.25), 10.0, 1e-9);
  EXPECT_NEAR(red(mirror, -0.25), 15.0, 1e-9);  // (20 + 10) / 2
  // u = 1.25: x = 4.5, texels 4 and 5.
  EXPECT_NEAR(red(repeat, 1.25), 15.0, 1e-9);
  EXPECT_NEAR(red(clamp, 1.25), 40.0, 1e-9);
  EXPECT_NEAR(red(mirror, 1.25), 35.0, 1e-9);  // texels 3, 2
}

TEST(OracleTextureSampling, BilinearAtTexelCentresReturnsTheTexel) {
  const Scene scene = fourByTwo(gpu::TEXTURE_WRAP_REPEAT, gpu::TEXTURE_FILTER_LINEAR);
  const TextureGpuData data = gpuData(scene);
  for (uint32_t y = 0; y < 2; ++y) {
    for (uint32_t x = 0; x < 4; ++x) {
      const glm::dvec2 uv((x + 0.5) / 4.0, (y + 0.5) / 2.0);
      const glm::dvec4 c = oracle::sampleTexture(data, 0, uv, 0.0, false);
      // Measured 0 (exact weights 1 and 0), bound 1e-12.
      EXPECT_NEAR(c.r, scene.textures[0].rgba[4 * (y * 4 + x)] / 255.0, 1e-12);
      EXPECT_NEAR(c.a, 1.0, 1e-12);
    }
  }
}

TEST(OracleTextureSampling, TrilinearAtIntegerLodEqualsTheLevel) {
  const Scene scene = fourByTwo(gpu::TEXTURE_WRAP_REPEAT, gpu::TEXTURE_FILTER_LINEAR);
  const TextureGpuData data = gpuData(scene);
  ASSERT_EQ(data.infos[0].levels, 3u);
  const glm::dvec2 uv(0.3, 0.7);
  for (uint32_t k = 1; k < 3; ++k) {
    const glm::dvec4 tri = oracle::sampleTexture(data, 0, uv, double(k), false);
    const glm::dvec4 level = oracle::sampleTextureLevel(data, 0, k, uv, true, false);
    EXPECT_EQ(tri, level);
  }
  // lod above the last level clamps to it; half-way blends the two levels.
  EXPECT_EQ(oracle::sampleTexture(data, 0, uv, 9.0, false),
            oracle::sampleTextureLevel(data, 0, 2, uv, true, false));
  const glm::dvec4 mid = oracle::sampleTexture(data, 0, uv, 1.5, false);
  const glm::dvec4 expected = 0.5 * (oracle::sampleTextureLevel(data, 0, 1, uv, true, false) +
                                     oracle::sampleTextureLevel(data, 0, 2, uv, true, false));
  EXPECT_NEAR(mid.r, expected.r, 1e-15);  // measured 0, bound 1e-15
  // Level 1 of the 4 x 2 image is 2 x 1: red (10 + 20 + 110 + 120) / 4 = 65.
  EXPECT_NEAR(oracle::sampleTextureLevel(data, 0, 1, {0.25, 0.5}, true, false).r * 255.0, 65.0, 1e-9);
}

TEST(OracleTextureSampling, MipmapNearestRoundsTheLod) {
  const TextureGpuData data = gpuData(
      fourByTwo(gpu::TEXTURE_WRAP_REPEAT, gpu::TEXTURE_FILTER_NEAREST, gpu::TEXTURE_MIPMAP_NEAREST));
  const glm::dvec2 uv(0.1, 0.2);
  EXPECT_EQ(oracle::sampleTexture(data, 0, uv, 1.49, false),
            oracle::sampleTextureLevel(data, 0, 1, uv, false, false));
  EXPECT_EQ(oracle::sampleTexture(data, 0, uv, 1.5, false),
            oracle::sampleTextureLevel(data, 0, 2, uv, false, false));
}

TEST(OracleTextureSampling, SrgbDecodesBeforeFiltering) {
  Scene scene;
  Texture t;
  t.name = "bw";
  t.width = 2;
  t.height = 1;
  t.rgba = {0, 0, 0, 0, 255, 255, 255, 255};
  t.srgb = true;
  scene.textures.push_back(t);
  const TextureGpuData data = gpuData(scene);
  // Half-way between black and white: linear 0.5 (decode, then blend), not decode(0.5) = 0.214.
  const glm::dvec4 c = oracle::sampleTexture(data, 0, {0.5, 0.5}, 0.0, true);
  EXPECT_NEAR(c.r, 0.5, 1e-15);  // measured 0, bound 1e-15
  EXPECT_NEAR(c.a, 0.5, 1e-15);
  // A texel centre decodes with the exact curve: byte 128 -> 0.2158605.
  scene.textures[0].rgba = {128, 128, 128, 128, 0, 0, 0, 0};
  const TextureGpuData mid = gpuData(scene);
  EXPECT_NEAR(oracle::sampleTexture(mid, 0, {0.25, 0.5}, 0.0, true).r,
              std::pow((128.0 / 255.0 + 0.055) / 1.055, 2.4), 1e-15);
  EXPECT_NEAR(oracle::sampleTexture(mid, 0, {0.25, 0.5}, 0.0, true).a, 128.0 / 255.0, 1e-15);
}

TEST(OracleTextureSampling, RayConeLodOnAKnownQuad) {
  // A 2 x 2 quad in the z = 0 plane with uvs over [0, 1]^2, as two triangles, texture 256 x 256.
  // Texel area per triangle 256^2 / 2, world area 2: lodConstant = 0.5 log2(16384) = 7.
  const glm::dvec3 p0(0, 0, 0), p1(2, 0, 0), p2(2, 2, 0);
  const glm::dvec2 t0(0, 0), t1(1, 0), t2(1, 1);
  const double c = oracle::triangleLodConstant(p0, p1, p2, t0, t1, t2, 256, 256);
  EXPECT_NEAR(c, 7.0, 1e-12);  // measured 0, bound 1e-12
  // A cone 2/256 wide (one texel) seen head-on reads level 0; at 60 degrees from the normal
  // (|cos| = 1/2) level 1; twice as wide, level 1 head-on.
  const glm::dvec3 n(0, 0, 1);
  EXPECT_NEAR(oracle::rayConeLod(c, 2.0 / 256.0, glm::dvec3(0, 0, -1), n), 0.0, 1e-12);
  const glm::dvec3 slanted(std::sin(M_PI / 3), 0.0, -std::cos(M_PI / 3));
  EXPECT_NEAR(oracle::rayConeLod(c, 2.0 / 256.0, slanted, n), 1.0, 1e-12);
  EXPECT_NEAR(oracle::rayConeLod(c, 4.0 / 256.0, glm::dvec3(0, 0, -1), n), 1.0, 1e-12);
  // The uv orientation does not matter (the uv area is unsigned).
  EXPECT_NEAR(oracle::triangleLodConstant(p0, p1, p2, t0, t2, t1, 256, 256), 7.0, 1e-12);
}

}  // namespace
}  // namespace curtain
