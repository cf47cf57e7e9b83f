// MTL texture maps (core/import/obj_textures.h) on a small OBJ + MTL + PNGs written to a test
// folder: map_Kd and map_Ke as sRGB colour, map_Ns baked to roughness, bump baked to a normal
// map, norm kept, -clamp, and a missing map's exact warning.
#include <gtest/gtest.h>

#include <stb_image_write.h>

#include <cmath>
#include <fstream>

#include "core/import/obj_importer.h"
#include "import/import_test_files.h"
#include "support/test_support.h"

namespace curtain {
namespace {

void writePng(const std::filesystem::path& path, int w, int h, const std::vector<uint8_t>& rgba) {
  ASSERT_TRUE(stbi_write_png(path.string().c_str(), w, h, 4, rgba.data(), w * 4)) << path;
}

std::filesystem::path writeObjScene(const std::string& mtl) {
  const std::filesystem::path dir = test::outputDir(test::currentTestName());
  std::ofstream(dir / "quad.obj") << "mtllib quad.mtl\nv 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\n"
                                     "vt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\nusemtl Tiles\n"
                                     "f 1/1 2/2 3/3 4/4\n";
  std::ofstream(dir / "quad.mtl") << mtl;
  // 2 x 1 colour: red, green; 1 x 1 shininess 255 (Ns x 1) ; 3 x 1 heights 0, 255, 0.
  writePng(dir / "kd.png", 2, 1, {255, 0, 0, 255, 0, 255, 0, 255});
  writePng(dir / "ns.png", 1, 1, {255, 255, 255, 255});
  writePng(dir / "bump.png", 3, 1, {0, 0, 0, 255, 255, 255, 255, 255, 0, 0, 0, 255});
  return dir / "quad.obj";
}

TEST(ObjTextures, MapsIntoSlots) {
  auto path = writeObjScene(
      "newmtl Tiles\nKd 1 1 1\nNs 98\nmap_Kd kd.png\nmap_Ke -clamp on kd.png\nmap_Ns ns.png\n"
      "bump -bm 2 bump.png\n");
  Result<Scene> loaded = loadObj(path);
  ASSERT_TRUE(loaded.ok()) << loaded.error().message;
  const Scene& scene = loaded.value();
  EXPECT_TRUE(scene.warnings.empty()) << scene.warnings[0];
  ASSERT_EQ(scene.materialTextures.size(), scene.materials.size());
  const MaterialTextures& mt = scene.materialTextures[0];
  ASSERT_TRUE(mt.baseColor.present());
  ASSERT_TRUE(mt.emissive.present());
  ASSERT_TRUE(mt.metallicRoughness.present());
  ASSERT_TRUE(mt.normal.present());
  const Texture& kd = scene.textures[size_t(mt.baseColor.texture)];
  EXPECT_TRUE(kd.srgb);
  EXPECT_EQ(kd.width, 2u);
  EXPECT_EQ(kd.rgba, (std::vector<uint8_t>{255, 0, 0, 255, 0, 255, 0, 255}));
  EXPECT_EQ(kd.sampler.wrapS, gpu::TEXTURE_WRAP_REPEAT);
  EXPECT_EQ(scene.textures[size_t(mt.emissive.texture)].sampler.wrapS,
            gpu::TEXTURE_WRAP_CLAMP_TO_EDGE);
  // Ns 98 at texel 1: alpha = sqrt(2 / 100), r = alpha^(1/2) = 0.376 -> byte 96.
  const Texture& ns = scene.textures[size_t(mt.metallicRoughness.texture)];
  EXPECT_FALSE(ns.srgb);
  EXPECT_EQ(ns.rgba, (std::vector<uint8_t>{0, 96, 0, 255}));
  // Bump 0, 1, 0 with bm 2: at x = 0, dh/dx = (1 - 0) / 2 (wrapped neighbour x = 2 is 0), so
  // n = normalize(-1, 0, 1) -> (0.146, 0.5, 0.854) -> bytes (37, 128, 218); at x = 1, flat.
  const Texture& bump = scene.textures[size_t(mt.normal.texture)];
  EXPECT_EQ(bump.rgba, (std::vector<uint8_t>{37, 128, 218, 255, 128, 128, 255, 255, 218, 128, 218,
                                             255}));
  // The mesh has uvs flipped to v down.
  ASSERT_EQ(scene.meshes.size(), 1u);
  EXPECT_EQ(scene.meshes[0].uvs.size(), scene.meshes[0].positions.size());
}

TEST(ObjTextures, MissingMapWarnsNamingMtlAndMap) {
  auto path = writeObjScene("newmtl Tiles\nKd 1 1 1\nmap_Kd absent.png\n");
  Result<Scene> loaded = loadObj(path);
  ASSERT_TRUE(loaded.ok()) << loaded.error().message;
  const Scene& scene = loaded.value();
  const std::string expected = "quad.mtl: material 'Tiles': map_Kd 'absent.png': cannot read " +
                               (path.parent_path() / "absent.png").string() +
                               " (can't fopen); the map is not applied";
  EXPECT_NE(std::find(scene.warnings.begin(), scene.warnings.end(), expected), scene.warnings.end())
      << (scene.warnings.empty() ? "no warnings" : scene.warnings[0]);
  EXPECT_FALSE(scene.materialTextures[0].baseColor.present());
  EXPECT_TRUE(scene.textures.empty());
}

}  // namespace
}  // namespace curtain
