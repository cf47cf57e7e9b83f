// bench_trace: Curtain's GPU traversal against Embree 3 on the same rays.
//
//   build/tools/bench_trace [SCENE ...] [--rays primary,shadow,secondary,random] [--size WxH]
//                           [--reps N] [--out DIR] [--threads N] [--no-packets] [--device NAME]
//                           [--traversal-cost C] [--max-leaf N] [--bins N]
//                           [--spatial-splits F] [--camera-order tiled|rows] [--shadow-order
//                           light|pixel] [--oracle-cones]
//
// SCENE is a scene file or "builtin" (core/default_scene.h); without one, the seven standard SPD
// databases at their default sizes (../shared/scenes/spd/README.md) and the built-in scene. Ray
// batches are made once per scene (host/embree/ray_batches.h) and traced, closest hit and any hit,
// by Curtain's kernel (shaders/trace_rays.comp through the renderer's lib/bvh.glsl) and by Embree
// one ray at a time (rtcIntersect1 / rtcOccluded1) and in 8- and 16-wide packets (rtcIntersect8/16,
// rtcOccluded8/16), each on --threads threads. Embree's spheres are its own sphere points, its
// cones a float user geometry (host/embree/float_cone.h; --oracle-cones: the oracle's double test
// instead). The geometric means of Curtain/Embree are given over the triangle-only SPD scenes and
// over all SPD scenes, apart. Times are medians of --reps runs after one warm-up; Curtain's are kernel times
// from Vulkan timestamp queries where the device has them, wall time of the submission otherwise
// (the report says which).
// --traversal-cost, --max-leaf, --bins and --spatial-splits (extra references per primitive that
// spatial splits may add; 0 turns them off) set Curtain's SAH build (core/bvh.h BvhBuildOptions)
// to tune the tree against measured ray cost. --camera-order and --shadow-order pick the order of
// the rays in a batch (host/embree/ray_batches.h; defaults tiled and light, the renderer's order of
// shadow rays); Embree traces the same batch. Results: a table on stdout, DIR/bench_trace.csv and
// DIR/bench_trace.json.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <tuple>
#include <vector>

#include "core/bvh_wide.h"
#include "core/default_scene.h"
#include "core/parse_number.h"
#include "core/scene_loader.h"
#include "embree/embree_trace.h"
#include "embree/hit_agreement.h"
#include "embree/ray_batches.h"
#include "render/ray_batch_tracer.h"
#include "tool_options.h"
#include "vk/context.h"

using namespace curtain;
using curtain::tools::valueOrExit;
namespace eb = curtain::embree;

