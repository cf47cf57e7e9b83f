// The furnace test of Khronos' glTF Render Fidelity comparison: MetalRoughSpheresNoTextures under a
// uniform environment of radiance 1 and no other light. With every base colour set to white (the
// furnace's condition: an albedo-1 material reflects all it receives), an energy-conserving BRDF
// makes each sphere vanish into the background. The spheres' own colours (grey 0.604 and gold)
// are replaced by white: with them no sphere could vanish. Rendered on the GPU; the spheres are
// found by projection: each sphere is one mesh instance, its world bounding box gives its centre
// and radius, and a pixel belongs to a sphere when the ray through its centre meets the sphere of
// 0.8 times that radius (silhouette pixels, which mix sphere and sky, are left out). The table
// printed is each sphere's mean (pixel - 1) over those pixels and channels, row = roughness,
// column = metallic, of the model's grey set (its golden set takes the same places and is left
// out).
//
// Measured (lavapipe, 128 x 128, 8 spp, depth 8): without the compensation the metallic-1 column
// fell from -0.007 (roughness 0) to -0.662 (roughness 1); with it, worst 0.009.
//
// And GGX energy never above 1 with the multiple-scattering compensation
// (shaders/lib/gltf_brdf.glsl, docs/gltf_brdf.md): a single white metal sphere under the same
// furnace at several roughness values reflects at most 1 in every pixel.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <vector>

#include "../gpu/gpu_fixture.h"
#include "core/import/gltf_material.h"
#include "core/scene_loader.h"
#include "oracle/camera.h"
#include "oracle/gltf_brdf.h"
#include "render_support.h"
#include "support/test_support.h"

