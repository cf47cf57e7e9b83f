// Textured OBJ/MTL materials (classic Phong materials, docs/textures.md) rendered by the trace
// kernel and by the oracle with the same samples: map_Kd (sRGB), map_Ke, map_Ns (baked to a
// roughness and read back as the Phong exponent), bump (baked to a normal map) and norm, on a
// floor and a wall written with their PNGs into the test's output folder and lit by a point light.
// And each comparison can fail: the GPU render with all textures, or any one map, left out must
// differ from the oracle's image.
#include <gtest/gtest.h>

#include <stb_image_write.h>

#include <cstdio>
#include <fstream>
#include <functional>

#include "../gpu/gpu_fixture.h"
#include "core/scene_loader.h"
#include "import/import_test_files.h"
#include "render_support.h"
#include "support/test_support.h"

namespace curtain::test {
namespace {

void writePng(const std::filesystem::path& path, int w, int h,
              const std::function<std::array<uint8_t, 3>(int, int)>& texel) {
  std::vector<uint8_t> rgba;
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const std::array<uint8_t, 3> c = texel(x, y);
      rgba.insert(rgba.end(), {c[0], c[1], c[2], 255});
    }
  }
  ASSERT_TRUE(stbi_write_png(path.string().c_str(), w, h, 4, rgba.data(), w * 4)) << path;
}

// A floor (y = 0, uvs 0..2: the maps repeat twice) with a colour checker and a bump map, and a
// wall behind it (z = -1) with a shininess map, a normal map and an emission map.
std::filesystem::path writeTexturedObj() {
  const std::filesystem::path dir = outputDir(currentTestName());
  std::ofstream(dir / "room.obj")
      << "mtllib room.mtl\n"
         "v -1 0 -1\nv 1 0 -1\nv 1 0 1\nv -1 0 1\nv 1 1.5 -1\nv -1 1.5 -1\n"
         "vt 0 0\nvt 2 0\nvt 2 2\nvt 0 2\nvt 1 0\nvt 1 1\nvt 0 1\n"
         "usemtl Floor\nf 1/1 4/4 3/3 2/2\n"
         "usemtl Wall\nf 1/1 2/5 5/6 6/7\n";
  std::ofstream(dir / "room.mtl")
      << "newmtl Floor\nillum 1\nKd 1 1 1\nmap_Kd checker.png\nbump -bm 3 heights.png\n"
         "newmtl Wall\nillum 2\nKd 0.6 0.6 0.6\nKs 0.4 0.4 0.4\nNs 300\nKe 0.2 0.2 0.2\n"
         "map_Ns shininess.png\nnorm normals.png\nmap_Ke glow.png\n";
  writePng(dir / "checker.png", 8, 8, [](int x, int y) {
    return (x + y) % 2 ? std::array<uint8_t, 3>{200, 40, 40} : std::array<uint8_t, 3>{40, 200, 220};
  });
  writePng(dir / "heights.png", 8, 8, [](int x, int y) {
    const uint8_t h = (x + 2 * y) % 3 == 0 ? 255 : 0;
    return std::array<uint8_t, 3>{h, h, h};
  });
  writePng(dir / "shininess.png", 4, 4, [](int x, int) {
    const uint8_t s = uint8_t(20 + 75 * x);
    return std::array<uint8_t, 3>{s, s, s};
  });
  writePng(dir / "normals.png", 4, 4, [](int x, int y) {
    return (x + y) % 2 ? std::array<uint8_t, 3>{200, 128, 220} : std::array<uint8_t, 3>{60, 90, 220};
  });
  writePng(dir / "glow.png", 4, 4, [](int x, int y) {
    const uint8_t g = x == y ? 255 : 0;
    return std::array<uint8_t, 3>{g, uint8_t(g / 2), 0};
  });
  return dir / "room.obj";
}

