// The media of Curtain JSON scenes (core/import/json_media.h, docs/media.md): the scene-level
// "medium" with its ball, a material's interior "medium", feature detection, and each malformed
// input's exact message.
#include <gtest/gtest.h>

#include "core/feature_set.h"
#include "core/import/json_scene.h"
#include "core/scene_hash.h"

namespace curtain {
namespace {

Result<Scene> parse(const std::string& text) { return parseJsonScene(text, "scene.json", "."); }

std::string errorOf(const std::string& text) {
  Result<Scene> scene = parse(text);
  EXPECT_FALSE(scene.ok()) << text;
  return scene.ok() ? std::string() : scene.error().message;
}

const char* kGlass =
    R"("materials": {"glass": {"kt": 1, "ior": 1.5, "absorption": [0.1, 0.2, 0.3],
                                "medium": {"scattering": [1, 2, 3], "phase": "henyey-greenstein",
                                           "g": 0.5}}})";

TEST(JsonMedia, GlobalMediumWithBallAndRayleighPhase) {
  Result<Scene> s = parse(R"({"medium": {"absorption": 0.5, "scattering": [1e-6, 2e-6, 3e-6],
      "phase": "rayleigh", "ball": {"center": [0, -10, 0], "radius": 20}}})");
  ASSERT_TRUE(s.ok()) << s.error().message;
  const gpu::Medium& m = s->media.global;
  EXPECT_EQ(m.sigmaA, glm::vec3(0.5f));
  EXPECT_EQ(m.sigmaS, glm::vec3(1e-6f, 2e-6f, 3e-6f));
  EXPECT_EQ(m.phase, gpu::PHASE_RAYLEIGH);
  EXPECT_EQ(m.g, 0.0f);
  EXPECT_EQ(m.center, glm::vec3(0.0f, -10.0f, 0.0f));
  EXPECT_EQ(m.radius, 20.0f);
  EXPECT_TRUE(usesMedia(s->media));
  EXPECT_TRUE(analyzeScene(s.value(), 4).has(gpu::FEATURE_MEDIA));
}

TEST(JsonMedia, GlobalMediumDefaultsToUnboundedIsotropic) {
  Result<Scene> s = parse(R"({"medium": {"scattering": 0.1}})");
  ASSERT_TRUE(s.ok()) << s.error().message;
  EXPECT_EQ(s->media.global.phase, gpu::PHASE_ISOTROPIC);
  EXPECT_EQ(s->media.global.radius, 0.0f);
  EXPECT_EQ(s->media.global.sigmaA, glm::vec3(0.0f));
}

TEST(JsonMedia, MieTakesG) {
  Result<Scene> s = parse(R"({"medium": {"scattering": 0.1, "phase": "mie", "g": -0.25}})");
  ASSERT_TRUE(s.ok()) << s.error().message;
  EXPECT_EQ(s->media.global.phase, gpu::PHASE_CORNETTE_SHANKS);
  EXPECT_EQ(s->media.global.g, -0.25f);
}

TEST(JsonMedia, MaterialInteriorIsParallelToMaterials) {
  Result<Scene> s = parse(std::string("{") +
                          R"("materials": {"plain": {"kd": 1}, )" + (kGlass + 14) + "}");
  ASSERT_TRUE(s.ok()) << s.error().message;
  ASSERT_EQ(s->materials.size(), 2u);
  ASSERT_EQ(s->media.interior.size(), 2u);
  EXPECT_FALSE(isMedium(s->media.interior[0]));
  const gpu::Medium& m = s->media.interior[1];
  EXPECT_EQ(m.sigmaS, glm::vec3(1.0f, 2.0f, 3.0f));
  EXPECT_EQ(m.phase, gpu::PHASE_HENYEY_GREENSTEIN);
  EXPECT_EQ(m.g, 0.5f);
  // Its absorption stays the material's (KHR_materials_volume's Beer-Lambert term).
  EXPECT_EQ(s->materials[1].absorption, glm::vec3(0.1f, 0.2f, 0.3f));
  EXPECT_TRUE(analyzeScene(s.value(), 4).has(gpu::FEATURE_MEDIA));
  // In the GPU table: global first (none here), then one record per material, sigmaA 0.
  std::vector<gpu::Medium> gpuMedia = makeMediaGpuData(s->media, s->materials.size(), {});
  ASSERT_EQ(gpuMedia.size(), 3u);
  EXPECT_FALSE(isMedium(gpuMedia[gpu::MEDIUM_GLOBAL]));
  EXPECT_EQ(gpuMedia[2].sigmaS, glm::vec3(1.0f, 2.0f, 3.0f));
  EXPECT_EQ(gpuMedia[2].sigmaA, glm::vec3(0.0f));
}

