// The default sky's rule (docs/environment.md): a scene with no light of any kind, or one whose
// settings ask for it (glTF), gets a uniform white environment of radiance 1; a scene lit by its
// own lights or emission keeps them alone, and an environment already chosen is never replaced.
#include <gtest/gtest.h>

#include "core/scene.h"

namespace curtain {
namespace {

Scene unlitScene() {
  Scene s;
  s.materials.push_back(makeDiffuseMaterial(glm::vec3(0.5f), true));
  s.spheres.push_back(SphereDesc{glm::vec3(0.0f), 1.0f, 0});
  return s;
}

TEST(DefaultSky, ASceneWithNoLightGetsAWhiteSky) {
  Scene s = unlitScene();
  EXPECT_TRUE(hasNoLight(s));
  EXPECT_TRUE(applyDefaultEnvironment(s));
  EXPECT_EQ(s.environment.kind, gpu::ENV_CONSTANT);
  EXPECT_EQ(s.environment.radiance, glm::vec3(1.0f));
  // It lights the scene but the camera sees the background behind it (docs/environment.md).
  EXPECT_TRUE(s.environment.hiddenFromCamera);
  EXPECT_FALSE(applyDefaultEnvironment(s));  // once only: it has an environment now
}

TEST(DefaultSky, LightsOrEmissionKeepTheSceneAsItIs) {
  Scene lit = unlitScene();
  lit.lights.push_back(makePointLight(glm::vec3(0, 5, 0), glm::vec3(10.0f), true));
  EXPECT_FALSE(applyDefaultEnvironment(lit));
  EXPECT_EQ(lit.environment.kind, gpu::ENV_NONE);
  Scene glowing = unlitScene();
  glowing.materials[0].emission = glm::vec3(0.0f, 0.1f, 0.0f);
  EXPECT_FALSE(hasNoLight(glowing));
  EXPECT_FALSE(applyDefaultEnvironment(glowing));
}

TEST(DefaultSky, SkyByDefaultAddsItToALitScene) {
  Scene s = unlitScene();
  s.lights.push_back(makePointLight(glm::vec3(0, 5, 0), glm::vec3(10.0f), true));
  s.settings.skyByDefault = true;
  EXPECT_TRUE(applyDefaultEnvironment(s));
  EXPECT_EQ(s.environment.kind, gpu::ENV_CONSTANT);
}

TEST(DefaultSky, AChosenEnvironmentIsNeverReplaced) {
  Scene s = unlitScene();
  s.settings.skyByDefault = true;
  s.environment.kind = gpu::ENV_CONSTANT;
  s.environment.radiance = glm::vec3(0.25f);
  EXPECT_FALSE(applyDefaultEnvironment(s));
  EXPECT_EQ(s.environment.radiance, glm::vec3(0.25f));
}

}  // namespace
}  // namespace curtain
