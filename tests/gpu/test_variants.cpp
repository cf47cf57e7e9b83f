// Issue 5: the specialised kernel variant renders exactly what the full one renders, for every
// scene, and no scene ever gets a variant that lacks something it uses.
//
// Tolerance: bit-exact. Specialisation only removes branches whose condition is constant; the
// arithmetic that remains is the same SPIR-V in the same order, and lavapipe compiles it without
// fast-math, so every float op rounds identically.
#include <gtest/gtest.h>

#include <cstdio>

#include "core/default_scene.h"
#include "core/scene_loader.h"
#include "gpu_fixture.h"
#include "render/renderer.h"
#include "support/test_support.h"

namespace curtain::test {
namespace {

std::vector<std::pair<std::string, Scene>> variantScenes() {
  std::vector<std::pair<std::string, Scene>> scenes;
  scenes.emplace_back("built-in whitted", makeWhittedScene());
  for (const auto& entry : std::filesystem::directory_iterator(sourceDir() / "scenes")) {
    if (entry.path().extension() != ".json") continue;
    Result<Scene> s = loadScene(entry.path());
    EXPECT_TRUE(s.ok()) << s.error().message;
    if (s.ok()) scenes.emplace_back(entry.path().filename().string(), std::move(s.value()));
  }
  for (const char* rel : {"spd/balls-s1.nff", "spd/rings-s1.nff", "spd/mount-s1.nff",
                          "cornell-box/CornellBox-Sphere.obj",
                          "gltf/AttenuationTest/glTF-Binary/AttenuationTest.glb",
                          "gltf/EmissiveStrengthTest/glTF-Binary/EmissiveStrengthTest.glb",
                          "gltf/SpecularTest/glTF-Binary/SpecularTest.glb"}) {
    std::filesystem::path p = sharedScene(rel);
    if (!haveSharedScene(p)) continue;
    Result<Scene> s = loadScene(p);
    EXPECT_TRUE(s.ok()) << s.error().message;
    if (!s.ok()) continue;
    if (s->lights.empty()) {  // glTF files without lights: light them so shading paths run
      s->lights.push_back(makePointLight(s->camera.position, glm::vec3(10.0f), true));
    }
    scenes.emplace_back(rel, std::move(s.value()));
  }
  return scenes;
}

class Variants : public GpuTest {
 protected:
  LinearImage render(const Scene& scene, bool full, uint32_t forcedMask = 0) {
    RenderOptions o;
    o.width = 40;
    o.height = 30;
    o.fullVariant = full;
    o.forcedFeatureMask = forcedMask;
    auto r = Renderer::create(ctx(), scene, o);
    EXPECT_TRUE(r.ok()) << r.error().message;
    if (!r.ok()) return {};
    r.value()->addSamples(2);
    return r.value()->linearImage();
  }
};

size_t differingPixels(const LinearImage& a, const LinearImage& b) {
  size_t n = 0;
  for (size_t i = 0; i < a.pixels.size(); ++i) n += a.pixels[i] != b.pixels[i];
  return n;
}

TEST_F(Variants, SpecialisedEqualsFullOnEveryScene) {
  for (const auto& [name, scene] : variantScenes()) {
    FeatureSet f = analyzeScene(scene, scene.settings.maxDepth);
    size_t diff = differingPixels(render(scene, false), render(scene, true));
    std::printf("[variant] %-58s %s: %zu of 1200 pixels differ from the full variant\n",
                name.c_str(), f.variantName().c_str(), diff);
    EXPECT_EQ(diff, 0u) << name;
  }
}

// For every feature one at a time: if taking it out of the full variant changes the image, the
// scene uses it, and its FeatureSet must say so. (The test above takes every absent feature out at
// once, on every scene.) Each variant is a pipeline compile (~0.5 s on lavapipe), so this runs on
// four scenes that together use most features; the features they lack are covered by the first.
TEST_F(Variants, NoSceneLacksAFeatureItUses) {
  for (const auto& [name, scene] : variantScenes()) {
    if (name != "built-in whitted" && name != "spd/rings-s1.nff" &&
        name != "cornell-box/CornellBox-Sphere.obj" &&
        name != "gltf/AttenuationTest/glTF-Binary/AttenuationTest.glb") {
      continue;
    }
    FeatureSet f = analyzeScene(scene, scene.settings.maxDepth);
    LinearImage full = render(scene, true);
    std::string mattered;
    for (uint32_t bit = 0; bit < gpu::FEATURE_COUNT; ++bit) {
      const uint32_t feature = 1u << bit;
      if (f.has(feature)) continue;  // in the variant by construction
      if (differingPixels(render(scene, true, gpu::FEATURE_ALL & ~feature), full) == 0) continue;
      mattered += std::string(" ") + featureName(feature);
      EXPECT_TRUE(f.has(feature)) << name << " uses " << featureName(feature)
                                  << " but its FeatureSet leaves it out";
    }
    std::printf("[variant] %-58s %zu absent features checked one by one; wrongly absent:%s\n",
                name.c_str(), f.absent().size(), mattered.empty() ? " none" : mattered.c_str());
  }
}

TEST(FeatureSetAnalysis, DepthOneWithoutSecondaryRays) {
  Scene s;
  s.materials.push_back(makeDiffuseMaterial(glm::vec3(0.5f), true));
  s.spheres.push_back({{0, 0, 0}, 1.0f, 0});
  FeatureSet f = analyzeScene(s, 64);
  EXPECT_EQ(f.maxUsefulDepth, 1u);
  EXPECT_TRUE(f.has(gpu::FEATURE_SPHERES));
  EXPECT_FALSE(f.has(gpu::FEATURE_TRIANGLES));
  s.materials[0].reflection = glm::vec3(0.5f);
  EXPECT_EQ(analyzeScene(s, 64).maxUsefulDepth, 64u);
}

}  // namespace
}  // namespace curtain::test
