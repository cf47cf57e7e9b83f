// Issue 4 convergence measurement: on the soft-shadow scene, the RMSE against a high-spp reference
// of each sampler (random, stratified, bluenoise) at 1, 2, 4, ... spp, and the time per spp. The
// stratified and blue-noise tables should reach a lower error than random at equal spp.
//   bench_convergence [--size WxH] [--reference-spp N] [--max-spp N] [--device NAME] [SCENE]
// Each sampler's image is accumulated progressively (every prefix of a table is well distributed,
// so the 16 spp image is the first 16 samples of the 256 spp one); the reference uses the
// stratified sampler with another seed, so its own error is independent of every row's.
// Measured (160x120, 4096-spp reference, llvmpipe), RMSE at 16 / 256 / 1024 spp, before -> after
// the stratified sampler's index shuffle (docs/distribution.md): stratified 0.0778 / 0.0130 /
// 0.00446 -> 0.0775 / 0.0127 / 0.00357 (512 -> 1024 spp: 1.72x -> 2.01x lower); random
// 0.172 / 0.0439 / 0.0231 and bluenoise 0.104 / 0.0194 / 0.00679 -> 0.00645 (same samples; only
// the reference, a stratified render, changed). Past 1024 spp (--size 32x24 --reference-spp
// 16384 --max-spp 4096), stratified at 1024 / 2048 / 4096 spp: 0.0128 / 0.00774 / 0.00612
// before (flattening), 0.0117 / 0.00556 / 0.00289 after (2x lower per doubling).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "core/scene_loader.h"
#include "render/renderer.h"
#include "vk/context.h"

using namespace curtain;

namespace {

struct Args {
  uint32_t width = 160, height = 120, referenceSpp = 4096, maxSpp = 256;
  std::string device;
  std::filesystem::path scene = std::filesystem::path(CURTAIN_SOURCE_DIR) / "scenes/soft_shadows.json";
};

double rmse(const LinearImage& a, const LinearImage& b) {
  double sum = 0.0;
  for (size_t i = 0; i < a.pixels.size(); ++i) {
    const glm::dvec3 d = glm::dvec3(a.pixels[i]) - glm::dvec3(b.pixels[i]);
    sum += glm::dot(d, d);
  }
  return std::sqrt(sum / (3.0 * double(a.pixels.size())));
}

Result<std::unique_ptr<Renderer>> makeRenderer(vk::Context& ctx, const Scene& scene, const Args& a,
                                               sampling::SamplerKind sampler, uint32_t seed) {
  RenderOptions o;
  o.width = a.width;
  o.height = a.height;
  o.maxDepth = scene.settings.maxDepth;
  o.minContribution = scene.settings.minContribution;
  o.seed = seed;
  o.sampler = sampler;
  return Renderer::create(ctx, scene, o);
}

// Adds samples in dispatches of at most 64 spp, so that no single dispatch runs for long.
void addSamplesInSteps(Renderer& r, uint32_t samples) {
  for (uint32_t done = 0; done < samples;) {
    const uint32_t n = std::min(samples - done, 64u);
    r.addSamples(n);
    done += n;
  }
}

double seconds(const Renderer& r, double wall) { return r.hasTimestamps() ? r.gpuSeconds() : wall; }

}  // namespace

int main(int argc, char** argv) {
  Args a;
  for (int i = 1; i < argc; ++i) {
    const std::string s = argv[i];
    if (s == "--size" && i + 1 < argc) {
      std::sscanf(argv[++i], "%ux%u", &a.width, &a.height);
    } else if (s == "--reference-spp" && i + 1 < argc) {
      a.referenceSpp = uint32_t(std::atoi(argv[++i]));
    } else if (s == "--max-spp" && i + 1 < argc) {
      a.maxSpp = uint32_t(std::atoi(argv[++i]));
    } else if (s == "--device" && i + 1 < argc) {
      a.device = argv[++i];
    } else {
      a.scene = s;
    }
  }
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

  auto ref = makeRenderer(*ctx.value(), scene.value(), a, sampling::SamplerKind::Stratified, 0x5EEDu);
  if (!ref.ok()) {
    std::fprintf(stderr, "%s\n", ref.error().message.c_str());
    return 1;
  }
  auto t0 = std::chrono::steady_clock::now();
  addSamplesInSteps(*ref.value(), a.referenceSpp);
  const double refWall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const LinearImage reference = ref.value()->linearImage();
  std::printf("scene: %s, %ux%u; device: %s; timing: %s\n", a.scene.filename().string().c_str(),
              a.width, a.height, ctx.value()->deviceName().c_str(),
              ref.value()->hasTimestamps() ? "timestamp queries" : "wall clock");
  // The reference's own error adds to every cell (in quadrature); it is about the stratified
  // row's error at referenceSpp, below the last column when referenceSpp >> maxSpp.
  std::printf("reference: stratified, seed 0x5EED, %u spp in %.1f s\n\n", a.referenceSpp,
              seconds(*ref.value(), refWall));
  ref.value().reset();

  std::vector<uint32_t> counts;
  for (uint32_t n = 1; n <= a.maxSpp; n *= 2) counts.push_back(n);
  std::string header = "| sampler |", rule = "|---|";
  for (uint32_t n : counts) {
    header += " " + std::to_string(n) + " spp |";
    rule += "---:|";
  }
  std::printf("RMSE against the reference (linear radiance, all pixels and channels)\n\n%s ms/spp |\n%s---:|\n",
              header.c_str(), rule.c_str());
  for (sampling::SamplerKind kind :
       {sampling::SamplerKind::Random, sampling::SamplerKind::Stratified, sampling::SamplerKind::BlueNoise}) {
    auto r = makeRenderer(*ctx.value(), scene.value(), a, kind, 1);
    if (!r.ok()) {
      std::fprintf(stderr, "%s\n", r.error().message.c_str());
      return 1;
    }
    std::string row = "| " + std::string(sampling::samplerKindName(kind)) + " |";
    auto start = std::chrono::steady_clock::now();
    for (uint32_t n : counts) {
      addSamplesInSteps(*r.value(), n - r.value()->samplesDone());
      char cell[32];
      std::snprintf(cell, sizeof(cell), " %.4g |", rmse(r.value()->linearImage(), reference));
      row += cell;
    }
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    char cell[32];
    std::snprintf(cell, sizeof(cell), " %.2f |", seconds(*r.value(), wall) / r.value()->samplesDone() * 1e3);
    std::printf("%s%s\n", row.c_str(), cell);
    std::fflush(stdout);
  }
  return 0;
}