class TexturedObj : public GpuTest {
 protected:
  void SetUp() override {
    GpuTest::SetUp();
    Result<Scene> loaded = loadScene(writeTexturedObj());
    ASSERT_TRUE(loaded.ok()) << loaded.error().message;
    scene_ = std::move(loaded.value());
    ASSERT_TRUE(scene_.warnings.empty()) << scene_.warnings[0];
    ASSERT_EQ(scene_.materialTextures.size(), 2u);
    scene_.camera.position = glm::vec3(0.0f, 1.2f, 2.6f);
    scene_.camera.target = glm::vec3(0.0f, 0.4f, -0.3f);
    scene_.camera.verticalFovRadians = 0.9f;
    scene_.hasCamera = true;
    scene_.lights.push_back(makePointLight(glm::vec3(0.5f, 1.6f, 0.8f), glm::vec3(3.0f), true));
    ro_.width = 64;
    ro_.height = 48;
    ro_.maxDepth = 3;
    ro_.seed = 7;
  }

  ImageDiff gpuAgainstOracle(const Scene& gpuScene, const char* what) {
    GpuRender gpu = renderGpu(ctx(), gpuScene, ro_, kSpp, 2);
    EXPECT_FALSE(gpu.image.pixels.empty());
    oracle::TraceOptions to;
    to.maxDepth = ro_.maxDepth;
    to.minContribution = ro_.minContribution;
    auto ref = oracle::renderImage(scene_, ro_.width, ro_.height, kSpp, gpu.tables,
                                   gpu::FILTER_BOX, to);
    EXPECT_TRUE(ref.ok()) << ref.error().message;
    if (!ref.ok()) return {};
    ImageDiff d = compareImages(gpu.image, ref.value());
    std::printf("[textured obj] %-34s mean |diff| %.3g, max %.3g\n", what, d.meanAbs, d.maxAbs);
    saveImage("textured_obj", std::string(what) + "_gpu", gpu.image);
    saveImage("textured_obj", std::string(what) + "_oracle", toLinear(ref.value()));
    return d;
  }

  static constexpr uint32_t kSpp = 2;
  Scene scene_;
  RenderOptions ro_;
};

TEST_F(TexturedObj, GpuMatchesOracle) {
  ImageDiff d = gpuAgainstOracle(scene_, "textured");
  // Float against double on the same samples. Measured on lavapipe mean 2.5e-8, max 2.4e-6 (no
  // pixel off by more than 1e-3): bounds 2e-7 (8x) and 1e-3.
  EXPECT_LT(d.meanAbs, 2e-7);
  EXPECT_LT(d.maxAbs, 1e-3);
}

// Negative controls: the GPU without the maps against the oracle with them.
TEST_F(TexturedObj, ComparisonFailsWithoutTextures) {
  Scene plain = scene_;
  plain.textures.clear();
  plain.materialTextures.clear();
  ImageDiff d = gpuAgainstOracle(plain, "without textures");
  // Measured mean 0.105: bound 1e-2 (10x below it, 4e5x the textured figure).
  EXPECT_GT(d.meanAbs, 1e-2);
}

TEST_F(TexturedObj, ComparisonFailsWithoutAnyOneMap) {
  struct Removal {
    const char* what;
    size_t material;
    TextureRef MaterialTextures::*slot;
    double bound;  // on mean |diff|, from the figure measured (in the comment beside each)
  } removals[] = {
      // Measured means: map_Kd 0.0368, bump 0.00232, map_Ns 1.34e-4 (the highlight is small),
      // norm 0.0287, map_Ke 0.0338. Bounds 2.7x to 57x below them and at least 250x above the
      // textured render's bound (2e-7).
      {"without map_Kd", 0, &MaterialTextures::baseColor, 1e-3},
      {"without bump", 0, &MaterialTextures::normal, 5e-4},
      {"without map_Ns", 1, &MaterialTextures::metallicRoughness, 5e-5},
      {"without norm", 1, &MaterialTextures::normal, 5e-4},
      {"without map_Ke", 1, &MaterialTextures::emissive, 5e-4},
  };
  for (const Removal& r : removals) {
    Scene less = scene_;
    less.materialTextures[r.material].*r.slot = TextureRef{};
    ImageDiff d = gpuAgainstOracle(less, r.what);
    EXPECT_GT(d.meanAbs, r.bound) << r.what;
  }
}

}  // namespace
}  // namespace curtain::test
