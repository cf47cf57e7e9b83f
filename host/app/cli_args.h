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
  std::string command;               // render | merge | view | converge | info | help | version
  std::optional<std::string> scene;  // none: the built-in default scene
  std::string output = "curtain.png";
  bool outputGiven = false;  // -o was on the command line (a partial render writes no PNG without)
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
  // render, view, converge: one wavelength in nm instead of sampled ones, on a spectral scene
  // (docs/spectral.md, "One wavelength").
  std::optional<double> wavelengthNm;
  // render, view: the display transform of PNG and window images (EXR stays linear).
  std::optional<double> exposureEv;
  std::optional<uint32_t> tonemap;  // gpu::TONEMAP_*
  // render only (docs/scale_out.md): samples [first, end) of the --spp sequence, written as a
  // partial accumulation EXR.
  std::optional<std::pair<uint32_t, uint32_t>> sampleRange;
  std::optional<std::string> partial;
  // render only: one instant of the scene's animation and motion timeline, in scene seconds
  // (the shutter collapsed there); --frame N --fps F means --time N / F.
  std::optional<double> time, fps;
  std::optional<uint32_t> frame;
  // render, info: a folder of cached BVHs keyed by the scene's content and the build options.
  std::optional<std::string> bvhCache;
  // merge only: the partial EXRs, whether missing ranges are allowed, a per-partial listing.
  std::vector<std::string> inputs;
  bool allowGaps = false;
  bool report = false;
};

// The instant --time, or --frame / --fps, asks for (none: the scene's own shutter).
std::optional<double> requestedTime(const CliOptions& o);

Result<CliOptions> parseCommandLine(const std::vector<std::string>& args);
std::string usageText();

}  // namespace curtain
