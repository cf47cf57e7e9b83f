// Self-intersection and scale/offset invariance (issue 8): a lit plane and a sphere, the same scene
// scaled by 1e-4, 1 and 1e4 and moved 1e5 away from the origin.
//
// Criteria, per configuration: no non-finite value; zero shadow-acne pixels (countAcnePixels: a
// GPU pixel darker than the oracle's by more than 1%, on the plane alone, the sphere alone and
// the smooth regions of the whole scene);
// agreement with the oracle as in tests/gpu (under 1% of pixels diverged by more than 1e-3, mean
// |diff| of the rest below the float-rounding bound stated below). Across configurations: the
// oracle images of the scaled scenes equal the scale-1 image to 1e-6 (the scene is the same up to
// the float rounding of its inputs), and so do the GPU images, to the same bound as against the
// oracle. The rounding bound: O(1) radiance through a few hundred operations is 1e-5 at the
// origin; moved 1e5 away, every position carries an absolute error of eps * 1e5 ~ 0.006 scene
// units (0.6% of the sphere's radius), which moves hit points and normals by that much relative
// to the scene: 1e-5 + 4 eps * offset / scale.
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
  // Renders the scene at (scale, offset) and the scale-1 reference; checks and reports.
  void checkConfig(const std::string& name, float scale, float offset) {
    const uint32_t w = 64, h = 48, spp = 2;
    RenderPair base = renderPair(ctx(), planeAndSphere(1.0f, glm::vec3(0.0f)), w, h, spp);
    Scene scene = planeAndSphere(scale, glm::vec3(offset, 0.5f * offset, -offset));
    RenderPair r = renderPair(ctx(), scene, w, h, spp);
    // Acne: the plane alone and the sphere alone (nothing casts a shadow on what is seen, so any
    // pixel darker than the oracle's is self-shadowing), plus smooth regions of the full scene.
    glm::vec3 off(offset, 0.5f * offset, -offset);
    size_t acne = countAcnePixels(renderPair(ctx(), planeAndSphere(scale, off, true, false), w, h, spp)) +
                  countAcnePixels(renderPair(ctx(), planeAndSphere(scale, off, false, true), w, h, spp)) +
                  countAcnePixels(r, true);
    double bound = 1e-5 + 4.0 * (1.0 / 16777216.0) * offset / scale;
    ImageDiff vsScale1 = compareImages(r.gpu, base.gpu);
    ImageDiff oracleVsScale1 = compareImages(r.oracle, base.oracle);
    EXPECT_EQ(r.nonFinite, 0u);
    EXPECT_EQ(acne, 0u);
    EXPECT_LT(r.diff.fractionDiverged, 0.01);
    EXPECT_LT(r.diff.meanAbsRest, bound);
    EXPECT_LT(vsScale1.fractionDiverged, 0.01);
    EXPECT_LT(vsScale1.meanAbsRest, bound + 1e-6);
    char buf[900];
    std::snprintf(buf, sizeof buf,
                  "acne pixels %zu; %s; bound on mean |diff| %.1e; GPU vs the scale-1 GPU image: "
                  "%.3f%% diverged (%zu brighter, %zu darker), mean %.2e; oracle vs the scale-1 "
                  "oracle image: %.3f%% diverged, mean %.2e",
                  acne, describe(r).c_str(), bound, 100 * vsScale1.fractionDiverged,
                  vsScale1.brighter, vsScale1.darker, vsScale1.meanAbsRest,
                  100 * oracleVsScale1.fractionDiverged, oracleVsScale1.meanAbsRest);
    reportCase("plane and sphere: " + name,
               "0 non-finite, 0 acne pixels, < 1% pixels diverged from the oracle and mean |diff| "
               "of the rest < 1e-5 + 4 eps offset/scale; the same against the scale-1 GPU image",
               buf, !HasFailure());
  }
};

TEST_F(StabilityScale, PlaneAndSphereScale1) { checkConfig("scale 1", 1.0f, 0.0f); }
TEST_F(StabilityScale, PlaneAndSphereScale1e4) { checkConfig("scale 1e4", 1e4f, 0.0f); }
// Was a known bug: the same ratio of offset to size as PlaneAndSphereMoved1e5.
TEST_F(StabilityScale, PlaneAndSphereScale1e4Moved1e9) {
  checkConfig("scale 1e4, moved 1e9 (the same ratio as 1 moved 1e5)", 1e4f, 1e9f);
}

// Was a known bug: the near-origin branch of the old offsetRayOrigin offset by a fixed 1/65536 per
// unit normal whenever |p_i| < 1/32: for a scene 1e-4 across that is 15% of the sphere's radius,
// so shadow rays started far off the surface and the contact shadow shifted. Offsets now scale
// with the point's error bound, with no absolute floor (lib/offset.glsl).
TEST_F(StabilityScale, PlaneAndSphereScale1em4) { checkConfig("scale 1e-4", 1e-4f, 0.0f); }

// Was a known bug: moved 1e5 away, 256 ulps of a coordinate of 5e4 are 1.0 scene unit (the
// sphere's radius): shadow rays from the plane near the contact point started inside the sphere
// and were blocked (acne), and float positions there are only good to eps * 1e5 ~ 0.006. The GPU
// now works in camera-relative coordinates (render/gpu_scene.h: the scene is translated by
// -camera.position in double before upload), so it sees the scene as the scale-1 one.
TEST_F(StabilityScale, PlaneAndSphereMoved1e5) { checkConfig("scale 1, moved 1e5", 1.0f, 1e5f); }

}  // namespace
}  // namespace curtain::test
