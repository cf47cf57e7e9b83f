// bench_build: Curtain's binned SAH build (core/bvh.h) against Embree 3's builds
// (rtcCommitScene at RTC_BUILD_QUALITY_MEDIUM and RTC_BUILD_QUALITY_HIGH) over the same triangles
// on the same number of threads.
//
//   build/tools/bench_build [SCENE ...] [--grid N] [--threads 1,2] [--reps R] [--hash]
//                           [--all-primitives]
//
// SCENE is a scene file; without one, four triangle-only SPD scenes from ../shared/scenes/spd.
// --grid N adds a synthetic wavy height surface of N x N quads (2 N^2 triangles; N = 1000 gives
// 2,000,000). Each build runs --reps times (default 3); the table gives the minimum and median
// seconds of each builder and the ratio of Curtain's median to Embree HIGH's median. Only the
// scene's triangles are given to both builders (spheres and cones are left out), so both build
// over the same primitives; --all-primitives keeps them (Embree then builds over its sphere points
// and cone user geometry). --hash prints an FNV-1a digest of Curtain's tree (nodes, references,
// occlusion priorities): equal digests mean node-for-node equal trees.
#include <embree3/rtcore.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

#include "core/bvh.h"
#include "core/parse_number.h"
#include "core/scene_loader.h"
#include "embree/embree_scene.h"
#include "tool_options.h"

using namespace curtain;
using curtain::tools::optionValue;
using curtain::tools::valueOrExit;

namespace {

const char* kTool = "bench_build";
const char* kDefaultScenes[] = {"spd/teapot-s12.nff", "spd/gears-s4.nff", "spd/mount-s6.nff",
                                "spd/tetra-s7.nff"};

struct Args {
  std::vector<std::string> scenes;
  uint32_t grid = 0;
  std::vector<unsigned> threads{1, 2};
  uint32_t reps = 3;
  bool hash = false;
  bool allPrimitives = false;
};

[[noreturn]] void usage(const std::string& why) {
  std::fprintf(stderr,
               "%s: %s\nusage: bench_build [SCENE ...] [--grid N] [--threads 1,2] [--reps R] "
               "[--hash] [--all-primitives]\n",
               kTool, why.c_str());
  std::exit(2);
}

Args parseArgs(int argc, char** argv) {
  Args a;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--grid") {
      a.grid = valueOrExit(kTool, parseUnsigned("--grid", optionValue(kTool, argc, argv, i), 1, 100000));
    } else if (arg == "--reps") {
      a.reps = valueOrExit(kTool, parseUnsigned("--reps", optionValue(kTool, argc, argv, i), 1, 1000));
    } else if (arg == "--threads") {
      a.threads.clear();
      std::string list = optionValue(kTool, argc, argv, i);
      for (size_t start = 0; start <= list.size();) {
        const size_t end = std::min(list.find(',', start), list.size());
        a.threads.push_back(
            valueOrExit(kTool, parseUnsigned("--threads", list.substr(start, end - start), 1, 256)));
        start = end + 1;
      }
    } else if (arg == "--hash") {
      a.hash = true;
    } else if (arg == "--all-primitives") {
      a.allPrimitives = true;
    } else if (!arg.empty() && arg[0] == '-') {
      usage("unknown option " + arg);
    } else {
      a.scenes.push_back(arg);
    }
  }
  if (a.scenes.empty() && a.grid == 0) {
    for (const char* s : kDefaultScenes) {
      a.scenes.push_back((std::filesystem::path(CURTAIN_SCENES_DIR) / s).string());
    }
  }
  return a;
}

// N x N quads of the surface y = 0.05 (sin 8 pi x + cos 6 pi z) over the unit square, two
// triangles each.
GpuGeometry wavyGrid(uint32_t n) {
  GpuGeometry g;
  g.triangles.reserve(size_t(2) * n * n);
  auto at = [&](uint32_t i, uint32_t j) {
    const float x = float(i) / float(n), z = float(j) / float(n);
    return glm::vec3(x, 0.05f * (std::sin(8.0f * 3.14159265f * x) + std::cos(6.0f * 3.14159265f * z)),
                     z);
  };
  for (uint32_t j = 0; j < n; ++j) {
    for (uint32_t i = 0; i < n; ++i) {
      gpu::Triangle a{}, b{};
      a.v0 = at(i, j), a.v1 = at(i + 1, j), a.v2 = at(i + 1, j + 1);
      b.v0 = at(i, j), b.v1 = at(i + 1, j + 1), b.v2 = at(i, j + 1);
      g.triangles.push_back(a);
      g.triangles.push_back(b);
    }
  }
  return g;
}