namespace {

struct Args {
  std::vector<std::string> scenes;
  std::vector<eb::RayKind> kinds{eb::RayKind::Primary, eb::RayKind::Shadow, eb::RayKind::Secondary,
                                 eb::RayKind::Random};
  uint32_t width = 960, height = 540;
  uint32_t reps = 5;
  unsigned threads = 2;
  bool packets = true;
  bool oracleCones = false;  // --oracle-cones: Embree runs the oracle's double cone test
  curtain::BvhBuildOptions bvh;  // --traversal-cost, --max-leaf
  eb::CameraOrder cameraOrder = eb::CameraOrder::Tiled;    // --camera-order tiled|rows
  eb::ShadowOrder shadowOrder = eb::ShadowOrder::ByLight;  // --shadow-order light|pixel
  std::string out = "bench-results";
  std::string device;
};

const char* kDefaultScenes[] = {"spd/balls-s4.nff",  "spd/gears-s4.nff", "spd/mount-s6.nff",
                                "spd/rings-s7.nff",  "spd/teapot-s6.nff", "spd/tetra-s6.nff",
                                "spd/tree-s11.nff",  "builtin"};

[[noreturn]] void usage(const std::string& why) {
  std::fprintf(stderr,
               "bench_trace: %s\nusage: bench_trace [SCENE|builtin ...] [--rays "
               "primary,shadow,secondary,random] [--size WxH] [--reps N] [--out DIR] [--threads N] "
               "[--no-packets] [--device NAME] [--traversal-cost C] [--max-leaf N] "
               "[--bins N] [--spatial-splits F]\n"
               "       [--camera-order tiled|rows] [--shadow-order light|pixel] [--oracle-cones]\n",
               why.c_str());
  std::exit(2);
}

Args parseArgs(int argc, char** argv) {
  Args a;
  for (int i = 1; i < argc; ++i) {
    const std::string s = argv[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= argc) usage(s + " needs a value");
      return argv[++i];
    };
    if (s == "--rays") {
      a.kinds.clear();
      std::stringstream list(value());
      for (std::string k; std::getline(list, k, ',');) {
        eb::RayKind kind;
        if (!eb::parseRayKind(k, kind)) usage("unknown ray kind '" + k + "'");
        a.kinds.push_back(kind);
      }
    } else if (s == "--size") {
      std::tie(a.width, a.height) = valueOrExit("bench_trace", parseSize(s, value()));
      if (!a.width || !a.height) usage("--size: width and height must be at least 1");
    } else if (s == "--reps") {
      a.reps = valueOrExit("bench_trace", parseUnsigned(s, value(), 1, 100000));
    } else if (s == "--threads") {
      a.threads = valueOrExit("bench_trace", parseUnsigned(s, value(), 1, 1024));
    } else if (s == "--out") {
      a.out = value();
    } else if (s == "--device") {
      a.device = value();
    } else if (s == "--traversal-cost") {
      const double cost = valueOrExit("bench_trace", parsePositiveNumber(s, value()));
      if (cost > std::numeric_limits<float>::max()) usage(s + ": beyond the float range");
      a.bvh.traversalCost = float(cost);
    } else if (s == "--max-leaf") {
      a.bvh.maxLeafSize =
          valueOrExit("bench_trace", parseUnsigned(s, value(), 1, curtain::gpu::BVH_MAX_LEAF_SIZE));
    } else if (s == "--spatial-splits") {
      // Extra references per primitive that spatial splits may add.
      a.bvh.spatialSplitBudget =
          float(valueOrExit("bench_trace", parseFiniteNumber(s, value(), 0.0, 16.0)));
    } else if (s == "--bins") {
      a.bvh.binCount = valueOrExit("bench_trace", parseUnsigned(s, value(), 2, 1024));
    } else if (s == "--camera-order") {
      const std::string v = value();
      if (v != "tiled" && v != "rows")
        usage("--camera-order: expected tiled or rows, got '" + v + "'");
      a.cameraOrder = v == "tiled" ? eb::CameraOrder::Tiled : eb::CameraOrder::Rows;
    } else if (s == "--shadow-order") {
      const std::string v = value();
      if (v != "light" && v != "pixel")
        usage("--shadow-order: expected light or pixel, got '" + v + "'");
      a.shadowOrder = v == "light" ? eb::ShadowOrder::ByLight : eb::ShadowOrder::ByPixel;
    } else if (s == "--no-packets") {
      a.packets = false;
    } else if (s == "--oracle-cones") {
      a.oracleCones = true;
    } else if (s.starts_with("--")) {
      usage("unknown option " + s);
    } else {
      a.scenes.push_back(s);
    }
  }
  if (a.scenes.empty()) a.scenes.assign(std::begin(kDefaultScenes), std::end(kDefaultScenes));
  return a;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

struct SceneStats {
  std::string name;
  size_t primitives = 0;
  bool trianglesOnly = false;  // no spheres, cones or height fields
  size_t references = 0;  // leaf references: more than primitives where spatial splits cut some
  double curtainBuild = 0, embreeBuild = 0, sah = 0;
  size_t nodes = 0;      // binary
  size_t wideNodes = 0;  // the 4-wide collapse the GPU traverses
  double curtainBytesPerPrim = 0, embreeReportedBytes = 0, embreeBytesPerPrim = 0;
};

struct Row {
  std::string scene, kind, query;
  size_t rays = 0;
  double curtain = 0, embree1 = 0, embree8 = 0, embree16 = 0;  // Mrays/s (0: not run)
  eb::HitAgreement agreement;
};

}  // namespace

