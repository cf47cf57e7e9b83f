// Convergence of the samplers on a soft-shadow scene (issue 4): at equal samples per pixel,
// stratified (PMJ02) and blue-noise (best candidate + void-and-cluster shifts) tables give a lower
// RMSE than independent random points. Measured against a high-spp reference and printed.
//
// Why it must hold: the pixel value is a 4D integral (sub-pixel position x light position) of a
// bounded integrand that is smooth except along edges (the sphere's silhouette, the penumbra's
// boundaries). Independent points have error sigma / sqrt(N); well-distributed 2D points in each
// dimension cut the variance of the smooth, dominant part (the light-position integral of the
// penumbra), e.g. O(N^-1.5) for jittered strata of a piecewise-continuous 2D integrand (Mitchell
// 1996, "Consequences of Stratified Sampling in Graphics"). The reference's own error is kept
// apart: another seed (independent tables and shifts), 4096 spp, blue noise. (Until the stratified
// sampler's dimensions were decorrelated by the per-dimension index shuffle of
// docs/distribution.md, its 4D points were correlated and its error stopped falling near 8e-4
// here; the shuffle removed that floor: about 5e-4 at 256 spp against 9.5e-4 before.)
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "../gpu/gpu_fixture.h"
#include "effect_scenes.h"
#include "render_support.h"

namespace curtain::test {
namespace {

double rmse(const LinearImage& a, const LinearImage& b) {
  double sum = 0.0;
  for (size_t i = 0; i < a.pixels.size(); ++i) {
    for (int c = 0; c < 3; ++c) {
      const double e = double(a.pixels[i][c]) - double(b.pixels[i][c]);
      sum += e * e;
    }
  }
  return std::sqrt(sum / (3.0 * double(a.pixels.size())));
}

class Convergence : public GpuTest {};

TEST_F(Convergence, StratifiedAndBlueNoiseBeatRandom) {
  const Scene scene = softShadowScene(gpu::LIGHT_RECTANGLE);
  RenderOptions ro;
  ro.width = 64;
  ro.height = 48;
  ro.sampler = sampling::SamplerKind::BlueNoise;
  ro.seed = 1001;
  const uint32_t referenceSpp = 4096;
  GpuRender reference = renderGpu(ctx(), scene, ro, referenceSpp, 256);
  ASSERT_FALSE(reference.image.pixels.empty());
  saveImage("convergence", "reference", reference.image);
  // The reference's own error: a second one with independent tables and shifts differs from it by
  // sqrt(2) times that.
  ro.seed = 2002;
  GpuRender second = renderGpu(ctx(), scene, ro, referenceSpp, 256);
  const double referenceError = rmse(reference.image, second.image) / std::sqrt(2.0);

  struct Row {
    sampling::SamplerKind kind;
    double rmse16 = 0.0, rmse256 = 0.0;
  };
  std::vector<Row> rows = {{sampling::SamplerKind::Random}, {sampling::SamplerKind::Stratified},
                           {sampling::SamplerKind::BlueNoise}};
  for (Row& row : rows) {
    RenderOptions o = ro;
    o.sampler = row.kind;
    o.seed = 1;
    auto r = Renderer::create(ctx(), scene, o);
    ASSERT_TRUE(r.ok()) << r.error().message;
    // Progressive: the 256-spp image continues the 16-spp one (every prefix of every table is
    // well distributed, which is what progressive rendering needs).
    r.value()->addSamples(16);
    row.rmse16 = rmse(r.value()->linearImage(), reference.image);
    for (uint32_t done = 16; done < 256; done += 48) r.value()->addSamples(std::min(48u, 256 - done));
    ASSERT_EQ(r.value()->samplesDone(), 256u);
    LinearImage img = r.value()->linearImage();
    row.rmse256 = rmse(img, reference.image);
    saveImage("convergence", std::string(sampling::samplerKindName(row.kind)) + "_256", img);
  }
  std::printf("[convergence] soft shadow (rectangle light), %ux%u, RMSE against a %u-spp "
              "blue-noise reference (seed 1001; its own RMSE ~%.1e, from a second one)\n",
              ro.width, ro.height, referenceSpp, referenceError);
  std::printf("[convergence] %-11s %12s %12s %10s\n", "sampler", "16 spp", "256 spp", "ratio");
  for (const Row& row : rows) {
    std::printf("[convergence] %-11s %12.3e %12.3e %10.2f\n",
                std::string(sampling::samplerKindName(row.kind)).c_str(), row.rmse16, row.rmse256,
                row.rmse16 / row.rmse256);
  }
  const Row& random = rows[0];
  // The reference must be well below the errors it measures.
  EXPECT_LT(referenceError, 0.5 * rows[1].rmse256);
  for (size_t i = 1; i < rows.size(); ++i) {
    EXPECT_LT(rows[i].rmse16, random.rmse16) << sampling::samplerKindName(rows[i].kind);
    EXPECT_LT(rows[i].rmse256, random.rmse256) << sampling::samplerKindName(rows[i].kind);
  }
  // Random points converge as N^-1/2: 16x the samples, ~4x less error (loose: the reference's own
  // error and the finite image make it approximate).
  EXPECT_GT(random.rmse16 / random.rmse256, 3.0);
}

}  // namespace
}  // namespace curtain::test
