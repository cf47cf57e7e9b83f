// Whole images from the oracle, sampled exactly as the trace kernel samples them, for the image
// tests that compare the two (design.md §4).
#pragma once

#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "../core/error.h"
#include "../core/scene.h"
#include "oracle.h"

namespace curtain::oracle {

struct OracleImage {
  uint32_t width = 0;
  uint32_t height = 0;
  std::vector<glm::dvec3> pixels;  // row-major, y = 0 the top row; mean radiance of each pixel
  Stats stats;                     // rays traced for the whole image
  const glm::dvec3& at(uint32_t x, uint32_t y) const { return pixels[size_t(y) * width + x]; }
};

// Sample s in [0, samplesPerPixel) of pixel (x, y) sits at
// pixelSamplePosition(pixelTable, x, y, s, seed) (host/core/sample_tables.h); the pixel is the
// mean of its samples' radiance (box filter). Rows are shared among `threads` std::threads; the
// result does not depend on the thread count. Errors: an unsupported camera projection or light
// type, a zero size or sample count, an empty pixel table.
Result<OracleImage> renderImage(const Scene& scene, uint32_t width, uint32_t height,
                                uint32_t samplesPerPixel, const std::vector<glm::vec2>& pixelTable,
                                uint32_t seed, const TraceOptions& options, unsigned threads = 2);

}  // namespace curtain::oracle
