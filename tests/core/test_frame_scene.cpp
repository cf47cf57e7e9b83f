// frameSceneBounds (core/scene.h): a scene without a camera is framed from +Z, and a flat scene
// face on, never edge on.
#include <gtest/gtest.h>

#include "core/scene.h"

namespace curtain::test {
namespace {

Scene quad(glm::vec3 a, glm::vec3 b, glm::vec3 c, glm::vec3 d) {
  Scene s;
  s.materials.push_back(Material{});
  Mesh m;
  m.positions = {a, b, c, d};
  m.indices = {0, 1, 2, 0, 2, 3};
  s.meshes.push_back(m);
  s.instances.push_back(MeshInstance{});
  return s;
}

glm::vec3 viewDirection(const Scene& s) {
  return glm::normalize(s.camera.target - s.camera.position);
}

TEST(FrameSceneBounds, ABoxIsSeenFromPlusZ) {
  Scene s = quad({-1, -1, -1}, {1, -1, -1}, {1, 1, 1}, {-1, 1, 1});
  frameSceneBounds(s);
  EXPECT_NEAR(viewDirection(s).z, -1.0f, 1e-6f);
  EXPECT_EQ(s.camera.up, glm::vec3(0, 1, 0));
}

TEST(FrameSceneBounds, AGroundPlaneIsSeenFromAbove) {
  Scene s = quad({-1, 0, -1}, {1, 0, -1}, {1, 0, 1}, {-1, 0, 1});
  frameSceneBounds(s);
  EXPECT_NEAR(viewDirection(s).y, -1.0f, 1e-6f);
  EXPECT_NEAR(glm::dot(s.camera.up, viewDirection(s)), 0.0f, 1e-6f);
}

TEST(FrameSceneBounds, ACardInYZIsSeenFromPlusX) {
  Scene s = quad({0, -1, -1}, {0, -1, 1}, {0, 1, 1}, {0, 1, -1});
  frameSceneBounds(s);
  EXPECT_NEAR(viewDirection(s).x, -1.0f, 1e-6f);
}

TEST(FrameSceneBounds, ACardInXYKeepsThePlusZView) {
  Scene s = quad({-1, -1, 0}, {1, -1, 0}, {1, 1, 0}, {-1, 1, 0});
  frameSceneBounds(s);
  EXPECT_NEAR(viewDirection(s).z, -1.0f, 1e-6f);
}

}  // namespace
}  // namespace curtain::test
