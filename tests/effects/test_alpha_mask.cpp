// glTF alphaMode MASK (docs/textures.md, "Alpha"): the trace kernel and the oracle cut the same
// texels away, for camera and shadow rays, on the Khronos AlphaBlendModeTest model (its MASK
// materials, with textures and cutoffs 0.25 to 0.75, beside OPAQUE and BLEND ones). Bounds as in
// test_textured_gltf.cpp, set from the figures printed here. And the check can fail: the same GPU
// render with the masks read as OPAQUE differs from the oracle's image in many pixels.
#include <gtest/gtest.h>

#include <cstdio>

#include "../gpu/gpu_fixture.h"
#include "core/feature_set.h"
#include "core/scene_loader.h"
#include "render_support.h"
#include "support/test_support.h"

namespace curtain::test {
namespace {

constexpr const char* kModel = "gltf/AlphaBlendModeTest/glTF-Binary/AlphaBlendModeTest.glb";

class AlphaMask : public GpuTest {};

TEST_F(AlphaMask, GpuAgreesWithTheOracleAndTheMaskMatters) {
  const auto path = sharedScene(kModel);
  CURTAIN_REQUIRE_SHARED_SCENE(path);
  Result<Scene> loaded = loadScene(path);
  ASSERT_TRUE(loaded.ok()) << loaded.error().message;
  Scene& scene = loaded.value();
  size_t masks = 0;
  for (const MaterialTextures& mt : scene.materialTextures) {
    masks += mt.alphaMode == gpu::ALPHA_MODE_MASK;
  }
  ASSERT_GT(masks, 0u);
  EXPECT_TRUE(analyzeScene(scene, 3).has(gpu::FEATURE_ALPHA_MASK));
  applyDefaultEnvironment(scene);
  RenderOptions ro;
  ro.width = 96;
  ro.height = 48;
  ro.maxDepth = 3;
  ro.seed = 7;
  const uint32_t spp = 2;
  GpuRender gpu = renderGpu(ctx(), scene, ro, spp, 2);
  ASSERT_FALSE(gpu.image.pixels.empty());
  oracle::TraceOptions to;
  to.maxDepth = ro.maxDepth;
  to.minContribution = ro.minContribution;
  auto ref = oracle::renderImage(scene, ro.width, ro.height, spp, gpu.tables, gpu::FILTER_BOX, to);
  ASSERT_TRUE(ref.ok()) << ref.error().message;
  ImageDiff d = compareImages(gpu.image, ref.value());
  std::printf("[alpha] %zu MASK materials, %ux%u %u spp: %s\n", masks, ro.width, ro.height, spp,
              describe(d).c_str());
  saveImage("alpha_mask", "AlphaBlendModeTest_gpu", gpu.image);
  saveImage("alpha_mask", "AlphaBlendModeTest_oracle", toLinear(ref.value()));
  // Measured on lavapipe: 0 of 4608 pixels diverged (> 1e-3), mean |diff| 1.9e-8; bounds as for
  // the other textured models (2 pixels, summed error 0.02, mean 6e-7).
  EXPECT_TRUE(withinBounds(d, {2, 0.02, 6e-7}));

  Scene opaque = scene;
  for (MaterialTextures& mt : opaque.materialTextures) {
    if (mt.alphaMode == gpu::ALPHA_MODE_MASK) mt.alphaMode = gpu::ALPHA_MODE_OPAQUE;
  }
  EXPECT_FALSE(analyzeScene(opaque, 3).has(gpu::FEATURE_ALPHA_MASK));
  GpuRender unmasked = renderGpu(ctx(), opaque, ro, spp, 2);
  ImageDiff u = compareImages(unmasked.image, ref.value());
  std::printf("[alpha] masks read as OPAQUE: %.1f%% of the pixels off by > 1e-3\n",
              100.0 * u.fractionDiverged());
  // Measured 3.4% (157 pixels: the three cut-away bands); bound 1.5%.
  EXPECT_GT(u.fractionDiverged(), 0.015);
}

// A scene without MASK materials keeps FEATURE_ALPHA_MASK out of its variant.
TEST(AlphaMaskFeature, AbsentWithoutMaskMaterials) {
  const auto path = sharedScene("gltf/BoxTextured/glTF-Binary/BoxTextured.glb");
  CURTAIN_REQUIRE_SHARED_SCENE(path);
  Result<Scene> loaded = loadScene(path);
  ASSERT_TRUE(loaded.ok()) << loaded.error().message;
  EXPECT_FALSE(analyzeScene(loaded.value(), 3).has(gpu::FEATURE_ALPHA_MASK));
}

}  // namespace
}  // namespace curtain::test