TEST(JsonMedia, NoMediaNoFeatureNoBufferSameHash) {
  Result<Scene> plain = parse(R"({"materials": {"m": {"kd": 1}}})");
  Result<Scene> zero = parse(R"({"materials": {"m": {"kd": 1}}, "medium": {"scattering": 0}})");
  ASSERT_TRUE(plain.ok() && zero.ok());
  EXPECT_FALSE(analyzeScene(plain.value(), 4).has(gpu::FEATURE_MEDIA));
  EXPECT_FALSE(analyzeScene(zero.value(), 4).has(gpu::FEATURE_MEDIA));
  EXPECT_TRUE(makeMediaGpuData(zero->media, 1, {}).empty());
  EXPECT_EQ(sceneContentHash(plain.value()), sceneContentHash(zero.value()));
  Result<Scene> fog = parse(R"({"materials": {"m": {"kd": 1}}, "medium": {"scattering": 0.1}})");
  ASSERT_TRUE(fog.ok());
  EXPECT_NE(sceneContentHash(plain.value()), sceneContentHash(fog.value()));
}

TEST(JsonMedia, BallCentreIsMovedWithTheGeometry) {
  Result<Scene> s = parse(R"({"medium": {"scattering": 1, "ball": {"center": [1, 2, 3], "radius": 5}}})");
  ASSERT_TRUE(s.ok());
  std::vector<gpu::Medium> m = makeMediaGpuData(s->media, 0, glm::dvec3(1.0, 1.0, 1.0));
  ASSERT_EQ(m.size(), 1u);
  EXPECT_EQ(m[0].center, glm::vec3(0.0f, 1.0f, 2.0f));
  EXPECT_EQ(m[0].radius, 5.0f);
}

TEST(JsonMedia, RayleighLawPerChannel) {
  EXPECT_DOUBLE_EQ(rayleighSigmaS(1.0, 550.0, 275.0), 16.0);
  const glm::vec3 rgb = rayleighSigmaSRgb(13.5e-6f, 550.0f);
  EXPECT_FLOAT_EQ(rgb.g, 13.5e-6f);
  // Rounded to float: measured 4.0e-8 relative (blue), bound 1.2e-7 (two float ulps).
  EXPECT_NEAR(rgb.r, 13.5e-6 * std::pow(550.0 / 680.0, 4.0), 1.2e-7 * rgb.r);
  EXPECT_NEAR(rgb.b, 13.5e-6 * std::pow(550.0 / 440.0, 4.0), 1.2e-7 * rgb.b);
}

TEST(JsonMedia, MalformedInputsNameTheFileAndField) {
  EXPECT_EQ(errorOf(R"({"medium": {"scattering": [-1, 0, 0]}})"),
            "scene.json: /medium/scattering: expected a non-negative number or an array of 3 "
            "non-negative numbers, got [-1,0,0]");
  EXPECT_EQ(errorOf(R"({"medium": {"absorption": -0.5}})"),
            "scene.json: /medium/absorption: expected a non-negative number or an array of 3 "
            "non-negative numbers, got -0.5");
  EXPECT_EQ(errorOf(R"({"medium": {"phase": "henyey-greenstein", "g": 1}})"),
            "scene.json: /medium/g: expected a number in (-1, 1), got 1");
  EXPECT_EQ(errorOf(R"({"medium": {"phase": "mie", "g": -1.5}})"),
            "scene.json: /medium/g: expected a number in (-1, 1), got -1.5");
  EXPECT_EQ(errorOf(R"({"medium": {"phase": "rayleigh", "g": 0.5}})"),
            "scene.json: /medium/g: only the \"henyey-greenstein\" and \"mie\" phase functions "
            "take \"g\" (phase is \"rayleigh\")");
  EXPECT_EQ(errorOf(R"({"medium": {"phase": "schlick"}})"),
            "scene.json: /medium/phase: expected one of \"isotropic\", \"rayleigh\", "
            "\"henyey-greenstein\", \"mie\", got \"schlick\"");
  EXPECT_EQ(errorOf(R"({"medium": {"ball": {"center": [0, 0, 0], "radius": 0}}})"),
            "scene.json: /medium/ball/radius: expected a positive number, got 0");
  EXPECT_EQ(errorOf(R"({"medium": {"ball": {"radius": 1}}})"),
            "scene.json: /medium/ball: missing required key \"center\"");
  EXPECT_EQ(errorOf(R"({"materials": {"m": {"medium": {"absorption": 1}}}})"),
            "scene.json: /materials/m/medium/absorption: unknown key (allowed: scattering, "
            "phase, g)");
  EXPECT_EQ(errorOf(R"({"materials": {"m": {"medium": {"scattering": -2}}}})"),
            "scene.json: /materials/m/medium/scattering: expected a non-negative number or an "
            "array of 3 non-negative numbers, got -2");
}

}  // namespace
}  // namespace curtain
