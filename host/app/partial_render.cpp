#include "app/partial_render.h"

#include <algorithm>
#include <cstdio>

#include "core/partial_image.h"

#ifndef CURTAIN_VERSION
#define CURTAIN_VERSION "0.1.0"
#endif
#ifndef CURTAIN_GIT_COMMIT
#define CURTAIN_GIT_COMMIT ""
#endif

namespace curtain {

const char* curtainVersion() { return CURTAIN_VERSION; }
const char* curtainCommit() { return CURTAIN_GIT_COMMIT; }

namespace {

// %.9g: enough digits that a float reads back to the same bits.
std::string floatText(double v) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.9g", v);
  return buf;
}

}  // namespace

std::string imageOptionsText(const RenderOptions& o, uint32_t effectiveMaxDepth,
                             uint32_t totalSamples, std::optional<double> time) {
  return "size=" + std::to_string(o.width) + "x" + std::to_string(o.height) +
         " spp=" + std::to_string(totalSamples) + " seed=" + std::to_string(o.seed) +
         " sampler=" + std::string(sampling::samplerKindName(o.sampler)) +
         " filter=" + (o.pixelFilter == gpu::FILTER_TENT ? "tent" : "box") +
         " max-depth=" + std::to_string(o.maxDepth) + "/" + std::to_string(effectiveMaxDepth) +
         " min-contribution=" + floatText(o.minContribution) +
         " exposure=" + floatText(o.exposureEv) + " tonemap=" + std::to_string(o.tonemap) +
         " time=" + (time ? floatText(float(*time)) : std::string("shutter")) +
         " wavelength=" + (o.fixedWavelengthNm > 0.0f ? floatText(o.fixedWavelengthNm) : "sampled");
}

std::string optionValue(const std::string& options, const std::string& key) {
  const std::string needle = key + "=";
  for (size_t start = 0; start < options.size();) {
    size_t space = std::min(options.find(' ', start), options.size());
    if (options.compare(start, needle.size(), needle) == 0) {
      return options.substr(start + needle.size(), space - start - needle.size());
    }
    start = space + 1;
  }
  return "";
}

Status writeRenderPartial(const std::string& path, Renderer& renderer, const PartialRun& run) {
  PartialImage p;
  p.sums = renderer.accumulationSums();
  p.info.sceneHash = run.sceneHash;
  p.info.options = run.options;
  p.info.first = run.first;
  p.info.end = run.end;
  p.info.total = run.total;
  p.info.version = curtainVersion();
  p.info.commit = curtainCommit();
  p.info.scene = run.scene;
  p.info.device = run.device;
  return writePartialExr(path, p);
}

}  // namespace curtain
