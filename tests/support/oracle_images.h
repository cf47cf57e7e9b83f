// GPU images against the oracle's images of the same scene and samples (design.md §4), shared by
// the gpu and effects test groups (tests/CMakeLists.txt adds the source to them).
#pragma once

#include "core/image_io.h"
#include "oracle/render_image.h"

namespace curtain::test {

// The fraction of pixels where some channel differs by more than 1e-3 (diverged ray trees), the
// mean |difference| over the other pixels and channels, and the largest difference.
struct ImageDiff {
  double meanAbs = 0.0;
  double maxAbs = 0.0;
  double fractionAbove = 0.0;
};
ImageDiff compareImages(const LinearImage& gpu, const oracle::OracleImage& ref);

LinearImage toLinear(const oracle::OracleImage& image);

}  // namespace curtain::test
