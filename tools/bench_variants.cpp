// bench_variants: specialised against full kernel variants. Every scene in scenes/ (plus the built-in one and, when present, a few shared
// scenes) rendered with the full ("uber") kernel variant and with its specialised one, on the same
// samples; prints time per sample and the speed-up.
//   bench_variants [--size WxH] [--spp N] [--repeat R] [--shared DIR] [SCENE ...]
#include <algorithm>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <string>
#include <tuple>
#include <vector>

#include "core/parse_number.h"
#include "core/default_scene.h"
#include "core/scene_loader.h"
#include "render/renderer.h"
#include "vk/context.h"
#include "tool_options.h"

using namespace curtain;
using curtain::tools::optionValue;
using curtain::tools::valueOrExit;

namespace {

struct Timing {
  double secondsPerSample = 0.0;
  double mrays = 0.0;
};

// Median over `repeat` dispatches of `spp` samples each (after one warm-up dispatch).
Timing timeVariant(vk::Context& ctx, const Scene& scene, uint32_t w, uint32_t h, uint32_t spp,
                   uint32_t repeat, bool full) {
  RenderOptions o;
  o.width = w;
  o.height = h;
  o.fullVariant = full;
  auto r = Renderer::create(ctx, scene, o);
  if (!r.ok()) {
    std::fprintf(stderr, "%s\n", r.error().message.c_str());
    return {};
  }
  r.value()->addSamples(1);
  std::vector<double> times;
  uint64_t rays0 = r.value()->rayCounts().total();
  double gpu0 = r.value()->gpuSeconds();
  for (uint32_t i = 0; i < repeat; ++i) {
    double before = r.value()->gpuSeconds();
    r.value()->addSamples(spp);
    double t = r.value()->hasTimestamps() ? r.value()->gpuSeconds() - before : r.value()->lastDispatchSeconds();
    times.push_back(t / spp);
  }
  std::sort(times.begin(), times.end());
  Timing t;
  t.secondsPerSample = times[times.size() / 2];
  double total = r.value()->hasTimestamps() ? r.value()->gpuSeconds() - gpu0 : 0.0;
  if (total > 0.0) t.mrays = double(r.value()->rayCounts().total() - rays0) / total * 1e-6;
  return t;
}

}  // namespace

int main(int argc, char** argv) {
  uint32_t w = 320, h = 240, spp = 2, repeat = 5;
  std::filesystem::path shared = std::filesystem::path(CURTAIN_SOURCE_DIR) / ".." / "shared" / "scenes";
  std::vector<std::string> files;
  const char* kTool = "bench_variants";
  for (int i = 1; i < argc; ++i) {
    std::string a = argv[i];
    if (a == "--size") {
      std::tie(w, h) = valueOrExit(kTool, parseSize(a, optionValue(kTool, argc, argv, i)));
    } else if (a == "--spp") {
      spp = valueOrExit(kTool, parseUnsigned(a, optionValue(kTool, argc, argv, i), 1, 1u << 16));
    } else if (a == "--repeat") {
      repeat = valueOrExit(kTool, parseUnsigned(a, optionValue(kTool, argc, argv, i), 1, 1000));
    } else if (a == "--shared") {
      shared = optionValue(kTool, argc, argv, i);
    } else {
      files.push_back(a);
    }
  }
  std::vector<std::pair<std::string, Scene>> scenes;
  if (files.empty()) {
    scenes.emplace_back("built-in whitted", makeWhittedScene());
    for (const auto& e : std::filesystem::directory_iterator(std::filesystem::path(CURTAIN_SOURCE_DIR) / "scenes")) {
      if (e.path().extension() == ".json") files.push_back(e.path().string());
    }
    for (const char* rel : {"spd/balls-s3.nff", "spd/rings-s2.nff", "spd/mount-s3.nff",
                            "cornell-box/CornellBox-Sphere.obj",
                            "gltf/AttenuationTest/glTF-Binary/AttenuationTest.glb"}) {
      if (std::filesystem::exists(shared / rel)) files.push_back((shared / rel).string());
    }
  }
  for (const std::string& f : files) {
    Result<Scene> s = loadScene(f);
    if (!s.ok()) {
      std::fprintf(stderr, "skipping: %s\n", s.error().message.c_str());
      continue;
    }
    if (s->lights.empty()) s->lights.push_back(makePointLight(s->camera.position, glm::vec3(10.0f), true));
    scenes.emplace_back(std::filesystem::path(f).filename().string(), std::move(s.value()));
  }
  vk::ContextOptions co;
  auto ctx = vk::Context::create(co);
  if (!ctx.ok()) {
    std::fprintf(stderr, "%s\n", ctx.error().message.c_str());
    return 1;
  }
  std::printf("device: %s; %ux%u, %u spp per dispatch, median of %u; timing: %s\n",
              ctx.value()->deviceName().c_str(), w, h, spp, repeat,
              ctx.value()->timestampPeriodNs() > 0 ? "timestamp queries" : "wall clock");
  std::printf("| scene | variant | features left out | full ms/spp | specialised ms/spp | speed-up |\n");
  std::printf("|---|---|---:|---:|---:|---:|\n");
  for (const auto& [name, scene] : scenes) {
    FeatureSet f = analyzeScene(scene, scene.settings.maxDepth);
    Timing full = timeVariant(*ctx.value(), scene, w, h, spp, repeat, true);
    Timing spec = timeVariant(*ctx.value(), scene, w, h, spp, repeat, false);
    std::printf("| %s | %s | %zu | %.2f | %.2f | %.2fx |\n", name.c_str(), f.variantName().c_str(),
                f.absent().size(), full.secondsPerSample * 1e3, spec.secondsPerSample * 1e3,
                spec.secondsPerSample > 0 ? full.secondsPerSample / spec.secondsPerSample : 0.0);
  }
  return 0;
}
