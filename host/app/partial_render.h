// The render side of a split render (docs/scale_out.md): what a partial records about the run it
// belongs to, and writing one from the renderer's accumulators.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include "core/error.h"
#include "render/renderer.h"

namespace curtain {

// "0.1.0" and the git commit CMake configured the build at ("" when unknown).
const char* curtainVersion();
const char* curtainCommit();

// The options that change a partial's sums or the merged PNG, as "key=value" pairs in a fixed
// order: size, spp (the whole sequence), seed, sampler, filter, max-depth (asked and used),
// min-contribution, exposure, tonemap, time ("shutter" when the scene's own). The scene itself
// (camera, motion, environment) is in the scene hash.
std::string imageOptionsText(const RenderOptions& options, uint32_t effectiveMaxDepth,
                             uint32_t totalSamples, std::optional<double> time);

// The value of `key` in such a list, or "" when absent.
std::string optionValue(const std::string& options, const std::string& key);

struct PartialRun {
  std::string sceneHash, options, scene, device;
  uint32_t first = 0, end = 0, total = 0;
};

// Writes the renderer's raw sums (samples [run.first, run.end)) as a partial EXR.
Status writeRenderPartial(const std::string& path, Renderer& renderer, const PartialRun& run);

}  // namespace curtain
