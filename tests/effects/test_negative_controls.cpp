// Negative controls (design.md §4, issue 17): each image-comparison family run against a renderer
// given a scene with one known fault (support/fault_injection.h) while the oracle renders the
// original, with the very bounds that family's tests use. Each control passes unfaulted and must
// fail faulted; the figures print so that the margin between the two is visible.
//   - Whitted images (tests/gpu/test_image_vs_oracle.cpp, DefaultScene: 160x120, 4 spp, bounds 2
//     pixels, 0.02, 4e-7): an albedo 1% off on one material, a light 2% too bright.
//   - distribution effects (tests/effects/test_gpu_vs_oracle.cpp, RectangleLight: 64x48, 8 spp,
//     bounds 2, 0.02, 1.5e-7): the area light 2% too bright, the floor's albedo 1% off.
//   - textures (tests/effects/test_textured_gltf.cpp, BoxTextured: 48x36, 2 spp, bounds 2, 0.02,
//     6e-7): the base-colour texture read one row off.
#include <gtest/gtest.h>

#include <cstdio>

#include "../gpu/gpu_fixture.h"
#include "core/default_scene.h"
#include "core/scene_loader.h"
#include "effect_scenes.h"
#include "render_support.h"
#include "support/fault_injection.h"
#include "support/test_support.h"

namespace curtain::test {
namespace {

class NegativeControls : public GpuTest {
 protected:
  // The oracle's image of `reference` against the GPU's of `reference` and of `faulted`, with the
  // same options and sample tables; expects the first within `bounds` and the second not.
  void control(const Scene& reference, const Scene& faulted, const std::string& name,
               const RenderOptions& ro, uint32_t spp, uint32_t perDispatch,
               const ImageBounds& bounds) {
    GpuRender clean = renderGpu(ctx(), reference, ro, spp, perDispatch);
    GpuRender broken = renderGpu(ctx(), faulted, ro, spp, perDispatch);
    ASSERT_FALSE(clean.image.pixels.empty() || broken.image.pixels.empty());
    oracle::TraceOptions to;
    to.maxDepth = ro.maxDepth;
    to.minContribution = ro.minContribution;
    auto ref =
        oracle::renderImage(reference, ro.width, ro.height, spp, clean.tables, ro.pixelFilter, to);
    ASSERT_TRUE(ref.ok()) << ref.error().message;
    const ImageDiff ok = compareImages(clean.image, ref.value());
    const ImageDiff bad = compareImages(broken.image, ref.value());
    std::printf("[negative control] %-40s unfaulted: %s\n", name.c_str(), describe(ok).c_str());
    std::printf("[negative control] %-40s faulted:   %s\n", name.c_str(), describe(bad).c_str());
    EXPECT_TRUE(withinBounds(ok, bounds)) << name << " (unfaulted)";
    EXPECT_FALSE(withinBounds(bad, bounds)) << name << ": the fault went unnoticed";
  }
};

RenderOptions options(uint32_t w, uint32_t h, uint32_t seed, uint32_t maxDepth) {
  RenderOptions ro;
  ro.width = w;
  ro.height = h;
  ro.seed = seed;
  ro.maxDepth = maxDepth;
  return ro;
}

// The Whitted scene's materials: 0 checker red, 1 checker yellow, 2 mirror, 3 glass.
TEST_F(NegativeControls, WhittedAlbedoOnePercentOff) {
  const Scene s = makeWhittedScene();
  control(s, fault::albedoOff(s, 1, 1.01f), "whitted: yellow checker albedo x1.01",
          options(160, 120, 1, 8), 4, 1, {2, 0.02, 4e-7});
}

TEST_F(NegativeControls, WhittedLightTwoPercentBright) {
  const Scene s = makeWhittedScene();
  control(s, fault::lightBrighter(s, 1, 1.02f), "whitted: light 1 x1.02", options(160, 120, 1, 8),
          4, 1, {2, 0.02, 4e-7});
}

TEST_F(NegativeControls, AreaLightTwoPercentBright) {
  const Scene s = softShadowScene(gpu::LIGHT_RECTANGLE);
  control(s, fault::lightBrighter(s, 0, 1.02f), "rectangle light x1.02", options(64, 48, 3, 4), 8,
          4, {2, 0.02, 1.5e-7});
}

TEST_F(NegativeControls, AreaLitAlbedoOnePercentOff) {
  const Scene s = softShadowScene(gpu::LIGHT_RECTANGLE);
  control(s, fault::albedoOff(s, 0, 1.01f), "rectangle light: material 0 albedo x1.01",
          options(64, 48, 3, 4), 8, 4, {2, 0.02, 1.5e-7});
}

TEST_F(NegativeControls, TextureRowOffByOne) {
  const auto path = sharedScene("gltf/BoxTextured/glTF-Binary/BoxTextured.glb");
  CURTAIN_REQUIRE_SHARED_SCENE(path);
  Result<Scene> loaded = loadScene(path);
  ASSERT_TRUE(loaded.ok()) << loaded.error().message;
  Scene& s = loaded.value();
  ASSERT_FALSE(s.textures.empty());
  applyDefaultEnvironment(s);
  control(s, fault::textureRowOffByOne(s, 0), "BoxTextured: texture 0 one row off",
          options(48, 36, 7, 3), 2, 2, {2, 0.02, 6e-7});
}

}  // namespace
}  // namespace curtain::test
