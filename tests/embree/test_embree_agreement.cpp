// Embree 3 as a second, independent intersection oracle (issue 7): Curtain's GPU traversal
// (RayBatchTracer: shaders/trace_rays.comp over lib/bvh.glsl) against Embree on the benchmark's
// ray kinds (camera, shadow, reflection, random; host/embree/ray_batches.h), at small sizes, on
// the seven standard SPD databases and the built-in scene. Embree shares nothing with Curtain's
// BVH or GLSL: its own BVH and float triangle test; spheres and cones through user geometry with
// the CPU oracle's double-precision tests; robust traversal (RTC_SCENE_FLAG_ROBUST).
//
// Tolerance: the counting of tests/support/hit_agreement.h, shared with the GPU-vs-oracle test
// (tests/gpu/test_hit_agreement.cpp) and the benchmark: same primitive and |dt| <= 1e-3 t agree
// (both are float results with a few ulps, ~1e-6, of relative error; those above 1e-4 are
// grazing, at most 0.1%), equal distances on different primitives are ties (shared edges,
// touching spheres; at most 0.1%), and the largest |dt|/t and barycentric difference are bounded
// from their measured figures. Two correct float
// tracers can still disagree on rays that graze a silhouette within rounding, or on shadow rays
// whose segment ends within rounding of a surface; such rays are a tiny fraction of any batch, so
// up to 1 in 10^4 mismatches is allowed per scene and query, and every count is printed. Cones
// share that bound: until the float cone test stopped cancelling on thin, far cones (issues 6 and
// 7, lib/intersect.glsl) about 1 camera ray in 600 on the SPD tree and rings hit a different cone
// than the exact test and had an allowance of 1 in 500; now none does (the counts print them).
#include <gtest/gtest.h>

#include <cstdio>

#include "core/default_scene.h"
#include "core/scene_loader.h"
#include "embree/embree_trace.h"
#include "embree/hit_agreement.h"
#include "embree/ray_batches.h"
#include "gpu/gpu_fixture.h"
#include "render/ray_batch_tracer.h"
#include "support/test_support.h"

