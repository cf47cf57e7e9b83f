// The specialised kernel variant renders exactly what the full one renders, for every scene, and no
// scene ever gets a variant that lacks something it uses.
//
// Tolerance: bit-exact. Specialisation only removes branches whose condition is constant; the
// arithmetic that remains is the same SPIR-V in the same order, and lavapipe compiles it without
// fast-math, so every float op rounds identically.
#include <gtest/gtest.h>

#include <cstdio>
#include <string>
#include <vector>

#include "core/default_scene.h"
#include "core/scene_loader.h"
#include "gpu_fixture.h"
#include "render/renderer.h"
#include "support/test_support.h"

namespace curtain::test {
namespace {

// The shared scenes every test here renders; a test skips (or, where the scenes are required,
// fails) when one is missing, rather than passing over fewer scenes.
constexpr const char* kSharedVariantScenes[] = {
    "spd/balls-s1.nff",
    "spd/rings-s1.nff",
    "spd/mount-s1.nff",
    "cornell-box/CornellBox-Sphere.obj",
    "gltf/AttenuationTest/glTF-Binary/AttenuationTest.glb",
    "gltf/EmissiveStrengthTest/glTF-Binary/EmissiveStrengthTest.glb",
    "gltf/SpecularTest/glTF-Binary/SpecularTest.glb"};

#define CURTAIN_REQUIRE_VARIANT_SCENES() \
  for (const char* rel : kSharedVariantScenes) CURTAIN_REQUIRE_SHARED_SCENE(sharedScene(rel))

std::vector<std::pair<std::string, Scene>> variantScenes() {
  std::vector<std::pair<std::string, Scene>> scenes;
  scenes.emplace_back("built-in whitted", makeWhittedScene());
  for (const auto& entry : std::filesystem::directory_iterator(sourceDir() / "scenes")) {
    if (entry.path().extension() != ".json") continue;
    Result<Scene> s = loadScene(entry.path());
    EXPECT_TRUE(s.ok()) << s.error().message;
    if (s.ok()) scenes.emplace_back(entry.path().filename().string(), std::move(s.value()));
  }
  for (const char* rel : kSharedVariantScenes) {
    Result<Scene> s = loadScene(sharedScene(rel));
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
  CURTAIN_REQUIRE_VARIANT_SCENES();
  for (const auto& [name, scene] : variantScenes()) {
    FeatureSet f = analyzeScene(scene, scene.settings.maxDepth);
    size_t diff = differingPixels(render(scene, false), render(scene, true));
    std::printf("[variant] %-58s %s: %zu of 1200 pixels differ from the full variant\n",
                name.c_str(), f.variantName().c_str(), diff);
    EXPECT_EQ(diff, 0u) << name;
  }
}

// The features among `candidates` whose removal from the full variant changes `full`, the full
// variant's image. Found by halving: a group whose removal changes nothing is cleared whole, one
// that changes the image is split, so a scene whose analysis is right costs one pipeline compile
// (several seconds each on lavapipe for the full kernel) instead of one per feature bit. A group
// that matters while neither half does (features that only matter together) is reported whole.
template <typename RenderFn>
std::vector<uint32_t> featuresThatMatter(RenderFn&& renderWithout, const LinearImage& full,
                                         const std::vector<uint32_t>& candidates) {
  if (candidates.empty()) return {};
  uint32_t group = 0;
  for (uint32_t f : candidates) group |= f;
  if (differingPixels(renderWithout(group), full) == 0) return {};
  if (candidates.size() == 1) return candidates;
  const auto middle = candidates.begin() + std::ptrdiff_t(candidates.size() / 2);
  std::vector<uint32_t> found =
      featuresThatMatter(renderWithout, full, std::vector<uint32_t>(candidates.begin(), middle));
  std::vector<uint32_t> rest =
      featuresThatMatter(renderWithout, full, std::vector<uint32_t>(middle, candidates.end()));
  found.insert(found.end(), rest.begin(), rest.end());
  return found.empty() ? std::vector<uint32_t>{group} : found;
}

std::string featureNames(const std::vector<uint32_t>& features) {
  std::string names;
  for (uint32_t group : features) {
    names += " ";
    for (uint32_t bit = 0; bit < gpu::FEATURE_COUNT; ++bit) {
      if (group & (1u << bit))
        names += std::string(names.back() == ' ' ? "" : "+") + featureName(1u << bit);
    }
  }
  return names.empty() ? " none" : names;
}

std::vector<uint32_t> absentFeatures(const FeatureSet& f) {
  std::vector<uint32_t> absent;
  for (uint32_t bit = 0; bit < gpu::FEATURE_COUNT; ++bit) {
    if (!f.has(1u << bit)) absent.push_back(1u << bit);
  }
  return absent;
}

// No feature that a scene's FeatureSet leaves out changes its image when taken out of the full
// variant, alone or with the others (the test above takes them all out at once, on every scene;
// this one names the culprit). Four scenes that together use most features.
TEST_F(Variants, NoSceneLacksAFeatureItUses) {
  CURTAIN_REQUIRE_VARIANT_SCENES();
  for (const auto& [name, scene] : variantScenes()) {
    if (name != "built-in whitted" && name != "spd/rings-s1.nff" &&
        name != "cornell-box/CornellBox-Sphere.obj" &&
        name != "gltf/AttenuationTest/glTF-Binary/AttenuationTest.glb") {
      continue;
    }
    const FeatureSet f = analyzeScene(scene, scene.settings.maxDepth);
    const LinearImage full = render(scene, true);
    const std::vector<uint32_t> wrong = featuresThatMatter(
        [&](uint32_t without) { return render(scene, true, gpu::FEATURE_ALL & ~without); }, full,
        absentFeatures(f));
    std::printf("[variant] %-58s %zu absent features checked; wrongly absent:%s\n", name.c_str(),
                f.absent().size(), featureNames(wrong).c_str());
    EXPECT_TRUE(wrong.empty()) << name << " uses" << featureNames(wrong)
                               << " but its FeatureSet leaves it out";
  }
}

// The search above finds a feature that is wrongly left out: the built-in Whitted scene
// uses FEATURE_SPHERES, so among the absent features plus that one, the search must name exactly
// FEATURE_SPHERES (a search that cannot find anything would pass the test above).
TEST_F(Variants, FeatureSearchFindsAWronglyAbsentFeature) {
  CURTAIN_REQUIRE_VARIANT_SCENES();
  for (const auto& [name, scene] : variantScenes()) {
    if (name != "built-in whitted") continue;
    const FeatureSet f = analyzeScene(scene, scene.settings.maxDepth);
    ASSERT_TRUE(f.has(gpu::FEATURE_SPHERES));
    std::vector<uint32_t> candidates = absentFeatures(f);
    candidates.insert(candidates.begin() + std::ptrdiff_t(candidates.size() / 2),
                      gpu::FEATURE_SPHERES);
    const LinearImage full = render(scene, true);
    const std::vector<uint32_t> found = featuresThatMatter(
        [&](uint32_t without) { return render(scene, true, gpu::FEATURE_ALL & ~without); }, full,
        candidates);
    std::printf("[variant] search among %zu candidates found:%s\n", candidates.size(),
                featureNames(found).c_str());
    EXPECT_EQ(found, std::vector<uint32_t>{gpu::FEATURE_SPHERES});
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
