// The height-field model: the min-max quadtree's invariants, the generators, the GPU packing and
// the JSON "heightfields" key with its error messages (scenes/FORMAT.md "Height fields").
#include <gtest/gtest.h>

#include <algorithm>

#include "core/bvh.h"
#include "core/feature_set.h"
#include "core/gpu_geometry.h"
#include "core/heightfield/heightfield_generators.h"
#include "core/import/json_scene.h"
#include "hf_support.h"
#include "support/test_support.h"

namespace curtain::test {
namespace {

TEST(MinMaxQuadtree, EveryBlockBoundsItsCellsExactly) {
  // Odd cell counts exercise the partial blocks at the right and far edges.
  for (uint32_t side : {2u, 3u, 17u, 38u}) {
    HeightSamples s = fbmSamples(side, side);
    const uint32_t cx = side - 1, cz = side - 1;
    MinMaxQuadtree q = buildMinMaxQuadtree(s.heights, cx, cz);
    ASSERT_EQ(q.levelWidth(uint32_t(q.levelOffset.size() - 1)), 1u);
    ASSERT_EQ(q.levelHeight(uint32_t(q.levelOffset.size() - 1)), 1u);
    ASSERT_EQ(q.levelOffset.size() > 1, cx > 1);
    for (uint32_t k = 0; k < q.levelOffset.size(); ++k) {
      const uint32_t size = 1u << k;
      for (uint32_t bz = 0; bz < q.levelHeight(k); ++bz) {
        for (uint32_t bx = 0; bx < q.levelWidth(k); ++bx) {
          float lo = INFINITY, hi = -INFINITY;
          // Brute force over the block's samples (its cells' corners).
          for (uint32_t z = bz * size; z <= std::min((bz + 1) * size, cz); ++z) {
            for (uint32_t x = bx * size; x <= std::min((bx + 1) * size, cx); ++x) {
              lo = std::min(lo, s.heights[size_t(z) * side + x]);
              hi = std::max(hi, s.heights[size_t(z) * side + x]);
            }
          }
          const glm::vec2 r = q.ranges[q.levelOffset[k] + size_t(bz) * q.levelWidth(k) + bx];
          EXPECT_EQ(r.x, lo) << "side " << side << " level " << k;
          EXPECT_EQ(r.y, hi) << "side " << side << " level " << k;
        }
      }
    }
  }
}

TEST(HeightfieldGenerators, RangesAndShapes) {
  HeightfieldGenerator g;
  g.width = 65;
  g.height = 33;
  for (const char* type : {"fbm", "sine"}) {
    g.type = type;
    Result<HeightSamples> r = generateHeightfield(g);
    ASSERT_TRUE(r.ok());
    EXPECT_EQ(r->heights.size(), 65u * 33u);
    auto [mn, mx] = std::minmax_element(r->heights.begin(), r->heights.end());
    EXPECT_GE(*mn, 0.0f) << type;
    EXPECT_LE(*mx, 1.0f) << type;
    EXPECT_GT(*mx - *mn, 0.2f) << type << ": not flat";
  }
  g.type = "flat";
  g.value = 0.25f;
  Result<HeightSamples> flat = generateHeightfield(g);
  ASSERT_TRUE(flat.ok());
  for (float h : flat->heights) EXPECT_EQ(h, 0.25f);
  g.type = "single-cell";
  g.corners = {1.0f, 2.0f, 3.0f, 4.0f};
  Result<HeightSamples> cell = generateHeightfield(g);
  ASSERT_TRUE(cell.ok());
  EXPECT_EQ(cell->width, 2u);
  EXPECT_EQ(cell->heights, (std::vector<float>{1.0f, 2.0f, 3.0f, 4.0f}));
  // Deterministic: the same seed gives the same terrain, another seed another one.
  g.type = "fbm";
  EXPECT_EQ(generateHeightfield(g)->heights, generateHeightfield(g)->heights);
  HeightfieldGenerator g2 = g;
  g2.seed = 2;
  EXPECT_NE(generateHeightfield(g)->heights, generateHeightfield(g2)->heights);
  g.type = "ridges";
  EXPECT_EQ(generateHeightfield(g).error().message,
            "unknown generator type \"ridges\" (expected \"fbm\", \"sine\", \"flat\" or \"single-cell\")");
}

TEST(HeightfieldPacking, BoundsAndBvh) {
  Scene s = makeHeightfieldScene(fbmSamples(33, 3), 8.0f, 2.0f);
  s.spheres.push_back(SphereDesc{glm::vec3(0, 3, 0), 0.5f, 0, glm::vec3(0.0f)});
  GpuGeometry g = flattenGeometry(s);
  ASSERT_EQ(g.heightfields.size(), 1u);
  const gpu::Heightfield& f = g.heightfields[0];
  EXPECT_EQ(f.width, 33u);
  EXPECT_EQ(f.levels, 6u);  // 32 cells: 32, 16, 8, 4, 2, 1 blocks per side
  EXPECT_FLOAT_EQ(f.cellSize.x, 0.25f);
  EXPECT_EQ(g.heightfieldHeights.size(), 33u * 33u);
  EXPECT_EQ(g.heightfieldMinMax.size(), size_t(32 * 32 + 16 * 16 + 8 * 8 + 4 * 4 + 2 * 2 + 1));
  const glm::vec2 all = g.heightfieldMinMax.back();
  EXPECT_LE(f.boundsMin.y, all.x);
  EXPECT_GE(f.boundsMax.y, all.y);
  Result<Bvh> bvh = buildBinnedSahBvh(g);
  ASSERT_TRUE(bvh.ok());
  EXPECT_EQ(bvh->primRefs.size(), 2u);
  EXPECT_NE(std::find(bvh->primRefs.begin(), bvh->primRefs.end(), gpu::PRIM_HEIGHTFIELD << gpu::PRIM_KIND_SHIFT),
            bvh->primRefs.end());
  EXPECT_TRUE(analyzeScene(s, 8).has(gpu::FEATURE_HEIGHTFIELDS));
  Bounds3 b = sceneBounds(s);
  EXPECT_FLOAT_EQ(b.min.x, -4.0f);
  EXPECT_FLOAT_EQ(b.max.z, 4.0f);
}

Result<Scene> parse(const std::string& text, const std::filesystem::path& dir = ".") {
  return parseJsonScene(text, "scene.json", dir);
}

std::string errorOf(const std::string& text, const std::filesystem::path& dir = ".") {
  Result<Scene> r = parse(text, dir);
  return r.ok() ? "(no error)" : r.error().message;
}

const char* kMaterials = R"("materials": {"rock": {"kd": 0.5}}, )";

TEST(JsonHeightfields, GeneratorAndFile) {
  std::filesystem::path dir = outputDir("heightfield_json");
  writeFile(dir / "hill.pgm", "P2 3 2 4\n0 1 2\n3 4 0\n");
  Result<Scene> r = parse(std::string("{") + kMaterials + R"("heightfields": [
      {"generator": {"type": "fbm", "resolution": [17, 9], "seed": 4, "octaves": 3, "frequency": 2},
       "origin": [1, 2, 3], "extent": [4, 5], "heightScale": 2.5, "material": "rock"},
      {"file": "hill.pgm", "extent": [1, 1], "material": "rock", "quadtree": false}]})", dir);
  ASSERT_TRUE(r.ok()) << r.error().message;
  ASSERT_EQ(r->heightfields.size(), 2u);
  const HeightfieldDesc& a = r->heightfields[0];
  EXPECT_EQ(a.width, 17u);
  EXPECT_EQ(a.height, 9u);
  EXPECT_EQ(a.origin, glm::vec3(1, 2, 3));
  EXPECT_EQ(a.extent, glm::vec2(4, 5));
  EXPECT_EQ(a.heightScale, 2.5f);
  EXPECT_TRUE(a.minMaxQuadtree);
  const HeightfieldDesc& b = r->heightfields[1];
  EXPECT_EQ(b.width, 3u);
  EXPECT_EQ(b.heights[4], 1.0f);
  EXPECT_EQ(b.heightScale, 1.0f);
  EXPECT_FALSE(b.minMaxQuadtree);
}

