// Command-line parsing for `curtain`: every bad value is an Error naming the option and the text.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "core/error.h"
#include "core/parse_number.h"
#include "core/sampling/sample_table.h"

namespace curtain {

struct CliOptions {
  std::string command;               // render | view | converge | info | help | version
  std::optional<std::string> scene;  // none: the built-in default scene
  std::string output = "curtain.png";
  std::optional<std::string> exr;
  std::optional<std::string> stats;
  std::optional<uint32_t> width, height, spp, maxDepth, seed;
  // render only: the sample tables' kind and the pixel filter (FILTER_*); defaults in RenderOptions.
  std::optional<sampling::SamplerKind> sampler;
  std::optional<uint32_t> pixelFilter;
  std::string device;
  bool validation = false;
  bool quiet = false;
  // view only: stop after N frames, save the last presented frame, replay input events, and a
  // fixed number of samples per frame instead of sizing each frame to stay interactive.
  std::optional<uint32_t> frames, sppPerFrame;
  std::optional<std::string> screenshot, script;
  // render only: stop once the half-buffer estimate of relMSE falls below this (--spp the cap).
  std::optional<double> targetError;
  // converge only: output folder, samplers to compare, largest spp, a reference EXR to measure
  // against (none: the command renders one).
  std::optional<std::string> outDir, reference;
  std::vector<sampling::SamplerKind> samplers;
  std::optional<uint32_t> maxSpp;
  // render, view, converge: light from outside (docs/environment.md). --env FILE (.hdr, .exr) or
  // "none"; the intensity scales it (a constant sky or a map), the rotation turns it about +Y.
  std::optional<std::string> environment;
  std::optional<double> environmentIntensity, environmentRotationDegrees;
  // render, view: the display transform of PNG and window images (EXR stays linear).
  std::optional<double> exposureEv;
  std::optional<uint32_t> tonemap;  // gpu::TONEMAP_*
};

Result<CliOptions> parseCommandLine(const std::vector<std::string>& args);
std::string usageText();

}  // namespace curtain
