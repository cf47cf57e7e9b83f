// MTL texture maps (core/import/obj_textures.h) on a small OBJ + MTL + PNGs written to a test
// folder: map_Kd and map_Ke as sRGB colour, map_Ns baked to roughness, bump baked to a normal
// map, norm kept (its -bm as the normal scale), -clamp, -o and -s as the slot's transform, and the
// exact warnings for a missing map, maps and options that are not applied.
#include <gtest/gtest.h>

#include <stb_image_write.h>

#include <cmath>
#include <algorithm>
#include <array>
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
      "newmtl Tiles\nKd 1 1 1\nKe 1 1 1\nNs 98\nmap_Kd kd.png\nmap_Ke -clamp on kd.png\n"
      "map_Ns ns.png\n"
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

bool hasWarning(const Scene& scene, const std::string& expected) {
  return std::find(scene.warnings.begin(), scene.warnings.end(), expected) != scene.warnings.end();
}

std::string allWarnings(const Scene& scene) {
  std::string all;
  for (const std::string& w : scene.warnings) all += w + "\n";
  return all.empty() ? "no warnings" : all;
}

TEST(ObjTextures, OffsetAndScaleBecomeTheSlotTransform) {
  auto path = writeObjScene("newmtl Tiles\nKd 1 1 1\nmap_Kd -o 0.25 0.5 0 -s 2 4 1 kd.png\n");
  Result<Scene> loaded = loadObj(path);
  ASSERT_TRUE(loaded.ok()) << loaded.error().message;
  const Scene& scene = loaded.value();
  EXPECT_TRUE(scene.warnings.empty()) << allWarnings(scene);
  const TextureRef& ref = scene.materialTextures[0].baseColor;
  ASSERT_TRUE(ref.present());
  // MTL's (2 u + 0.25, 4 v + 0.5) with v up is, in the stored v' = 1 - v, offset
  // (0.25, 1 - 4 - 0.5) and scale (2, 4).
  EXPECT_EQ(ref.scale, glm::vec2(2.0f, 4.0f));
  EXPECT_EQ(ref.offset, glm::vec2(0.25f, -3.5f));
  // Check the mapping at one corner: OBJ (u, v) = (1, 1), stored (1, 0), must reach MTL's
  // (2.25, 4.5), i.e. (2.25, 1 - 4.5) in the v-down texture.
  const std::array<glm::vec3, 2> rows = textureTransformRows(ref);
  const glm::vec3 h(1.0f, 0.0f, 1.0f);
  EXPECT_FLOAT_EQ(glm::dot(rows[0], h), 2.25f);
  EXPECT_FLOAT_EQ(glm::dot(rows[1], h), -3.5f);
}

TEST(ObjTextures, NormalMapScaleAndUnusedBump) {
  auto path = writeObjScene("newmtl Tiles\nKd 1 1 1\nnorm -bm 0.5 kd.png\nbump bump.png\n");
  Result<Scene> loaded = loadObj(path);
  ASSERT_TRUE(loaded.ok()) << loaded.error().message;
  const Scene& scene = loaded.value();
  EXPECT_EQ(scene.materialTextures[0].normalScale, 0.5f);
  EXPECT_TRUE(hasWarning(scene, "quad.mtl: material 'Tiles': bump 'bump.png': not applied "
                                "(norm is used instead)"))
      << allWarnings(scene);
}

TEST(ObjTextures, MapsAndOptionsNotAppliedWarn) {
  auto path = writeObjScene(
      "newmtl Tiles\nKd 1 1 1\nmap_Kd -t 1 0 0 -mm 0.1 2 kd.png\nmap_Ke kd.png\n"
      "map_d kd.png\nmap_Ks kd.png\nmap_Ns -imfchan g ns.png\n");
  Result<Scene> loaded = loadObj(path);
  ASSERT_TRUE(loaded.ok()) << loaded.error().message;
  const Scene& scene = loaded.value();
  const std::string m = "quad.mtl: material 'Tiles': ";
  for (const std::string& expected :
       {m + "map_Kd 'kd.png': option -t is not applied",
        m + "map_Kd 'kd.png': option -mm is not applied",
        m + "map_Ke 'kd.png': Ke is 0 (or absent), so the map multiplies nothing",
        m + "map_d 'kd.png': not applied (alpha is not textured)",
        m + "map_Ks 'kd.png': not applied (Ks is not textured)",
        m + "map_Ns 'ns.png': option -imfchan g is not applied"}) {
    EXPECT_TRUE(hasWarning(scene, expected)) << expected << "\nin\n" << allWarnings(scene);
  }
  EXPECT_EQ(scene.warnings.size(), 6u) << allWarnings(scene);
  // Still read: the base colour, emissive and map_Ns slots.
  EXPECT_TRUE(scene.materialTextures[0].baseColor.present());
  EXPECT_TRUE(scene.materialTextures[0].emissive.present());
  EXPECT_TRUE(scene.materialTextures[0].metallicRoughness.present());
}

TEST(ObjTextures, LinearColourSpaceOption) {
  auto path = writeObjScene("newmtl Tiles\nKd 1 1 1\nmap_Kd -colorspace linear kd.png\n");
  Result<Scene> loaded = loadObj(path);
  ASSERT_TRUE(loaded.ok()) << loaded.error().message;
  const Scene& scene = loaded.value();
  ASSERT_TRUE(scene.materialTextures[0].baseColor.present());
  EXPECT_FALSE(scene.textures[size_t(scene.materialTextures[0].baseColor.texture)].srgb);
}

}  // namespace
}  // namespace curtain