int main(int argc, char** argv) {
  Args args = parseArgs(argc, argv);
  vk::ContextOptions co;
  co.device = args.device;
  auto ctx = vk::Context::create(co);
  if (!ctx.ok()) {
    std::fprintf(stderr, "bench_trace: %s\n", ctx.error().message.c_str());
    return 1;
  }
  const bool timestamps = ctx.value()->timestampPeriodNs() > 0.0;
  const std::filesystem::path scenesDir = [] {
    const char* env = std::getenv("CURTAIN_SCENES_DIR");
    return std::filesystem::path(env ? env : CURTAIN_SCENES_DIR);
  }();
  const char* coneTest = args.oracleCones
                             ? "user geometry, the oracle's double-precision test"
                             : "float user geometry (host/embree/float_cone.h)";
  std::printf(
      "bench_trace: device %s; Curtain times: %s; Embree %s on %u threads; %ux%u (%s, "
      "shadow rays by %s); median of %u runs after a warm-up\n"
      "Embree1: rtcIntersect1 / rtcOccluded1; Embree8: rtcIntersect8 / rtcOccluded8; Embree16: "
      "rtcIntersect16 / rtcOccluded16; Embree spheres: RTC_GEOMETRY_TYPE_SPHERE_POINT; Embree "
      "cones: %s\n",
      ctx.value()->deviceName().c_str(),
      timestamps ? "Vulkan timestamp queries (kernel only)" : "wall time (no timestamps)", "3",
      args.threads, args.width, args.height,
      args.cameraOrder == eb::CameraOrder::Tiled ? "8x8 Morton tiles" : "row order",
      args.shadowOrder == eb::ShadowOrder::ByLight ? "light" : "pixel", args.reps, coneTest);

  std::vector<SceneStats> sceneStats;
  std::vector<Row> rows;
  for (const std::string& name : args.scenes) {
    Result<Scene> loaded = name == "builtin" ? Result<Scene>(makeWhittedScene())
                                             : loadScene(std::filesystem::exists(name) ? std::filesystem::path(name) : scenesDir / name);
    if (!loaded.ok()) {
      std::fprintf(stderr, "bench_trace: %s: %s (skipped)\n", name.c_str(), loaded.error().message.c_str());
      continue;
    }
    const Scene& scene = loaded.value();
    auto tracer = RayBatchTracer::create(*ctx.value(), scene, args.bvh);
    if (!tracer.ok()) {
      std::fprintf(stderr, "bench_trace: %s: %s (skipped)\n", name.c_str(), tracer.error().message.c_str());
      continue;
    }
    RayBatchTracer& curtain = *tracer.value();
    const GpuGeometry& g = curtain.geometry();
    eb::SceneOptions eo;
    eo.floatCones = !args.oracleCones;
    auto escene = eb::Scene::create(g, eo);
    if (!escene.ok()) {
      std::fprintf(stderr, "bench_trace: %s: %s (skipped)\n", name.c_str(), escene.error().message.c_str());
      continue;
    }
    const eb::Scene& embree = *escene.value();
    const bool ray16 = args.packets && embree.nativeRay16();
    const bool ray8 = args.packets && embree.nativeRay8();

    SceneStats st;
    st.name = name;
    const BvhStats& bs = curtain.bvh().stats;
    st.primitives = bs.primitiveCount;
    st.trianglesOnly = g.spheres.empty() && g.cones.empty() && g.heightfields.empty();
    st.references = bs.referenceCount;
    st.curtainBuild = bs.buildSeconds;
    st.embreeBuild = embree.stats().buildSeconds;
    st.sah = bs.sahCost;
    st.nodes = bs.nodeCount;
    // The GPU holds the 4-wide collapse of the binary tree (core/bvh_wide.h): its time counts as
    // build time, its texels as the BVH's bytes.
    const auto collapseStart = std::chrono::steady_clock::now();
    Result<WideBvh> wide = collapseToWide(curtain.bvh());
    st.curtainBuild +=
        std::chrono::duration<double>(std::chrono::steady_clock::now() - collapseStart).count();
    st.wideNodes = wide.ok() ? wide->nodeCount : 0;
    const size_t wideBytes = wide.ok() ? wide->nodes.size() * sizeof(gpu::WideBvhNode) : 0;
    const double primBytes = double(g.triangles.size() * sizeof(gpu::Triangle) +
                                    g.spheres.size() * sizeof(gpu::Sphere) + g.cones.size() * sizeof(gpu::Cone));
    const double prims = double(std::max<size_t>(1, st.primitives));
    st.curtainBytesPerPrim =
        (double(wideBytes + curtain.bvh().primRefs.size() * sizeof(uint32_t)) + primBytes) / prims;
    st.embreeReportedBytes = double(embree.stats().memoryBytes);
    // Embree reads triangle vertices from the shared GpuGeometry array and cones through
    // callbacks: its footprint is what it reports plus those arrays.
    st.embreeBytesPerPrim = (st.embreeReportedBytes + double(embree.stats().sharedBytes)) / prims;
    sceneStats.push_back(st);
    std::printf(
        "\n%s: %zu primitives | Curtain BVH %.3f s, SAH %.2f, %zu references, %zu nodes (%zu "
        "4-wide), %.1f B/prim "
        "| "
        "Embree %s BVH %.3f s, %.1f B/prim (reported %.2f MB + shared arrays)\n",
        name.c_str(), st.primitives, st.curtainBuild, st.sah, st.references, st.nodes, st.wideNodes,
        st.curtainBytesPerPrim, embree.version().c_str(), st.embreeBuild, st.embreeBytesPerPrim,
        st.embreeReportedBytes / 1e6);
    std::printf("  %-9s %-7s %9s | %8s %8s %8s %8s | %6s | %s\n", "rays", "query", "count", "Curtain",
                "Embree1", "Embree8", "Embree16", "C/E1", "agreement with Embree (agree/ties/mismatch)");

    for (eb::RayKind kind : args.kinds) {
      eb::RayBatchOptions ro;
      ro.width = args.width;
      ro.height = args.height;
      ro.cameraOrder = args.cameraOrder;
      ro.shadowOrder = args.shadowOrder;
      Result<std::vector<gpu::TestRay>> batch = eb::makeRayBatch(scene, embree, kind, ro);
      if (!batch.ok()) {
        std::fprintf(stderr, "  %s: %s (skipped)\n", eb::rayKindName(kind), batch.error().message.c_str());
        continue;
      }
      const std::vector<gpu::TestRay>& rays = batch.value();
      if (rays.empty()) continue;
      Status up = curtain.setRays(rays);
      if (!up.ok()) {
        std::fprintf(stderr, "  %s: %s (skipped)\n", eb::rayKindName(kind), up.error().message.c_str());
        continue;
      }
      const double mrays = double(rays.size()) * 1e-6;
      for (eb::Query q : {eb::Query::ClosestHit, eb::Query::AnyHit}) {
        Row row{name, eb::rayKindName(kind), q == eb::Query::ClosestHit ? "closest" : "any", rays.size()};
        const TraceMode mode = q == eb::Query::ClosestHit ? TraceMode::ClosestHit : TraceMode::AnyHit;
        std::vector<double> t;
        curtain.trace(mode);  // warm-up: first-use costs (lavapipe compiles the pipeline lazily)
        for (uint32_t r = 0; r < args.reps; ++r) t.push_back(curtain.trace(mode).seconds);
        row.curtain = mrays / median(t);
        std::vector<gpu::TestHit> curtainHits = curtain.hits();

        std::vector<gpu::TestHit> embreeHits, scratch;
        auto timeEmbree = [&](unsigned packet, std::vector<gpu::TestHit>& out) {
          eb::BatchOptions bo;
          bo.threads = args.threads;
          bo.packet = packet;
          bo.coherent = packet > 1 && kind == eb::RayKind::Primary;
          std::vector<double> te;
          eb::traceBatch(embree, rays, q, bo, out);
          for (uint32_t r = 0; r < args.reps; ++r) te.push_back(eb::traceBatch(embree, rays, q, bo, out));
          return mrays / median(te);
        };
        row.embree1 = timeEmbree(1, embreeHits);
        if (ray8) row.embree8 = timeEmbree(8, scratch);
        if (ray16) row.embree16 = timeEmbree(16, scratch);
        row.agreement = q == eb::Query::AnyHit ? eb::compareOcclusion(curtainHits, embreeHits)
                                               : eb::compareClosestHits(curtainHits, embreeHits);
        const eb::HitAgreement& a = row.agreement;
        std::printf("  %-9s %-7s %9zu | %8.2f %8.2f %8.2f %8.2f | %6.3f | %zu/%zu/%zu (%.4f%% mismatch, %zu hit)\n",
                    row.kind.c_str(), row.query.c_str(), row.rays, row.curtain, row.embree1, row.embree8,
                    row.embree16, row.curtain / row.embree1, a.agree, a.ties, a.mismatches,
                    100.0 * double(a.mismatches) / double(row.rays), a.hits);
        std::fflush(stdout);
        rows.push_back(row);
      }
    }
  }

  std::filesystem::create_directories(args.out);
  const std::filesystem::path csvPath = std::filesystem::path(args.out) / "bench_trace.csv";
  std::ofstream csv(csvPath);
  csv << "scene,rays,query,count,curtain_mrays,embree1_mrays,embree8_mrays,embree16_mrays,ratio_curtain_embree1,"
         "agree,ties,mismatches,curtain_timing,reps,threads,width,height\n";
  nlohmann::json js;
  js["device"] = ctx.value()->deviceName();
  js["curtain_timing"] = timestamps ? "vulkan-timestamps" : "wall";
  js["reps"] = args.reps;
  js["statistic"] = "median";
  js["threads"] = args.threads;
  js["size"] = {args.width, args.height};
  js["camera_order"] = args.cameraOrder == eb::CameraOrder::Tiled ? "tiled" : "rows";
  js["shadow_order"] = args.shadowOrder == eb::ShadowOrder::ByLight ? "light" : "pixel";
  js["embree_apis"] = {{"embree1", "rtcIntersect1/rtcOccluded1"},
                       {"embree8", "rtcIntersect8/rtcOccluded8"},
                       {"embree16", "rtcIntersect16/rtcOccluded16"}};
  js["embree_cones"] = coneTest;
  for (const SceneStats& s : sceneStats) {
    js["scenes"].push_back({{"scene", s.name},
                            {"primitives", s.primitives},
                            {"triangles_only", s.trianglesOnly},
                            {"references", s.references},
                            {"curtain_build_s", s.curtainBuild},
                            {"embree_build_s", s.embreeBuild},
                            {"sah_cost", s.sah},
                            {"nodes", s.nodes},
                            {"wide_nodes", s.wideNodes},
                            {"curtain_bytes_per_prim", s.curtainBytesPerPrim},
                            {"embree_reported_bytes", s.embreeReportedBytes},
                            {"embree_bytes_per_prim", s.embreeBytesPerPrim}});
  }
  for (const Row& r : rows) {
    csv << r.scene << ',' << r.kind << ',' << r.query << ',' << r.rays << ',' << r.curtain << ','
        << r.embree1 << ',' << r.embree8 << ',' << r.embree16 << ',' << r.curtain / r.embree1 << ','
        << r.agreement.agree << ',' << r.agreement.ties << ',' << r.agreement.mismatches << ','
        << (timestamps ? "vulkan-timestamps" : "wall") << ',' << args.reps << ',' << args.threads << ','
        << args.width << ',' << args.height << '\n';
    js["results"].push_back({{"scene", r.scene}, {"rays", r.kind}, {"query", r.query}, {"count", r.rays},
                             {"curtain_mrays", r.curtain}, {"embree1_mrays", r.embree1},
                             {"embree8_mrays", r.embree8}, {"embree16_mrays", r.embree16},
                             {"ratio_curtain_embree1", r.curtain / r.embree1},
                             {"agree", r.agreement.agree}, {"ties", r.agreement.ties},
                             {"mismatches", r.agreement.mismatches}});
  }
  std::ofstream(std::filesystem::path(args.out) / "bench_trace.json") << js.dump(2) << '\n';
  // Geometric means of Curtain/Embree over the SPD scenes, per query and Embree API: over the
  // triangle-only scenes (no Embree user geometry involved) and over all of them, apart; with the
  // lowest row of each set.
  auto trianglesOnly = [&](const std::string& scene) {
    for (const SceneStats& s : sceneStats) {
      if (s.name == scene) return s.trianglesOnly;
    }
    return false;
  };
  struct Api {
    const char* name;
    double Row::*mrays;
  };
  for (bool onlyTriangles : {true, false}) {
    std::printf("\n%s SPD scenes:", onlyTriangles ? "triangle-only" : "all");
    for (const char* q : {"closest", "any"}) {
      for (Api api : {Api{"Embree1", &Row::embree1}, Api{"Embree8", &Row::embree8},
                      Api{"Embree16", &Row::embree16}}) {
        double logSum = 0.0, lowest = INFINITY;
        size_t n = 0;
        for (const Row& r : rows) {
          if (r.query != q || !r.scene.starts_with("spd/") || r.*api.mrays <= 0.0) continue;
          if (onlyTriangles && !trianglesOnly(r.scene)) continue;
          const double ratio = r.curtain / (r.*api.mrays);
          logSum += std::log(ratio);
          lowest = std::min(lowest, ratio);
          ++n;
        }
        if (n) {
          std::printf("\n  geometric mean Curtain/%s (%s hit, %zu rows): %.3f (lowest row %.3f)",
                      api.name, q, n, std::exp(logSum / double(n)), lowest);
        }
      }
    }
  }
  std::printf("\nresults: %s, %s\n", csvPath.c_str(), (std::filesystem::path(args.out) / "bench_trace.json").c_str());
  return 0;
}
