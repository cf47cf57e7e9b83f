// Shared pieces of the stiff-and-extreme-case tests (issue 8): the report collector, GPU-and-oracle
// renders of one scene with the same samples, image comparison, finiteness checks and scene
// builders (the comparison itself is support/image_compare.h). Every case names its pass criterion
// and records its figures in the report (test-output/stability/report.md under the test's working
// directory, i.e. build/tests/).
#pragma once

#include <glm/glm.hpp>
#include <string>
#include <vector>

#include "core/image_io.h"
#include "core/scene.h"
#include "oracle/render_image.h"
#include "render/renderer.h"
#include "support/image_compare.h"
#include "vk/context.h"

namespace curtain::test {

// Writes this case's section (test-output/stability/cases/<name>.md) and rebuilds report.md from
// every section written so far (ctest runs each test in its own process).
void reportCase(const std::string& name, const std::string& criterion, const std::string& figures,
                bool passed);

struct RenderPair {
  std::vector<glm::dvec3> gpu;     // GPU mean radiance per pixel
  std::vector<glm::dvec3> oracle;  // oracle, same samples and seed
  RayCounts rays;
  oracle::Stats oracleStats;
  size_t nonFinite = 0;            // non-finite values in the GPU accumulators (both halves)
  ImageDiff diff;                  // gpu against oracle
  uint32_t width = 0, height = 0;
};

// Renders `scene` on the GPU (validation on, through ctx) and with the oracle at the same sample
// positions; counts non-finite values of linearImage() (sum / count of every pixel) and of the
// half-buffer error estimate (which reads the odd-sample accumulator too).
RenderPair renderPair(vk::Context& ctx, const Scene& scene, uint32_t width, uint32_t height,
                      uint32_t spp, uint32_t maxDepth = 8, bool withOracle = true);

// Pixels that are darker on the GPU than in the oracle by more than 1% (plus 1e-4): dark speckles
// on a lit surface. Meant for scenes with nothing that casts a shadow onto what is seen (a lit
// plane alone, a lit sphere alone), where every darker pixel is self-shadowing; with
// `requireSmooth`, pixels whose oracle 3x3 neighbourhood has an edge (max > 1.5 min + 1e-4) are
// left out, so that a sample diverging at a real shadow edge is not counted.
size_t countAcnePixels(const RenderPair& r, bool requireSmooth = false);

std::string describe(const RenderPair& r);  // one line of figures

// Scene builders (glTF conventions: metres, +Y up).
Material glassMaterial(float ior, bool fresnel);
Material mirrorMaterial(glm::vec3 reflection);
// A closed cube mesh [c - h, c + h]^3, outward winding.
uint32_t addCube(Scene& scene, glm::vec3 center, float half, uint32_t material);
// A closed icosphere of `subdivisions` levels (20 * 4^s triangles), outward winding.
uint32_t addIcosphere(Scene& scene, glm::vec3 center, float radius, int subdivisions,
                      uint32_t material);
// A checkerboard of n x n quads in the plane y = height, side `size`, centred on (cx, cz).
void addChecker(Scene& scene, float cx, float cz, float height, float size, int n, uint32_t a,
                uint32_t b);

}  // namespace curtain::test
