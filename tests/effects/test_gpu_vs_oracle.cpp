// Each distribution effect rendered by the trace kernel against the oracle (design.md §4, image
// tests), on the same scene with the same sample tables.
//
// Why a per-pixel comparison at identical samples, not a z-test. Both renderers take every sample
// value (pixel, lens, time, light per bounce and light index, gloss per bounce) from the same
// tables through samplePoint() (docs/distribution.md), so each sample is the same deterministic
// function of the same numbers, evaluated in float on the GPU and in double by the oracle. The
// images therefore agree like the Whitted image tests' (tests/gpu/test_image_vs_oracle.cpp), far
// more tightly than any noise level: a z-test against the Monte Carlo standard error could only
// detect a bias larger than the noise (~1e-2 here), while this detects any deviation from the
// contract down to ~1e-7. The two failure modes are bounded apart (support/image_compare.h):
//   - float rounding of O(1) radiance over a few hundred operations, ~1e-7 each: the mean
//     |difference| over all pixels, bounded per case at ~10x what it measured;
//   - diverged ray trees: a ray within a few ulps of a silhouette, a shadow or penumbra boundary,
//     a fisheye's circle or a lobe direction grazing the surface takes the other branch in float,
//     and changes its pixel by up to (contrast) / spp. Such rays have measure zero in exact
//     arithmetic; no case here measured one, so 2 such pixels are allowed, in all off by 0.02.
// Ray counts must agree to within the same diverging rays (1%).
#include <gtest/gtest.h>

#include <cstdio>

#include "../gpu/gpu_fixture.h"
#include "core/scene_loader.h"
#include "effect_scenes.h"
#include "render_support.h"
#include "support/test_support.h"

