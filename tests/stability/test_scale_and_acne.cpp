// Self-intersection and scale/offset invariance (issue 8): a lit plane and a sphere, the same scene
// scaled by 1e-4, 1 and 1e4 and moved 1e5 away from the origin.
//
// Criteria, per configuration: no non-finite value; zero shadow-acne pixels (countAcnePixels: a
// GPU pixel darker than the oracle's by more than 1%, on the plane alone, the sphere alone and
// the smooth regions of the whole scene);
// three image comparisons (support/image_compare.h), each with bounds measured for the case and
// written beside it: GPU against the oracle (float rounding only: 0 diverged pixels, mean ~2e-8
// everywhere), GPU against the scale-1 GPU image, and oracle against the scale-1 oracle image.
// Scaled scenes are the same scene up to the float rounding of their inputs (the last two ~1e-8);
// moved ones are not: their float coordinates are rounded to eps * offset, so the moved scene is
// a slightly different one, and its difference from the scale-1 image is measured in the oracle
// and must be no larger on the GPU.
#include <gtest/gtest.h>

#include <cstdio>

#include "gpu/gpu_fixture.h"
#include "oracle/analytic_scenes.h"
#include "stability_support.h"

namespace curtain::test {
namespace {

Scene planeAndSphere(float s, glm::vec3 offset, bool withPlane = true, bool withSphere = true) {
  Scene scene;
  scene.source = "<built-in: plane and sphere>";
  scene.hasCamera = true;
  uint32_t plane = oracle::addMaterial(scene, makeDiffuseMaterial(glm::vec3(0.8f), true), "plane");
  uint32_t ball = oracle::addMaterial(scene, makeDiffuseMaterial({0.6f, 0.5f, 0.4f}, true), "ball");
  if (withPlane) {
    oracle::addQuad(scene, offset + s * glm::vec3(-10, 0, -10), s * glm::vec3(0, 0, 20),
                    s * glm::vec3(20, 0, 0), plane);
  }
  if (withSphere) scene.spheres.push_back({offset + s * glm::vec3(0, 1, 0), s, ball});
  // Inverse-square intensity scaled by s^2: the same irradiance at every scale.
  scene.lights.push_back(makePointLight(offset + s * glm::vec3(2, 4, 3), glm::vec3(30 * s * s), true));
  scene.camera.position = offset + s * glm::vec3(0, 2, 6);
  scene.camera.target = offset + s * glm::vec3(0, 0.7f, 0);
  scene.background = glm::vec3(0.1f);
  return scene;
}

class StabilityScale : public GpuTest {
 protected:
  struct Bounds {
    ImageBounds vsOracle, vsScale1, oracleVsScale1;
  };
  // Renders the scene at (scale, offset) and the scale-1 reference; checks and reports.
  void checkConfig(const std::string& name, float scale, float offset, const Bounds& b) {
    const uint32_t w = 64, h = 48, spp = 2;
    RenderPair base = renderPair(ctx(), planeAndSphere(1.0f, glm::vec3(0.0f)), w, h, spp);
    Scene scene = planeAndSphere(scale, glm::vec3(offset, 0.5f * offset, -offset));
    RenderPair r = renderPair(ctx(), scene, w, h, spp);
    // Acne: the plane alone and the sphere alone (nothing casts a shadow on what is seen, so any
    // pixel darker than the oracle's is self-shadowing), plus smooth regions of the full scene.
    glm::vec3 off(offset, 0.5f * offset, -offset);
    size_t acne =
        countAcnePixels(renderPair(ctx(), planeAndSphere(scale, off, true, false), w, h, spp)) +
        countAcnePixels(renderPair(ctx(), planeAndSphere(scale, off, false, true), w, h, spp)) +
        countAcnePixels(r, true);
    ImageDiff vsScale1 = compareImages(r.gpu, base.gpu);
    ImageDiff oracleVsScale1 = compareImages(r.oracle, base.oracle);
    EXPECT_EQ(r.nonFinite, 0u);
    EXPECT_EQ(acne, 0u);
    EXPECT_TRUE(withinBounds(r.diff, b.vsOracle)) << "GPU vs oracle";
    EXPECT_TRUE(withinBounds(vsScale1, b.vsScale1)) << "GPU vs the scale-1 GPU image";
    EXPECT_TRUE(withinBounds(oracleVsScale1, b.oracleVsScale1)) << "oracle vs the scale-1 oracle";
    char buf[900];
    std::snprintf(buf, sizeof buf,
                  "acne pixels %zu; %s; GPU vs the scale-1 GPU image: %s; oracle vs the scale-1 "
                  "oracle image: %s",
                  acne, describe(r).c_str(), describe(vsScale1).c_str(),
                  describe(oracleVsScale1).c_str());
    std::printf("[scale] %s: %s\n", name.c_str(), buf);
    reportCase("plane and sphere: " + name,
               "0 non-finite, 0 acne pixels; against the oracle, the scale-1 GPU image and (for "
               "the oracle) the scale-1 oracle image within the bounds measured for the case",
               buf, !HasFailure());
  }
};

TEST_F(StabilityScale, PlaneAndSphereScale1) {
  // Measured: vs oracle 0 diverged, mean 2.0e-8; against itself 0 and 0 (deterministic).
  checkConfig("scale 1", 1.0f, 0.0f, {{2, 0.02, 2e-7}, {0, 0.0, 0.0}, {0, 0.0, 0.0}});
}
TEST_F(StabilityScale, PlaneAndSphereScale1e4) {
  // Measured: vs oracle 0 diverged, mean 2.0e-8; vs scale 1 0, 2.7e-8; oracle vs oracle 0, 8.3e-10.
  checkConfig("scale 1e4", 1e4f, 0.0f, {{2, 0.02, 2e-7}, {2, 0.02, 3e-7}, {0, 0.0, 1e-8}});
}
// The same ratio of offset to size as PlaneAndSphereMoved1e5.
TEST_F(StabilityScale, PlaneAndSphereScale1e4Moved1e9) {
  // The scene's float coordinates at 1e9 are themselves another scene (positions rounded to 64
  // units, 0.6% of the sphere): measured vs oracle 0 diverged, mean 2.0e-8; against the scale-1
  // image the GPU and the oracle alike 28 diverged (26 darker), summed error 0.223, mean 1.95e-4:
  // bounds 32, 0.3, 3e-4 for both (the GPU adds nothing the oracle does not).
  checkConfig("scale 1e4, moved 1e9 (the same ratio as 1 moved 1e5)", 1e4f, 1e9f,
              {{2, 0.02, 2e-7}, {32, 0.3, 3e-4}, {32, 0.3, 3e-4}});
}

// A scene 1e-4 across: a fixed near-origin offset (1/65536 per unit normal whenever |p_i| < 1/32)
// would be 15% of the sphere's radius, start shadow rays far off the surface and shift the contact
// shadow. Offsets scale with the point's error bound, with no absolute floor (lib/offset.glsl).
TEST_F(StabilityScale, PlaneAndSphereScale1em4) {
  // Measured: vs oracle 0 diverged, mean 2.1e-8; vs scale 1 0, 2.6e-8; oracle vs oracle 0, 2.5e-9.
  checkConfig("scale 1e-4", 1e-4f, 0.0f, {{2, 0.02, 2e-7}, {2, 0.02, 3e-7}, {0, 0.0, 2.5e-8}});
}

// Moved 1e5 away, 256 ulps of a coordinate of 5e4 are 1.0 scene unit (the sphere's radius): a
// fixed-ulp offset would start shadow rays from the plane near the contact point inside the
// sphere (acne), and float positions there are only good to eps * 1e5 ~ 0.006. The GPU works in
// camera-relative coordinates (render/gpu_scene.h: the scene is translated by
// -camera.position in double before upload), so it sees the scene as the scale-1 one.
TEST_F(StabilityScale, PlaneAndSphereMoved1e5) {
  // Positions rounded to 1/128 at 1e5: measured vs oracle 0 diverged, mean 2.1e-8; against the
  // scale-1 image the GPU and the oracle alike 6 diverged (brighter), summed error 0.049, mean
  // 6.8e-5: bounds 8, 0.07, 1e-4 for both.
  checkConfig("scale 1, moved 1e5", 1.0f, 1e5f,
              {{2, 0.02, 2e-7}, {8, 0.07, 1e-4}, {8, 0.07, 1e-4}});
}

}  // namespace
}  // namespace curtain::test
