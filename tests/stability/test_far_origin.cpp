// Far from the origin (issue 17): one quantised scene rendered where it is built, around the
// origin, and moved by 1e5 and by 1e7 with its camera moved by the same offset. Every position
// of the scene (vertices, sphere centres, light centres, the height field's origin, camera
// position and target) is an integer no larger than 2^24 - 1 even when moved, so the moved scene
// is exactly the same float32 geometry (radii, edges and height samples do not move): the GPU
// renders in camera-relative coordinates (render/gpu_scene.h), so it must see the same scene and
// draw the same image, and so must the double-precision oracle.
//
// Criteria per offset: no non-finite value; for the GPU, edges identical (no pixel diverged,
// support/image_compare.h: no channel more than 1e-3 off), relative RMSE at most 0.005 and mean
// |diff| at most 3e-8 against its image at the origin; for the oracle, the bounds measured for it
// (its self-intersection epsilon grows with |p|).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "gpu/gpu_fixture.h"
#include "oracle/analytic_scenes.h"
#include "stability_support.h"

namespace curtain::test {
namespace {

// sqrt(sum |a - b|^2 / sum |b|^2) over every pixel and channel.
double relativeRmse(const std::vector<glm::dvec3>& a, const std::vector<glm::dvec3>& b) {
  double num = 0.0, den = 0.0;
  for (size_t i = 0; i < std::min(a.size(), b.size()); ++i) {
    glm::dvec3 d = a[i] - b[i];
    num += glm::dot(d, d);
    den += glm::dot(b[i], b[i]);
  }
  return den > 0.0 ? std::sqrt(num / den) : 0.0;
}

// True when p + o is exactly representable in float for every component (the move is exact).
bool movesExactly(glm::vec3 p, glm::dvec3 o) {
  for (int a = 0; a < 3; ++a) {
    const double moved = double(p[a]) + o[a];
    if (double(float(moved)) != moved) return false;
  }
  return true;
}

// A checker ground, a moving diffuse cube, a mirror cube, a glass sphere, a moving sphere and a
// height field under a point light and a rectangle light; every position an integer, then moved by
// `o`. The camera looks across the ground so that edges at several depths (cube silhouettes,
// checker lines, shadow and refracted edges) are seen. Sets `exact` false if any position does not
// move exactly.
Scene quantisedScene(glm::dvec3 o, bool& exact) {
  exact = true;
  auto at = [&](glm::vec3 p) {
    exact = exact && movesExactly(p, o);
    return glm::vec3(glm::dvec3(p) + o);
  };
  Scene scene;
  scene.source = "<built-in: quantised far-origin scene>";
  scene.hasCamera = true;
  uint32_t light = oracle::addMaterial(scene, makeDiffuseMaterial(glm::vec3(0.8f), true), "light");
  uint32_t dark = oracle::addMaterial(scene, makeDiffuseMaterial(glm::vec3(0.2f), true), "dark");
  uint32_t red = oracle::addMaterial(scene, makeDiffuseMaterial({0.7f, 0.2f, 0.1f}, true), "red");
  uint32_t mirror = oracle::addMaterial(scene, mirrorMaterial(glm::vec3(0.9f)), "mirror");
  uint32_t glass = oracle::addMaterial(scene, glassMaterial(1.5f, true), "glass");
  // Checker: 8 x 8 cells of 4 units, corners on the integer grid.
  for (int i = 0; i < 8; ++i) {
    for (int j = 0; j < 8; ++j) {
      const glm::vec3 corner(float(-16 + 4 * i), 0.0f, float(-16 + 4 * j));
      oracle::addQuad(scene, at(corner), glm::vec3(0, 0, 4), glm::vec3(4, 0, 0),
                      (i + j) % 2 ? light : dark);
    }
  }
  addCube(scene, at({-5, 2, -3}), 2.0f, red);
  scene.instances.back().velocity = glm::vec3(0.6f, 0.0f, 0.35f);  // moving over the shutter
  addCube(scene, at({6, 3, -6}), 3.0f, mirror);
  scene.spheres.push_back({at({1, 3, 2}), 3.0f, glass});
  // A sphere moving over the shutter; velocities are not positions and do not move.
  SphereDesc moving{at({-9, 1, 6}), 1.0f, red};
  moving.velocity = glm::vec3(0.7f, 0.3f, 0.0f);
  scene.spheres.push_back(moving);
  // A height field: its origin on the grid; its heights are samples (like a radius), not
  // positions, so they move with the origin whatever their value.
  HeightfieldDesc hill;
  hill.width = hill.height = 17;
  hill.origin = at({-14, 0, -14});
  hill.extent = glm::vec2(8.0f);
  hill.heightScale = 0.75f;
  hill.material = red;
  for (uint32_t z = 0; z < hill.height; ++z) {
    for (uint32_t x = 0; x < hill.width; ++x) {
      const double r = std::hypot(double(x) - 8.0, double(z) - 8.0) / 8.0;
      hill.heights.push_back(float(std::max(0.0, 1.0 - r * r) * (1.0 + 0.3 * std::sin(1.8 * x))));
    }
  }
  scene.heightfields.push_back(std::move(hill));
  scene.lights.push_back(makePointLight(at({8, 20, 12}), glm::vec3(900.0f), true));
  Light rect{};
  rect.type = gpu::LIGHT_RECTANGLE;
  rect.position = at({-8, 16, 4});
  rect.direction = glm::vec3(0.0f, -1.0f, 0.0f);
  rect.edgeU = glm::vec3(4.0f, 0.0f, 0.0f);  // cross(+X, +Z) = -Y: emits downward
  rect.edgeV = glm::vec3(0.0f, 0.0f, 4.0f);
  rect.radius = 2.0f;
  rect.intensity = glm::vec3(6.0f);
  scene.lights.push_back(rect);
  scene.camera.position = at({3, 11, 27});
  scene.camera.target = at({0, 1, -2});
  scene.camera.verticalFovRadians = 0.8f;
  scene.camera.shutterOpen = 0.0f;
  scene.camera.shutterClose = 1.0f;
  scene.background = glm::vec3(0.05f, 0.07f, 0.1f);
  return scene;
}

class StabilityFarOrigin : public GpuTest {
 protected:
  // The GPU: no pixel diverged and relative RMSE <= gpuRelBound; the oracle: within oracleBounds
  // (support/image_compare.h) and relative RMSE <= oracleRelBound.
  void checkOffset(const std::string& name, double offset, double gpuRelBound,
                   const ImageBounds& oracleBounds, double oracleRelBound) {
    const uint32_t w = 96, h = 72, spp = 2;
    bool exact = true;
    RenderPair base = renderPair(ctx(), quantisedScene(glm::dvec3(0.0), exact), w, h, spp);
    const glm::dvec3 o(offset, 0.5 * offset, -offset);
    RenderPair moved = renderPair(ctx(), quantisedScene(o, exact), w, h, spp);
    ASSERT_TRUE(exact) << "a position of the quantised scene does not move exactly by " << offset;
    ASSERT_EQ(moved.gpu.size(), base.gpu.size());
    const ImageDiff gpuDiff = compareImages(moved.gpu, base.gpu);
    const ImageDiff oracleDiff = compareImages(moved.oracle, base.oracle);
    const double gpuRel = relativeRmse(moved.gpu, base.gpu);
    const double oracleRel = relativeRmse(moved.oracle, base.oracle);
    EXPECT_EQ(moved.nonFinite, 0u);
    EXPECT_EQ(gpuDiff.diverged, 0u) << "GPU: an edge moved";
    // The camera-relative scenes are the same floats: measured 0 at both offsets; before the
    // fixes (height fields, sphere velocities) down to 3.3e-7 at 1e5, where no pixel diverged.
    EXPECT_LE(gpuDiff.meanAbs, 3e-8) << "GPU: mean |diff| against the image at the origin";
    EXPECT_TRUE(withinBounds(oracleDiff, oracleBounds))
        << "oracle against the oracle at the origin";
    EXPECT_LE(gpuRel, gpuRelBound) << "GPU relative RMSE against the image at the origin";
    EXPECT_LE(oracleRel, oracleRelBound) << "oracle relative RMSE against the image at the origin";
    char buf[900];
    std::snprintf(buf, sizeof buf,
                  "GPU vs the GPU image at the origin: %s, relative RMSE %.3g (bound %.3g); "
                  "oracle vs the oracle at the origin: %s, relative RMSE %.3g (bound %.3g); "
                  "GPU vs oracle at the offset: %s",
                  describe(gpuDiff).c_str(), gpuRel, gpuRelBound, describe(oracleDiff).c_str(),
                  oracleRel, oracleRelBound, describe(moved.diff).c_str());
    std::printf("[far origin] %s: %s\n", name.c_str(), buf);
    reportCase("quantised scene " + name,
               "0 non-finite; against the same scene at the origin (camera moved by the same "
               "offset): GPU 0 diverged pixels, mean |diff| <= 3e-8, relative RMSE <= 0.005; "
               "oracle within the bounds measured for it",
               buf, !HasFailure());
  }
};

// Measured, GPU: 0 diverged, max |diff| 0, relative RMSE 0 (bit-identical; bound 0.005, the
// issue's). Before height fields were made around the camera (gpu_scene.cpp makeRelative) their
// heights were rounded at the world coordinate: 0 diverged, mean 3.3e-7, max 4.4e-4, relative
// RMSE 3.5e-5; before velocities were applied in double (core/motion.cpp sphereMotionKeys) the
// moving sphere's keys were rounded there too: mean 7.3e-7, relative RMSE 6.7e-5, GPU and oracle
// alike; before moving triangles' displacements were taken in double (triangle_primitive.cpp
// keyDisplacement) the moving cube's were rounded there on the GPU: 1 diverged, mean 1.0e-5,
// relative RMSE 3.6e-3. All three are caught by the mean bound (3e-8). Oracle now: 0 diverged,
// mean 2.6e-14, relative RMSE 8.6e-13: bounds 0, 1e-10 and 1e-9.
TEST_F(StabilityFarOrigin, QuantisedSceneMoved1e5) {
  checkOffset("moved (1e5, 5e4, -1e5)", 1e5, 0.005, {0, 0.0, 1e-10}, 1e-9);
}

// Measured, GPU: bit-identical as at 1e5. Before the height-field fix 42 diverged, summed 0.393,
// mean 5.7e-5, relative RMSE 5.2e-3; before the velocity fix 59 diverged, summed 1.68, mean
// 2.4e-4, relative RMSE 0.019 (the oracle alike); before the moving-triangle fix 75 diverged,
// summed 2.36, mean 3.5e-4, relative RMSE 0.022 (GPU only). The oracle works in absolute double
// coordinates and ignores hits within 1e-9 (1 + |p|) (0.017 here) of the primitive it leaves, so 2
// contact pixels darken: 2 diverged, summed 0.0176, mean 2.5e-6, relative RMSE 6.9e-4: bounds 3,
// 0.03, 5e-6 and 1.5e-3.
TEST_F(StabilityFarOrigin, QuantisedSceneMoved1e7) {
  checkOffset("moved (1e7, 5e6, -1e7)", 1e7, 0.005, {3, 0.03, 5e-6}, 1.5e-3);
}

}  // namespace
}  // namespace curtain::test
