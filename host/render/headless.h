// Headless progressive rendering: dispatches sized to stay short, a progress line on stderr,
// and a summary (text and JSON) of time, samples and rays.
#pragma once

#include <nlohmann/json.hpp>

#include <string>

#include "renderer.h"

namespace curtain {

struct HeadlessOptions {
  uint32_t samplesPerPixel = 16;
  double targetDispatchSeconds = 0.25;  // one dispatch stays about this short
  bool progress = true;                 // progress line on stderr
  double targetError = 0.0;             // > 0: stop once the estimated relMSE falls below it
};

// What one render pays before its first sample (wall seconds; the front end measures them): a
// short task of a split render (docs/scale_out.md) pays all of it again.
struct StartupCost {
  double deviceSeconds = 0.0;     // Vulkan instance and device creation
  double sceneLoadSeconds = 0.0;  // reading and importing the scene file(s)
  double bvhSeconds = 0.0;        // BVH build (or, with --bvh-cache, the cache read)
  double tableSeconds = 0.0;      // sample tables
  // The rest of Renderer::create: flattening, GPU upload, buffers, kernel pipelines.
  double gpuSetupSeconds = 0.0;
  double total() const {
    return deviceSeconds + sceneLoadSeconds + bvhSeconds + tableSeconds + gpuSetupSeconds;
  }
};

struct RenderSummary {
  double wallSeconds = 0.0;
  double gpuSeconds = 0.0;  // timestamp queries; 0 when the device has none
  bool timestamps = false;
  uint32_t samplesPerPixel = 0;
  uint32_t dispatches = 0;
  RayCounts rays;
  ErrorEstimate error;
  StartupCost startup;
  double mraysPerSecond() const { return wallSeconds > 0.0 ? rays.total() / wallSeconds * 1e-6 : 0.0; }
};

RenderSummary renderProgressive(Renderer& renderer, const HeadlessOptions& options);

std::string summaryText(const RenderSummary& summary);
nlohmann::json summaryJson(const RenderSummary& summary);

}  // namespace curtain
