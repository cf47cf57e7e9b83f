#include "support/image_compare.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace curtain::test {

ImageDiff compareImages(const std::vector<glm::dvec3>& a, const std::vector<glm::dvec3>& b,
                        double threshold) {
  EXPECT_EQ(a.size(), b.size()) << "images of different sizes";
  ImageDiff d;
  d.pixels = std::min(a.size(), b.size());
  double total = 0.0;
  for (size_t i = 0; i < d.pixels; ++i) {
    double worst = 0.0, sum = 0.0;
    for (int c = 0; c < 3; ++c) {
      double e = std::abs(a[i][c] - b[i][c]);
      if (!std::isfinite(e)) e = INFINITY;
      worst = std::max(worst, e);
      sum += e;
    }
    d.maxAbs = std::max(d.maxAbs, worst);
    total += sum / 3.0;
    if (!(worst <= threshold)) {
      ++d.diverged;
      d.divergedError += sum / 3.0;
      if (a[i].x + a[i].y + a[i].z > b[i].x + b[i].y + b[i].z)
        ++d.brighter;
      else
        ++d.darker;
    }
  }
  d.meanAbs = total / double(std::max<size_t>(d.pixels, 1));
  return d;
}

::testing::AssertionResult withinBounds(const ImageDiff& d, const ImageBounds& b) {
  const bool ok = d.pixels > 0 && d.diverged <= b.diverged && d.divergedError <= b.divergedError &&
                  d.meanAbs <= b.meanAbs;
  char buf[400];
  std::snprintf(buf, sizeof buf,
                "%zu pixels: diverged %zu (bound %zu), their summed error %.3g (bound %.3g), mean "
                "|diff| %.3g (bound %.3g), max %.3g",
                d.pixels, d.diverged, b.diverged, d.divergedError, b.divergedError, d.meanAbs,
                b.meanAbs, d.maxAbs);
  return ok ? ::testing::AssertionSuccess() << buf : ::testing::AssertionFailure() << buf;
}

std::string describe(const ImageDiff& d) {
  char buf[300];
  std::snprintf(buf, sizeof buf,
                "%zu/%zu diverged (err %.3g; %zu brighter, %zu darker), mean |diff| %.3g, max %.3g",
                d.diverged, d.pixels, d.divergedError, d.brighter, d.darker, d.meanAbs, d.maxAbs);
  return buf;
}

}  // namespace curtain::test
