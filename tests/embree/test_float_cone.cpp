// The benchmark's float cone test for Embree (host/embree/float_cone.h) against the oracle's
// double-precision cone (host/oracle/intersect.h): on random cones and rays aimed near them, the
// same hit or miss except on rays that graze a rim or silhouette within float rounding, and the
// same distance to float precision; and through Embree, the same closest hits on the SPD rings as
// the double user geometry.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

#include "core/scene_loader.h"
#include "embree/embree_trace.h"
#include "embree/float_cone.h"
#include "embree/hit_agreement.h"
#include "embree/ray_batches.h"
#include "oracle/intersect.h"
#include "support/test_support.h"

namespace curtain::test {
namespace {

TEST(FloatCone, AgreesWithTheOraclesDoubleCone) {
  std::mt19937 rng(23);
  std::uniform_real_distribution<float> u(-2.0f, 2.0f), radius(0.05f, 1.0f), far(-50.0f, 50.0f);
  int hits = 0, disagreements = 0, rays = 0;
  double worstRel = 0.0;
  for (int trial = 0; trial < 4000; ++trial) {
    GpuGeometry g;
    gpu::Cone cone{};
    cone.base = glm::vec3(u(rng), u(rng), u(rng));
    cone.apex = glm::vec3(u(rng), u(rng), u(rng));
    cone.baseRadius = radius(rng);
    cone.apexRadius = trial % 5 == 0 ? 0.0f : radius(rng);
    g.cones.push_back(cone);
    const embree::FloatCone fc = embree::prepareFloatCones(g)[0];
    for (int k = 0; k < 8; ++k, ++rays) {
      // Origins near the cone and far from it (where the float test moves the origin first).
      const glm::vec3 org = k % 2 ? glm::vec3(far(rng), far(rng), far(rng))
                                  : glm::vec3(3.0f * u(rng), 3.0f * u(rng), 3.0f * u(rng));
      const glm::vec3 target = 0.5f * (cone.base + cone.apex) + 0.6f * glm::vec3(u(rng), u(rng), u(rng));
      const glm::vec3 dir = (target - org) * (k % 3 == 0 ? 3.0f : 1.0f);  // not unit length
      float t = 0.0f;
      glm::vec3 n;
      const bool got = embree::intersectFloatCone(fc, org, dir, 0.0f, INFINITY, t, n);
      const double len = glm::length(glm::dvec3(dir));
      oracle::Ray r{glm::dvec3(org), glm::dvec3(dir) / len};
      const std::optional<double> exact =
          oracle::intersectCone(r, glm::dvec3(cone.base), cone.baseRadius, glm::dvec3(cone.apex),
                                cone.apexRadius, 0.0, INFINITY);
      if (got != exact.has_value()) {
        ++disagreements;
        continue;
      }
      if (!got) continue;
      ++hits;
      const double tExact = *exact / len;
      worstRel = std::max(worstRel, std::abs(double(t) - tExact) / tExact);
    }
  }
  std::printf("[float-cone] %d rays, %d hits: %d hit/miss disagreements, worst |dt|/t %.3g\n",
              rays, hits, disagreements, worstRel);
  EXPECT_GT(hits, 5000);
  // Measured 0 of 32000; bound 1 in 2000 (rays that graze a rim within rounding may differ).
  EXPECT_LE(disagreements, rays / 2000);
  // Measured 7.0e-6 (a few float ulps, the far origins' move included), bound 1e-4.
  EXPECT_LT(worstRel, 1e-4);
}

TEST(FloatCone, EmbreeSceneMatchesTheDoubleConesOnRings) {
  const std::filesystem::path path = sharedScene("spd/rings-s2.nff");
  CURTAIN_REQUIRE_SHARED_SCENE(path);
  Result<Scene> s = loadScene(path);
  ASSERT_TRUE(s.ok()) << s.error().message;
  const GpuGeometry g = flattenGeometry(s.value());
  ASSERT_FALSE(g.cones.empty());
  embree::SceneOptions floatOptions, doubleOptions;
  floatOptions.floatCones = true;
  auto withFloat = embree::Scene::create(g, floatOptions);
  auto withDouble = embree::Scene::create(g, doubleOptions);
  ASSERT_TRUE(withFloat.ok() && withDouble.ok());
  embree::RayBatchOptions ro;
  ro.width = 160;
  ro.height = 120;
  for (embree::RayKind kind : {embree::RayKind::Primary, embree::RayKind::Random}) {
    auto rays = embree::makeRayBatch(s.value(), *withDouble.value(), kind, ro);
    ASSERT_TRUE(rays.ok()) << rays.error().message;
    std::vector<gpu::TestHit> a, b;
    embree::traceBatch(*withFloat.value(), rays.value(), embree::Query::ClosestHit, {}, a);
    embree::traceBatch(*withDouble.value(), rays.value(), embree::Query::ClosestHit, {}, b);
    const embree::HitAgreement agreement = embree::compareClosestHits(a, b);
    std::printf("[float-cone] rings-s2 %s: %zu agree, %zu ties, %zu mismatches of %zu rays\n",
                embree::rayKindName(kind), agreement.agree, agreement.ties, agreement.mismatches,
                rays->size());
    // Measured 0 mismatches; bound 1 in 10^4 as the agreement tests (test_embree_agreement.cpp).
    EXPECT_LE(agreement.mismatches, rays->size() / 10000);
  }
}

}  // namespace
}  // namespace curtain::test
