// Light from outside the scene (docs/environment.md) on the GPU: the white furnace, where the exact
// image is known, and GPU against the oracle on a scene lit by a non-uniform, rotated map, seen
// directly, through a mirror and on diffuse surfaces (same samples: see test_gpu_vs_oracle.cpp for
// why a per-pixel comparison at identical samples, and its two bounds).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <functional>
#include <memory>

#include "../gpu/gpu_fixture.h"
#include "render_support.h"

namespace curtain::test {
namespace {

Scene sphereUnderSky(uint32_t kind) {
  Scene s;
  s.source = "<test: sphere under the sky>";
  s.materials.push_back(makeDiffuseMaterial(glm::vec3(1.0f), true));
  s.spheres.push_back(SphereDesc{glm::vec3(0.0f), 1.0f, 0});
  s.camera.position = glm::vec3(0.3f, 0.8f, 4.0f);
  s.camera.target = glm::vec3(0.0f);
  s.hasCamera = true;
  s.environment.kind = kind;
  s.environment.radiance = glm::vec3(1.0f);
  return s;
}

// A 32 x 16 map: a sky gradient, a warm bright spot (a sun 40 times the sky) and a blue band.
std::shared_ptr<const EnvironmentMap> testMap() {
  auto m = std::make_shared<EnvironmentMap>();
  m->width = 32;
  m->height = 16;
  for (uint32_t y = 0; y < m->height; ++y) {
    for (uint32_t x = 0; x < m->width; ++x) {
      glm::vec3 c = glm::vec3(0.2f, 0.3f, 0.5f) * (1.0f - float(y) / 16.0f) + 0.05f;
      if (x >= 20 && x <= 21 && y >= 4 && y <= 5) c = glm::vec3(40.0f, 30.0f, 20.0f);
      if (y == 9) c = glm::vec3(0.0f, 0.0f, 2.0f);
      m->texels.push_back(c);
    }
  }
  return m;
}

class EnvironmentLight : public GpuTest {};

TEST_F(EnvironmentLight, WhiteFurnaceIsOneEverywhere) {
  const Scene scene = sphereUnderSky(gpu::ENV_CONSTANT);
  RenderOptions ro;
  ro.width = 48;
  ro.height = 36;
  GpuRender gpu = renderGpu(ctx(), scene, ro, 4);
  ASSERT_FALSE(gpu.image.pixels.empty());
  double worst = 0.0;
  for (const glm::vec3& p : gpu.image.pixels) {
    for (int c = 0; c < 3; ++c) worst = std::max(worst, std::abs(double(p[c]) - 1.0));
  }
  oracle::TraceOptions to;
  auto ref = oracle::renderImage(scene, ro.width, ro.height, 4, gpu.tables, gpu::FILTER_BOX, to);
  ASSERT_TRUE(ref.ok()) << ref.error().message;
  double worstOracle = 0.0;
  for (const glm::dvec3& p : ref->pixels) {
    for (int c = 0; c < 3; ++c) worstOracle = std::max(worstOracle, std::abs(p[c] - 1.0));
  }
  std::printf("[environment] white furnace: worst |pixel - 1| GPU %.2e, oracle %.2e; %llu shadow "
              "rays\n", worst, worstOracle, (unsigned long long)gpu.rays.shadow);
  // Each shadow ray gives 1 * (n.l / pi) / (n.l / pi): at most the float rounding of a few
  // operations, 1e-5 (measured 0 on lavapipe, GPU and oracle alike, at 48x36, 4 spp).
  EXPECT_LT(worst, 1e-5);
  EXPECT_LT(worstOracle, 1e-12);
  EXPECT_GT(gpu.rays.shadow, 0u);
}

TEST_F(EnvironmentLight, NoneLeavesTheBackground) {
  Scene scene = sphereUnderSky(gpu::ENV_NONE);
  scene.background = glm::vec3(0.25f);
  RenderOptions ro;
  ro.width = 32;
  ro.height = 24;
  GpuRender gpu = renderGpu(ctx(), scene, ro, 2);
  ASSERT_FALSE(gpu.image.pixels.empty());
  // A corner sees the background; the unlit sphere in the centre is black.
  EXPECT_FLOAT_EQ(gpu.image.pixels[0].x, 0.25f);
  EXPECT_FLOAT_EQ(gpu.image.pixels[12 * 32 + 16].x, 0.0f);
}

// A sky hidden from the camera (the default sky): camera rays that leave see the background, and
// everything else is as under a visible sky: the white furnace sphere stays 1, and a mirror sphere
// beside it reflects the sky (1), not the background. GPU and oracle alike.
TEST_F(EnvironmentLight, HiddenSkyLightsButCameraRaysSeeTheBackground) {
  Scene scene = sphereUnderSky(gpu::ENV_CONSTANT);
  scene.environment.hiddenFromCamera = true;
  scene.background = glm::vec3(0.25f);
  scene.spheres[0].center = glm::vec3(-1.1f, 0.0f, 0.0f);
  Material mirrorMaterial = makeDiffuseMaterial(glm::vec3(0.0f), true);
  mirrorMaterial.reflection = glm::vec3(1.0f);
  scene.materials.push_back(mirrorMaterial);
  scene.spheres.push_back(SphereDesc{glm::vec3(1.1f, 0.0f, 0.0f), 1.0f, 1});
  scene.camera.position = glm::vec3(0.0f, 0.0f, 6.0f);
  RenderOptions ro;
  ro.width = 48;
  ro.height = 24;
  ro.maxDepth = 2;
  GpuRender gpu = renderGpu(ctx(), scene, ro, 4);
  ASSERT_FALSE(gpu.image.pixels.empty());
  oracle::TraceOptions to;
  to.maxDepth = ro.maxDepth;
  auto ref = oracle::renderImage(scene, ro.width, ro.height, 4, gpu.tables, gpu::FILTER_BOX, to);
  ASSERT_TRUE(ref.ok()) << ref.error().message;
  // The pixels' centres: a corner (background), the diffuse sphere's and the mirror's centres
  // (x = -1.1 and 1.1 at distance 6 with a 45-degree field project to columns 14.3 and 33.7).
  const uint32_t corner = 0, diffuse = 12 * 48 + 14, mirror = 12 * 48 + 33;
  for (const auto& [who, at] : {std::pair<const char*, std::function<double(uint32_t)>>{
                                    "GPU", [&](uint32_t i) { return double(gpu.image.pixels[i].x); }},
                                {"oracle", [&](uint32_t i) { return ref->pixels[i].x; }}}) {
    EXPECT_NEAR(at(corner), 0.25, 1e-6) << who;  // exact: the background's value
    EXPECT_NEAR(at(diffuse), 1.0, 1e-5) << who;  // the furnace: measured 0 off, bound 1e-5
    EXPECT_NEAR(at(mirror), 1.0, 1e-5) << who;   // the mirror sees the sky, not 0.25
  }
}

TEST_F(EnvironmentLight, MapLitSceneAgreesWithTheOracle) {
  Scene scene = sphereUnderSky(gpu::ENV_MAP);
  scene.environment.map = testMap();
  scene.environment.radiance = glm::vec3(1.0f, 0.9f, 1.1f);
  scene.environment.rotationRadians = 0.7f;
  Material mirror = makeDiffuseMaterial(glm::vec3(0.1f), true);
  mirror.reflection = glm::vec3(0.8f);
  scene.materials.push_back(mirror);
  scene.spheres.push_back(SphereDesc{glm::vec3(1.6f, 0.2f, 0.5f), 0.6f, 1});
  // A ground quad under both spheres.
  Mesh ground;
  ground.positions = {{-4, -1, -4}, {4, -1, -4}, {4, -1, 4}, {-4, -1, 4}};
  ground.indices = {0, 2, 1, 0, 3, 2};
  ground.material = 0;
  scene.meshes.push_back(ground);
  scene.instances.push_back(MeshInstance{0});
  RenderOptions ro;
  ro.width = 64;
  ro.height = 48;
  ro.seed = 3;
  ro.maxDepth = 3;
  const uint32_t spp = 8;
  GpuRender gpu = renderGpu(ctx(), scene, ro, spp, 4);
  ASSERT_FALSE(gpu.image.pixels.empty());
  oracle::TraceOptions to;
  to.maxDepth = ro.maxDepth;
  to.minContribution = ro.minContribution;
  auto ref = oracle::renderImage(scene, ro.width, ro.height, spp, gpu.tables, gpu::FILTER_BOX, to);
  ASSERT_TRUE(ref.ok()) << ref.error().message;
  ImageDiff d = compareImages(gpu.image, ref.value());
  std::printf(
      "[environment] map-lit scene %ux%u %u spp: %s; shadow rays gpu/oracle %llu/%llu, "
      "reflected %llu/%llu\n",
      ro.width, ro.height, spp, describe(d).c_str(), (unsigned long long)gpu.rays.shadow,
      (unsigned long long)ref->stats.shadowRays, (unsigned long long)gpu.rays.reflected,
      (unsigned long long)ref->stats.reflectedRays);
  saveImage("environment", "map_lit_gpu", gpu.image);
  saveImage("environment", "map_lit_oracle", toLinear(ref.value()));
  // As test_gpu_vs_oracle.cpp: measured 0 diverged, mean over all pixels 2.6e-6; bounds 2 pixels,
  // summed error 0.02, mean 1e-5.
  EXPECT_TRUE(withinBounds(d, {2, 0.02, 1e-5}));
  EXPECT_NEAR(double(gpu.rays.shadow), double(ref->stats.shadowRays),
              0.01 * ref->stats.shadowRays + 10);
  EXPECT_NEAR(double(gpu.rays.reflected), double(ref->stats.reflectedRays),
              0.01 * ref->stats.reflectedRays + 10);
  double sum = 0.0;
  for (const glm::dvec3& p : ref->pixels) sum += p.x + p.y + p.z;
  EXPECT_GT(sum, 0.05 * double(ref->pixels.size()));
}

}  // namespace
}  // namespace curtain::test
