// The benchmark's ray orders (host/embree/ray_batches.h): each order is a permutation of the
// plain one, and the permutation is the one the option names.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>

#include "core/default_scene.h"
#include "core/gpu_geometry.h"
#include "embree/embree_scene.h"
#include "embree/ray_batches.h"

namespace curtain::test {
namespace {

using embree::CameraOrder;
using embree::RayBatchOptions;
using embree::RayKind;
using embree::ShadowOrder;

bool sameRay(const gpu::TestRay& a, const gpu::TestRay& b) { return std::memcmp(&a, &b, sizeof a) == 0; }

std::vector<gpu::TestRay> batch(const Scene& scene, const embree::Scene& eb, RayKind kind,
                                CameraOrder camera, ShadowOrder shadow) {
  RayBatchOptions o;
  o.width = 37;  // not a multiple of the 8x8 tiles
  o.height = 21;
  o.cameraOrder = camera;
  o.shadowOrder = shadow;
  Result<std::vector<gpu::TestRay>> r = embree::makeRayBatch(scene, eb, kind, o);
  EXPECT_TRUE(r.ok()) << (r.ok() ? "" : r.error().message);
  return r.ok() ? r.value() : std::vector<gpu::TestRay>{};
}

// The light a shadow ray aims at: the one whose direction from the ray's origin it follows.
size_t lightOf(const Scene& scene, const gpu::TestRay& r) {
  size_t best = 0;
  float bestDot = -2.0f;
  for (size_t l = 0; l < scene.lights.size(); ++l) {
    const float d = glm::dot(r.direction, glm::normalize(scene.lights[l].position - r.origin));
    if (d > bestDot) {
      bestDot = d;
      best = l;
    }
  }
  return best;
}

TEST(RayBatches, TiledCameraRaysAreTheRowOrderRaysInFourByTwoBlocks) {
  const Scene scene = makeWhittedScene();
  const GpuGeometry geometry = flattenGeometry(scene);  // outlives the Embree scene
  auto eb = embree::Scene::create(geometry);
  ASSERT_TRUE(eb.ok()) << eb.error().message;
  std::vector<gpu::TestRay> rows = batch(scene, *eb.value(), RayKind::Primary, CameraOrder::Rows, ShadowOrder::ByLight);
  std::vector<gpu::TestRay> tiled = batch(scene, *eb.value(), RayKind::Primary, CameraOrder::Tiled, ShadowOrder::ByLight);
  ASSERT_EQ(rows.size(), 37u * 21u);
  ASSERT_EQ(tiled.size(), rows.size());
  // The first 8 rays (one lavapipe SIMD group) are pixels x 0..3, y 0..1.
  for (uint32_t k = 0; k < 8; ++k) {
    const uint32_t x = (k & 1) | ((k >> 1) & 2), y = (k >> 1) & 1;
    EXPECT_TRUE(sameRay(tiled[k], rows[y * 37 + x])) << "ray " << k;
  }
  // Every pixel once: the last tile column (x 32..36) and row (y 16..20) are clipped, not padded.
  std::vector<bool> seen(rows.size(), false);
  for (const gpu::TestRay& t : tiled) {
    auto it = std::find_if(rows.begin(), rows.end(), [&](const gpu::TestRay& r) { return sameRay(r, t); });
    ASSERT_NE(it, rows.end());
    const size_t i = size_t(it - rows.begin());
    EXPECT_FALSE(seen[i]) << "pixel " << i << " twice";
    seen[i] = true;
  }
}

TEST(RayBatches, ShadowRaysByLightAreThePixelOrderRaysGroupedByLight) {
  const Scene scene = makeWhittedScene();
  ASSERT_GE(scene.lights.size(), 2u);
  const GpuGeometry geometry = flattenGeometry(scene);  // outlives the Embree scene
  auto eb = embree::Scene::create(geometry);
  ASSERT_TRUE(eb.ok()) << eb.error().message;
  std::vector<gpu::TestRay> byPixel = batch(scene, *eb.value(), RayKind::Shadow, CameraOrder::Rows, ShadowOrder::ByPixel);
  std::vector<gpu::TestRay> byLight = batch(scene, *eb.value(), RayKind::Shadow, CameraOrder::Rows, ShadowOrder::ByLight);
  ASSERT_FALSE(byPixel.empty());
  std::vector<gpu::TestRay> expected = byPixel;
  std::stable_sort(expected.begin(), expected.end(), [&](const gpu::TestRay& a, const gpu::TestRay& b) {
    return lightOf(scene, a) < lightOf(scene, b);
  });
  ASSERT_EQ(byLight.size(), expected.size());
  for (size_t i = 0; i < expected.size(); ++i) EXPECT_TRUE(sameRay(byLight[i], expected[i])) << "ray " << i;
  // Both lights occur, and in pixel order they interleave (else the test shows nothing).
  EXPECT_NE(lightOf(scene, byLight.front()), lightOf(scene, byLight.back()));
  EXPECT_FALSE(std::equal(byPixel.begin(), byPixel.end(), byLight.begin(), sameRay));
}

}  // namespace
}  // namespace curtain::test
