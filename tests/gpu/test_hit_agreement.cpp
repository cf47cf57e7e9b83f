// GPU closest-hit and any-hit traversal against the brute-force double-precision oracle on
// camera rays and random rays (issue 2: at least 100k rays per scene).
//
// Tolerance: float against double, counted by support/hit_agreement.h. A ray agrees when both
// miss, or both hit the same primitive with |t_gpu - t_oracle| <= 1e-3 t_oracle (float hit
// distances carry a few ulps of relative error, ~1e-6; near a tangent the root loses half its
// digits, so those above 1e-4 are counted as grazing, at most 0.1% of the rays). When the
// primitives differ but the distances agree within 1e-3, the ray hit two surfaces at the same
// place (a shared edge, a vertex, touching spheres): a tie, at most 0.1% of the rays, and real
// only when the GPU's hit lies on an edge of its triangle or the exact test of the GPU's
// primitive finds it at that distance (none may be unreal).
// The rest are mismatches; float rounding can legitimately flip rays that graze a silhouette
// within an ulp, so up to 1 in 10^4 is allowed. The largest |dt|/t over every same-primitive ray
// and the largest barycentric difference are bounded from their measured figures.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <random>
#include <string>
#include <thread>

#include "core/default_scene.h"
#include "core/scene_loader.h"
#include "gpu_fixture.h"
#include "oracle/intersect.h"
#include "oracle/oracle.h"
#include "render/camera_params.h"
#include "render/ray_batch_tracer.h"
#include "support/hit_agreement.h"
#include "support/ray_sets.h"
#include "support/test_support.h"

