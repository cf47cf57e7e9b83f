// The "environment" object of Curtain JSON scenes (core/import/json_environment.h,
// docs/environment.md): each field, a map read relative to the scene's folder, and each malformed
// input's exact message.
#include <gtest/gtest.h>

#include <stb_image_write.h>

#include <cmath>

#include "core/import/json_scene.h"
#include "import/import_test_files.h"
#include "support/test_support.h"

namespace curtain {
namespace {

// A scene holding only the given environment object.
std::string withEnvironment(const std::string& environment) {
  return "{\"environment\": " + environment + "}";
}

Result<Scene> parse(const std::string& text, const std::filesystem::path& baseDir = ".") {
  return parseJsonScene(text, "scene.json", baseDir);
}

std::string errorOf(const std::string& environment, const std::filesystem::path& baseDir = ".") {
  Result<Scene> scene = parse(withEnvironment(environment), baseDir);
  EXPECT_FALSE(scene.ok()) << environment;
  return scene.ok() ? std::string() : scene.error().message;
}

// A 4 x 2 Radiance map of radiance (x + 1, y + 1, 0.5) in the test's folder.
std::filesystem::path writeMap(const std::string& name) {
  const std::filesystem::path dir = test::outputDir(test::currentTestName());
  std::vector<float> rgb;
  for (int y = 0; y < 2; ++y) {
    for (int x = 0; x < 4; ++x) rgb.insert(rgb.end(), {float(x + 1), float(y + 1), 0.5f});
  }
  EXPECT_TRUE(stbi_write_hdr((dir / name).string().c_str(), 4, 2, 3, rgb.data()));
  return dir;
}

TEST(JsonEnvironment, ConstantWithRadianceAndIntensity) {
  Result<Scene> s =
      parse(withEnvironment(R"({"kind": "constant", "radiance": [0.5, 1, 2], "intensity": 3})"));
  ASSERT_TRUE(s.ok()) << s.error().message;
  EXPECT_EQ(s->environment.kind, gpu::ENV_CONSTANT);
  EXPECT_EQ(s->environment.radiance, glm::vec3(1.5f, 3.0f, 6.0f));
  EXPECT_EQ(s->environment.map, nullptr);
}

TEST(JsonEnvironment, ConstantDefaultsToRadianceOne) {
  Result<Scene> s = parse(withEnvironment(R"({"kind": "constant"})"));
  ASSERT_TRUE(s.ok()) << s.error().message;
  EXPECT_EQ(s->environment.radiance, glm::vec3(1.0f));
  EXPECT_EQ(s->environment.rotationRadians, 0.0f);
}

TEST(JsonEnvironment, MapRelativeToTheSceneWithRotationAndIntensity) {
  const std::filesystem::path dir = writeMap("sky.hdr");
  Result<Scene> s = parse(
      withEnvironment(R"({"kind": "map", "file": "sky.hdr", "intensity": 2, "rotation": 90})"),
      dir);
  ASSERT_TRUE(s.ok()) << s.error().message;
  const EnvironmentDesc& env = s->environment;
  EXPECT_EQ(env.kind, gpu::ENV_MAP);
  EXPECT_EQ(env.radiance, glm::vec3(2.0f));
  EXPECT_NEAR(env.rotationRadians, 1.5707963f, 1e-6f);
  EXPECT_EQ(env.source, (dir / "sky.hdr").string());
  ASSERT_NE(env.map, nullptr);
  EXPECT_EQ(env.map->width, 4u);
  EXPECT_EQ(env.map->height, 2u);
  // RGBE keeps about 8 bits of mantissa: texel (3, 1) = (4, 2, 0.5) exactly representable.
  EXPECT_EQ(env.map->texels[7], glm::vec3(4.0f, 2.0f, 0.5f));
}

TEST(JsonEnvironment, ASceneWithAnEnvironmentGetsNoDefaultSky) {
  Result<Scene> s = parse(withEnvironment(R"({"kind": "constant", "radiance": 0.25})"));
  ASSERT_TRUE(s.ok()) << s.error().message;
  EXPECT_FALSE(hasNoLight(s.value()));
  EXPECT_FALSE(applyDefaultEnvironment(s.value()));
  EXPECT_EQ(s->environment.radiance, glm::vec3(0.25f));
}

// visibleToCamera: a visible sky by default; false hides it from camera rays (docs/environment.md).
TEST(JsonEnvironment, VisibleToCameraHidesTheSkyFromCameraRays) {
  Result<Scene> seen = parse(withEnvironment(R"({"kind": "constant"})"));
  ASSERT_TRUE(seen.ok()) << seen.error().message;
  EXPECT_FALSE(seen->environment.hiddenFromCamera);
  Result<Scene> hidden = parse(withEnvironment(R"({"kind": "constant", "visibleToCamera": false})"));
  ASSERT_TRUE(hidden.ok()) << hidden.error().message;
  EXPECT_TRUE(hidden->environment.hiddenFromCamera);
}

TEST(JsonEnvironment, ErrorsNameTheField) {
  EXPECT_EQ(errorOf(R"({"radiance": 1})"),
            "scene.json: /environment: missing required key \"kind\"");
  EXPECT_EQ(errorOf(R"({"kind": "sky"})"),
            "scene.json: /environment/kind: expected one of \"constant\", \"map\", got \"sky\"");
  EXPECT_EQ(errorOf(R"({"kind": "constant", "intensity": -1})"),
            "scene.json: /environment/intensity: expected a non-negative number, got -1");
  EXPECT_EQ(errorOf(R"({"kind": "constant", "rotation": 10})"),
            "scene.json: /environment/rotation: only a \"map\" environment takes \"rotation\"");
  EXPECT_EQ(errorOf(R"({"kind": "constant", "file": "a.hdr"})"),
            "scene.json: /environment/file: only a \"map\" environment takes \"file\"");
  EXPECT_EQ(errorOf(R"({"kind": "map"})"),
            "scene.json: /environment: missing required key \"file\"");
  EXPECT_EQ(errorOf(R"({"kind": "map", "file": "a.hdr", "radiance": 2})"),
            "scene.json: /environment/radiance: a \"map\" environment takes no \"radiance\" (its "
            "texels are the radiance; scale them with \"intensity\")");
  EXPECT_EQ(errorOf(R"({"kind": "constant", "intensty": 2})"),
            "scene.json: /environment/intensty: unknown key (allowed: kind, radiance, intensity, "
            "rotation, file, visibleToCamera)");
  EXPECT_EQ(errorOf(R"({"kind": "constant", "visibleToCamera": "no"})"),
            "scene.json: /environment/visibleToCamera: expected true or false, got \"no\"");
  EXPECT_EQ(errorOf(R"({"kind": "map", "file": "absent.hdr"})", "/nonexistent"),
            "scene.json: /environment/file: /nonexistent/absent.hdr: no such file");
  EXPECT_EQ(errorOf(R"("constant")").rfind("scene.json: /environment: ", 0), 0u)
      << errorOf(R"("constant")");
}

}  // namespace
}  // namespace curtain
