// Texture mip levels and the GPU layout (core/texture/texture_gpu.h): level sizes including odd
// and non-square ones, box-filter values on small known images, averaging in linear space for
// sRGB textures, texel packing and sharing, slot transforms, and the limits' exact messages.
#include <gtest/gtest.h>

#include <cmath>

#include "core/texture/texture_gpu.h"

namespace curtain {
namespace {

Texture makeTexture(uint32_t w, uint32_t h, std::vector<uint8_t> rgba, bool srgb,
                    uint32_t mipmap = gpu::TEXTURE_MIPMAP_LINEAR) {
  Texture t;
  t.name = "test";
  t.width = w;
  t.height = h;
  t.rgba = std::move(rgba);
  t.srgb = srgb;
  t.sampler.mipmap = mipmap;
  return t;
}

// A w x h texture whose every channel of texel (x, y) is `value(x, y)`.
template <typename F>
Texture filled(uint32_t w, uint32_t h, bool srgb, F value) {
  std::vector<uint8_t> rgba;
  for (uint32_t y = 0; y < h; ++y) {
    for (uint32_t x = 0; x < w; ++x) {
      for (int c = 0; c < 4; ++c) rgba.push_back(uint8_t(value(x, y)));
    }
  }
  return makeTexture(w, h, rgba, srgb);
}

TEST(TextureMips, LevelCountsAndSizes) {
  EXPECT_EQ(fullMipLevelCount(1, 1), 1u);
  EXPECT_EQ(fullMipLevelCount(256, 256), 9u);
  EXPECT_EQ(fullMipLevelCount(5, 3), 3u);    // 5x3, 2x1, 1x1
  EXPECT_EQ(fullMipLevelCount(1, 16), 5u);
  EXPECT_EQ(fullMipLevelCount(16384, 1), 15u);
  std::vector<TextureLevel> levels = makeMipLevels(filled(5, 3, false, [](auto, auto) { return 7; }));
  ASSERT_EQ(levels.size(), 3u);
  EXPECT_EQ(levels[1].width, 2u);
  EXPECT_EQ(levels[1].height, 1u);
  EXPECT_EQ(levels[2].width, 1u);
  EXPECT_EQ(levels[2].height, 1u);
  for (const TextureLevel& l : levels) {
    EXPECT_EQ(l.rgba.size(), size_t(l.width) * l.height * 4);
    for (uint8_t b : l.rgba) EXPECT_EQ(b, 7);  // a constant image stays constant
  }
  // No mipmaps: level 0 alone.
  Texture plain = filled(4, 4, false, [](auto, auto) { return 1; });
  plain.sampler.mipmap = gpu::TEXTURE_MIPMAP_NONE;
  EXPECT_EQ(makeMipLevels(plain).size(), 1u);
}

TEST(TextureMips, EvenSizeIsTheTwoByTwoBox) {
  // 4 x 2 linear data: level 1 is 2 x 1, each the mean of a 2 x 2 block.
  const uint8_t v[2][4] = {{0, 10, 100, 200}, {20, 30, 50, 51}};
  Texture t = filled(4, 2, false, [&](uint32_t x, uint32_t y) { return v[y][x]; });
  std::vector<TextureLevel> levels = makeMipLevels(t);
  ASSERT_EQ(levels.size(), 3u);
  EXPECT_EQ(levels[1].rgba[0], 15);   // (0 + 10 + 20 + 30) / 4
  EXPECT_EQ(levels[1].rgba[4], 100);  // (100 + 200 + 50 + 51) / 4 = 100.25
  // Level 2 from level 1's unquantised values: (15 + 100.25) / 2 = 57.6 -> 58.
  EXPECT_EQ(levels[2].rgba[0], 58);
}

TEST(TextureMips, OddSizeWeighsEveryTexelByOverlap) {
  // 3 x 1 -> 1 x 1: one destination texel covers all three source texels, weights 1/3 each.
  Texture t = makeTexture(3, 1, {30, 30, 30, 30, 60, 60, 60, 60, 240, 240, 240, 240}, false);
  std::vector<TextureLevel> levels = makeMipLevels(t);
  ASSERT_EQ(levels.size(), 2u);
  EXPECT_EQ(levels[1].rgba[0], 110);  // (30 + 60 + 240) / 3
  // 5 x 1 -> 2 x 1: texel 0 covers [0, 2.5): weights 1, 1, 0.5 over 2.5.
  Texture five = makeTexture(5, 1, {}, false);
  for (uint8_t b : {0, 50, 100, 150, 200}) five.rgba.insert(five.rgba.end(), {b, b, b, b});
  levels = makeMipLevels(five);
  ASSERT_GE(levels.size(), 2u);
  EXPECT_EQ(levels[1].rgba[0], 40);   // (0 + 50 + 0.5 * 100) / 2.5
  EXPECT_EQ(levels[1].rgba[4], 160);  // (0.5 * 100 + 150 + 200) / 2.5
}

TEST(TextureMips, SrgbTexturesAverageInLinear) {
  // Black and white sRGB texels average to linear 0.5, which encodes as 0.735357 -> byte 188,
  // not the 128 of averaging the encoded bytes. Alpha (0 and 255) averages linearly to 128.
  Texture t = makeTexture(2, 1, {0, 0, 0, 0, 255, 255, 255, 255}, true);
  std::vector<TextureLevel> levels = makeMipLevels(t);
  ASSERT_EQ(levels.size(), 2u);
  const double expected = linearToSrgbExact(0.5) * 255.0;
  EXPECT_NEAR(expected, 187.516, 1e-3);
  EXPECT_EQ(levels[1].rgba, (std::vector<uint8_t>{188, 188, 188, 128}));
  // The same bytes as linear data average to 127.5 -> 128.
  t.srgb = false;
  EXPECT_EQ(makeMipLevels(t)[1].rgba, (std::vector<uint8_t>{128, 128, 128, 128}));
}

TEST(TextureMips, SrgbCurveRoundTrips) {
  for (int b = 0; b < 256; ++b) {
    const double c = b / 255.0;
    EXPECT_NEAR(linearToSrgbExact(srgbToLinear(c)), c, 1e-12) << b;  // measured < 2e-16
  }
  EXPECT_DOUBLE_EQ(srgbToLinear(0.04045), 0.04045 / 12.92);
}

TEST(TextureGpuData, LayoutPackingAndSharing) {
  Scene scene;
  scene.source = "scene.gltf";
  scene.textures.push_back(makeTexture(2, 2, {1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16},
                                       false));
  Texture clamp = scene.textures[0];
  clamp.sampler.wrapS = gpu::TEXTURE_WRAP_CLAMP_TO_EDGE;
  clamp.sampler.wrapT = gpu::TEXTURE_WRAP_MIRRORED_REPEAT;
  clamp.sampler.magFilter = gpu::TEXTURE_FILTER_NEAREST;
  scene.textures.push_back(clamp);  // same texels, other sampler: shares them
  Texture single = makeTexture(3, 1, std::vector<uint8_t>(12, 9), true, gpu::TEXTURE_MIPMAP_NONE);
  scene.textures.push_back(single);
  Result<TextureGpuData> data = makeTextureGpuData(scene);
  ASSERT_TRUE(data.ok()) << data.error().message;
  ASSERT_EQ(data->infos.size(), 3u);
  EXPECT_EQ(data->infos[0].firstTexel, 0u);
  EXPECT_EQ(data->infos[0].levels, 2u);
  EXPECT_EQ(data->infos[1].firstTexel, 0u);
  EXPECT_EQ(data->infos[2].firstTexel, 5u);  // 2x2 + 1x1
  EXPECT_EQ(data->infos[2].levels, 1u);
  EXPECT_EQ(data->texelCount(), 8u);
  EXPECT_EQ(data->texels[0], 0x04030201u);  // R | G << 8 | B << 16 | A << 24
  EXPECT_EQ(data->infos[0].flags, gpu::TEXTURE_MAG_LINEAR | gpu::TEXTURE_MIN_LINEAR |
                                      (gpu::TEXTURE_MIPMAP_LINEAR << gpu::TEXTURE_MIPMAP_SHIFT));
  EXPECT_EQ(data->infos[1].flags,
            (gpu::TEXTURE_WRAP_CLAMP_TO_EDGE << gpu::TEXTURE_WRAP_S_SHIFT) |
                (gpu::TEXTURE_WRAP_MIRRORED_REPEAT << gpu::TEXTURE_WRAP_T_SHIFT) |
                gpu::TEXTURE_MIN_LINEAR | (gpu::TEXTURE_MIPMAP_LINEAR << gpu::TEXTURE_MIPMAP_SHIFT));
  EXPECT_EQ(data->infos[2].flags, gpu::TEXTURE_MAG_LINEAR | gpu::TEXTURE_MIN_LINEAR | gpu::TEXTURE_SRGB);
  EXPECT_TRUE(data->materials.empty());
}

TEST(TextureGpuData, MaterialSlotsAndTransform) {
  Scene scene;
  scene.source = "scene.gltf";
  scene.textures.push_back(makeTexture(1, 1, {1, 2, 3, 4}, true));
  scene.materials.resize(3);
  scene.materialNames = {"a", "b", "c"};
  MaterialTextures mt;
  mt.emissive.texture = 0;
  mt.emissive.texCoord = 1;
  mt.emissive.offset = glm::vec2(0.0f, 1.0f);
  mt.emissive.rotation = 1.57079632679f;
  mt.emissive.scale = glm::vec2(0.5f);
  mt.alphaMode = gpu::ALPHA_MODE_MASK;
  mt.alphaCutoff = 0.25f;
  mt.doubleSided = true;
  scene.materialTextures = {MaterialTextures{}, mt};  // shorter than materials: "c" has none
  Result<TextureGpuData> data = makeTextureGpuData(scene);
  ASSERT_TRUE(data.ok()) << data.error().message;
  ASSERT_EQ(data->materials.size(), 3u);
  for (const gpu::TextureSlot& s : data->materials[0].slots) EXPECT_EQ(s.texture, gpu::INVALID_INDEX);
  for (const gpu::TextureSlot& s : data->materials[2].slots) EXPECT_EQ(s.texture, gpu::INVALID_INDEX);
  const gpu::TextureSlot& e = data->materials[1].slots[gpu::TEXTURE_SLOT_EMISSIVE];
  EXPECT_EQ(e.texture, 0u);
  EXPECT_EQ(e.texCoord, 1u);
  // KHR_texture_transform's example (lower-left quadrant, rotated 90 degrees): uv' = (v / 2,
  // 1 - u / 2). Measured error 2e-8 (float cos of pi/2), bound 1e-6.
  auto apply = [&](glm::vec2 uv) {
    glm::vec3 h(uv, 1.0f);
    return glm::vec2(glm::dot(e.transformRow0, h), glm::dot(e.transformRow1, h));
  };
  for (glm::vec2 uv : {glm::vec2(0, 0), glm::vec2(1, 0), glm::vec2(0, 1), glm::vec2(1, 1)}) {
    const glm::vec2 got = apply(uv);
    EXPECT_NEAR(got.x, uv.y / 2.0f, 1e-6f);
    EXPECT_NEAR(got.y, 1.0f - uv.x / 2.0f, 1e-6f);
  }
  EXPECT_EQ(data->materials[1].alphaMode, gpu::ALPHA_MODE_MASK);
  EXPECT_FLOAT_EQ(data->materials[1].alphaCutoff, 0.25f);
  EXPECT_EQ(data->materials[1].flags, gpu::MATERIAL_TEXTURES_DOUBLE_SIDED);
}

TEST(TextureGpuData, LimitsAndBadReferencesAreErrors) {
  Scene scene;
  scene.source = "/some/dir/big.gltf";
  Texture big = makeTexture(16385, 1, {}, false);
  big.name = "huge.png";
  scene.textures.push_back(big);
  Result<TextureGpuData> data = makeTextureGpuData(scene);
  ASSERT_FALSE(data.ok());
  EXPECT_EQ(data.error().message,
            "big.gltf: texture 0 'huge.png': size 16385 x 1 is outside 1 .. 16384 per side");

  scene.textures[0] = makeTexture(2, 1, {1, 2, 3}, false);
  data = makeTextureGpuData(scene);
  ASSERT_FALSE(data.ok());
  EXPECT_EQ(data.error().message, "big.gltf: texture 0 'test': has 3 bytes, expected 4 * 2 * 1");

  scene.textures[0] = makeTexture(1, 1, {1, 2, 3, 4}, false);
  scene.materials.resize(1);
  scene.materialNames = {"Metal"};
  scene.materialTextures.resize(1);
  scene.materialTextures[0].normal.texture = 4;
  data = makeTextureGpuData(scene);
  ASSERT_FALSE(data.ok());
  EXPECT_EQ(data.error().message,
            "big.gltf: material 0 'Metal': normalTexture: texture 4 is out of range (1 textures)");
  scene.materialTextures[0].normal.texture = 0;
  scene.materialTextures[0].normal.texCoord = 2;
  data = makeTextureGpuData(scene);
  ASSERT_FALSE(data.ok());
  EXPECT_EQ(data.error().message, "big.gltf: material 0 'Metal': normalTexture: TEXCOORD_2 is not "
                                  "supported (only TEXCOORD_0 and TEXCOORD_1)");
}

}  // namespace
}  // namespace curtain
