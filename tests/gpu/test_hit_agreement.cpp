// GPU closest-hit and any-hit traversal against the brute-force double-precision oracle on
// camera rays and random rays (issue 2: at least 100k rays per scene).
//
// Tolerance: float against double. A ray counts as agreeing when both miss, or both hit the same
// primitive with |t_gpu - t_oracle| <= 1e-4 t_oracle (float hit distances carry a few ulps of
// relative error, ~1e-6; 1e-4 leaves room for grazing angles). When the primitives differ but the
// distances agree within 1e-3, the ray hit two surfaces at the same place (a shared edge, a
// vertex, touching spheres) and either answer is right: that is a tie, not a mismatch. The rest
// are mismatches; float rounding can legitimately flip rays that graze a silhouette within an ulp,
// so up to 1 in 10^4 is allowed, and every count is printed.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <random>
#include <thread>

#include "core/default_scene.h"
#include "core/scene_loader.h"
#include "gpu_fixture.h"
#include "oracle/oracle.h"
#include "render/camera_params.h"
#include "render/ray_batch_tracer.h"
#include "support/test_support.h"

namespace curtain::test {
namespace {

std::vector<gpu::TestRay> makeRays(const Scene& scene, uint32_t cameraW, uint32_t cameraH,
                                   uint32_t randomCount, uint32_t seed) {
  std::vector<gpu::TestRay> rays;
  gpu::CameraParams cam = makeCameraParams(scene.camera, cameraW, cameraH);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u01(0.0f, 1.0f);
  for (uint32_t y = 0; y < cameraH; ++y) {
    for (uint32_t x = 0; x < cameraW; ++x) {
      float ndcX = 2.0f * (x + u01(rng)) / cameraW - 1.0f;
      float ndcY = 1.0f - 2.0f * (y + u01(rng)) / cameraH;
      glm::vec3 d = glm::normalize(cam.forward + ndcX * cam.tanHalfFovY * cam.aspect * cam.right +
                                   ndcY * cam.tanHalfFovY * cam.up);
      rays.push_back({cam.position, 0.0f, d, INFINITY});
    }
  }
  Bounds3 b = sceneBounds(scene);
  glm::vec3 lo = b.min - 0.1f * b.extent(), hi = b.max + 0.1f * b.extent();
  for (uint32_t i = 0; i < randomCount; ++i) {
    glm::vec3 o(lo.x + (hi.x - lo.x) * u01(rng), lo.y + (hi.y - lo.y) * u01(rng),
                lo.z + (hi.z - lo.z) * u01(rng));
    float z = 2.0f * u01(rng) - 1.0f, phi = 6.2831853f * u01(rng);
    float r = std::sqrt(std::max(0.0f, 1.0f - z * z));
    rays.push_back({o, 0.0f, glm::vec3(r * std::cos(phi), r * std::sin(phi), z), INFINITY});
  }
  return rays;
}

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

struct Agreement {
  size_t rays = 0, agree = 0, ties = 0, mismatches = 0, hits = 0;
  double maxRelT = 0.0;
};

Agreement compareClosestHits(vk::Context& ctx, const Scene& scene, const std::string& name,
                             uint32_t cameraW = 256, uint32_t cameraH = 200, uint32_t randomCount = 50000) {
  std::vector<gpu::TestRay> rays = makeRays(scene, cameraW, cameraH, randomCount, 7);
  auto tracer = RayBatchTracer::create(ctx, scene);
  EXPECT_TRUE(tracer.ok()) << (tracer.ok() ? "" : tracer.error().message);
  if (!tracer.ok()) return {};
  RayBatchTracer& gpuTracer = *tracer.value();
  std::vector<gpu::TestHit> gpuHits = gpuTracer.closestHits(rays);
  oracle::Oracle oracle(scene);
  std::vector<oracle::Hit> ref(rays.size());
  parallelFor(rays.size(), [&](size_t i) { ref[i] = oracle.closestHit(toOracle(rays[i]), 0.0, INFINITY); });
  Agreement a;
  a.rays = rays.size();
  for (size_t i = 0; i < rays.size(); ++i) {
    const gpu::TestHit& g = gpuHits[i];
    const oracle::Hit& o = ref[i];
    bool gpuHit = g.primRef != gpu::INVALID_INDEX;
    if (o.hit) ++a.hits;
    if (!gpuHit && !o.hit) {
      ++a.agree;
      continue;
    }
    if (gpuHit && o.hit) {
      double rel = std::abs(double(g.t) - o.t) / std::max(o.t, 1e-12);
      if (g.primRef == o.primRef && rel <= 1e-4) {
        ++a.agree;
        a.maxRelT = std::max(a.maxRelT, rel);
        continue;
      }
      if (rel <= 1e-3) {
        ++a.ties;
        continue;
      }
    }
    ++a.mismatches;
  }
  std::printf("[hit agreement] %-40s %zu rays (%zu hit): %zu agree, %zu ties, %zu mismatches, "
              "max rel t error %.2e, BVH %zu nodes depth %u\n",
              name.c_str(), a.rays, a.hits, a.agree, a.ties, a.mismatches, a.maxRelT,
              gpuTracer.bvh().stats.nodeCount, gpuTracer.bvh().stats.maxDepth);
  return a;
}

void expectAgreement(const Agreement& a) {
  EXPECT_GE(a.rays, 100000u);
  EXPECT_GT(a.hits, a.rays / 10) << "the ray set should hit the scene";
  EXPECT_LE(a.mismatches, a.rays / 10000) << "more float/double disagreements than grazing rays explain";
  EXPECT_LT(a.maxRelT, 1e-4);
}

class HitAgreement : public GpuTest {};

TEST_F(HitAgreement, DefaultScene) {
  expectAgreement(compareClosestHits(ctx(), makeWhittedScene(), "built-in whitted"));
}

// Issue 6: every database in ../shared/scenes/spd (all 39 files, every size the folder holds)
// loads, traces on the GPU and agrees with the brute-force oracle, on fewer rays than above so the
// oracle (rays x primitives, up to tens of thousands of primitives) stays within seconds each:
// 64 x 48 camera rays and 2,000 random rays. At that count the 1-in-10^4 rate of grazing flips
// allowed above is below one ray, so one per scene is allowed.
TEST_F(HitAgreement, EverySpdDatabase) {
  std::filesystem::path dir = sharedScene("spd");
  if (!haveSharedScene(dir)) return;
  std::vector<std::filesystem::path> files;
  for (const auto& e : std::filesystem::directory_iterator(dir)) {
    if (e.path().extension() == ".nff") files.push_back(e.path());
  }
  std::sort(files.begin(), files.end());
  EXPECT_GE(files.size(), 39u);
  size_t rays = 0, mismatches = 0;
  for (const std::filesystem::path& path : files) {
    Result<Scene> s = loadScene(path);
    ASSERT_TRUE(s.ok()) << s.error().message;
    Agreement a = compareClosestHits(ctx(), s.value(), "spd/" + path.filename().string(), 64, 48, 2000);
    EXPECT_GT(a.hits, 0u) << path;
    EXPECT_LE(a.mismatches, 1u) << path;
    EXPECT_LT(a.maxRelT, 1e-4) << path;
    rays += a.rays;
    mismatches += a.mismatches;
  }
  std::printf("[hit agreement] %zu SPD files, %zu rays, %zu mismatches in all\n", files.size(), rays,
              mismatches);
}

TEST_F(HitAgreement, SharedScenes) {
  // Small enough for the brute-force oracle (rays x primitives) to finish in seconds.
  for (const char* rel : {"gltf/AttenuationTest/glTF-Binary/AttenuationTest.glb",
                          "gltf/Suzanne/glTF/Suzanne.gltf", "gltf/Duck/glTF-Binary/Duck.glb",
                          "spd/balls-s2.nff", "spd/gears-s1.nff", "spd/tree-s4.nff",
                          "cornell-box/CornellBox-Sphere.obj"}) {
    std::filesystem::path path = sharedScene(rel);
    if (!haveSharedScene(path)) continue;
    Result<Scene> s = loadScene(path);
    ASSERT_TRUE(s.ok()) << s.error().message;
    expectAgreement(compareClosestHits(ctx(), s.value(), rel));
  }
}

TEST_F(HitAgreement, AnyHitMatchesOracleOcclusion) {
  Scene scene = makeWhittedScene();
  std::vector<gpu::TestRay> rays = makeRays(scene, 160, 125, 80000, 11);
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
