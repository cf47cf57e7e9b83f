// GPU images against the oracle's images of the same scene, samples and seed (design.md §4), and
// against closed-form pixel values for an analytic scene.
//
// Tolerance. GPU and oracle trace the same sample positions, so each pixel differs only by float
// against double rounding, except where a ray tree diverges: a sample whose ray passes within a
// few ulps of an edge, a silhouette or a shadow boundary can take the other branch and change its
// pixel by up to (sample difference) / spp. A pixel with some channel off by more than 1e-3 counts
// as diverged (support/image_compare.h); every case here measured none, so each allows 2 diverged
// pixels with a summed error of 0.02 (two pixels off by 1% of unit radiance), and bounds the mean
// |difference| over all pixels at about 10x the figure it measured (float rounding of O(1)
// radiance). Each bound sits beside its case with the figure it was set from.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "core/default_scene.h"
#include "render/camera_params.h"
#include "core/image_io.h"
#include "core/sample_tables.h"
#include "core/scene_loader.h"
#include "gpu_fixture.h"
#include "oracle/analytic_scenes.h"
#include "oracle/render_image.h"
#include "render/renderer.h"
#include "support/oracle_images.h"
#include "support/test_support.h"

namespace curtain::test {
namespace {

class ImageVsOracle : public GpuTest {
 protected:
  void check(const Scene& scene, const std::string& name, uint32_t w, uint32_t h, uint32_t spp,
             const ImageBounds& bounds, uint32_t maxDepth = 8) {
    RenderOptions ro;
    ro.width = w;
    ro.height = h;
    ro.maxDepth = maxDepth;
    ro.seed = 1;
    auto renderer = Renderer::create(ctx(), scene, ro);
    ASSERT_TRUE(renderer.ok()) << renderer.error().message;
    for (uint32_t s = 0; s < spp; ++s) renderer.value()->addSamples(1);
    LinearImage gpuImage = renderer.value()->linearImage();
    oracle::TraceOptions to;
    to.maxDepth = maxDepth;
    to.minContribution = ro.minContribution;
    auto ref = oracle::renderImage(scene, w, h, spp, makeStratified02Table(gpu::SAMPLE_TABLE_SIZE, 1),
                                   1, to);
    ASSERT_TRUE(ref.ok()) << ref.error().message;
    ImageDiff d = compareImages(gpuImage, ref.value());
    const RayCounts& rc = renderer.value()->rayCounts();
    const oracle::Stats& os = ref->stats;
    std::printf(
        "[image] %-34s %ux%u %u spp: %s; "
        "rays gpu/oracle camera %llu/%llu reflected %llu/%llu refracted %llu/%llu shadow "
        "%llu/%llu\n",
        name.c_str(), w, h, spp, describe(d).c_str(), (unsigned long long)rc.camera,
        (unsigned long long)os.cameraRays, (unsigned long long)rc.reflected,
        (unsigned long long)os.reflectedRays, (unsigned long long)rc.refracted,
        (unsigned long long)os.refractedRays, (unsigned long long)rc.shadow,
        (unsigned long long)os.shadowRays);
    std::filesystem::path out = outputDir("image_vs_oracle");
    std::string stem = name;
    for (char& c : stem) if (c == '/' || c == '.') c = '_';
    (void)writeImage(out / (stem + "_gpu.png"), gpuImage);
    (void)writeImage(out / (stem + "_oracle.png"), toLinear(ref.value()));
    EXPECT_TRUE(withinBounds(d, bounds)) << name;
    EXPECT_EQ(rc.camera, os.cameraRays);
    // Ray counts differ only through the same diverging rays.
    EXPECT_NEAR(double(rc.shadow), double(os.shadowRays), 0.01 * os.shadowRays + 10);
    EXPECT_NEAR(double(rc.reflected), double(os.reflectedRays), 0.01 * os.reflectedRays + 10);
    EXPECT_NEAR(double(rc.refracted), double(os.refractedRays), 0.01 * os.refractedRays + 10);
    EXPECT_EQ(rc.stackOverflow, 0u);
  }
};

TEST_F(ImageVsOracle, DefaultScene) {
  // measured 0 diverged, mean 3.6e-8; bounds 2 pixels, 0.02, 4e-7
  check(makeWhittedScene(), "built-in whitted", 160, 120, 4, {2, 0.02, 4e-7});
}

TEST_F(ImageVsOracle, DefaultSceneDeepTrees) {
  // measured 0 diverged, mean 4.6e-8; bounds 2 pixels, 0.02, 5e-7
  check(makeWhittedScene(), "built-in whitted depth 64", 64, 48, 2, {2, 0.02, 5e-7}, 64);
}

TEST_F(ImageVsOracle, GltfSampleModels) {
  // The brute-force oracle costs rays x triangles: the 128k-triangle TransmissionTest is rendered
  // small. (MetalRoughSpheresNoTextures has 1M triangles: too many for brute force in CI.)
  struct Case {
    const char* path;
    uint32_t width, height;
    ImageBounds bounds;
  };
  // Each: measured 0 diverged; bounds 2 pixels, summed error 0.02; mean bound beside it.
  for (const Case& c :
       {// measured mean 4.2e-8, bound 5e-7
        Case{"gltf/TransmissionTest/glTF-Binary/TransmissionTest.glb", 48, 36, {2, 0.02, 5e-7}},
        // measured mean 2.5e-8, bound 3e-7
        Case{"gltf/AttenuationTest/glTF-Binary/AttenuationTest.glb", 96, 72, {2, 0.02, 3e-7}},
        // Emissive cubes as triangle lights (60 of them) close to a backdrop.
        // measured mean 1.2e-8, bound 1.5e-7
        Case{"gltf/EmissiveStrengthTest/glTF-Binary/EmissiveStrengthTest.glb",
             96,
             72,
             {2, 0.02, 1.5e-7}},
        // measured mean 2.6e-8 (3.8e-7 at 7c50fce), bound 1e-6
        Case{"gltf/Suzanne/glTF/Suzanne.gltf", 96, 72, {2, 0.02, 1e-6}}}) {
    const char* rel = c.path;
    std::filesystem::path path = sharedScene(rel);
    CURTAIN_REQUIRE_SHARED_SCENE(path);
    Result<Scene> s = loadScene(path);
    ASSERT_TRUE(s.ok()) << s.error().message;
    // glTF scenes carry no lights of their own: light them as a viewer would, with a point light
    // at the camera and a directional key light.
    Scene scene = s.value();
    if (scene.lights.empty()) {
      Bounds3 b = sceneBounds(scene);
      float r = glm::length(b.extent());
      scene.lights.push_back(makePointLight(scene.camera.position + glm::vec3(0, r * 0.5f, 0),
                                            glm::vec3(r * r), true));
      scene.lights.push_back(makeDirectionalLight({-0.3f, -1.0f, -0.5f}, glm::vec3(1.5f)));
      scene.background = glm::vec3(0.2f);
    }
    check(scene, rel, c.width, c.height, 1, c.bounds);
  }
}

// A Lambertian plane (albedo a, normalised BRDF) lit by one inverse-square point light of
// intensity I at height hL above the origin: the radiance at a point x on the plane is
// a / pi * I * hL / |x - light|^3 (cosine hL / d times I / d^2). The expected pixel is that formula
// averaged over the pixel's own sample positions, computed here in double.
TEST_F(ImageVsOracle, AnalyticLambertianPlane) {
  const glm::vec3 albedo(0.8f, 0.5f, 0.25f);
  const double intensity = 20.0, lightHeight = 2.0;
  Scene scene = oracle::diffusePlaneScene(albedo, true);
  scene.lights.push_back(makePointLight({0.0f, float(lightHeight), 0.0f}, glm::vec3(float(intensity)), true));
  const uint32_t w = 64, h = 48, spp = 4, seed = 1;
  RenderOptions ro;
  ro.width = w;
  ro.height = h;
  ro.seed = seed;
  auto renderer = Renderer::create(ctx(), scene, ro);
  ASSERT_TRUE(renderer.ok()) << renderer.error().message;
  renderer.value()->addSamples(spp);
  LinearImage img = renderer.value()->linearImage();
  std::vector<glm::vec2> table = makeStratified02Table(gpu::SAMPLE_TABLE_SIZE, seed);
  gpu::CameraParams cam = makeCameraParams(scene.camera, w, h);
  double worstRel = 0.0;
  for (uint32_t y = 0; y < h; ++y) {
    for (uint32_t x = 0; x < w; ++x) {
      double expected = 0.0;
      for (uint32_t s = 0; s < spp; ++s) {
        glm::vec2 sub = pixelSamplePosition(table, x, y, s, seed);
        double ndcX = 2.0 * (x + sub.x) / w - 1.0, ndcY = 1.0 - 2.0 * (y + sub.y) / h;
        glm::dvec3 d = glm::normalize(glm::dvec3(cam.forward) +
                                      ndcX * cam.tanHalfFovY * cam.aspect * glm::dvec3(cam.right) +
                                      ndcY * cam.tanHalfFovY * glm::dvec3(cam.up));
        glm::dvec3 o(cam.position);
        double t = -o.y / d.y;
        glm::dvec3 p = o + t * d;
        double dist = glm::length(glm::dvec3(0.0, lightHeight, 0.0) - p);
        expected += intensity * lightHeight / (dist * dist * dist) / M_PI;
      }
      expected /= spp;
      for (int c = 0; c < 3; ++c) {
        double want = albedo[c] * expected;
        double got = img.pixels[size_t(y) * w + x][c];
        worstRel = std::max(worstRel, std::abs(got - want) / want);
      }
    }
  }
  std::printf("[analytic] Lambertian plane: worst relative pixel error %.2e\n", worstRel);
  // Float evaluation of the same formula: a few ulps per operation, ~1e-6; 1e-4 is generous.
  EXPECT_LT(worstRel, 1e-4);
}

}  // namespace
}  // namespace curtain::test
