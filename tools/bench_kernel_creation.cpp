// bench_kernel_creation: seconds it takes to create the trace kernel's pipeline for each scene's
// specialised variant and for the full variant (the start-up that every render, test and
// scale-out task pays; on lavapipe it is an LLVM compile), with the specialisation constants
// applied on the host (vk/spirv_specialise.h, what the renderer does) and by the driver alone.
// Median of --repeat creations.
//   bench_kernel_creation [--repeat R] [--spirv FILE.spv] [SCENE ...]
// --spirv takes the trace kernel's SPIR-V from a file instead of the embedded one (to compare a
// shader change without rebuilding). Without scenes: the built-in one and scenes/*.json.
#include <algorithm>
#include <cstring>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "core/default_scene.h"
#include "core/feature_set.h"
#include "core/parse_number.h"
#include "core/scene_loader.h"
#include "render/embedded_shaders.h"
#include "tool_options.h"
#include "vk/context.h"
#include "vk/kernel.h"

using namespace curtain;
using curtain::tools::optionValue;
using curtain::tools::valueOrExit;

namespace {

std::vector<uint32_t> readSpirv(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::vector<char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (bytes.empty() || bytes.size() % 4 != 0) {
    std::fprintf(stderr, "bench_kernel_creation: %s: not a SPIR-V file\n", path.c_str());
    std::exit(2);
  }
  std::vector<uint32_t> words(bytes.size() / 4);
  std::memcpy(words.data(), bytes.data(), bytes.size());
  return words;
}

// A fresh context for each creation: a context compiles a variant once and keeps it.
double medianCreationSeconds(std::span<const uint32_t> spirv,
                             const std::vector<uint32_t>& specialization, vk::Specialisation where,
                             uint32_t repeat) {
  std::vector<double> t;
  for (uint32_t i = 0; i < repeat; ++i) {
    auto ctx = vk::Context::create({});
    if (!ctx.ok()) {
      std::fprintf(stderr, "bench_kernel_creation: %s\n", ctx.error().message.c_str());
      std::exit(1);
    }
    auto start = std::chrono::steady_clock::now();
    vk::Kernel kernel(*ctx.value(), "trace", spirv, specialization, where);
    t.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  }
  std::sort(t.begin(), t.end());
  return t[t.size() / 2];
}

}  // namespace

int main(int argc, char** argv) {
  const char* kTool = "bench_kernel_creation";
  uint32_t repeat = 3;
  std::string spirvFile;
  std::vector<std::string> files;
  for (int i = 1; i < argc; ++i) {
    std::string a = argv[i];
    if (a == "--repeat") {
      repeat = valueOrExit(kTool, parseUnsigned(a, optionValue(kTool, argc, argv, i), 1, 100));
    } else if (a == "--spirv") {
      spirvFile = optionValue(kTool, argc, argv, i);
    } else {
      files.push_back(a);
    }
  }
  if (files.empty()) {
    files.push_back("");
    for (const auto& e : std::filesystem::directory_iterator(std::string(CURTAIN_SOURCE_DIR) + "/scenes")) {
      if (e.path().extension() == ".json") files.push_back(e.path().string());
    }
    std::sort(files.begin() + 1, files.end());
  }
  auto ctx = vk::Context::create({});
  if (!ctx.ok()) {
    std::fprintf(stderr, "%s: %s\n", kTool, ctx.error().message.c_str());
    return 1;
  }
  std::vector<uint32_t> fromFile;
  std::span<const uint32_t> spirv = curtain_shaders_find("trace");
  if (!spirvFile.empty()) {
    fromFile = readSpirv(spirvFile);
    spirv = fromFile;
  }
  std::printf("device: %s; trace kernel %zu bytes of SPIR-V; median of %u\n",
              ctx.value()->deviceName().c_str(), spirv.size() * 4, repeat);
  double sumHost = 0.0, sumDriver = 0.0;
  uint32_t count = 0;
  for (const std::string& file : files) {
    Scene scene;
    if (file.empty()) {
      scene = makeWhittedScene();
    } else {
      auto loaded = loadScene(file);
      if (!loaded.ok()) {
        std::fprintf(stderr, "%s: skipped: %s\n", kTool, loaded.error().message.c_str());
        continue;
      }
      scene = std::move(loaded.value());
    }
    const FeatureSet f = analyzeScene(scene, scene.settings.maxDepth);
    const uint32_t depth = scene.settings.maxDepth;
    const std::vector<uint32_t> spec{depth + 1, f.mask, 0u, 0u};
    const double host = medianCreationSeconds(spirv, spec, vk::Specialisation::OnHost, repeat);
    const double driver =
        medianCreationSeconds(spirv, spec, vk::Specialisation::InDriver, repeat);
    sumHost += host;
    sumDriver += driver;
    ++count;
    std::printf("%-36s mask 0x%08x  host %.3f s  driver only %.3f s\n",
                file.empty() ? "<built-in whitted>" : std::filesystem::path(file).filename().c_str(),
                f.mask, host, driver);
    std::fflush(stdout);
  }
  const std::vector<uint32_t> all{9u, gpu::FEATURE_ALL, 0u, 0u};
  const double fullHost = medianCreationSeconds(spirv, all, vk::Specialisation::OnHost, repeat);
  const double fullDriver =
      medianCreationSeconds(spirv, all, vk::Specialisation::InDriver, repeat);
  std::printf("mean over %u scenes: host %.3f s, driver only %.3f s; full variant: host %.3f s, "
              "driver only %.3f s\n",
              count, count ? sumHost / count : 0.0, count ? sumDriver / count : 0.0, fullHost,
              fullDriver);
  return 0;
}