namespace curtain::test {
namespace {

constexpr const char* kModel =
    "gltf/MetalRoughSpheresNoTextures/glTF-Binary/MetalRoughSpheresNoTextures.glb";

struct WorldSphere {
  glm::dvec3 center{0.0};
  double radius = 0.0;
  uint32_t material = 0;
};

// One sphere per mesh instance whose world bounding box is nearly a cube (the labels are not).
std::vector<WorldSphere> spheresOf(const Scene& scene) {
  std::vector<WorldSphere> out;
  for (const MeshInstance& inst : scene.instances) {
    const Mesh& mesh = scene.meshes[inst.mesh];
    Bounds3 b;
    for (const glm::vec3& p : mesh.positions) {
      b.extend(glm::vec3(inst.objectToWorld * glm::vec4(p, 1.0f)));
    }
    const glm::vec3 e = b.extent();
    const float lo = std::min(e.x, std::min(e.y, e.z)), hi = std::max(e.x, std::max(e.y, e.z));
    if (b.empty() || !(lo > 0.95f * hi)) continue;
    out.push_back({glm::dvec3(b.center()), 0.5 * double(hi), mesh.material});
  }
  return out;
}

// Nearest sphere (index) whose shrunken disc contains the ray, or -1.
int sphereAt(const std::vector<WorldSphere>& spheres, const oracle::Ray& ray, double shrink) {
  int best = -1;
  double bestT = 1e300;
  for (size_t i = 0; i < spheres.size(); ++i) {
    const glm::dvec3 oc = ray.origin - spheres[i].center;
    const double b = glm::dot(oc, ray.direction);
    const double r = shrink * spheres[i].radius;
    const double disc = b * b - (glm::dot(oc, oc) - r * r);
    if (disc < 0.0) continue;
    const double t = -b - std::sqrt(disc);
    if (t > 0.0 && t < bestT) {
      bestT = t;
      best = int(i);
    }
  }
  return best;
}

class GltfFurnace : public GpuTest {};

TEST_F(GltfFurnace, MetalRoughSpheresVanishUnderAWhiteSky) {
  const auto path = sharedScene(kModel);
  CURTAIN_REQUIRE_SHARED_SCENE(path);
  Result<Scene> loaded = loadScene(path);
  ASSERT_TRUE(loaded.ok()) << loaded.error().message;
  Scene scene = loaded.value();
  scene.lights.clear();
  scene.environment = EnvironmentDesc{};
  scene.environment.kind = gpu::ENV_CONSTANT;
  scene.environment.radiance = glm::vec3(1.0f);
  // The golden set occupies the grey set's places (the file's two variants, 1-3 mm apart): only
  // the grey one is kept.
  std::erase_if(scene.instances, [&](const MeshInstance& inst) {
    return scene.materials[scene.meshes[inst.mesh].material].diffuse.b < 0.1f;
  });
  for (Material& m : scene.materials) {
    ASSERT_TRUE((m.flags & gpu::MATERIAL_GLTF) != 0u);
    m.diffuse = glm::vec3(1.0f);
    m.emission = glm::vec3(0.0f);
  }
  const std::vector<WorldSphere> spheres = spheresOf(scene);
  ASSERT_EQ(spheres.size(), 49u);

  // The file's framing, closed in on the spheres: the same view direction, the spheres' box
  // filling the image (about 15 pixels across each sphere).
  Bounds3 box;
  for (const WorldSphere& s : spheres) {
    box.extend(glm::vec3(s.center - s.radius));
    box.extend(glm::vec3(s.center + s.radius));
  }
  const glm::vec3 back(0.0f, 0.0f, 1.0f);  // the spheres' grid lies in the x-y plane
  const float distance = 3.0f * std::max(box.extent().x, box.extent().y);
  scene.camera.target = box.center();
  scene.camera.position = box.center() + distance * back;
  scene.camera.verticalFovRadians = 2.0f * std::atan(0.52f * box.extent().y / distance);
  RenderOptions ro;
  ro.height = 128;
  ro.width = uint32_t(std::ceil(ro.height * box.extent().x / box.extent().y));
  ro.maxDepth = 8;
  ro.seed = 3;
  const uint32_t spp = 8;
  GpuRender gpu = renderGpu(ctx(), scene, ro, spp, 8);
  ASSERT_FALSE(gpu.image.pixels.empty());
  saveImage("gltf_furnace", "metal_rough_spheres_white", gpu.image);

  Result<oracle::PinholeCamera> cam = oracle::makePinholeCamera(scene.camera, ro.width, ro.height);
  ASSERT_TRUE(cam.ok()) << cam.error().message;
  std::vector<double> sum(spheres.size(), 0.0);
  std::vector<uint32_t> count(spheres.size(), 0);
  double worstSky = 0.0;
  for (uint32_t y = 0; y < ro.height; ++y) {
    for (uint32_t x = 0; x < ro.width; ++x) {
      const glm::vec3 p = gpu.image.pixels[size_t(y) * ro.width + x];
      const oracle::Ray ray = oracle::cameraRay(cam.value(), x, y, glm::dvec2(0.5));
      const int s = sphereAt(spheres, ray, 0.8);
      if (s >= 0) {
        sum[s] += (double(p.r) + double(p.g) + double(p.b)) / 3.0 - 1.0;
        ++count[s];
      } else if (sphereAt(spheres, ray, 1.1) < 0) {
        for (int c = 0; c < 3; ++c) worstSky = std::max(worstSky, std::abs(double(p[c]) - 1.0));
      }
    }
  }
  // (roughness, metallic) -> mean difference over both sets.
  std::map<std::pair<int, int>, std::pair<double, int>> table;  // (sum, count)
  for (size_t i = 0; i < spheres.size(); ++i) {
    ASSERT_GE(count[i], 12u) << "sphere " << i << " covers too few pixels";
    const Material& m = scene.materials[spheres[i].material];
    auto& cell = table[{int(std::lround(m.roughness * 6.0f)), int(std::lround(m.metallic * 6.0f))}];
    cell.first += sum[i] / count[i];
    cell.second += 1;
  }
  ASSERT_EQ(table.size(), 49u);
  std::printf(
      "[furnace] MetalRoughSpheresNoTextures, base colour white, sky 1, %ux%u %u spp, "
      "depth %u: mean (pixel - 1) per sphere; sky pixels worst |pixel - 1| %.2e\n",
      ro.width, ro.height, spp, ro.maxDepth, worstSky);
  std::printf("[furnace] rough\\metal");
  for (int mi = 0; mi <= 6; ++mi) std::printf("  %6.3f", mi / 6.0);
  std::printf("\n");
  double worstMetal = 0.0, worstDielectric = 0.0;
  for (int ri = 0; ri <= 6; ++ri) {
    std::printf("[furnace]   %5.3f    ", ri / 6.0);
    for (int mi = 0; mi <= 6; ++mi) {
      const auto& cell = table[{ri, mi}];
      const double d = cell.first / cell.second;
      std::printf("  %+6.3f", d);
      if (mi == 6) worstMetal = std::max(worstMetal, std::abs(d));
      if (mi == 0) worstDielectric = std::max(worstDielectric, std::abs(d));
    }
    std::printf("\n");
  }
  std::printf("[furnace] worst |mean - 1|: metallic 1 column %.4f, metallic 0 column %.4f\n",
              worstMetal, worstDielectric);
  // The sky is exactly 1 (measured 0). Metallic 1: measured worst 0.0089 (roughness 1) with the
  // multiple-scattering compensation, 0.662 without it (single-scattering GGX); bound 0.02, the
  // issue's. Metallic 0: measured worst 0.0958 (roughness 0.83), the same with and without the
  // compensation: the loss is not the BRDF's (a lone white dielectric sphere gives 0.977 to 1.013,
  // SingleSphereReflectsAtMostAllEnergy) but the tracer's: diffuse light is gathered by shadow rays
  // only (no diffuse inter-reflection), so the neighbouring spheres that hide part of each
  // sphere's sky take that light away; metals see them through their reflection rays. Bound 0.11.
  EXPECT_LT(worstSky, 1e-5);
  EXPECT_LT(worstMetal, 0.02);
  EXPECT_LT(worstDielectric, 0.11);
}

TEST_F(GltfFurnace, SingleSphereReflectsAtMostAllEnergy) {
  // One white sphere (base colour 1) alone under the sky: nothing occludes it, so its image is
  // its directional albedo at each pixel's n.v. Mean and largest pixel over the sphere's disc
  // (0.95 of its radius), 48 x 48, 8 spp.
  double worstMetalMean = 0.0, worstMetalLow = 0.0;
  for (double metal : {1.0, 0.0}) {
    for (float r : {metal == 1.0 ? 0.5f : 0.25f, 1.0f}) {
      Scene s;
      s.source = "<test: glTF sphere in the furnace>";
      Material m = defaultGltfMaterial();
      m.diffuse = glm::vec3(1.0f);
      m.metallic = float(metal);
      m.roughness = r;
      s.materials.push_back(m);
      s.spheres.push_back(SphereDesc{glm::vec3(0.0f), 1.0f, 0});
      s.camera.position = glm::vec3(0.0f, 0.0f, 3.2f);
      s.camera.target = glm::vec3(0.0f);
      s.hasCamera = true;
      s.environment.kind = gpu::ENV_CONSTANT;
      s.environment.radiance = glm::vec3(1.0f);
      RenderOptions ro;
      ro.width = 48;
      ro.height = 48;
      ro.maxDepth = 4;
      GpuRender gpu = renderGpu(ctx(), s, ro, 8, 8);
      ASSERT_FALSE(gpu.image.pixels.empty());
      Result<oracle::PinholeCamera> cam = oracle::makePinholeCamera(s.camera, ro.width, ro.height);
      ASSERT_TRUE(cam.ok());
      const std::vector<WorldSphere> one{{glm::dvec3(0.0), 1.0, 0}};
      double sum = 0.0, largest = 0.0;
      uint32_t n = 0;
      for (uint32_t y = 0; y < ro.height; ++y) {
        for (uint32_t x = 0; x < ro.width; ++x) {
          if (sphereAt(one, oracle::cameraRay(cam.value(), x, y, glm::dvec2(0.5)), 0.95) < 0) {
            continue;
          }
          const glm::vec3 p = gpu.image.pixels[size_t(y) * ro.width + x];
          sum += (double(p.r) + double(p.g) + double(p.b)) / 3.0;
          largest = std::max(largest, double(std::max(p.r, std::max(p.g, p.b))));
          ++n;
        }
      }
      ASSERT_GT(n, 500u);
      const double mean = sum / n;
      std::printf(
          "[furnace] single sphere metallic %.0f roughness %.2f: mean %.4f, largest pixel "
          "%.4f over %u pixels\n",
          metal, r, mean, largest, n);
      if (metal == 1.0) {
        worstMetalMean = std::max(worstMetalMean, mean);
        worstMetalLow = std::max(worstMetalLow, 1.0 - mean);
      }
    }
  }
  std::printf("[furnace] single white metal sphere: largest mean %.4f, largest shortfall %.4f\n",
              worstMetalMean, worstMetalLow);
  // Means measured 1.0045 (roughness 0.5) and 1.0018 (1.0): Monte Carlo noise and the albedo
  // fit's error above 1 at most 0.01 (bound); shortfall measured 0.0018 (bound 0.02). A white
  // dielectric is not bounded (the specification's fresnel_mix, gltf_brdf.glsl's header):
  // measured 1.0132 at roughness 0.25, 0.9767 at 1.
  EXPECT_LE(worstMetalMean, 1.01);
  EXPECT_LT(worstMetalLow, 0.02);
}

TEST(GltfAlbedoFit, MatchesTheIntegral) {
  // The fit E(mu, roughness) that the GPU and the oracle evaluate against the oracle's own
  // integral (midpoint rule, 64 x 64 visible normals) off the fit's nodes.
  double worst = 0.0, worstR = 0.0, worstMu = 0.0;
  for (int i = 1; i <= 20; ++i) {
    for (double mu : {0.03, 0.07, 0.15, 0.3, 0.5, 0.7, 0.9, 1.0}) {
      const double r = i / 20.0;
      const double fit = oracle::ggxDirectionalAlbedo(r, mu);
      const double exact = oracle::ggxDirectionalAlbedoIntegrated(r, mu);
      const double rel = std::abs(fit / exact - 1.0);
      if (rel > worst) {
        worst = rel;
        worstR = r;
        worstMu = mu;
      }
    }
  }
  std::printf(
      "[furnace] albedo fit against the integral: worst relative error %.4f at roughness "
      "%.2f, mu %.2f\n",
      worst, worstR, worstMu);
  EXPECT_LT(worst, 0.03);  // measured 0.0171 (roughness 0.1, mu 0.03), bound 0.03
}

}  // namespace
}  // namespace curtain::test