uint64_t fnv1a(uint64_t h, const void* data, size_t bytes) {
  const auto* p = static_cast<const unsigned char*>(data);
  for (size_t i = 0; i < bytes; ++i) h = (h ^ p[i]) * 0x100000001b3ull;
  return h;
}

uint64_t treeDigest(const Bvh& bvh) {
  uint64_t h = 0xcbf29ce484222325ull;
  h = fnv1a(h, bvh.nodes.data(), bvh.nodes.size() * sizeof(BvhNode));
  h = fnv1a(h, bvh.primRefs.data(), bvh.primRefs.size() * sizeof(uint32_t));
  return fnv1a(h, bvh.occlusionPriority.data(), bvh.occlusionPriority.size() * sizeof(float));
}

struct Timing {
  double min = 0, median = 0;
};
Timing summarise(std::vector<double> t) {
  std::sort(t.begin(), t.end());
  return Timing{t.front(), t[t.size() / 2]};
}

void benchScene(const std::string& name, const GpuGeometry& g, const Args& args) {
  for (unsigned threads : args.threads) {
    std::vector<double> curtain, medium, high;
    uint64_t digest = 0;
    BvhStats stats;
    for (uint32_t r = 0; r < args.reps; ++r) {
      BvhBuildOptions options;
      options.threads = threads;
      Result<Bvh> bvh = buildBinnedSahBvh(g, options);
      if (!bvh.ok()) {
        std::fprintf(stderr, "%s: %s: %s\n", kTool, name.c_str(), bvh.error().message.c_str());
        std::exit(1);
      }
      curtain.push_back(bvh->stats.buildSeconds);
      stats = bvh->stats;
      if (args.hash) digest = treeDigest(bvh.value());
      for (RTCBuildQuality q : {RTC_BUILD_QUALITY_MEDIUM, RTC_BUILD_QUALITY_HIGH}) {
        embree::SceneOptions eo;
        eo.buildThreads = threads;
        eo.quality = q;
        auto scene = embree::Scene::create(g, eo);
        if (!scene.ok()) {
          std::fprintf(stderr, "%s: %s: %s\n", kTool, name.c_str(), scene.error().message.c_str());
          std::exit(1);
        }
        (q == RTC_BUILD_QUALITY_HIGH ? high : medium).push_back(scene.value()->stats().buildSeconds);
      }
    }
    const Timing c = summarise(curtain), m = summarise(medium), h = summarise(high);
    std::printf("| %s | %zu | %u | %.4f / %.4f | %.4f / %.4f | %.4f / %.4f | %.2f | %zu | %.2f |",
                name.c_str(), g.triangles.size(), threads, c.min, c.median, m.min, m.median, h.min,
                h.median, c.median / h.median, stats.nodeCount, stats.sahCost);
    if (args.hash) std::printf(" %016llx |", static_cast<unsigned long long>(digest));
    std::printf("\n");
    std::fflush(stdout);
  }
}

}  // namespace

int main(int argc, char** argv) {
  const Args args = parseArgs(argc, argv);
  std::printf(
      "| scene | triangles | threads | Curtain s (min / median) | Embree medium s (min / median) "
      "| Embree high s (min / median) | Curtain / Embree high | nodes | SAH |%s\n",
      args.hash ? " digest |" : "");
  std::printf("|---|---|---|---|---|---|---|---|---|%s\n", args.hash ? "---|" : "");
  for (const std::string& file : args.scenes) {
    Result<Scene> scene = loadScene(file);
    if (!scene.ok()) {
      std::fprintf(stderr, "%s: %s\n", kTool, scene.error().message.c_str());
      return 1;
    }
    GpuGeometry all = flattenGeometry(scene.value());
    GpuGeometry g;
    if (args.allPrimitives) {
      g = std::move(all);
    } else {
      g.triangles = std::move(all.triangles);
    }
    benchScene(std::filesystem::path(file).filename().string(), g, args);
  }
  if (args.grid > 0) {
    benchScene("grid-" + std::to_string(args.grid), wavyGrid(args.grid), args);
  }
  return 0;
}
