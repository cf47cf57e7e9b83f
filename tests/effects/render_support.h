// GPU renders and image comparisons shared by the effects tests.
#pragma once

#include <cstdint>
#include <string>

#include "core/image_io.h"
#include "core/scene.h"
#include "oracle/render_image.h"
#include "render/renderer.h"
#include "support/image_compare.h"
#include "support/oracle_images.h"

namespace curtain::test {

struct GpuRender {
  LinearImage image;
  RayCounts rays;
  SampleTables tables;  // the tables the renderer made (the oracle takes the same ones)
  uint32_t maxDepth = 1;
  ErrorEstimate error;  // the renderer's own estimate from its even and odd half-images
};

// Renders `spp` samples per pixel, `perDispatch` at a time. Fails the test on an error.
GpuRender renderGpu(vk::Context& ctx, const Scene& scene, const RenderOptions& options, uint32_t spp,
                    uint32_t perDispatch = 8);

// A GPU render and the oracle's image of the same scene with the same sample tables (box filter,
// the render options' depth and cut-off), compared pixel by pixel (support/image_compare.h). Both
// images are saved under <build>/Testing/<test>/ as <name>_gpu.png and <name>_oracle.png.
struct OracleComparison {
  GpuRender gpu;
  LinearImage oracle;
  ImageDiff diff;
};
OracleComparison renderAndCompareWithOracle(vk::Context& ctx, const Scene& scene,
                                            const RenderOptions& options, uint32_t spp,
                                            const std::string& test, const std::string& name);

// Writes `image` as <build>/Testing/<test>/<name>.png (for looking at, never compared).
void saveImage(const std::string& test, const std::string& name, const LinearImage& image);

}  // namespace curtain::test
