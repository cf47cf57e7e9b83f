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

ImageDiff compareImages(const LinearImage& gpu, const oracle::OracleImage& ref) {
  ImageDiff d;
  EXPECT_EQ(gpu.pixels.size(), ref.pixels.size());
  const size_t n = std::min(gpu.pixels.size(), ref.pixels.size());
  size_t above = 0;
  for (size_t i = 0; i < n; ++i) {
    double worst = 0.0, sum = 0.0;
    for (int c = 0; c < 3; ++c) {
      const double e = std::abs(double(gpu.pixels[i][c]) - ref.pixels[i][c]);
      sum += e;
      worst = std::max(worst, e);
    }
    d.maxAbs = std::max(d.maxAbs, worst);
    if (worst > 1e-3) {
      ++above;
    } else {
      d.meanAbs += sum;
    }
  }
  d.meanAbs /= 3.0 * double(std::max<size_t>(1, n - above));
  d.fractionAbove = double(above) / double(std::max<size_t>(1, n));
  return d;
}

LinearImage toLinear(const oracle::OracleImage& image) {
  LinearImage out{image.width, image.height, {}};
  out.pixels.reserve(image.pixels.size());
  for (const glm::dvec3& p : image.pixels) out.pixels.push_back(glm::vec3(p));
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
