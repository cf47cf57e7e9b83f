// Whole images from the oracle, sampled exactly as the trace kernel samples them, for the image
// tests that compare the two (design.md §4).
#pragma once

#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "../core/error.h"
#include "../core/sample_points.h"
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

// Samples s in [0, samplesPerPixel) of every pixel, each value from curtain::samplePoint with
// `tables` exactly as docs/distribution.md places it: the pixel dimension (warped by the tent when
// pixelFilter is FILTER_TENT), the lens (thin lens), the time (motion blur: every ray of the
// sample's tree sees the primitives at that time; without motion, time = shutterOpen), the light
// tables per bounce and light index, the gloss tables per bounce. The pixel is the mean of its
// samples' radiance, a sample outside a fisheye's circle counting as 0 with no ray. Rows are
// shared among `threads` std::threads; the result does not depend on the thread count. Errors: an
// unsupported camera projection or light type, a zero size or sample count, a sample dimension
// the scene needs (neededDimensions) missing from the tables.
Result<OracleImage> renderImage(const Scene& scene, uint32_t width, uint32_t height,
                                uint32_t samplesPerPixel, const SampleTables& tables,
                                uint32_t pixelFilter, const TraceOptions& options,
                                unsigned threads = 2);

// The foundation's form: sample s of pixel (x, y) sits at
// pixelSamplePosition(pixelTable, x, y, s, seed) (host/core/sample_tables.h), box filter; any other
// dimension the scene needs comes from makeSampleTables(Stratified, seed, ...), which is what the
// renderer's default options make (with pixelTable = makeStratified02Table(SAMPLE_TABLE_SIZE,
// seed) the image is the renderer's, sample for sample). Errors as above, and an empty table.
Result<OracleImage> renderImage(const Scene& scene, uint32_t width, uint32_t height,
                                uint32_t samplesPerPixel, const std::vector<glm::vec2>& pixelTable,
                                uint32_t seed, const TraceOptions& options, unsigned threads = 2);

}  // namespace curtain::oracle
