// core/camera_basis.h: the one orientation rule of a Camera (refused, never repaired).
#include <gtest/gtest.h>

#include <cmath>

#include "core/camera_basis.h"

namespace curtain {
namespace {

Camera lookingDown(glm::vec3 up) {
  Camera c;
  c.position = {0.0f, 5.0f, 0.0f};
  c.target = {0.0f, 0.0f, 0.0f};
  c.up = up;
  return c;
}

TEST(CameraBasis, AcceptsAnUpAtAnAngleToTheView) {
  EXPECT_EQ(cameraBasisProblem(lookingDown({0.0f, 0.0f, -1.0f})), "");
  EXPECT_EQ(cameraBasisProblem(Camera{}), "");  // the default camera
  EXPECT_TRUE(validateCameraBasis(Camera{}, "scene.json").ok());
}

TEST(CameraBasis, RefusesAnUpParallelToTheView) {
  Status s = validateCameraBasis(lookingDown({0.0f, 1.0f, 0.0f}), "scene.json");
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.error().message,
            "scene.json: camera up (0, 1, 0) is parallel to the view direction (0, -1, 0) "
            "(give an up vector at an angle to it)");
  // Antiparallel, and tilted by a sine below kMinCameraUpSine (1e-7 < 1e-6), count the same.
  EXPECT_NE(cameraBasisProblem(lookingDown({0.0f, -3.0f, 0.0f})), "");
  EXPECT_NE(cameraBasisProblem(lookingDown({1e-7f, 1.0f, 0.0f})), "");
  // A sine of 1e-5, ten times the bound, is accepted.
  EXPECT_EQ(cameraBasisProblem(lookingDown({1e-5f, 1.0f, 0.0f})), "");
}

TEST(CameraBasis, RefusesAZeroUpOrAZeroView) {
  EXPECT_EQ(cameraBasisProblem(lookingDown({0.0f, 0.0f, 0.0f})), "camera up is zero");
  Camera c;
  c.target = c.position;
  EXPECT_EQ(cameraBasisProblem(c), "camera target equals its position");
  Camera nan = lookingDown({std::nanf(""), 0.0f, 1.0f});
  EXPECT_NE(cameraBasisProblem(nan), "");  // NaN fails every comparison: refused
}

}  // namespace
}  // namespace curtain
