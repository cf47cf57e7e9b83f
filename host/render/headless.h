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

struct RenderSummary {
  double wallSeconds = 0.0;
  double gpuSeconds = 0.0;  // timestamp queries; 0 when the device has none
  bool timestamps = false;
  uint32_t samplesPerPixel = 0;
  uint32_t dispatches = 0;
  RayCounts rays;
  ErrorEstimate error;
  double mraysPerSecond() const { return wallSeconds > 0.0 ? rays.total() / wallSeconds * 1e-6 : 0.0; }
};

RenderSummary renderProgressive(Renderer& renderer, const HeadlessOptions& options);

std::string summaryText(const RenderSummary& summary);
nlohmann::json summaryJson(const RenderSummary& summary);

}  // namespace curtain
