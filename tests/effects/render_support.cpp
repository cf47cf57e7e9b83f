#include "render_support.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "support/test_support.h"

namespace curtain::test {

GpuRender renderGpu(vk::Context& ctx, const Scene& scene, const RenderOptions& options, uint32_t spp,
                    uint32_t perDispatch) {
  GpuRender out;
  auto renderer = Renderer::create(ctx, scene, options);
  EXPECT_TRUE(renderer.ok()) << renderer.error().message;
  if (!renderer.ok()) return out;
  Renderer& r = *renderer.value();
  for (uint32_t done = 0; done < spp;) {
    const uint32_t n = std::min(perDispatch, spp - done);
    r.addSamples(n);
    done += n;
  }
  // No test image may hold samples that the driver's loop limit cut short.
  EXPECT_EQ(r.rayCounts().cutSamples, 0u) << "samples cut short by the driver's loop limit";
  // Nothing was cut short by the driver's loop limit (or it was traced again: say so).
  if (r.rayCounts().truncated > 0) {
    std::printf("[render] %llu pixel dispatch(es) cut short by the driver's loop limit, traced again\n",
                (unsigned long long)r.rayCounts().truncated);
  }
  out.image = r.linearImage();
  out.rays = r.rayCounts();
  out.tables = r.sampleTables();
  out.maxDepth = r.effectiveMaxDepth();
  out.error = r.estimateError();
  return out;
}

OracleComparison renderAndCompareWithOracle(vk::Context& ctx, const Scene& scene,
                                            const RenderOptions& options, uint32_t spp,
                                            const std::string& test, const std::string& name) {
  OracleComparison c;
  c.gpu = renderGpu(ctx, scene, options, spp, 2);
  if (c.gpu.image.pixels.empty()) return c;
  oracle::TraceOptions to;
  to.maxDepth = options.maxDepth;
  to.minContribution = options.minContribution;
  auto ref = oracle::renderImage(scene, options.width, options.height, spp, c.gpu.tables,
                                 gpu::FILTER_BOX, to);
  EXPECT_TRUE(ref.ok()) << ref.error().message;
  if (!ref.ok()) return c;
  c.oracle = toLinear(ref.value());
  c.diff = compareImages(c.gpu.image, ref.value());
  saveImage(test, name + "_gpu", c.gpu.image);
  saveImage(test, name + "_oracle", c.oracle);
  return c;
}

void saveImage(const std::string& test, const std::string& name, const LinearImage& image) {
  std::string stem = name;
  for (char& c : stem) {
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  }
  (void)writeImage(outputDir(test) / (stem + ".png"), image);
}

}  // namespace curtain::test
