// The two-level BVH (docs/instancing.md): meshes placed many times are traced in their own space
// under a top level of instances. The image must be the one the flattened scene gives (the same
// geometry with every instance carried to world space on the host) and the oracle's (which
// flattens in double), under rotation, non-uniform and mirroring scale, with glass and mirrors
// whose secondary rays start on instanced surfaces (offsets) and shadow rays that end on them.
#include <gtest/gtest.h>

#include <cstdio>

#include "../gpu/gpu_fixture.h"
#include "core/feature_set.h"
#include "core/gpu_geometry.h"
#include "core/instancing.h"
#include "core/scene_loader.h"
#include "effect_scenes.h"
#include "render_support.h"
#include "support/test_support.h"

namespace curtain::test {
namespace {

class Instancing : public GpuTest {
 protected:
  // Renders `scene` two-level and flattened, each against the oracle; prints the three figures.
  struct Figures {
    ImageDiff instancedVsOracle, flatVsOracle, instancedVsFlat;
  };
  Figures compare(const Scene& scene, const std::string& name, uint32_t w, uint32_t h,
                  uint32_t spp) {
    RenderOptions ro;
    ro.width = w;
    ro.height = h;
    ro.maxDepth = 6;
    ro.seed = 3;
    OracleComparison two = renderAndCompareWithOracle(ctx(), scene, ro, spp, "instancing", name);
    ro.flattenInstances = true;
    OracleComparison flat =
        renderAndCompareWithOracle(ctx(), scene, ro, spp, "instancing", name + "_flat");
    Figures f{two.diff, flat.diff, compareImages(toDouble(two.gpu.image), toDouble(flat.gpu.image))};
    {
      LinearImage big;
      big.width = w * 4;
      big.height = h * 8;
      big.pixels.resize(size_t(big.width) * big.height);
      for (uint32_t y = 0; y < big.height; ++y) {
        for (uint32_t x = 0; x < big.width; ++x) {
          const size_t src = size_t((y / 4) % h) * w + x / 4;
          const LinearImage& from = y / 4 < h ? two.gpu.image : flat.gpu.image;
          glm::vec3 v = from.pixels[src];
          if (y / 4 >= h) v = 20.0f * glm::abs(two.gpu.image.pixels[src] - flat.gpu.image.pixels[src]);
          big.pixels[size_t(y) * big.width + x] = v;
        }
      }
      saveImage("instancing", name + "_look", big);
    }
    std::printf("[instancing] %-24s two-level vs oracle: %s\n", name.c_str(),
                describe(f.instancedVsOracle).c_str());
    std::printf("[instancing] %-24s flattened vs oracle: %s\n", name.c_str(),
                describe(f.flatVsOracle).c_str());
    std::printf("[instancing] %-24s two-level vs flattened: %s\n", name.c_str(),
                describe(f.instancedVsFlat).c_str());
    return f;
  }
};

TEST_F(Instancing, SceneUsesTheTopLevel) {
  const Scene scene = instancedScene();
  EXPECT_TRUE(usesInstancing(scene));
  EXPECT_TRUE(analyzeScene(scene, 6).has(gpu::FEATURE_INSTANCES));
  const GpuGeometry g = flattenGeometry(scene, true);
  EXPECT_EQ(g.instancedMeshes.size(), 2u);
  EXPECT_EQ(g.instances.size(), 10u);
  EXPECT_EQ(g.triangles.size(), 2u);  // the floor only
  const GpuGeometry flat = flattenGeometry(scene);
  EXPECT_TRUE(flat.instances.empty());
  EXPECT_EQ(flat.triangles.size(),
            2u + 5u * (g.instancedMeshes[0].geometry.triangles.size() +
                       g.instancedMeshes[1].geometry.triangles.size()));
}

TEST_F(Instancing, TransformedInstancesMatchFlattenedAndOracle) {
  Figures f = compare(instancedScene(), "transformed", 128, 64, 2);
  // Measured on lavapipe: 0 of 8192 pixels diverged (> 1e-3) in all three; mean |diff| 4.9e-8
  // (two-level vs oracle), 4.6e-8 (flattened vs oracle), 6.9e-9 (two-level vs flattened). Bounds
  // as for the other GPU-vs-oracle families: 2 pixels, summed error 0.02, mean 6e-7 (about 10x).
  // The check can fail: shading normals interpolated before the map instead of after (under the
  // non-uniform scale) gave 213 diverged pixels, a shading normal carried without the mirroring
  // sign 217.
  EXPECT_TRUE(withinBounds(f.instancedVsOracle, {2, 0.02, 6e-7}));
  EXPECT_TRUE(withinBounds(f.flatVsOracle, {2, 0.02, 6e-7}));
  EXPECT_TRUE(withinBounds(f.instancedVsFlat, {2, 0.02, 6e-7}));
}

// Khronos samples whose nodes share meshes: NegativeScaleTest (mirroring node transforms) and
// SimpleMeshes (one triangle mesh placed twice).
TEST_F(Instancing, KhronosSamplesWithSharedMeshes) {
  for (const char* model : {"gltf/NegativeScaleTest/glTF-Binary/NegativeScaleTest.glb",
                            "gltf/SimpleMeshes/glTF/SimpleMeshes.gltf"}) {
    const auto path = sharedScene(model);
    CURTAIN_REQUIRE_SHARED_SCENE(path);
    Result<Scene> loaded = loadScene(path);
    ASSERT_TRUE(loaded.ok()) << loaded.error().message;
    Scene& scene = loaded.value();
    applyDefaultEnvironment(scene);
    if (!usesInstancing(scene)) {
      ADD_FAILURE() << model << " has no instanced mesh";
      continue;
    }
    Figures f = compare(scene, path.stem().string(), 96, 64, 2);
    // Measured: 0 of 6144 diverged; mean |diff| vs oracle 1.6e-8 (NegativeScaleTest), 2.1e-8
    // (SimpleMeshes); two-level vs flattened 3.5e-11 and 0. Bounds as above.
    EXPECT_TRUE(withinBounds(f.instancedVsOracle, {2, 0.02, 6e-7})) << model;
    EXPECT_TRUE(withinBounds(f.instancedVsFlat, {2, 0.02, 6e-7})) << model;
  }
}

}  // namespace
}  // namespace curtain::test