namespace curtain::test {
namespace {

class EffectsVsOracle : public GpuTest {
 protected:
  // meanBound: the bound on the mean |diff| over all pixels, ~10x the figure measured on lavapipe
  // (written beside each call). Diverged pixels (> 1e-3): every case measured 0; bound 2 pixels
  // with a summed error of 0.02 (two pixels off by 1% of unit radiance).
  void check(const Scene& scene, const std::string& name, uint32_t w, uint32_t h, uint32_t spp,
             double meanBound, sampling::SamplerKind sampler = sampling::SamplerKind::Stratified,
             uint32_t filter = gpu::FILTER_BOX, uint32_t maxDepth = 4) {
    RenderOptions ro;
    ro.width = w;
    ro.height = h;
    ro.maxDepth = maxDepth;
    ro.seed = 3;
    ro.sampler = sampler;
    ro.pixelFilter = filter;
    GpuRender gpu = renderGpu(ctx(), scene, ro, spp, 4);
    ASSERT_FALSE(gpu.image.pixels.empty());
    oracle::TraceOptions to;
    to.maxDepth = maxDepth;
    to.minContribution = ro.minContribution;
    auto ref = oracle::renderImage(scene, w, h, spp, gpu.tables, filter, to);
    ASSERT_TRUE(ref.ok()) << ref.error().message;
    ImageDiff d = compareImages(gpu.image, ref.value());
    const oracle::Stats& os = ref->stats;
    std::printf(
        "[effects] %-28s %ux%u %u spp: %s; rays gpu/oracle camera %llu/%llu reflected "
        "%llu/%llu shadow %llu/%llu\n",
        name.c_str(), w, h, spp, describe(d).c_str(), (unsigned long long)gpu.rays.camera,
        (unsigned long long)os.cameraRays, (unsigned long long)gpu.rays.reflected,
        (unsigned long long)os.reflectedRays, (unsigned long long)gpu.rays.shadow,
        (unsigned long long)os.shadowRays);
    saveImage("effects_vs_oracle", name + "_gpu", gpu.image);
    saveImage("effects_vs_oracle", name + "_oracle", toLinear(ref.value()));
    EXPECT_TRUE(withinBounds(d, {2, 0.02, meanBound})) << name;
    EXPECT_NEAR(double(gpu.rays.camera), double(os.cameraRays), 0.001 * os.cameraRays) << name;
    EXPECT_NEAR(double(gpu.rays.shadow), double(os.shadowRays), 0.01 * os.shadowRays + 10) << name;
    EXPECT_NEAR(double(gpu.rays.reflected), double(os.reflectedRays), 0.01 * os.reflectedRays + 10)
        << name;
    EXPECT_NEAR(double(gpu.rays.refracted), double(os.refractedRays), 0.01 * os.refractedRays + 10)
        << name;
    EXPECT_EQ(gpu.rays.stackOverflow, 0u);
    // The image is not trivially black: the effect was exercised.
    double sum = 0.0;
    for (const glm::dvec3& p : ref->pixels) sum += p.x + p.y + p.z;
    EXPECT_GT(sum, 0.01 * double(ref->pixels.size())) << name;
  }
};

TEST_F(EffectsVsOracle, RectangleLight) {
  check(softShadowScene(gpu::LIGHT_RECTANGLE), "rectangle light", 64, 48, 8,
        /* measured 1.2e-8 */ 1.5e-7);
}

TEST_F(EffectsVsOracle, DiskLight) {
  check(softShadowScene(gpu::LIGHT_DISK), "disk light", 64, 48, 8, /* measured 9.0e-9 */ 1e-7);
}

TEST_F(EffectsVsOracle, SphereLight) {
  check(softShadowScene(gpu::LIGHT_SPHERE), "sphere light", 64, 48, 8,
        /* measured 2.2e-8 */ 2.5e-7);
}

TEST_F(EffectsVsOracle, EmissiveTrianglesCornellBox) {
  // The ceiling lamp's two emissive triangles become LIGHT_TRIANGLEs (loadScene calls
  // appendEmissiveTriangleLights), so the box is lit by them alone.
  std::filesystem::path path = sharedScene("cornell-box/CornellBox-Original.obj");
  CURTAIN_REQUIRE_SHARED_SCENE(path);
  Result<Scene> scene = loadScene(path);
  ASSERT_TRUE(scene.ok()) << scene.error().message;
  size_t triangleLights = 0;
  for (const Light& l : scene->lights) triangleLights += l.type == gpu::LIGHT_TRIANGLE;
  EXPECT_GE(triangleLights, 2u);
  check(scene.value(), "cornell box emissive triangles", 40, 40, 4, /* measured 4.4e-9 */ 5e-8);
}

TEST_F(EffectsVsOracle, GlossyReflection) {
  check(glossyScene(), "glossy", 64, 48, 8, /* measured 5.8e-7 */ 6e-6);
}

TEST_F(EffectsVsOracle, DepthOfField) {
  check(depthOfFieldScene(), "thin lens", 64, 48, 8, /* measured 1.0e-8 */ 1e-7);
}

TEST_F(EffectsVsOracle, MotionBlur) {
  check(motionBlurScene(), "motion blur", 64, 48, 8, /* measured 1.3e-8 */ 1.5e-7);
}

TEST_F(EffectsVsOracle, RotationalMotionBlur) {
  check(rotationBlurScene(), "rotation blur", 64, 48, 8, /* measured 1.7e-8 */ 2e-7);
}

// Shading normals carried by the motion keys (smooth mesh turning a quarter turn).
TEST_F(EffectsVsOracle, TurningSmoothMesh) {
  check(spinningSphereScene(0.5 * 3.14159265358979, true), "turning smooth mesh", 64, 48, 8,
        /* measured 1.2e-7 */ 1.5e-6);
}

TEST_F(EffectsVsOracle, FisheyeCamera) {
  check(allAroundScene(gpu::CAMERA_FISHEYE), "fisheye 220", 64, 48, 4, /* measured 9.0e-8 */ 1e-6);
}

TEST_F(EffectsVsOracle, DomeCamera) {
  check(allAroundScene(gpu::CAMERA_DOME), "dome", 48, 48, 4, /* measured 1.2e-7 */ 1.5e-6);
}

TEST_F(EffectsVsOracle, EquirectangularCamera) {
  check(allAroundScene(gpu::CAMERA_EQUIRECTANGULAR), "equirectangular", 64, 32, 4,
        /* measured 2.2e-8 */ 2.5e-7);
}

TEST_F(EffectsVsOracle, TentFilter) {
  check(softShadowScene(gpu::LIGHT_RECTANGLE), "tent filter", 64, 48, 8,
        /* measured 1.0e-8 */ 1.5e-7, sampling::SamplerKind::Stratified, gpu::FILTER_TENT);
}

// Each sampler on a scene that needs every sample dimension (pixel, lens, time, light, gloss).
TEST_F(EffectsVsOracle, RandomSampler) {
  check(everyEffectScene(), "every effect random", 48, 36, 8, /* measured 3.5e-8 */ 4e-7,
        sampling::SamplerKind::Random);
}

TEST_F(EffectsVsOracle, StratifiedSampler) {
  check(everyEffectScene(), "every effect stratified", 48, 36, 8, /* measured 2.5e-8 */ 3e-7,
        sampling::SamplerKind::Stratified);
}

TEST_F(EffectsVsOracle, BlueNoiseSampler) {
  check(everyEffectScene(), "every effect bluenoise", 48, 36, 8, /* measured 2.6e-8 */ 3e-7,
        sampling::SamplerKind::BlueNoise);
}

}  // namespace
}  // namespace curtain::test
