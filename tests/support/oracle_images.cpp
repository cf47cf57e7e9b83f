#include "oracle_images.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace curtain::test {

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

}  // namespace curtain::test