namespace curtain::test {
namespace {

using embree::HitAgreement;
using embree::RayKind;

struct SceneAgreement {
  HitAgreement closest, any;
};

SceneAgreement compareWithEmbree(vk::Context& ctx, const Scene& scene, const std::string& name) {
  SceneAgreement out;
  auto tracer = RayBatchTracer::create(ctx, scene);
  EXPECT_TRUE(tracer.ok()) << (tracer.ok() ? "" : tracer.error().message);
  if (!tracer.ok()) return out;
  embree::SceneOptions eo;
  eo.nativeSpheres = false;  // the oracle's double-precision sphere, not Embree's float one
  eo.robust = true;
  auto reference = embree::Scene::create(tracer.value()->geometry(), eo);
  EXPECT_TRUE(reference.ok()) << (reference.ok() ? "" : reference.error().message);
  if (!reference.ok()) return out;
  embree::RayBatchOptions ro;
  ro.width = 192;
  ro.height = 108;
  for (RayKind kind : {RayKind::Primary, RayKind::Shadow, RayKind::Secondary, RayKind::Random}) {
    auto rays = embree::makeRayBatch(scene, *reference.value(), kind, ro);
    EXPECT_TRUE(rays.ok()) << (rays.ok() ? "" : rays.error().message);
    if (!rays.ok() || rays.value().empty()) continue;
    std::vector<gpu::TestHit> gpuHits = tracer.value()->closestHits(rays.value()), ref;
    embree::traceBatch(*reference.value(), rays.value(), embree::Query::ClosestHit, {}, ref);
    HitAgreement c = embree::compareClosestHits(gpuHits, ref);
    std::vector<bool> occluded = tracer.value()->occluded(rays.value());
    std::vector<gpu::TestHit> gpuOcc(occluded.size());
    for (size_t i = 0; i < occluded.size(); ++i) gpuOcc[i].primRef = occluded[i] ? 1u : 0u;
    embree::traceBatch(*reference.value(), rays.value(), embree::Query::AnyHit, {}, ref);
    HitAgreement a = embree::compareOcclusion(gpuOcc, ref);
    std::printf(
        "[embree agreement] %-18s %-9s %6zu rays | closest: %zu hit, %zu agree, %zu ties "
        "(%zu off an edge), %zu grazing, %zu mismatches (%zu on cones), max rel t %.1e, max "
        "barycentric %.1e | any: %zu occluded, %zu mismatches\n",
        name.c_str(), embree::rayKindName(kind), c.rays, c.hits, c.agree, c.ties, c.tiesOffEdge,
        c.grazing, c.mismatches, c.coneMismatches, c.maxRelT, c.maxBarycentric, a.hits,
        a.mismatches);
    out.closest += c;
    out.any += a;
  }
  return out;
}

// maxRelT: the bound on |dt|/t over every ray both hit on the same primitive; barycentric: on
// |du|, |dv| over agreeing triangle hits. Each set from the figure measured beside it.
void expectAgreement(const SceneAgreement& s, double maxRelT, double maxBarycentric) {
  EXPECT_GT(s.closest.rays, 40000u);
  EXPECT_GT(s.closest.hits, s.closest.rays / 10) << "the ray batches should hit the scene";
  EXPECT_LE(s.closest.mismatches, s.closest.rays / 10000);
  // Ties and grazing agreements (1e-4 < |dt|/t <= 1e-3): measured at most 4 and 13 per scene
  // (rings-s7, tree-s11) in 100k-200k rays; bound 0.1% of the rays each.
  EXPECT_LE(s.closest.ties, s.closest.rays / 1000) << "ties (another primitive at the same t)";
  EXPECT_LE(s.closest.grazing, s.closest.rays / 1000) << "grazing agreements above 0.1%";
  EXPECT_LE(s.closest.maxRelT, maxRelT);
  EXPECT_LE(s.closest.maxBarycentric, maxBarycentric);
  EXPECT_LE(s.any.mismatches, s.any.rays / 10000);
}

class EmbreeAgreement : public GpuTest {};

TEST_F(EmbreeAgreement, BuiltInScene) {
  // measured max rel t 5.0e-5, barycentric 2.4e-6; bounds 2e-4, 1e-5
  expectAgreement(compareWithEmbree(ctx(), makeWhittedScene(), "builtin"), 2e-4, 1e-5);
}

TEST_F(EmbreeAgreement, StandardSpdScenes) {
  struct Case {
    const char* rel;
    double maxRelT;  // bound, with the figure measured
  };
  // Barycentrics: measured at most 2.4e-4 (gears-s4), bound 1e-3 for all.
  for (const Case& c : {Case{"spd/balls-s4.nff", 1e-3},   // measured 3.1e-4 (random rays)
                        Case{"spd/gears-s4.nff", 1e-3},   // measured 2.5e-4
                        Case{"spd/mount-s6.nff", 1e-4},   // measured 3.2e-5
                        Case{"spd/rings-s7.nff", 5e-4},   // measured 1.2e-4
                        Case{"spd/teapot-s6.nff", 2e-4},  // measured 6.8e-5
                        Case{"spd/tetra-s6.nff", 1e-4},   // measured 2.2e-5
                        // measured 3.4e-2: a random ray meets the same cone far apart (one of the
                        // 4 mismatches there); the mismatch count bounds how many.
                        Case{"spd/tree-s11.nff", 0.1}}) {
    const char* rel = c.rel;
    std::filesystem::path path = sharedScene(rel);
    CURTAIN_REQUIRE_SHARED_SCENE(path);
    Result<Scene> s = loadScene(path);
    ASSERT_TRUE(s.ok()) << s.error().message;
    expectAgreement(compareWithEmbree(ctx(), s.value(), rel), c.maxRelT, 1e-3);
  }
}

// Embree's own sphere points (float, the benchmark's default) against the oracle's double sphere
// through user geometry: how exact the faster primitive is, on the sphereflake.
TEST(EmbreeSpheres, NativePointsMatchAnalyticSpheres) {
  std::filesystem::path path = sharedScene("spd/balls-s4.nff");
  CURTAIN_REQUIRE_SHARED_SCENE(path);
  Result<Scene> s = loadScene(path);
  ASSERT_TRUE(s.ok()) << s.error().message;
  GpuGeometry g = flattenGeometry(s.value());
  embree::SceneOptions exact;
  exact.nativeSpheres = false;
  auto native = embree::Scene::create(g), analytic = embree::Scene::create(g, exact);
  ASSERT_TRUE(native.ok() && analytic.ok());
  embree::RayBatchOptions ro;
  ro.width = 192;
  ro.height = 108;
  HitAgreement total;
  for (RayKind kind : {RayKind::Primary, RayKind::Secondary, RayKind::Random}) {
    auto rays = embree::makeRayBatch(s.value(), *analytic.value(), kind, ro);
    ASSERT_TRUE(rays.ok());
    std::vector<gpu::TestHit> a, b;
    embree::traceBatch(*native.value(), rays.value(), embree::Query::ClosestHit, {}, a);
    embree::traceBatch(*analytic.value(), rays.value(), embree::Query::ClosestHit, {}, b);
    total += embree::compareClosestHits(a, b);
  }
  std::printf("[embree spheres] native vs analytic: %zu rays, %zu hit, %zu agree, %zu ties, "
              "%zu mismatches, max rel t %.1e\n",
              total.rays, total.hits, total.agree, total.ties, total.mismatches, total.maxRelT);
  EXPECT_LE(total.mismatches, total.rays / 10000);
}

}  // namespace
}  // namespace curtain::test
