// The renderer's own error estimate (two interleaved half-buffers, Renderer::estimateError) against
// the true error, measured with a reference, on two scenes whose noise has different sources: the
// built-in Whitted scene (point lights: only the pixel footprint is sampled, edges and mirrored or
// refracted edges) and scenes/soft_shadows.json (three area lights: penumbrae). And
// `--target-error` (HeadlessOptions::targetError) stops where the true error is near the target.
//
// What the factor must be (renderer.h). For independent samples (the random sampler) the estimate
// is unbiased: estimate / true is 1 in expectation. Its spread is large, though: every pixel of a
// render shifts one shared sample table (Cranley-Patterson rotation), so the image's error is set
// by that table's Fourier spectrum at the few low frequencies that dominate an edge's, and one
// table's luck moves all pixels together (measured per seed: 0.65 to 2.3). Pooled over 4 seeds
// the ratio must lie in [0.5, 2]. For stratified and blue-noise samples the full set is better
// than either half, so the estimate is an upper bound that grows looser with N (measured 2x to
// 30x at 16-64 spp): both sides are asserted around the pooled ratio measured for each scene,
// sampler and count (written where checkScene is called), within a factor 2 either way (the
// noise allowance of the random case), and never below 0.7 (0.5 for relMSE). The stratified
// sampler's index shuffle (docs/distribution.md) left these ratios where they were: pooled MSE
// ratio on soft_shadows 7.71 -> 7.68 at 16 spp, 22.8 -> 22.8 at 64 (relMSE 4.40 -> 3.52, 6.96
// -> 6.80); blue noise 4.61, 6.22 and random 1.21, 1.11 unchanged; whitted (pixel dimension only,
// which keeps table order) identical. relMSE divides by the image's own noisy mean^2 instead of the
// reference's, which biases it low where a few samples hit something bright (soft_shadows' visible
// lights: 0.75), so its lower bound is 0.5. Separately, the estimate must keep falling with N (the
// halves must converge to the same image): the regression test of the half-buffer split
// (trace.comp). The true error of an image x against a reference r rendered independently (other
// seed) is MSE(x - r) - MSE(r); MSE(r) is the reference's own estimate, unbiased because the
// reference uses random samples, and 1/16 of the smallest MSE measured here.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>

#include "../gpu/gpu_fixture.h"
#include "core/default_scene.h"
#include "core/scene_loader.h"
#include "render/convergence.h"
#include "render/headless.h"
#include "support/test_support.h"

