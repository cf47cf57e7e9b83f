// Negative controls for faults inside the trace kernel (issue 17; the scene-side ones are in
// test_negative_controls.cpp). RenderOptions::testFault sets the kernel's test-only
// specialisation constant (shared/config.h TEST_FAULT_*), so the GPU renders the unchanged scene
// with one known defect while the oracle renders it right; each comparison family's own bounds
// must pass unfaulted and fail faulted:
//   - Whitted images (tests/gpu/test_image_vs_oracle.cpp DefaultScene: 160x120, 4 spp, one
//     sample per dispatch, seed 1, bounds 2 pixels, 0.02, 4e-7): point lights lose their shadow
//     rays; refracted rays turned by 1e-3 rad.
//   - distribution effects (tests/effects/test_gpu_vs_oracle.cpp: 64x48, 8 spp, 4 per dispatch,
//     seed 3, depth 4, bounds 2, 0.02 and the case's mean bound): the area-light sample pdf 5%
//     too high (RectangleLight, SphereLight); point lights unshadowed in the glossy scene, which
//     is also lit by a rectangle light whose shadows stay right.
#include <gtest/gtest.h>

#include <cstdio>

#include "../gpu/gpu_fixture.h"
#include "core/default_scene.h"
#include "core/sample_tables.h"
#include "effect_scenes.h"
#include "render_support.h"

namespace curtain::test {
namespace {

struct Family {
  RenderOptions options;
  uint32_t spp = 1, perDispatch = 1;
  ImageBounds bounds;
};

Family family(uint32_t width, uint32_t height, uint32_t maxDepth, uint32_t seed, uint32_t spp,
              uint32_t perDispatch, const ImageBounds& bounds) {
  Family f;
  f.options.width = width;
  f.options.height = height;
  f.options.maxDepth = maxDepth;
  f.options.seed = seed;
  f.spp = spp;
  f.perDispatch = perDispatch;
  f.bounds = bounds;
  return f;
}

Family whitted() { return family(160, 120, 8, 1, 4, 1, {2, 0.02, 4e-7}); }

Family distribution(double meanBound) { return family(64, 48, 4, 3, 8, 4, {2, 0.02, meanBound}); }

class ShaderFaultControls : public GpuTest {
 protected:
  // The oracle's image of `scene` against the GPU's without and with `fault`; returns the faulted
  // comparison so that a test can check the fault's signature too.
  ImageDiff control(const Scene& scene, const std::string& name, const Family& f, uint32_t fault) {
    GpuRender clean = renderGpu(ctx(), scene, f.options, f.spp, f.perDispatch);
    RenderOptions faulted = f.options;
    faulted.testFault = fault;
    GpuRender broken = renderGpu(ctx(), scene, faulted, f.spp, f.perDispatch);
    EXPECT_FALSE(clean.image.pixels.empty() || broken.image.pixels.empty());
    oracle::TraceOptions to;
    to.maxDepth = f.options.maxDepth;
    to.minContribution = f.options.minContribution;
    auto ref = oracle::renderImage(scene, f.options.width, f.options.height, f.spp, clean.tables,
                                   f.options.pixelFilter, to);
    EXPECT_TRUE(ref.ok()) << (ref.ok() ? "" : ref.error().message);
    if (!ref.ok()) return {};
    const ImageDiff ok = compareImages(clean.image, ref.value());
    const ImageDiff bad = compareImages(broken.image, ref.value());
    std::printf("[shader fault] %-40s unfaulted: %s\n", name.c_str(), describe(ok).c_str());
    std::printf("[shader fault] %-40s faulted:   %s\n", name.c_str(), describe(bad).c_str());
    EXPECT_TRUE(withinBounds(ok, f.bounds)) << name << " (unfaulted)";
    EXPECT_FALSE(withinBounds(bad, f.bounds)) << name << ": the fault went unnoticed";
    return bad;
  }
};

TEST_F(ShaderFaultControls, WhittedPointLightsUnshadowed) {
  // Measured: unfaulted 0/19200 diverged, mean 3.6e-8; faulted 3431 diverged (all brighter),
  // summed 430, mean 2.2e-2 (bounds 2, 0.02, 4e-7).
  const ImageDiff d = control(makeWhittedScene(), "whitted: point lights unshadowed", whitted(),
                              gpu::TEST_FAULT_POINT_LIGHT_UNSHADOWED);
  EXPECT_GT(d.brighter, d.darker) << "a lost shadow only brightens";
}

TEST_F(ShaderFaultControls, WhittedRefractionTilted) {
  // Measured: unfaulted 0/19200 diverged, mean 3.6e-8; faulted 261 diverged (116 brighter, 145
  // darker: the view through the glass sphere shifts), summed 1.37, mean 7.7e-5.
  control(makeWhittedScene(), "whitted: refraction turned 1e-3 rad", whitted(),
          gpu::TEST_FAULT_REFRACTION_TILT);
}

TEST_F(ShaderFaultControls, GlossyPointLightUnshadowed) {
  // Measured: unfaulted 0/3072 diverged, mean 5.8e-7; faulted 266 diverged (all brighter),
  // summed 3.08, mean 1.0e-3 (bounds 2, 0.02, 6e-6).
  const ImageDiff d =
      control(glossyScene(), "glossy: point light unshadowed",
              distribution(/* measured 5.8e-7 */ 6e-6), gpu::TEST_FAULT_POINT_LIGHT_UNSHADOWED);
  EXPECT_GT(d.brighter, d.darker) << "a lost shadow only brightens";
}

TEST_F(ShaderFaultControls, RectangleLightPdfFivePercentOff) {
  // Measured: unfaulted 0/3072 diverged, mean 1.2e-8; faulted 2136 diverged (all darker),
  // summed 9.32, mean 3.1e-3 (bounds 2, 0.02, 1.5e-7).
  const ImageDiff d =
      control(softShadowScene(gpu::LIGHT_RECTANGLE), "rectangle light pdf x1.05",
              distribution(/* measured 1.2e-8 */ 1.5e-7), gpu::TEST_FAULT_AREA_LIGHT_PDF);
  EXPECT_GT(d.darker, d.brighter) << "a larger pdf darkens";
}

TEST_F(ShaderFaultControls, SphereLightPdfFivePercentOff) {
  // Measured: unfaulted 0/3072 diverged, mean 2.2e-8; faulted 2204 diverged (all darker),
  // summed 8.95, mean 3.0e-3 (bounds 2, 0.02, 2.5e-7).
  const ImageDiff d =
      control(softShadowScene(gpu::LIGHT_SPHERE), "sphere light pdf x1.05",
              distribution(/* measured 2.2e-8 */ 2.5e-7), gpu::TEST_FAULT_AREA_LIGHT_PDF);
  EXPECT_GT(d.darker, d.brighter) << "a larger pdf darkens";
}

}  // namespace
}  // namespace curtain::test
