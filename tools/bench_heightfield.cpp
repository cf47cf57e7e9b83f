// bench_heightfield: rays per second through a directly traced height field against its
// resolution, with the min-max quadtree and without it (the plain 2D DDA over every cell the ray
// crosses).
//
//   build/tools/bench_heightfield [--max-side N] [--size WxH] [--reps N] [--device NAME]
//
// The field is fbm terrain (6 octaves) of N x N cells for N = 64, 128, ..., --max-side (default
// 4096) over 16 x 16 units, 3 units high, seen from a low camera so that many rays travel far
// across it (the walk's worst case) and the rest leave it above the ridges. The rays are the
// camera's, --size of them (default 320x200), traced closest-hit by shaders/trace_rays.comp through
// the renderer's BVH and height-field code; the quadtree is switched per field
// (HeightfieldDesc::minMaxQuadtree -> HEIGHTFIELD_NO_QUADTREE), so both columns run the same
// kernel. Times are medians of --reps dispatches after one warm-up (Vulkan timestamps where the
// device has them, else wall time of the submission). Also printed: the mean number of walk
// steps a ray would take without the quadtree (cells crossed in the box, from the host), to show
// the plain walk's linear growth.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <tuple>
#include <vector>

#include "core/heightfield/heightfield_generators.h"
#include "core/parse_number.h"
#include "render/camera_params.h"
#include "render/ray_batch_tracer.h"
#include "vk/context.h"
#include "tool_options.h"

using namespace curtain;
using curtain::tools::valueOrExit;

namespace {

struct Args {
  uint32_t maxSide = 4096;
  uint32_t width = 320, height = 200;
  uint32_t reps = 3;
  std::string device;
};

[[noreturn]] void usage(const std::string& why) {
  std::fprintf(stderr, "bench_heightfield: %s\nusage: bench_heightfield [--max-side N] [--size WxH] "
               "[--reps N] [--device NAME]\n", why.c_str());
  std::exit(2);
}

Args parseArgs(int argc, char** argv) {
  Args a;
  for (int i = 1; i < argc; ++i) {
    std::string s = argv[i];
    auto next = [&]() -> std::string {
      if (i + 1 >= argc) usage(s + " needs a value");
      return argv[++i];
    };
    if (s == "--max-side") {
      a.maxSide = valueOrExit("bench_heightfield", parseUnsigned(s, next(), 64, 1u << 14));
    } else if (s == "--size") {
      std::tie(a.width, a.height) = valueOrExit("bench_heightfield", parseSize(s, next()));
      if (!a.width || !a.height) usage("--size: width and height must be at least 1");
    } else if (s == "--reps") {
      a.reps = valueOrExit("bench_heightfield", parseUnsigned(s, next(), 1, 100000));
    } else if (s == "--device") {
      a.device = next();
    } else {
      usage("unknown argument " + s);
    }
  }
  return a;
}

Scene terrain(uint32_t cells) {
  HeightfieldGenerator g;
  g.type = "fbm";
  g.width = g.height = cells + 1;
  g.seed = 7;
  g.octaves = 6;
  g.frequency = 3.0f;
  Result<HeightSamples> samples = generateHeightfield(g);
  Scene s;
  s.source = "<bench: fbm terrain>";
  s.materials.push_back(makeDiffuseMaterial(glm::vec3(0.5f), true));
  s.materialNames.push_back("rock");
  HeightfieldDesc h;
  h.width = h.height = cells + 1;
  h.heights = std::move(samples.value().heights);
  h.origin = glm::vec3(-8.0f, 0.0f, -8.0f);
  h.extent = glm::vec2(16.0f);
  h.heightScale = 3.0f;
  s.heightfields.push_back(std::move(h));
  s.camera.position = glm::vec3(0.0f, 3.2f, 10.0f);
  s.camera.target = glm::vec3(0.0f, 1.0f, -2.0f);
  s.camera.verticalFovRadians = 0.9f;
  s.hasCamera = true;
  return s;
}

std::vector<gpu::TestRay> cameraRays(const Scene& scene, uint32_t w, uint32_t h) {
  gpu::CameraParams cam = makeCameraParams(scene.camera, w, h);
  std::vector<gpu::TestRay> rays;
  for (uint32_t y = 0; y < h; ++y) {
    for (uint32_t x = 0; x < w; ++x) {
      float ndcX = 2.0f * (x + 0.5f) / w - 1.0f, ndcY = 1.0f - 2.0f * (y + 0.5f) / h;
      glm::vec3 d = glm::normalize(cam.forward + ndcX * cam.tanHalfFovY * cam.aspect * cam.right +
                                   ndcY * cam.tanHalfFovY * cam.up);
      rays.push_back({cam.position, 0.0f, d, INFINITY});
    }
  }
  return rays;
}

struct Timing {
  double raysPerSecond = 0.0;
  double hitFraction = 0.0;
  bool timestamps = false;
};

Timing time(vk::Context& ctx, const Scene& scene, const std::vector<gpu::TestRay>& rays, uint32_t reps) {
  auto tracer = RayBatchTracer::create(ctx, scene);
  if (!tracer.ok()) {
    std::fprintf(stderr, "bench_heightfield: %s\n", tracer.error().message.c_str());
    std::exit(1);
  }
  RayBatchTracer& t = *tracer.value();
  Status s = t.setRays(rays);
  if (!s.ok()) {
    std::fprintf(stderr, "bench_heightfield: %s\n", s.error().message.c_str());
    std::exit(1);
  }
  t.trace(TraceMode::ClosestHit);  // warm-up (pipeline compilation, first touch)
  std::vector<double> seconds;
  Timing out;
  for (uint32_t r = 0; r < reps; ++r) {
    TraceTiming tt = t.trace(TraceMode::ClosestHit);
    seconds.push_back(tt.seconds);
    out.timestamps = tt.fromTimestamps;
  }
  std::sort(seconds.begin(), seconds.end());
  out.raysPerSecond = double(rays.size()) / seconds[seconds.size() / 2];
  size_t hits = 0;
  for (const gpu::TestHit& h : t.hits()) hits += h.primRef != gpu::INVALID_INDEX;
  out.hitFraction = double(hits) / double(rays.size());
  return out;
}

// Cells a ray's xz projection crosses inside the field before its first hit or its exit: the
// plain walk's step count (|dx| + |dz| in cell units, Amanatides & Woo).
double meanCellsCrossed(const Scene& scene, const std::vector<gpu::TestRay>& rays, const std::vector<double>& tEnd) {
  const HeightfieldDesc& h = scene.heightfields[0];
  const double cs = double(h.extent.x) / (h.width - 1);
  double sum = 0.0;
  for (size_t i = 0; i < rays.size(); ++i) {
    const glm::dvec3 d(rays[i].direction);
    sum += (std::abs(d.x) + std::abs(d.z)) * tEnd[i] / cs;
  }
  return sum / double(rays.size());
}

}  // namespace