namespace curtain::test {
namespace {

using sampling::SamplerKind;

struct TrueError {
  double mse = 0.0, relMse = 0.0;
};

// MSE and relMSE of `image` against the truth, from its errors against `ref` (whose own MSE and
// relMSE `refEstimate` are subtracted: independent errors add).
TrueError trueError(const LinearImage& image, const LinearImage& ref, const ErrorEstimate& refEstimate) {
  Result<ImageErrors> e = measureImageErrors(image, ref);
  EXPECT_TRUE(e.ok()) << e.error().message;
  return TrueError{e->rmse * e->rmse - refEstimate.rmse * refEstimate.rmse, e->relMse - refEstimate.relMse};
}

RenderOptions smallOptions(const Scene& scene, SamplerKind kind, uint32_t seed) {
  RenderOptions o;
  o.width = 64;
  o.height = 48;
  o.maxDepth = scene.settings.maxDepth;
  o.minContribution = scene.settings.minContribution;
  o.sampler = kind;
  o.seed = seed;
  return o;
}

// Pooled ratios estimate / true measured on lavapipe (seeds 7-10) at 16 and 64 spp.
struct MeasuredRatios {
  double mse16, rel16, mse64, rel64;
};
struct SceneRatios {
  MeasuredRatios stratified, blueNoise;
};

class HalfBufferEstimate : public GpuTest {
 protected:
  void checkScene(const Scene& scene, const char* name, const SceneRatios& measured) {
    constexpr uint32_t kMaxSpp = 64, kReferenceSpp = 16 * kMaxSpp;
    Result<GpuReference> ref =
        renderGpuReference(ctx(), scene, smallOptions(scene, SamplerKind::Random, 0xC0FFEE), kReferenceSpp);
    ASSERT_TRUE(ref.ok()) << ref.error().message;
    std::printf("%s: reference %u spp, own MSE %.3g relMSE %.3g\n", name, kReferenceSpp,
                ref->estimate.rmse * ref->estimate.rmse, ref->estimate.relMse);
    for (SamplerKind kind : {SamplerKind::Random, SamplerKind::Stratified, SamplerKind::BlueNoise}) {
      const std::string kindName(sampling::samplerKindName(kind));
      for (uint32_t spp : {16u, kMaxSpp}) {
        // Pooled over seeds: every pixel of one render shares one sample table (shifted per
        // pixel), so one table's luck moves the whole image's error together (see the top).
        double estMse = 0, trueMse = 0, estRel = 0, trueRel = 0;
        std::string perSeed;
        for (uint32_t seed : kSeeds) {
          auto r = Renderer::create(ctx(), scene, smallOptions(scene, kind, seed));
          ASSERT_TRUE(r.ok()) << r.error().message;
          while (r.value()->samplesDone() < spp) r.value()->addSamples(std::min(16u, spp - r.value()->samplesDone()));
          const ErrorEstimate est = r.value()->estimateError();
          const TrueError t = trueError(r.value()->linearImage(), ref->image, ref->estimate);
          ASSERT_GT(t.mse, 0.0);
          estMse += est.rmse * est.rmse, trueMse += t.mse, estRel += est.relMse, trueRel += t.relMse;
          char buf[32];
          std::snprintf(buf, sizeof(buf), " %.2f", est.rmse * est.rmse / t.mse);
          perSeed += buf;
        }
        const double ratioMse = estMse / trueMse, ratioRel = estRel / trueRel;
        std::printf("%s %-10s %3u spp: true MSE %.4g relMSE %.4g | estimated MSE %.4g relMSE %.4g | "
                    "ratio MSE %.3f relMSE %.3f (MSE ratio per seed:%s)\n",
                    name, kindName.c_str(), spp, trueMse / kSeeds.size(), trueRel / kSeeds.size(),
                    estMse / kSeeds.size(), estRel / kSeeds.size(), ratioMse, ratioRel, perSeed.c_str());
        if (kind == SamplerKind::Random) {
          EXPECT_GT(ratioMse, 0.5) << name << " " << kindName << " " << spp;
          EXPECT_LT(ratioMse, 2.0) << name << " " << kindName << " " << spp;
          EXPECT_GT(ratioRel, 0.5) << name << " " << kindName << " " << spp;
          EXPECT_LT(ratioRel, 2.0) << name << " " << kindName << " " << spp;
        } else {
          const MeasuredRatios& m =
              kind == SamplerKind::Stratified ? measured.stratified : measured.blueNoise;
          const double mse = spp == 16 ? m.mse16 : m.mse64, rel = spp == 16 ? m.rel16 : m.rel64;
          EXPECT_GT(ratioMse, std::max(0.7, mse / 2)) << name << " " << kindName << " " << spp;
          EXPECT_LT(ratioMse, 2 * mse) << name << " " << kindName << " " << spp;
          EXPECT_GT(ratioRel, std::max(0.5, rel / 2)) << name << " " << kindName << " " << spp;
          EXPECT_LT(ratioRel, 2 * rel) << name << " " << kindName << " " << spp;
        }
      }
    }
  }
  static constexpr std::array<uint32_t, 4> kSeeds = {7, 8, 9, 10};
};

TEST_F(HalfBufferEstimate, TracksTrueErrorOnWhittedScene) {
  // Measured pooled ratios MSE, relMSE: stratified 4.66, 4.22 (16 spp) and 20.99, 18.85 (64);
  // blue noise 4.08, 3.59 and 6.43, 5.86. Bounds: a factor 2 either way.
  checkScene(makeWhittedScene(), "whitted",
             {{4.659, 4.216, 20.989, 18.848}, {4.076, 3.588, 6.426, 5.860}});
}

TEST_F(HalfBufferEstimate, TracksTrueErrorOnSoftShadows) {
  Result<Scene> scene = loadScene(sourceDir() / "scenes/soft_shadows.json");
  ASSERT_TRUE(scene.ok()) << scene.error().message;
  // Measured pooled ratios MSE, relMSE: stratified 7.68, 3.52 (16 spp) and 22.84, 6.80 (64);
  // blue noise 4.61, 2.10 and 6.22, 2.28. Bounds: a factor 2 either way.
  checkScene(scene.value(), "soft_shadows",
             {{7.678, 3.524, 22.842, 6.800}, {4.613, 2.098, 6.223, 2.281}});
}

// The halves converge to the same image for every sampler: from 16 to 256 spp the estimate falls
// like the error, 1/N or faster for independent halves, so by more than 4x (16x expected). With
// plain index parity as the split, PMJ02's stayed at relMSE 0.019 (0.0223 at 16, 0.0194 at 256).
TEST_F(HalfBufferEstimate, EstimateKeepsFallingForEverySampler) {
  Result<Scene> scene = loadScene(sourceDir() / "scenes/soft_shadows.json");
  ASSERT_TRUE(scene.ok()) << scene.error().message;
  for (SamplerKind kind : {SamplerKind::Random, SamplerKind::Stratified, SamplerKind::BlueNoise}) {
    auto r = Renderer::create(ctx(), scene.value(), smallOptions(scene.value(), kind, 7));
    ASSERT_TRUE(r.ok()) << r.error().message;
    r.value()->addSamples(16);
    const double at16 = r.value()->estimateError().relMse;
    for (int i = 0; i < 15; ++i) r.value()->addSamples(16);
    const double at256 = r.value()->estimateError().relMse;
    std::printf("%-10s estimated relMSE %.4g at 16 spp, %.4g at 256 spp (%.1fx lower)\n",
                std::string(sampling::samplerKindName(kind)).c_str(), at16, at256, at16 / at256);
    EXPECT_LT(at256, at16 / 4.0) << sampling::samplerKindName(kind);
  }
}

// --target-error: the render stops once the estimate is below the target, and the true error
// there is near it (random sampler: the estimate is unbiased, its relMSE form up to 1.33x low on
// this scene, see the top, hence 1.5; the last dispatch's overshoot only lowers the error).
TEST_F(HalfBufferEstimate, TargetErrorStopsNearTheTarget) {
  Result<Scene> scene = loadScene(sourceDir() / "scenes/soft_shadows.json");
  ASSERT_TRUE(scene.ok()) << scene.error().message;
  Result<GpuReference> ref =
      renderGpuReference(ctx(), scene.value(), smallOptions(scene.value(), SamplerKind::Random, 0xC0FFEE), 2048);
  ASSERT_TRUE(ref.ok()) << ref.error().message;
  auto r = Renderer::create(ctx(), scene.value(), smallOptions(scene.value(), SamplerKind::Random, 7));
  ASSERT_TRUE(r.ok()) << r.error().message;
  HeadlessOptions ho;
  ho.samplesPerPixel = 4096;  // the cap, far above what the target needs
  ho.progress = false;
  ho.targetError = 2e-3;
  ho.targetDispatchSeconds = 0.02;  // small steps: the stop lands close to the target
  RenderSummary s = renderProgressive(*r.value(), ho);
  const TrueError t = trueError(r.value()->linearImage(), ref->image, ref->estimate);
  std::printf("target relMSE %.3g: stopped at %u spp, estimated %.4g, true %.4g\n", ho.targetError,
              s.samplesPerPixel, s.error.relMse, t.relMse);
  EXPECT_LT(s.samplesPerPixel, ho.samplesPerPixel);
  EXPECT_LT(s.error.relMse, ho.targetError);
  EXPECT_LT(t.relMse, 1.5 * ho.targetError);
  EXPECT_GT(t.relMse, 0.25 * ho.targetError);  // it did not run far past the target either
}

}  // namespace
}  // namespace curtain::test
