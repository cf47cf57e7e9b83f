// Device limits on image buffers (render/storage_limits.h): an environment map or texture too
// large for the device is refused before upload with a message naming the image, its size and
// the limit; one that fits passes. The limits are given, not the device's, so the messages are
// exact on every device.
#include <gtest/gtest.h>

#include <memory>

#include "render/storage_limits.h"

namespace curtain {
namespace {

Scene sceneWithMap(uint32_t w, uint32_t h) {
  Scene scene;
  scene.source = "big.json";
  auto map = std::make_shared<EnvironmentMap>();
  map->width = w;
  map->height = h;
  scene.environment.kind = gpu::ENV_MAP;
  scene.environment.source = "sky.exr";
  scene.environment.map = map;  // texels left empty: only the size is read
  return scene;
}

TEST(StorageLimits, EnvironmentMapOverTheRangeNamesItsSizeAndTheLimit) {
  // 1024 x 512 float RGB: 6291456 bytes.
  Status s = checkEnvironmentFits(sceneWithMap(1024, 512), 6291455);
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.error().message,
            "big.json: the environment map 'sky.exr' (1024 x 512, 6291456 bytes) is larger than "
            "this device's maxStorageBufferRange of 6291455 bytes");
  EXPECT_TRUE(checkEnvironmentFits(sceneWithMap(1024, 512), 6291456).ok());
}

TEST(StorageLimits, EnvironmentSamplingDistributionIsCheckedToo) {
  // 1 x 4: texels 48 bytes, CDFs (4 + 1) + 4 x 2 = 13 floats, 52 bytes.
  Status s = checkEnvironmentFits(sceneWithMap(1, 4), 50);
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.error().message,
            "big.json: the environment map 'sky.exr''s sampling distribution (1 x 4, 52 bytes) is "
            "larger than this device's maxStorageBufferRange of 50 bytes");
}

TEST(StorageLimits, ConstantEnvironmentAlwaysFits) {
  Scene scene;
  scene.environment.kind = gpu::ENV_CONSTANT;
  EXPECT_TRUE(checkEnvironmentFits(scene, 0).ok());
}

TEST(StorageLimits, TextureWithItsMipLevelsOverTheTexelLimit) {
  Scene scene;
  scene.source = "model.gltf";
  Texture t;
  t.name = "albedo.png";
  t.width = 8;
  t.height = 4;
  scene.textures.push_back(t);  // mipmapped: 32 + 8 + 2 + 1 = 43 texels
  Status s = checkTexturesFit(scene, 42);
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.error().message,
            "model.gltf: texture 0 'albedo.png' with its mip levels (8 x 4, 172 bytes) is larger "
            "than this device's maxTexelBufferElements (x 4 bytes) of 168 bytes");
  EXPECT_TRUE(checkTexturesFit(scene, 43).ok());
  scene.textures[0].sampler.mipmap = gpu::TEXTURE_MIPMAP_NONE;  // level 0 alone: 32 texels
  EXPECT_TRUE(checkTexturesFit(scene, 32).ok());
}

}  // namespace
}  // namespace curtain
