// Textured glTF samples under the default sky (docs/textures.md, docs/environment.md), rendered by
// the trace kernel and by the oracle with the same samples: base colour, metallic-roughness,
// emissive and transmission textures, TEXCOORD_1, KHR_texture_transform, wrap modes, COLOR_0, and
// the ray-cone level of detail. The bounds are those of test_gpu_vs_oracle.cpp
// (support/image_compare.h): measured on lavapipe 0 pixels diverged (> 1e-3) on every model, bound
// 2 pixels with a summed error of 0.02; mean |diff| over all pixels measured 5.6e-8 (BoxTextured),
// 7.0e-9 (Duck), 2.3e-8 (TextureSettingsTest), 2.8e-8 (MultiUVTest), 1.2e-8 (BoxVertexColors),
// 1.1e-8 (VertexColorTest), 2.3e-8 (AlphaBlendModeTest), 5.4e-8 (GlassBrokenWindow), bound 6e-7
// (about 10x the largest). And the comparison can fail: the same GPU render with the textures and
// vertex colours left out must differ from the oracle's image in many pixels.
#include <gtest/gtest.h>

#include <cstdio>

#include "../gpu/gpu_fixture.h"
#include "core/scene_loader.h"
#include "render_support.h"
#include "support/test_support.h"

namespace curtain::test {
namespace {

class TexturedGltf : public GpuTest {
 protected:
  void check(const std::string& relative, uint32_t w, uint32_t h) {
    const auto path = sharedScene(relative);
    CURTAIN_REQUIRE_SHARED_SCENE(path);
    Result<Scene> loaded = loadScene(path);
    ASSERT_TRUE(loaded.ok()) << loaded.error().message;
    Scene& scene = loaded.value();
    ASSERT_FALSE(scene.textures.empty() && scene.meshes[0].colors.empty()) << relative;
    applyDefaultEnvironment(scene);
    RenderOptions ro;
    ro.width = w;
    ro.height = h;
    ro.maxDepth = 3;
    ro.seed = 7;
    const uint32_t spp = 2;
    GpuRender gpu = renderGpu(ctx(), scene, ro, spp, 2);
    ASSERT_FALSE(gpu.image.pixels.empty());
    oracle::TraceOptions to;
    to.maxDepth = ro.maxDepth;
    to.minContribution = ro.minContribution;
    auto ref = oracle::renderImage(scene, w, h, spp, gpu.tables, gpu::FILTER_BOX, to);
    ASSERT_TRUE(ref.ok()) << ref.error().message;
    ImageDiff d = compareImages(gpu.image, ref.value());
    std::printf("[textures] %-58s %ux%u %u spp: %s\n", relative.c_str(), w, h, spp,
                describe(d).c_str());
    const std::string name = path.stem().string();
    saveImage("textured_gltf", name + "_gpu", gpu.image);
    saveImage("textured_gltf", name + "_oracle", toLinear(ref.value()));
    EXPECT_TRUE(withinBounds(d, {2, 0.02, 6e-7})) << relative;
    {
      Scene plain = scene;
      plain.textures.clear();
      plain.materialTextures.clear();
      for (Mesh& mesh : plain.meshes) mesh.colors.clear();
      GpuRender untextured = renderGpu(ctx(), plain, ro, spp, 2);
      ImageDiff u = compareImages(untextured.image, ref.value());
      std::printf("[textures] %-58s without textures and colours: %.1f%% pixels off by > 1e-3\n",
                  relative.c_str(), 100.0 * u.fractionDiverged());
      // Measured 37.2% (BoxTextured), 6.0% (Duck: every duck pixel, the duck is small here),
      // 12.7%, 15.9%, 26.9% (BoxVertexColors), 33.2%, 16.3%, 23.4%: bound 3%.
      EXPECT_GT(u.fractionDiverged(), 0.03) << relative;
    }
    bool normalMaps = false;
    for (const MaterialTextures& mt : scene.materialTextures) normalMaps |= mt.normal.present();
    if (normalMaps) {
      Scene flat = scene;
      for (MaterialTextures& mt : flat.materialTextures) mt.normal = TextureRef{};
      GpuRender unbumped = renderGpu(ctx(), flat, ro, spp, 2);
      ImageDiff u = compareImages(unbumped.image, ref.value());
      std::printf("[textures] %-58s without its normal textures: %.1f%% pixels off by > 1e-3\n",
                  relative.c_str(), 100.0 * u.fractionDiverged());
      // The maps are subtle at 48x36: measured 0.2% (AlphaBlendModeTest) and 0.7%
      // (GlassBrokenWindow) of the pixels, so the bound is 0.1% (2 pixels).
      EXPECT_GT(u.fractionDiverged(), 0.001) << relative;
    }
  }
};

TEST_F(TexturedGltf, BoxTextured) { check("gltf/BoxTextured/glTF-Binary/BoxTextured.glb", 48, 36); }
TEST_F(TexturedGltf, Duck) { check("gltf/Duck/glTF-Binary/Duck.glb", 48, 36); }
TEST_F(TexturedGltf, TextureSettings) {
  check("gltf/TextureSettingsTest/glTF-Binary/TextureSettingsTest.glb", 64, 48);
}
TEST_F(TexturedGltf, MultiUv) { check("gltf/MultiUVTest/glTF-Binary/MultiUVTest.glb", 48, 36); }
TEST_F(TexturedGltf, VertexColorsAlone) {
  check("gltf/BoxVertexColors/glTF-Binary/BoxVertexColors.glb", 48, 36);
}
TEST_F(TexturedGltf, VertexColors) {
  check("gltf/VertexColorTest/glTF-Binary/VertexColorTest.glb", 48, 36);
}

// Normal textures: with TANGENT (AlphaBlendModeTest, whose alpha modes are rendered opaque by
// both) and with the frame derived from the uvs (GlassBrokenWindow, which has no TANGENT).
TEST_F(TexturedGltf, NormalMapWithTangents) {
  check("gltf/AlphaBlendModeTest/glTF-Binary/AlphaBlendModeTest.glb", 48, 36);
}
TEST_F(TexturedGltf, NormalMapWithoutTangents) {
  check("gltf/GlassBrokenWindow/glTF-Binary/GlassBrokenWindow.glb", 48, 36);
}

}  // namespace
}  // namespace curtain::test