TEST(JsonHeightfields, ErrorMessages) {
  const std::string head = std::string("{") + kMaterials + R"("heightfields": [)";
  EXPECT_EQ(errorOf(head + R"({"extent": [1, 1], "material": "rock"}]})"),
            "scene.json: /heightfields/0: give exactly one of \"file\" and \"generator\"");
  EXPECT_EQ(errorOf(head + R"({"generator": {"type": "flat"}, "extent": [1, 1], "material": "rock", "size": 2}]})")
                .rfind("scene.json: /heightfields/0/size: unknown key (allowed: ", 0),
            0u);
  EXPECT_EQ(errorOf(head + R"({"generator": {"type": "fbm", "octaves": 0}, "extent": [1, 1], "material": "rock"}]})"),
            "scene.json: /heightfields/0/generator/octaves: expected an integer from 1 to 16, got 0");
  EXPECT_EQ(errorOf(head + R"({"generator": {"type": "flat", "resolution": [1, 4]}, "extent": [1, 1], "material": "rock"}]})"),
            "scene.json: /heightfields/0/generator/resolution/0: expected an integer from 2 to 32769, got 1");
  EXPECT_EQ(errorOf(head + R"({"generator": {"type": "flat"}, "extent": [1, -1], "material": "rock"}]})"),
            "scene.json: /heightfields/0/extent: expected two positive sizes [x, z], got [1,-1]");
  EXPECT_EQ(errorOf(head + R"({"generator": {"type": "flat"}, "material": "rock"}]})"),
            "scene.json: /heightfields/0: missing required key \"extent\"");
  EXPECT_EQ(errorOf(head + R"({"generator": {"type": "flat"}, "extent": [1, 1], "material": "sand"}]})"),
            "scene.json: /heightfields/0/material: unknown material \"sand\" (defined: rock)");
  std::filesystem::path dir = outputDir("heightfield_json_bad");
  writeFile(dir / "bad.pgm", "P2 2 2 9\n1 2 3 x\n");
  EXPECT_EQ(errorOf(head + R"({"file": "bad.pgm", "extent": [1, 1], "material": "rock"}]})", dir),
            "scene.json: /heightfields/0/file: " + (dir / "bad.pgm").string() +
                ": line 2: expected sample 3 (x 1, z 1) (an integer 0..9), got \"x\"");
}

}  // namespace
}  // namespace curtain::test