int main(int argc, char** argv) {
  Args args = parseArgs(argc, argv);
  vk::ContextOptions o;
  o.device = args.device;
  auto ctx = vk::Context::create(o);
  if (!ctx.ok()) {
    std::fprintf(stderr, "bench_heightfield: %s\n", ctx.error().message.c_str());
    return 1;
  }
  std::printf("bench_heightfield: %ux%u camera rays, fbm terrain over 16 x 16 units, median of %u\n"
              "device: %s\n\n", args.width, args.height, args.reps, ctx.value()->deviceName().c_str());
  std::printf("| cells       | quadtree levels | hits   | Mrays/s quadtree | Mrays/s plain DDA | speed-up | cells/ray (plain) |\n");
  std::printf("|-------------|-----------------|--------|------------------|-------------------|----------|-------------------|\n");
  bool timestamps = false;
  for (uint32_t cells = 64; cells <= args.maxSide; cells *= 2) {
    Scene scene = terrain(cells);
    std::vector<gpu::TestRay> rays = cameraRays(scene, args.width, args.height);
    Timing q = time(*ctx.value(), scene, rays, args.reps);
    // The plain walk costs ~cells per ray: fewer rays (every 4th, then 16th) keep the big fields
    // within seconds on a CPU device. A rate, so comparable.
    const uint32_t stride = cells >= 2048 ? 16 : cells >= 512 ? 4 : 1;
    std::vector<gpu::TestRay> some;
    for (size_t i = 0; i < rays.size(); i += stride) some.push_back(rays[i]);
    Scene plainScene = scene;
    plainScene.heightfields[0].minMaxQuadtree = false;
    Timing p = time(*ctx.value(), plainScene, some, args.reps);
    // Distance walked: to the hit, else to where the ray leaves the field's box (approximated by
    // the box's diagonal bound per ray: the hit distance when it hits, the exit otherwise).
    auto tracer = RayBatchTracer::create(*ctx.value(), scene);
    std::vector<gpu::TestHit> hits = tracer.value()->closestHits(rays);
    std::vector<double> tEnd(rays.size());
    for (size_t i = 0; i < rays.size(); ++i) {
      if (hits[i].primRef != gpu::INVALID_INDEX) {
        tEnd[i] = hits[i].t;
      } else {
        // Exit of the xz square [-8, 8]^2 from the camera (inside it).
        const glm::dvec3 org(rays[i].origin), d(rays[i].direction);
        double t = 1e30;
        for (int k : {0, 2}) {
          if (d[k] > 0) t = std::min(t, (8.0 - org[k]) / d[k]);
          if (d[k] < 0) t = std::min(t, (-8.0 - org[k]) / d[k]);
        }
        // Above every peak (y > 3) the walk is over: the box's top.
        if (d.y > 0) t = std::min(t, (3.0 - org.y) / d.y);
        tEnd[i] = std::max(0.0, t);
      }
    }
    const uint32_t levels = tracer.value()->geometry().heightfields[0].levels;
    char cellText[32];
    std::snprintf(cellText, sizeof(cellText), "%u^2", cells);
    std::printf("| %-11s | %15u | %5.1f%% | %16.3f | %17.3f | %7.1fx | %17.0f |\n", cellText, levels,
                100.0 * q.hitFraction, q.raysPerSecond * 1e-6, p.raysPerSecond * 1e-6,
                q.raysPerSecond / p.raysPerSecond, meanCellsCrossed(scene, rays, tEnd));
    std::fflush(stdout);
    timestamps = q.timestamps;
  }
  std::printf("\ntimes from %s\n", timestamps ? "Vulkan timestamp queries" : "wall time of each submission");
  return 0;
}
