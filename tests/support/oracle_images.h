// GPU images against the oracle's images of the same scene and samples (design.md §4), shared by
// the gpu and effects test groups (tests/CMakeLists.txt adds the source to them); the comparison
// itself is support/image_compare.h.
#pragma once

#include "core/image_io.h"
#include "oracle/render_image.h"
#include "support/image_compare.h"

namespace curtain::test {

// compareImages of the GPU's float image (a) against the oracle's (b), threshold 1e-3.
ImageDiff compareImages(const LinearImage& gpu, const oracle::OracleImage& ref);

LinearImage toLinear(const oracle::OracleImage& image);
std::vector<glm::dvec3> toDouble(const LinearImage& image);

}  // namespace curtain::test
