// The preview's camera controller: each gesture against the geometry it promises.
#include <gtest/gtest.h>

#include <cmath>

#include "render/camera_controller.h"

namespace curtain {
namespace {

Camera makeCamera() {
  Camera c;
  c.position = {1.0f, 2.0f, 6.0f};
  c.target = {0.5f, 0.5f, -1.0f};
  c.up = {0.0f, 1.0f, 0.0f};
  c.verticalFovRadians = 0.7f;
  return c;
}

void expectNear(glm::vec3 a, glm::vec3 b, float tol) {
  EXPECT_NEAR(a.x, b.x, tol);
  EXPECT_NEAR(a.y, b.y, tol);
  EXPECT_NEAR(a.z, b.z, tol);
}

bool sameBits(const Camera& a, const Camera& b) {
  return a.position == b.position && a.target == b.target && a.up == b.up &&
         a.verticalFovRadians == b.verticalFovRadians;
}

TEST(CameraController, UntouchedCameraIsTheInitialOneExactly) {
  Camera c = makeCamera();
  CameraController cc(c);
  EXPECT_TRUE(sameBits(cc.camera(), c));
  EXPECT_FALSE(cc.modified());
  EXPECT_FLOAT_EQ(cc.distance(), glm::length(c.position - c.target));
}

TEST(CameraController, OrbitKeepsTargetAndDistanceAndTurnsByTheDragAngle) {
  Camera c = makeCamera();
  CameraControlTuning t;
  CameraController cc(c, t);
  const uint64_t v0 = cc.version();
  cc.orbit(100.0f, 0.0f);
  EXPECT_GT(cc.version(), v0);
  Camera o = cc.camera();
  expectNear(o.target, c.target, 1e-6f);
  EXPECT_NEAR(glm::length(o.position - o.target), glm::length(c.position - c.target), 1e-4f);
  // A pure horizontal drag turns about up: the height above the target is unchanged and the
  // horizontal offset turns by 100 px * orbitRadiansPerPixel.
  EXPECT_NEAR(o.position.y, c.position.y, 1e-4f);
  glm::vec2 before(c.position.x - c.target.x, c.position.z - c.target.z);
  glm::vec2 after(o.position.x - o.target.x, o.position.z - o.target.z);
  float angle = std::acos(glm::dot(before, after) / (glm::length(before) * glm::length(after)));
  EXPECT_NEAR(angle, 100.0f * t.orbitRadiansPerPixel, 1e-4f);
  // Dragging right moves the camera to its left (the scene turns with the cursor).
  glm::vec3 forward = glm::normalize(c.target - c.position);
  glm::vec3 right = glm::normalize(glm::cross(forward, c.up));
  EXPECT_LT(glm::dot(o.position - c.position, right), 0.0f);
}

TEST(CameraController, OrbitThereAndBackReturnsToTheStart) {
  Camera c = makeCamera();
  CameraController cc(c);
  cc.orbit(60.0f, 25.0f);
  cc.orbit(-60.0f, -25.0f);
  expectNear(cc.camera().position, c.position, 1e-5f);
  EXPECT_TRUE(cc.modified());
}

TEST(CameraController, PitchStopsShortOfThePole) {
  Camera c = makeCamera();
  CameraControlTuning t;
  CameraController cc(c, t);
  cc.orbit(0.0f, 1e5f);
  EXPECT_FLOAT_EQ(cc.pitch(), t.maxPitchRadians);
  Camera o = cc.camera();
  // Still a valid view: the view direction is not parallel to up.
  glm::vec3 f = glm::normalize(o.target - o.position);
  EXPECT_GT(glm::length(glm::cross(f, o.up)), 1e-3f);
  cc.orbit(0.0f, -2e5f);
  EXPECT_FLOAT_EQ(cc.pitch(), -t.maxPitchRadians);
}

TEST(CameraController, PanMovesCameraAndTargetTogetherByThePixelFootprint) {
  Camera c = makeCamera();
  CameraController cc(c);
  const float d = cc.distance();
  const uint32_t height = 600;
  cc.pan(30.0f, 0.0f, height);
  Camera p = cc.camera();
  glm::vec3 moved = p.target - c.target;
  expectNear(p.position - c.position, moved, 1e-5f);
  const float worldPerPixel = 2.0f * d * std::tan(0.35f) / float(height);
  EXPECT_NEAR(glm::length(moved), 30.0f * worldPerPixel, 1e-5f);
  glm::vec3 forward = glm::normalize(c.target - c.position);
  glm::vec3 right = glm::normalize(glm::cross(forward, c.up));
  EXPECT_NEAR(glm::dot(moved, right), -30.0f * worldPerPixel, 1e-5f);  // drag right: camera left
  cc.pan(0.0f, 20.0f, height);  // drag down: camera up
  EXPECT_GT(glm::dot(cc.camera().target - p.target, glm::cross(right, forward)), 0.0f);
}

TEST(CameraController, DollyScalesTheDistanceAndNeverReachesTheTarget) {
  Camera c = makeCamera();
  CameraControlTuning t;
  CameraController cc(c, t);
  const float d = cc.distance();
  cc.dolly(2.0f);
  EXPECT_NEAR(cc.distance(), d * t.dollyFactorPerStep * t.dollyFactorPerStep, 1e-5f);
  expectNear(cc.camera().target, c.target, 1e-6f);
  // Along the same line of sight.
  glm::vec3 a = glm::normalize(c.position - c.target), b = glm::normalize(cc.camera().position - c.target);
  expectNear(a, b, 1e-5f);
  cc.dolly(1e4f);
  EXPECT_GT(cc.distance(), 0.0f);
  cc.dolly(-3.0f);  // scroll down: away
  EXPECT_GT(cc.distance(), 1e-4f * d);
}

TEST(CameraController, FlyMovesAlongTheViewAndWorldUp) {
  Camera c = makeCamera();
  CameraControlTuning t;
  CameraController cc(c, t);
  const float d = cc.distance();
  cc.fly({0.0f, 0.0f, 1.0f}, 0.5f);  // forward for half a second
  Camera f = cc.camera();
  glm::vec3 forward = glm::normalize(c.target - c.position);
  expectNear(f.position - c.position, forward * (t.flySpeed * d * 0.5f), 1e-4f);
  expectNear(f.target - c.target, forward * (t.flySpeed * d * 0.5f), 1e-4f);
  CameraController up(c, t);
  up.fly({0.0f, 1.0f, 0.0f}, 1.0f);
  expectNear(up.camera().position - c.position, glm::vec3(0, t.flySpeed * d, 0), 1e-4f);
  const uint64_t v = up.version();
  up.fly({0.0f, 0.0f, 0.0f}, 1.0f);  // no key held: no change, no restart
  EXPECT_EQ(up.version(), v);
}

TEST(CameraController, ResetRestoresTheInitialCameraBitForBit) {
  Camera c = makeCamera();
  CameraController cc(c);
  cc.orbit(10.0f, 5.0f);
  cc.pan(3.0f, 4.0f, 100);
  cc.dolly(1.5f);
  cc.fly({1.0f, 0.0f, 1.0f}, 0.2f);
  const uint64_t v = cc.version();
  cc.reset();
  EXPECT_GT(cc.version(), v);  // a reset restarts accumulation too
  EXPECT_TRUE(sameBits(cc.camera(), c));
}

TEST(CameraController, ZUpCamerasOrbitAboutZ) {
  Camera c;
  c.position = {5.0f, 0.0f, 1.0f};
  c.target = {0.0f, 0.0f, 0.0f};
  c.up = {0.0f, 0.0f, 1.0f};
  CameraController cc(c);
  cc.orbit(200.0f, 0.0f);
  EXPECT_NEAR(cc.camera().position.z, 1.0f, 1e-5f);
}

TEST(CameraController, CameraLookingAlongUpStillOrbits) {
  Camera c;
  c.position = {0.0f, 5.0f, 0.0f};
  c.target = {0.0f, 0.0f, 0.0f};
  c.up = {0.0f, 1.0f, 0.0f};
  CameraController cc(c);
  EXPECT_TRUE(sameBits(cc.camera(), c));
  cc.orbit(10.0f, 0.0f);
  Camera o = cc.camera();
  EXPECT_TRUE(std::isfinite(o.position.x) && std::isfinite(o.position.y) && std::isfinite(o.position.z));
  EXPECT_NEAR(glm::length(o.position), 5.0f, 1e-4f);
}

}  // namespace
}  // namespace curtain
