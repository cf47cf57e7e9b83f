// bench_convergence: the RMSE against a high-spp reference of each sampler (random, stratified,
// bluenoise) at 1, 2, 4, ... spp, and the time per spp, as one Markdown table; by default on the
// soft-shadow scene. Stratified and blue-noise tables should reach a lower error than random at
// equal spp.
//   bench_convergence [--size WxH] [--reference-spp N] [--max-spp N] [--device NAME] [SCENE]
// The measurement is render/convergence.h's measureConvergence (the one `curtain converge` runs):
// each sampler's image is accumulated progressively (every prefix of a table is well distributed,
// so the 16 spp image is the first 16 samples of the 256 spp one). The reference is a GPU render
// with the stratified sampler and another seed, so its own error is independent of every row's.
// Figures it printed are in bench/results.md with the commit that measured them.
#include <cstdio>
#include <filesystem>
#include <string>
#include <tuple>
#include <vector>

#include "core/parse_number.h"
#include "core/scene_loader.h"
#include "render/convergence.h"
#include "vk/context.h"
#include "tool_options.h"

using namespace curtain;
using curtain::tools::optionValue;
using curtain::tools::valueOrExit;

namespace {

struct Args {
  uint32_t width = 160, height = 120, referenceSpp = 4096, maxSpp = 256;
  std::string device;
  std::filesystem::path scene = std::filesystem::path(CURTAIN_SOURCE_DIR) / "scenes/soft_shadows.json";
};

constexpr uint32_t kReferenceSeed = 0x5EEDu;
constexpr uint32_t kMeasuredSeed = 1u;

Args parseArgs(int argc, char** argv) {
  const char* kTool = "bench_convergence";
  Args a;
  for (int i = 1; i < argc; ++i) {
    const std::string s = argv[i];
    if (s == "--size") {
      std::tie(a.width, a.height) = valueOrExit(kTool, parseSize(s, optionValue(kTool, argc, argv, i)));
    } else if (s == "--reference-spp") {
      a.referenceSpp = valueOrExit(kTool, parseUnsigned(s, optionValue(kTool, argc, argv, i), 1, 1u << 24));
    } else if (s == "--max-spp") {
      a.maxSpp = valueOrExit(kTool, parseUnsigned(s, optionValue(kTool, argc, argv, i), 1, 1u << 24));
    } else if (s == "--device") {
      a.device = optionValue(kTool, argc, argv, i);
    } else {
      a.scene = s;
    }
  }
  return a;
}

RenderOptions renderOptions(const Scene& scene, const Args& a, sampling::SamplerKind sampler,
                            uint32_t seed) {
  RenderOptions o;
  o.width = a.width;
  o.height = a.height;
  o.maxDepth = scene.settings.maxDepth;
  o.minContribution = scene.settings.minContribution;
  o.seed = seed;
  o.sampler = sampler;
  return o;
}

// The table: one row per sampler, RMSE at each measured spp, then milliseconds per spp (GPU time
// where the device has timestamps, else the dispatches' wall time).
void printTable(const std::vector<ConvergencePoint>& points,
                const std::vector<sampling::SamplerKind>& samplers) {
  std::string header = "| sampler |", rule = "|---|";
  for (const ConvergencePoint& p : pointsOf(points, samplers.front())) {
    header += " " + std::to_string(p.spp) + " spp |";
    rule += "---:|";
  }
  std::printf("RMSE against the reference (linear radiance, all pixels and channels)\n\n%s ms/spp |\n%s---:|\n",
              header.c_str(), rule.c_str());
  for (sampling::SamplerKind kind : samplers) {
    const std::vector<ConvergencePoint> rows = pointsOf(points, kind);
    if (rows.empty()) continue;
    std::string row = "| " + std::string(sampling::samplerKindName(kind)) + " |";
    char cell[32];
    for (const ConvergencePoint& p : rows) {
      std::snprintf(cell, sizeof(cell), " %.4g |", p.error.rmse);
      row += cell;
    }
    const ConvergencePoint& last = rows.back();
    const double seconds = last.gpuSeconds > 0.0 ? last.gpuSeconds : last.wallSeconds;
    std::snprintf(cell, sizeof(cell), " %.2f |", seconds / last.spp * 1e3);
    std::printf("%s%s\n", row.c_str(), cell);
  }
}

}  // namespace

int main(int argc, char** argv) {
  const Args a = parseArgs(argc, argv);
  Result<Scene> scene = loadScene(a.scene);
  if (!scene.ok()) {
    std::fprintf(stderr, "%s\n", scene.error().message.c_str());
    return 1;
  }
  vk::ContextOptions co;
  co.device = a.device;
  auto ctx = vk::Context::create(co);
  if (!ctx.ok()) {
    std::fprintf(stderr, "%s\n", ctx.error().message.c_str());
    return 1;
  }

  Result<GpuReference> reference = renderGpuReference(
      *ctx.value(), scene.value(),
      renderOptions(scene.value(), a, sampling::SamplerKind::Stratified, kReferenceSeed), a.referenceSpp);
  if (!reference.ok()) {
    std::fprintf(stderr, "%s\n", reference.error().message.c_str());
    return 1;
  }
  std::printf("scene: %s, %ux%u; device: %s\n", a.scene.filename().string().c_str(), a.width,
              a.height, ctx.value()->deviceName().c_str());
  // The reference's own error adds to every cell (in quadrature); it is about the stratified
  // row's error at referenceSpp, below the last column when referenceSpp >> maxSpp.
  std::printf("reference: stratified, seed 0x%X, %u spp in %.1f s\n\n", kReferenceSeed,
              a.referenceSpp, reference->seconds);

  ConvergenceOptions options;
  options.render = renderOptions(scene.value(), a, sampling::SamplerKind::Stratified, kMeasuredSeed);
  options.maxSpp = a.maxSpp;
  Result<std::vector<ConvergencePoint>> points =
      measureConvergence(*ctx.value(), scene.value(), options, reference->image);
  if (!points.ok()) {
    std::fprintf(stderr, "%s\n", points.error().message.c_str());
    return 1;
  }
  printTable(points.value(), options.samplers);
  return 0;
}
