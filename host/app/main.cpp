// The `curtain` command line: render (headless, to PNG/EXR, or a partial of a split render), info,
// merge (app/merge_command.h), view (app/view_command.h) and converge (app/converge_command.h).
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

#include "app/cli_args.h"
#include "app/command_common.h"
#include "app/converge_command.h"
#include "app/merge_command.h"
#include "app/partial_render.h"
#include "app/sampling_report.h"
#include "app/view_command.h"
#include "core/bvh_cache.h"
#include "core/bvh_wide.h"
#include "core/feature_set.h"
#include "core/fnv1a.h"
#include "core/gpu_geometry.h"
#include "core/instancing.h"
#include "core/scene_hash.h"
#include "render/headless.h"
#include "vk/context.h"

namespace curtain {
namespace {

std::string vec3Text(glm::vec3 v) {
  char buf[96];
  std::snprintf(buf, sizeof(buf), "(%g, %g, %g)", v.x, v.y, v.z);
  return buf;
}

const char* lightTypeName(uint32_t t) {
  switch (t) {
    case gpu::LIGHT_POINT: return "point";
    case gpu::LIGHT_SPOT: return "spot";
    case gpu::LIGHT_DIRECTIONAL: return "directional";
    case gpu::LIGHT_RECTANGLE: return "rectangle";
    case gpu::LIGHT_DISK: return "disk";
    case gpu::LIGHT_SPHERE: return "sphere";
    case gpu::LIGHT_TRIANGLE: return "triangle";
    default: return "unknown";
  }
}

// The BVH cache's key: the scene's content and the binary that builds it, so that a changed
// builder never reads a tree an older one stored.
uint64_t bvhCacheKey(uint64_t sceneHash) {
  Fnv1a64 f;
  f.pod(sceneHash);
  const std::string build = std::string(curtainVersion()) + " " + curtainCommit();
  f.bytes(build.data(), build.size());
  return f.value();
}

// The BVH cache's refusals and write failures as warnings; what it did, unless quiet.
void reportBvhCache(const BvhCacheOutcome& c, bool quiet) {
  if (!c.message.empty()) std::fprintf(stderr, "curtain: warning: %s\n", c.message.c_str());
  if (!quiet && c.state != BvhCacheOutcome::State::Off) {
    std::fprintf(stderr, "curtain: BVH cache %s: %s (%.3f s)\n", bvhCacheStateName(c.state),
                 c.file.c_str(), c.seconds);
  }
}

int runInfo(const CliOptions& o) {
  Result<Scene> loaded = loadCommandScene(o);
  if (!loaded.ok()) return fail(loaded.error());
  const Scene& s = loaded.value();
  // What the renderer uploads: instanced meshes once under a top level (docs/instancing.md).
  GpuGeometry g = flattenGeometry(s, /*instancing=*/true);
  Result<std::vector<Bvh>> meshBvhs = buildInstancedMeshBvhs(g);
  if (!meshBvhs.ok()) return fail(makeError(s.source, meshBvhs.error().message));
  BvhCacheOutcome cache;
  Result<Bvh> bvh = loadOrBuildBvh(g, {}, o.bvhCache.value_or(""),
                                   o.bvhCache ? bvhCacheKey(sceneContentHash(s)) : 0, &cache);
  if (!bvh.ok()) return fail(makeError(s.source, bvh.error().message));
  reportBvhCache(cache, o.quiet);
  const BvhStats& b = bvh->stats;
  std::printf("scene: %s\n", s.source.c_str());
  std::printf("primitives: %zu triangles (%zu meshes, %zu instances), %zu spheres, %zu cones\n",
              triangleCount(s), s.meshes.size(), s.instances.size(), s.spheres.size(), s.cones.size());
  std::printf("%s", describeInstancing(g, meshBvhs.value()).c_str());
  std::printf("materials: %zu\n", s.materials.size());
  for (size_t i = 0; i < s.materials.size(); ++i) {
    const Material& m = s.materials[i];
    std::printf("  [%zu] %-20s kd %s ks %s p %g kr %s kt %s ior %g flags 0x%x\n", i,
                i < s.materialNames.size() ? s.materialNames[i].c_str() : "", vec3Text(m.diffuse).c_str(),
                vec3Text(m.specular).c_str(), m.phongExponent, vec3Text(m.reflection).c_str(),
                vec3Text(m.transmission).c_str(), m.ior, m.flags);
  }
  std::printf("lights: %zu\n", s.lights.size());
  for (const Light& l : s.lights) {
    // Area lights carry a radiance; falloff flags only mean something for punctual lights.
    const bool area = l.type >= gpu::LIGHT_RECTANGLE;
    std::printf("  %-11s at %s %s %s%s\n", lightTypeName(l.type), vec3Text(l.position).c_str(),
                area ? "radiance" : "intensity", vec3Text(l.intensity).c_str(),
                area ? "" : (l.flags & gpu::LIGHT_INVERSE_SQUARE) ? " (1/d^2)" : " (no falloff)");
  }
  std::printf("camera: from %s at %s up %s vfov %.2f deg\n", vec3Text(s.camera.position).c_str(),
              vec3Text(s.camera.target).c_str(), vec3Text(s.camera.up).c_str(),
              glm::degrees(s.camera.verticalFovRadians));
  std::printf("background %s, ambient %s\n", vec3Text(s.background).c_str(), vec3Text(s.ambient).c_str());
  std::printf(
      "bvh: %zu nodes (%zu leaves), depth %u, SAH cost %.2f, leaf size %u..%u (mean %.2f), "
      "%zu references to %zu primitives (spatial splits), built in %.3f s\n",
      b.nodeCount, b.leafCount, b.maxDepth, b.sahCost, b.minLeafSize, b.maxLeafSize, b.meanLeafSize,
      b.referenceCount, b.primitiveCount, b.buildSeconds);
  // The GPU traverses the tree's 4-wide collapse (core/bvh_wide.h).
  Result<WideBvh> wide = collapseToWide(bvh.value());
  if (wide.ok()) {
    std::printf("gpu bvh: %u 4-wide nodes, at most %u stack entries on a path (of %u)\n",
                wide->nodeCount, wide->maxStackDepth, gpu::BVH_STACK_SIZE);
  } else {
    std::printf("gpu bvh: %s\n", wide.error().message.c_str());
  }
  std::printf("gpu buffers:\n");
  size_t total = 0;
  for (const GpuBufferInfo& info : sceneBufferSizes(s, g, bvh.value(), meshBvhs.value())) {
    std::printf("  %-18s %12zu bytes\n", info.name.c_str(), info.bytes);
    total += info.bytes;
  }
  std::printf("  %-18s %12zu bytes\n", "total", total);
  FeatureSet f = analyzeScene(s, o.maxDepth.value_or(s.settings.maxDepth));
  std::string used, absent;
  for (const std::string& n : f.used()) used += " " + n;
  for (const std::string& n : f.absent()) absent += " " + n;
  std::printf("transport: %s\n", f.has(gpu::FEATURE_SPECTRAL)
                                      ? "spectral (hero wavelengths, docs/spectral.md)"
                                      : "rgb");
  std::printf("features:%s\nleft out:%s\nkernel variant: %s\nlargest useful ray depth: %u\n",
              used.c_str(), absent.c_str(), f.variantName().c_str(), f.maxUsefulDepth);
  const std::vector<uint32_t> dims = neededDimensions(f);
  std::printf("sample dimensions: %zu (%s)\n", dims.size(), sampleDimensionList(dims).c_str());
  return 0;
}

double secondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

int runRender(const CliOptions& o) {
  using Clock = std::chrono::steady_clock;
  StartupCost startup;
  auto t0 = Clock::now();
  Result<Scene> loaded = loadCommandScene(o);
  if (!loaded.ok()) return fail(loaded.error());
  startup.sceneLoadSeconds = secondsSince(t0);
  Scene& scene = loaded.value();
  Result<RenderOptions> options = renderOptionsFor(o, scene);
  if (!options.ok()) return fail(options.error());
  // The scene's content hash keys the BVH cache and goes into a partial's header.
  const uint64_t sceneHash = o.partial || o.bvhCache ? sceneContentHash(scene) : 0;
  if (o.bvhCache) {
    options->bvhCacheDir = *o.bvhCache;
    options->bvhCacheKey = bvhCacheKey(sceneHash);
  }
  const RenderOptions& ro = options.value();
  // The sample sequence of the whole run: --spp (or the scene's); a partial renders [first, end).
  const uint32_t totalSamples = o.spp.value_or(scene.settings.samplesPerPixel);
  uint32_t first = 0, end = totalSamples;
  if (o.sampleRange) {
    first = o.sampleRange->first;
    end = o.sampleRange->second;
    if (end > totalSamples) {
      return fail(Error{"--sample-range " + std::to_string(first) + ":" + std::to_string(end) +
                        ": END is past the run's " + std::to_string(totalSamples) +
                        " samples per pixel (give the whole run's --spp)"});
    }
  }

  t0 = Clock::now();
  auto ctx = vk::Context::create(deviceOptions(o));
  if (!ctx.ok()) return fail(ctx.error());
  startup.deviceSeconds = secondsSince(t0);
  if (!o.quiet) std::fprintf(stderr, "curtain: device %s\n", ctx.value()->deviceName().c_str());
  t0 = Clock::now();
  auto renderer = Renderer::create(*ctx.value(), scene, ro);
  if (!renderer.ok()) return fail(renderer.error());
  const double createSeconds = secondsSince(t0);
  reportBvhCache(renderer.value()->bvhCacheOutcome(), o.quiet);
  startup.bvhSeconds = renderer.value()->bvh().stats.buildSeconds;
  startup.tableSeconds = renderer.value()->sampleTables().buildSeconds;
  startup.gpuSetupSeconds = std::max(0.0, createSeconds - startup.bvhSeconds - startup.tableSeconds);
  renderer.value()->setFirstSample(first);

  HeadlessOptions ho;
  ho.samplesPerPixel = end - first;
  ho.progress = !o.quiet;
  // With a target error, --spp is only the cap; without one the scene's spp would stop the
  // render long before most targets, so the cap is large.
  ho.targetError = o.targetError.value_or(0.0);
  if (o.targetError && !o.spp) ho.samplesPerPixel = 1u << 16;
  RenderSummary summary = renderProgressive(*renderer.value(), ho);
  summary.startup = startup;
  if (const uint64_t cut = renderer.value()->rayCounts().cutSamples; cut > 0) {
    // Printed even with --quiet: the image is not what the scene describes.
    std::fprintf(stderr,
                 "curtain: warning: %s: %llu pixel samples are incomplete: one sample needs more "
                 "loop iterations than the driver allows an invocation (lavapipe: 65535 per "
                 "dispatch), so those pixels lack light (a GPU driver renders them whole)\n",
                 scene.source.c_str(), (unsigned long long)cut);
  }

  // A partial writes a PNG only when -o asks for one (a job array's tasks would race for the
  // default curtain.png).
  if (!o.partial || o.outputGiven) {
    std::vector<uint8_t> srgb = renderer.value()->srgbImage();
    if (Status st = writePng(o.output, ro.width, ro.height, srgb); !st.ok()) return fail(st.error());
  }
  if (o.exr) {
    if (Status st = writeImage(*o.exr, renderer.value()->linearImage()); !st.ok()) return fail(st.error());
  }
  const std::optional<double> time = requestedTime(o);
  if (o.partial) {
    PartialRun run;
    run.sceneHash = hashHex(sceneHash);
    run.options = imageOptionsText(ro, renderer.value()->effectiveMaxDepth(), totalSamples, time);
    run.scene = scene.source;
    run.device = ctx.value()->deviceName();
    run.first = first;
    run.end = end;
    run.total = totalSamples;
    if (Status st = writeRenderPartial(*o.partial, *renderer.value(), run); !st.ok()) {
      return fail(st.error());
    }
  }
  const SampleTables& tables = renderer.value()->sampleTables();
  if (!o.quiet) {
    std::fprintf(stderr, "%s%s", summaryText(summary).c_str(),
                 samplingSummaryText(tables, ro.pixelFilter).c_str());
  }
  if (o.stats) {
    nlohmann::json j = summaryJson(summary);
    j["scene"] = scene.source;
    j["device"] = ctx.value()->deviceName();
    j["width"] = ro.width;
    j["height"] = ro.height;
    j["max_depth"] = ro.maxDepth;
    j["sample_range"] = {first, end};
    j["time"] = time ? nlohmann::json(*time) : nlohmann::json(nullptr);
    const FeatureSet& fs = renderer.value()->features();
    j["variant"] = {{"name", fs.variantName()}, {"mask", fs.mask}, {"features", fs.used()},
                    {"left_out", fs.absent()}, {"max_depth_used", renderer.value()->effectiveMaxDepth()}};
    j["sampling"] = samplingJson(tables, ro.pixelFilter);
    j["bvh"] = {{"nodes", renderer.value()->bvh().stats.nodeCount},
                {"depth", renderer.value()->bvh().stats.maxDepth},
                {"sah_cost", renderer.value()->bvh().stats.sahCost},
                {"cache", bvhCacheStateName(renderer.value()->bvhCacheOutcome().state)}};
    std::ofstream f(*o.stats);
    if (!f) return fail(makeError(*o.stats, "cannot open for writing"));
    f << j.dump(2) << "\n";
  }
  renderer.value().reset();
  return validationStatus(ctx.value()->validationMessageCount());
}

}  // namespace
}  // namespace curtain

int main(int argc, char** argv) {
  using namespace curtain;
  std::vector<std::string> args(argv + 1, argv + argc);
  Result<CliOptions> o = parseCommandLine(args);
  if (!o.ok()) return fail(o.error());
  if (o->command == "help") {
    std::printf("%s", usageText().c_str());
    return 0;
  }
  if (o->command == "version") {
    std::printf("curtain %s%s%s\n", curtainVersion(), *curtainCommit() ? " " : "", curtainCommit());
    return 0;
  }
  if (o->command == "info") return runInfo(o.value());
  if (o->command == "view") return runView(o.value());
  if (o->command == "converge") return runConverge(o.value());
  if (o->command == "merge") return runMerge(o.value());
  return runRender(o.value());
}