namespace curtain::test {
namespace {

oracle::Ray toOracle(const gpu::TestRay& r) {
  return {glm::dvec3(r.origin), glm::normalize(glm::dvec3(r.direction))};
}

template <typename F>
void parallelFor(size_t n, F f) {
  std::vector<std::thread> threads;
  const unsigned count = 2;
  for (unsigned t = 0; t < count; ++t) {
    threads.emplace_back([&, t]() {
      for (size_t i = t; i < n; i += count) f(i);
    });
  }
  for (auto& th : threads) th.join();
}

using Agreement = test::HitAgreement;

// Whether the GPU's primitive of a tie really lies at the oracle's distance: the exact (double)
// test of that one primitive finds a root within kTieRelT of t. A GPU answering the wrong
// primitive at the right distance fails this.
bool tieIsReal(const oracle::World& w, const oracle::Ray& ray, uint32_t primRef, double t) {
  const uint32_t i = oracle::primIndex(primRef);
  const double lo = t * (1.0 - kTieRelT), hi = t * (1.0 + kTieRelT);
  switch (oracle::primKind(primRef)) {
    case gpu::PRIM_TRIANGLE:
      return i < w.triangles.size() &&
             oracle::intersectTriangle(ray, w.triangles[i].v0, w.triangles[i].v1, w.triangles[i].v2,
                                       lo, hi)
                 .has_value();
    case gpu::PRIM_SPHERE:
      return i < w.spheres.size() &&
             oracle::intersectSphere(ray, w.spheres[i].center, w.spheres[i].radius, lo, hi)
                 .has_value();
    case gpu::PRIM_CONE:
      return i < w.cones.size() &&
             oracle::intersectCone(ray, w.cones[i].base, w.cones[i].baseRadius, w.cones[i].apex,
                                   w.cones[i].apexRadius, lo, hi)
                 .has_value();
    default:
      return false;
  }
}

struct SceneAgreement {
  Agreement a;
  size_t unrealTies = 0;  // ties off the GPU triangle's edges whose primitive is not at that t
};

// `fault`, when given, edits the GPU's answers before they are compared (negative controls).
using HitFault = std::function<void(std::vector<HitRecord>&)>;

SceneAgreement compareClosestHits(vk::Context& ctx, const Scene& scene, const std::string& name,
                                  uint32_t cameraW = 256, uint32_t cameraH = 200,
                                  uint32_t randomCount = 50000, const HitFault& fault = {}) {
  std::vector<gpu::TestRay> rays = cameraAndRandomRays(scene, cameraW, cameraH, randomCount, 7);
  auto tracer = RayBatchTracer::create(ctx, scene);
  EXPECT_TRUE(tracer.ok()) << (tracer.ok() ? "" : tracer.error().message);
  if (!tracer.ok()) return {};
  RayBatchTracer& gpuTracer = *tracer.value();
  std::vector<HitRecord> gpuHits = toRecords(gpuTracer.closestHits(rays));
  if (fault) fault(gpuHits);
  oracle::Oracle oracle(scene);
  std::vector<HitRecord> ref(rays.size());
  parallelFor(rays.size(), [&](size_t i) {
    const oracle::Hit h = oracle.closestHit(toOracle(rays[i]), 0.0, INFINITY);
    ref[i] = {h.t, h.hit ? h.primRef : gpu::INVALID_INDEX, h.u, h.v};
  });
  SceneAgreement out;
  Agreement& a = out.a;
  a = test::compareClosestHits(gpuHits, ref);
  for (size_t i = 0; i < rays.size(); ++i) {
    const HitRecord &g = gpuHits[i], &o = ref[i];
    if (g.primRef == gpu::INVALID_INDEX || o.primRef == gpu::INVALID_INDEX ||
        g.primRef == o.primRef || std::abs(g.t - o.t) > kTieRelT * o.t) {
      continue;
    }
    // On an edge of the GPU's triangle: the float edge test may keep a ray the exact one drops.
    if (onTriangleEdge(g)) continue;
    out.unrealTies += !tieIsReal(oracle.world(), toOracle(rays[i]), g.primRef, o.t);
  }
  std::printf(
      "[hit agreement] %-40s %zu rays (%zu hit): %zu agree (%zu grazing), %zu ties (%zu "
      "off an edge, %zu not real), %zu mismatches, max rel t error %.2e, max barycentric "
      "error %.2e, BVH %zu nodes depth %u\n",
      name.c_str(), a.rays, a.hits, a.agree, a.grazing, a.ties, a.tiesOffEdge, out.unrealTies,
      a.mismatches, a.maxRelT, a.maxBarycentric, gpuTracer.bvh().stats.nodeCount,
      gpuTracer.bvh().stats.maxDepth);
  return out;
}

// Per scene set, each bound beside the figure it was set from.
struct AgreementBounds {
  double maxRelT;         // over every ray both hit on the same primitive
  double maxBarycentric;  // over agreeing triangle hits
};

// The checks every scene must pass, as the list of those it fails (empty: it agrees).
std::vector<std::string> agreementViolations(const SceneAgreement& s, const AgreementBounds& b) {
  const Agreement& a = s.a;
  std::vector<std::string> out;
  auto check = [&](bool ok, const std::string& what) {
    if (!ok) out.push_back(what);
  };
  check(a.rays >= 100000u, "fewer than 100000 rays");
  check(a.hits > a.rays / 10, "the ray set should hit the scene");
  check(a.mismatches <= a.rays / 10000, "more mismatches than grazing rays explain (1 in 10^4)");
  check(a.ties <= a.rays / 1000, "ties (another primitive at the same t) above 0.1%");
  check(a.grazing <= a.rays / 1000, "grazing agreements (1e-4 < |dt|/t <= 1e-3) above 0.1%");
  check(s.unrealTies == 0, "a tie whose GPU primitive is not at that distance");
  check(a.maxRelT <= b.maxRelT, "max rel t error above " + std::to_string(b.maxRelT));
  check(a.maxBarycentric <= b.maxBarycentric,
        "max barycentric error above " + std::to_string(b.maxBarycentric));
  return out;
}

void expectAgreement(const SceneAgreement& s, const AgreementBounds& b) {
  for (const std::string& v : agreementViolations(s, b)) ADD_FAILURE() << v;
}

class HitAgreement : public GpuTest {};

TEST_F(HitAgreement, DefaultScene) {
  // measured max rel t 7.7e-5, barycentric 1.5e-6; bounds 2e-4, 1e-5
  expectAgreement(compareClosestHits(ctx(), makeWhittedScene(), "built-in whitted"), {2e-4, 1e-5});
}

// Issue 6: every database in ../shared/scenes/spd (all 39 files, every size the folder holds)
// loads, traces on the GPU and agrees with the brute-force oracle, on fewer rays than above so the
// oracle (rays x primitives, up to tens of thousands of primitives) stays within seconds each:
// 64 x 48 camera rays and 2,000 random rays. At that count the 1-in-10^4 rate of grazing flips
// allowed above is below one ray, so one per scene is allowed.
TEST_F(HitAgreement, EverySpdDatabase) {
  std::filesystem::path dir = sharedScene("spd");
  CURTAIN_REQUIRE_SHARED_SCENE(dir);
  std::vector<std::filesystem::path> files;
  for (const auto& e : std::filesystem::directory_iterator(dir)) {
    if (e.path().extension() == ".nff") files.push_back(e.path());
  }
  std::sort(files.begin(), files.end());
  EXPECT_GE(files.size(), 39u);
  Agreement total;
  size_t unrealTies = 0;
  for (const std::filesystem::path& path : files) {
    Result<Scene> s = loadScene(path);
    ASSERT_TRUE(s.ok()) << s.error().message;
    SceneAgreement r =
        compareClosestHits(ctx(), s.value(), "spd/" + path.filename().string(), 64, 48, 2000);
    const Agreement& a = r.a;
    EXPECT_GT(a.hits, 0u) << path;
    EXPECT_LE(a.mismatches, 1u) << path;
    EXPECT_EQ(r.unrealTies, 0u) << path;
    // Measured at most 2.4e-3 (tree-s4, same cone), bound 5e-3; barycentric at most 6.8e-5
    // (mount-s6), bound 3e-4.
    EXPECT_LE(a.maxRelT, 5e-3) << path;
    EXPECT_LE(a.maxBarycentric, 3e-4) << path;
    total += a;
    unrealTies += r.unrealTies;
  }
  std::printf(
      "[hit agreement] %zu SPD files, %zu rays: %zu mismatches, %zu ties (%zu off an "
      "edge), %zu grazing in all\n",
      files.size(), total.rays, total.mismatches, total.ties, total.tiesOffEdge, total.grazing);
  // Ties and grazing agreements over the whole set: at most 0.1% of the rays each.
  EXPECT_LE(total.ties, total.rays / 1000);
  EXPECT_LE(total.grazing, total.rays / 1000);
}

TEST_F(HitAgreement, SharedScenes) {
  // Small enough for the brute-force oracle (rays x primitives) to finish in seconds.
  for (const char* rel : {"gltf/AttenuationTest/glTF-Binary/AttenuationTest.glb",
                          "gltf/Suzanne/glTF/Suzanne.gltf", "gltf/Duck/glTF-Binary/Duck.glb",
                          "spd/balls-s2.nff", "spd/gears-s1.nff", "spd/tree-s4.nff",
                          "cornell-box/CornellBox-Sphere.obj"}) {
    std::filesystem::path path = sharedScene(rel);
    CURTAIN_REQUIRE_SHARED_SCENE(path);
    Result<Scene> s = loadScene(path);
    ASSERT_TRUE(s.ok()) << s.error().message;
    // Measured max rel t at most 3.9e-3 (tree-s4), bound 8e-3; barycentric at most 1.2e-4
    // (CornellBox-Sphere), bound 5e-4.
    expectAgreement(compareClosestHits(ctx(), s.value(), rel), {8e-3, 5e-4});
  }
}

// Negative controls (issue 17): the classifier and the DefaultScene bounds must reject a GPU that
// answers the neighbouring triangle at the right distance, one whose distances are 5e-4 long, and
// one whose barycentrics are 1e-4 off.
TEST_F(HitAgreement, NegativeControlsFail) {
  const Scene scene = makeWhittedScene();
  auto onTriangles = [](auto edit) {
    return [edit](std::vector<HitRecord>& hits) {
      for (HitRecord& h : hits) {
        if (h.primRef != gpu::INVALID_INDEX && hitKind(h) == gpu::PRIM_TRIANGLE) edit(h);
      }
    };
  };
  struct Fault {
    const char* name;
    HitFault edit;
  };
  for (const Fault& f :
       {Fault{"neighbouring triangle", onTriangles([](HitRecord& h) { h.primRef ^= 1u; })},
        Fault{"t x (1 + 5e-4)", onTriangles([](HitRecord& h) { h.t *= 1.0 + 5e-4; })},
        Fault{"barycentric u + 1e-4", onTriangles([](HitRecord& h) { h.u += 1e-4; })}}) {
    const SceneAgreement s =
        compareClosestHits(ctx(), scene, std::string("fault: ") + f.name, 256, 200, 50000, f.edit);
    const std::vector<std::string> v = agreementViolations(s, {2e-4, 1e-5});
    std::printf("[hit agreement] fault %-24s caught by %zu checks%s%s\n", f.name, v.size(),
                v.empty() ? "" : ", first: ", v.empty() ? "" : v[0].c_str());
    EXPECT_FALSE(v.empty()) << f.name << ": the fault went unnoticed";
  }
}

TEST_F(HitAgreement, AnyHitMatchesOracleOcclusion) {
  Scene scene = makeWhittedScene();
  std::vector<gpu::TestRay> rays = cameraAndRandomRays(scene, 160, 125, 80000, 11);
  // Finite segments: each ray ends at a random distance, as shadow rays do.
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> len(0.1f, 12.0f);
  for (gpu::TestRay& r : rays) r.tMax = len(rng);
  auto tracer = RayBatchTracer::create(ctx(), scene);
  ASSERT_TRUE(tracer.ok()) << tracer.error().message;
  std::vector<bool> gpuOcc = tracer.value()->occluded(rays);
  oracle::Oracle oracle(scene);
  std::vector<char> ref(rays.size());
  parallelFor(rays.size(), [&](size_t i) { ref[i] = oracle.occluded(toOracle(rays[i]), rays[i].tMax); });
  size_t mismatches = 0, occludedCount = 0;
  for (size_t i = 0; i < rays.size(); ++i) {
    occludedCount += ref[i] != 0;
    mismatches += bool(ref[i]) != gpuOcc[i];
  }
  std::printf("[any hit] %zu rays, %zu occluded, %zu mismatches\n", rays.size(), occludedCount, mismatches);
  EXPECT_GT(occludedCount, rays.size() / 20);
  EXPECT_LE(mismatches, rays.size() / 10000);
}

}  // namespace
}  // namespace curtain::test
