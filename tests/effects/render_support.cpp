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
  out.image = r.linearImage();
  out.rays = r.rayCounts();
  out.tables = r.sampleTables();
  out.maxDepth = r.effectiveMaxDepth();
  out.error = r.estimateError();
  return out;
}

void saveImage(const std::string& test, const std::string& name, const LinearImage& image) {
  std::string stem = name;
  for (char& c : stem) {
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  }
  (void)writeImage(outputDir(test) / (stem + ".png"), image);
}

}  // namespace curtain::test
