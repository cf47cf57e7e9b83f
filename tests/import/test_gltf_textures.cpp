// Textures from glTF (core/import/gltf_textures.h): images, samplers, material slots,
// KHR_texture_transform, TEXCOORD_1, COLOR_0 and TANGENT, on the Khronos samples
// (../shared/scenes/gltf) and on small inline files with PNGs whose texels are known; every bad
// reference's exact warning.
#include <gtest/gtest.h>

#include <algorithm>

#include "core/import/gltf_importer.h"
#include "import/import_test_files.h"
#include "support/test_support.h"

namespace curtain {
namespace {

using nlohmann::json;
using test::sharedScene;
using test::triangleGltf;
using test::writeGltf;

Scene loadOk(const std::filesystem::path& path) {
  Result<Scene> scene = loadGltf(path);
  EXPECT_TRUE(scene.ok()) << (scene.ok() ? "" : scene.error().message);
  return scene.ok() ? std::move(scene.value()) : Scene{};
}

bool hasWarning(const Scene& scene, const std::string& text) {
  return std::find(scene.warnings.begin(), scene.warnings.end(), text) != scene.warnings.end();
}

// No warning mentions textures being ignored (the importer's old "ignoring N texture(s)").
void expectNoTextureWarnings(const Scene& scene) {
  for (const std::string& w : scene.warnings) {
    EXPECT_EQ(w.find("texture"), std::string::npos) << w;
    EXPECT_EQ(w.find("KHR_texture_transform"), std::string::npos) << w;
  }
}

size_t materialIndex(const Scene& scene, const std::string& name) {
  for (size_t i = 0; i < scene.materialNames.size(); ++i) {
    if (scene.materialNames[i] == name) return i;
  }
  ADD_FAILURE() << "no material " << name;
  return 0;
}

const Texture& textureOf(const Scene& scene, const TextureRef& ref) {
  static const Texture none{};
  if (ref.texture < 0 || size_t(ref.texture) >= scene.textures.size()) {
    ADD_FAILURE() << "texture " << ref.texture << " out of range";
    return none;
  }
  return scene.textures[size_t(ref.texture)];
}

// PNGs made for these tests (Python zlib + struct), as data URIs.
// 2 x 1, 16-bit grey: 0x12F0, 0xFFFF.
const char* kGrey16Png =
    "data:image/png;base64,iVBORw0KGgoAAAANSUhEUgAAAAIAAAABEAAAAACB2fwVAAAADUlEQVR4nGMQ+vD/"
    "PwAGGgMB1hTndgAAAABJRU5ErkJggg==";
// 1 x 1, 8-bit grey + alpha: (100, 50).
const char* kGreyAlphaPng =
    "data:image/png;base64,iVBORw0KGgoAAAANSUhEUgAAAAEAAAABCAQAAAC1HAwCAAAAC0lEQVR4nGNIMQIAAP0Al/"
    "xiaCMAAAAASUVORK5CYII=";
// 2 x 2, 8-bit RGB: rows (10,20,30) (40,50,60) / (70,80,90) (255,0,128).
const char* kRgbPng =
    "data:image/png;base64,iVBORw0KGgoAAAANSUhEUgAAAAIAAAACCAIAAAD91JpzAAAAFklEQVR4nGPgEpHTMLJhcAuI+"
    "s/QAAAQFQNCPcBlAwAAAABJRU5ErkJggg==";

// The one-triangle file with uvs (accessor 2, TEXCOORD_0) and one image used as base colour.
json texturedTriangle(const char* imageUri) {
  json g = triangleGltf();
  std::vector<uint8_t> bytes;
  test::appendBytes(bytes, std::vector<float>{0, 0, 1, 0, 0, 1});
  g["buffers"].push_back({{"byteLength", bytes.size()},
                          {"uri", "data:application/octet-stream;base64," + test::base64(bytes)}});
  g["bufferViews"].push_back({{"buffer", 1}, {"byteOffset", 0}, {"byteLength", bytes.size()}});
  g["accessors"].push_back({{"bufferView", 2}, {"componentType", 5126}, {"count", 3}, {"type", "VEC2"}});
  g["meshes"][0]["primitives"][0]["attributes"]["TEXCOORD_0"] = 2;
  g["images"] = {{{"uri", imageUri}}};
  g["textures"] = {{{"source", 0}}};
  g["materials"][0]["pbrMetallicRoughness"]["baseColorTexture"] = {{"index", 0}};
  return g;
}

// ---- The Khronos samples -------------------------------------------------------------------

TEST(GltfTextures, BoxTexturedHasOneBaseColourTexture) {
  auto path = sharedScene("gltf/BoxTextured/glTF-Binary/BoxTextured.glb");
  CURTAIN_REQUIRE_SHARED_SCENE(path);
  Scene scene = loadOk(path);
  ASSERT_EQ(scene.textures.size(), 1u);
  const Texture& t = scene.textures[0];
  EXPECT_EQ(t.width, 256u);  // an 8-bit palette PNG
  EXPECT_EQ(t.height, 256u);
  EXPECT_EQ(t.rgba.size(), 256u * 256u * 4u);
  EXPECT_TRUE(t.srgb);
  // Sampler: magFilter LINEAR, minFilter NEAREST_MIPMAP_LINEAR, REPEAT both ways.
  EXPECT_EQ(t.sampler.magFilter, gpu::TEXTURE_FILTER_LINEAR);
  EXPECT_EQ(t.sampler.minFilter, gpu::TEXTURE_FILTER_NEAREST);
  EXPECT_EQ(t.sampler.mipmap, gpu::TEXTURE_MIPMAP_LINEAR);
  EXPECT_EQ(t.sampler.wrapS, gpu::TEXTURE_WRAP_REPEAT);
  EXPECT_EQ(t.sampler.wrapT, gpu::TEXTURE_WRAP_REPEAT);
  ASSERT_EQ(scene.materialTextures.size(), scene.materials.size());
  const MaterialTextures& mt = scene.materialTextures[materialIndex(scene, "Texture")];
  EXPECT_EQ(mt.baseColor.texture, 0);
  EXPECT_EQ(mt.baseColor.texCoord, 0u);
  EXPECT_FALSE(mt.metallicRoughness.present());
  EXPECT_FLOAT_EQ(mt.metallicFactor, 0.0f);
  ASSERT_EQ(scene.meshes.size(), 1u);
  EXPECT_EQ(scene.meshes[0].uvs.size(), scene.meshes[0].positions.size());
  expectNoTextureWarnings(scene);
  EXPECT_TRUE(scene.warnings.empty());
}

TEST(GltfTextures, TextureSettingsTestWrapModes) {
  auto path = sharedScene("gltf/TextureSettingsTest/glTF-Binary/TextureSettingsTest.glb");
  CURTAIN_REQUIRE_SHARED_SCENE(path);
  Scene scene = loadOk(path);
  // Nine glTF textures over three images, each used once as base colour.
  EXPECT_EQ(scene.textures.size(), 9u);
  auto sampler = [&](const std::string& material) {
    return textureOf(scene, scene.materialTextures[materialIndex(scene, material)].baseColor).sampler;
  };
  const uint32_t repeat = gpu::TEXTURE_WRAP_REPEAT, clamp = gpu::TEXTURE_WRAP_CLAMP_TO_EDGE,
                 mirror = gpu::TEXTURE_WRAP_MIRRORED_REPEAT;
  EXPECT_EQ(sampler("TextureRepeatMaterialT").wrapS, clamp);  // RepeatTClampSSampler
  EXPECT_EQ(sampler("TextureRepeatMaterialT").wrapT, repeat);
  EXPECT_EQ(sampler("TextureClampMaterialT").wrapS, repeat);   // RepeatSClampTSampler
  EXPECT_EQ(sampler("TextureClampMaterialT").wrapT, clamp);
  EXPECT_EQ(sampler("TextureClampMaterialS").wrapS, clamp);
  EXPECT_EQ(sampler("TextureClampMaterialS").wrapT, repeat);
  EXPECT_EQ(sampler("TextureMirrorMaterialT").wrapS, repeat);  // RepeatSMirrorTSampler
  EXPECT_EQ(sampler("TextureMirrorMaterialT").wrapT, mirror);
  EXPECT_EQ(sampler("TextureMirrorMaterialS").wrapS, mirror);
  EXPECT_EQ(sampler("TextureMirrorMaterialS").wrapT, repeat);
  EXPECT_EQ(sampler("DoubleSidedMaterial").wrapS, repeat);
  EXPECT_EQ(sampler("DoubleSidedMaterial").wrapT, repeat);
  EXPECT_EQ(sampler("DoubleSidedMaterial").mipmap, gpu::TEXTURE_MIPMAP_LINEAR);  // 9986
  EXPECT_TRUE(scene.materialTextures[materialIndex(scene, "DoubleSidedMaterial")].doubleSided);
  EXPECT_FALSE(scene.materialTextures[materialIndex(scene, "SingleSidedMaterial")].doubleSided);
  EXPECT_FALSE(scene.materialTextures[materialIndex(scene, "BackgroundMaterial")].anyTexture());
  EXPECT_EQ(textureOf(scene, scene.materialTextures[materialIndex(scene, "LabelMaterial")].baseColor).width,
            256u);
  expectNoTextureWarnings(scene);
}

TEST(GltfTextures, MultiUvTestEmissiveOnTexcoord1) {
  auto path = sharedScene("gltf/MultiUVTest/glTF-Binary/MultiUVTest.glb");
  CURTAIN_REQUIRE_SHARED_SCENE(path);
  Scene scene = loadOk(path);
  const MaterialTextures& mt = scene.materialTextures[materialIndex(scene, "Material")];
  ASSERT_TRUE(mt.emissive.present());
  EXPECT_EQ(mt.emissive.texCoord, 1u);
  EXPECT_EQ(mt.baseColor.texCoord, 0u);
  EXPECT_TRUE(textureOf(scene, mt.emissive).srgb);
  EXPECT_EQ(textureOf(scene, mt.emissive).width, 1024u);
  ASSERT_EQ(scene.meshes.size(), 1u);
  const Mesh& mesh = scene.meshes[0];
  EXPECT_EQ(mesh.uvs1.size(), mesh.positions.size());
  EXPECT_EQ(mesh.tangents.size(), mesh.positions.size());
  EXPECT_NE(mesh.uvs1, mesh.uvs);
  expectNoTextureWarnings(scene);
}

TEST(GltfTextures, VertexColorTestColours) {
  auto path = sharedScene("gltf/VertexColorTest/glTF-Binary/VertexColorTest.glb");
  CURTAIN_REQUIRE_SHARED_SCENE(path);
  Scene scene = loadOk(path);
  const Mesh* coloured = nullptr;
  for (const Mesh& m : scene.meshes) {
    if (!m.colors.empty()) coloured = &m;
  }
  ASSERT_NE(coloured, nullptr);
  EXPECT_EQ(coloured->colors.size(), 48u);  // VEC4 FLOAT, min (0, 0, 0, 1), max (1, 1, 1, 1)
  EXPECT_EQ(coloured->colors.size(), coloured->positions.size());
  for (glm::vec4 c : coloured->colors) {
    EXPECT_GE(std::min({c.r, c.g, c.b}), 0.0f);
    EXPECT_LE(std::max({c.r, c.g, c.b}), 1.0f);
    EXPECT_EQ(c.a, 1.0f);
  }
  expectNoTextureWarnings(scene);
}

TEST(GltfTextures, BoxVertexColorsVec3GetsAlphaOne) {
  auto path = sharedScene("gltf/BoxVertexColors/glTF-Binary/BoxVertexColors.glb");
  CURTAIN_REQUIRE_SHARED_SCENE(path);
  Scene scene = loadOk(path);
  ASSERT_EQ(scene.meshes.size(), 1u);
  const Mesh& mesh = scene.meshes[0];
  ASSERT_EQ(mesh.colors.size(), 24u);  // VEC3 FLOAT
  bool nonWhite = false;
  for (glm::vec4 c : mesh.colors) {
    EXPECT_EQ(c.a, 1.0f);
    nonWhite = nonWhite || c.r != 1.0f || c.g != 1.0f || c.b != 1.0f;
  }
  EXPECT_TRUE(nonWhite);
  // No material: the glTF default one, with no textures, still parallel.
  EXPECT_EQ(scene.materialTextures.size(), scene.materials.size());
  EXPECT_FALSE(scene.materialTextures[mesh.material].anyTexture());
}

TEST(GltfTextures, CubeMetallicRoughnessIsLinearData) {
  auto path = sharedScene("gltf/Cube/glTF/Cube.gltf");
  CURTAIN_REQUIRE_SHARED_SCENE(path);
  Scene scene = loadOk(path);
  const MaterialTextures& mt = scene.materialTextures[materialIndex(scene, "Cube")];
  ASSERT_TRUE(mt.metallicRoughness.present());
  ASSERT_TRUE(mt.baseColor.present());
  EXPECT_FALSE(textureOf(scene, mt.metallicRoughness).srgb);
  EXPECT_TRUE(textureOf(scene, mt.baseColor).srgb);
  EXPECT_EQ(textureOf(scene, mt.metallicRoughness).width, 512u);  // a 1-bit palette PNG
  EXPECT_EQ(textureOf(scene, mt.metallicRoughness).name, "Cube_MetallicRoughness.png");
  EXPECT_EQ(scene.textures.size(), 2u);
  ASSERT_EQ(scene.meshes.size(), 1u);
  EXPECT_EQ(scene.meshes[0].tangents.size(), scene.meshes[0].positions.size());
  for (glm::vec4 t : scene.meshes[0].tangents) EXPECT_EQ(std::abs(t.w), 1.0f);
  expectNoTextureWarnings(scene);
}

TEST(GltfTextures, TwoSidedPlaneNormalMap) {
  // Suzanne has no normalTexture; TwoSidedPlane is the small sample with one.
  auto path = sharedScene("gltf/TwoSidedPlane/glTF/TwoSidedPlane.gltf");
  CURTAIN_REQUIRE_SHARED_SCENE(path);
  Scene scene = loadOk(path);
  const MaterialTextures& mt = scene.materialTextures[materialIndex(scene, "TwoSidedPlane")];
  ASSERT_TRUE(mt.normal.present());
  EXPECT_FALSE(textureOf(scene, mt.normal).srgb);
  EXPECT_EQ(textureOf(scene, mt.normal).name, "TwoSidedPlane_Normal.png");
  EXPECT_FLOAT_EQ(mt.normalScale, 1.0f);
  EXPECT_TRUE(mt.doubleSided);
  EXPECT_EQ(scene.textures.size(), 3u);
  expectNoTextureWarnings(scene);
}

// ---- Small files: decoded texels, transforms, and bad references ---------------------------

TEST(GltfTextures, RgbPngBecomesRgba8WithOpaqueAlpha) {
  Scene scene = loadOk(writeGltf("rgb.gltf", texturedTriangle(kRgbPng)));
  ASSERT_EQ(scene.textures.size(), 1u);
  const Texture& t = scene.textures[0];
  ASSERT_EQ(t.width, 2u);
  ASSERT_EQ(t.height, 2u);
  // Row 0 is the image's top row.
  EXPECT_EQ(t.rgba, (std::vector<uint8_t>{10, 20, 30, 255, 40, 50, 60, 255, 70, 80, 90, 255, 255, 0,
                                          128, 255}));
  EXPECT_TRUE(scene.warnings.empty());
}

TEST(GltfTextures, SixteenBitGreyIsRoundedToEightBits) {
  Scene scene = loadOk(writeGltf("grey16.gltf", texturedTriangle(kGrey16Png)));
  ASSERT_EQ(scene.textures.size(), 1u);
  // 0x12F0 = 4848: 4848 * 255 / 65535 = 18.86 rounds to 19 (taking the high byte would give 18).
  EXPECT_EQ(scene.textures[0].rgba, (std::vector<uint8_t>{19, 19, 19, 255, 255, 255, 255, 255}));
}

TEST(GltfTextures, GreyAlphaReplicatesGrey) {
  Scene scene = loadOk(writeGltf("greyalpha.gltf", texturedTriangle(kGreyAlphaPng)));
  ASSERT_EQ(scene.textures.size(), 1u);
  EXPECT_EQ(scene.textures[0].rgba, (std::vector<uint8_t>{100, 100, 100, 50}));
}

TEST(GltfTextures, TextureTransformAndAlpha) {
  json g = texturedTriangle(kRgbPng);
  g["extensionsUsed"] = {"KHR_texture_transform"};
  g["materials"][0]["pbrMetallicRoughness"]["baseColorTexture"]["extensions"] = {
      {"KHR_texture_transform", {{"offset", {0.0, 1.0}}, {"rotation", 1.5}, {"scale", {0.5, 0.25}}}}};
  g["materials"][0]["pbrMetallicRoughness"]["baseColorFactor"] = {1.0, 0.5, 0.25, 0.75};
  g["materials"][0]["alphaMode"] = "MASK";
  g["materials"][0]["alphaCutoff"] = 0.3;
  Scene scene = loadOk(writeGltf("transform.gltf", g));
  const MaterialTextures& mt = scene.materialTextures[0];
  EXPECT_EQ(mt.baseColor.offset, glm::vec2(0.0f, 1.0f));
  EXPECT_EQ(mt.baseColor.scale, glm::vec2(0.5f, 0.25f));
  EXPECT_FLOAT_EQ(mt.baseColor.rotation, 1.5f);
  EXPECT_EQ(mt.alphaMode, gpu::ALPHA_MODE_MASK);
  EXPECT_FLOAT_EQ(mt.alphaCutoff, 0.3f);
  EXPECT_FLOAT_EQ(mt.baseAlpha, 0.75f);
  EXPECT_EQ(mt.baseColorFactor, glm::vec3(1.0f, 0.5f, 0.25f));
  expectNoTextureWarnings(scene);
  EXPECT_TRUE(scene.warnings.empty());
}

TEST(GltfTextures, TextureTransformTexCoordOverride) {
  json g = texturedTriangle(kRgbPng);
  g["materials"][0]["pbrMetallicRoughness"]["baseColorTexture"]["extensions"] = {
      {"KHR_texture_transform", {{"texCoord", 1}}}};
  Scene scene = loadOk(writeGltf("override.gltf", g));
  EXPECT_EQ(scene.materialTextures[0].baseColor.texCoord, 1u);
  // The triangle has TEXCOORD_0 only.
  EXPECT_TRUE(hasWarning(scene, "override.gltf: mesh 'Tri' (0) primitive 0: material 'Plain': "
                                "baseColorTexture uses TEXCOORD_1, which this primitive does not have"));
}

TEST(GltfTextures, TextureIndexOutOfRangeWarns) {
  json g = texturedTriangle(kRgbPng);
  g["materials"][0]["emissiveTexture"] = {{"index", 5}};
  Scene scene = loadOk(writeGltf("range.gltf", g));
  EXPECT_TRUE(hasWarning(scene, "range.gltf: material 'Plain': emissiveTexture: texture 5 is out of "
                                "range (1 textures)"));
  EXPECT_FALSE(scene.materialTextures[0].emissive.present());
  EXPECT_TRUE(scene.materialTextures[0].baseColor.present());
}

TEST(GltfTextures, ImageWithoutDataWarns) {
  json g = texturedTriangle("missing.png");
  Scene scene = loadOk(writeGltf("nodata.gltf", g));
  EXPECT_TRUE(hasWarning(scene, "nodata.gltf: material 'Plain': baseColorTexture: image 0 "
                                "'missing.png' has no data (not loaded); the texture is not applied"));
  EXPECT_TRUE(scene.textures.empty());
  EXPECT_FALSE(scene.materialTextures[0].baseColor.present());
}

TEST(GltfTextures, UndecodableImageWarnsWithReason) {
  json g = texturedTriangle("data:image/png;base64,AAAAAAAA");
  Scene scene = loadOk(writeGltf("garbage.gltf", g));
  bool found = false;
  for (const std::string& w : scene.warnings) {
    found = found || w.rfind("garbage.gltf: material 'Plain': baseColorTexture: image 0 'image 0' "
                             "has no data (", 0) == 0;
  }
  EXPECT_TRUE(found);
  EXPECT_TRUE(scene.textures.empty());
}

TEST(GltfTextures, ImageSourceOutOfRangeWarns) {
  json g = texturedTriangle(kRgbPng);
  g["textures"][0]["source"] = 3;
  Scene scene = loadOk(writeGltf("source.gltf", g));
  EXPECT_TRUE(hasWarning(scene, "source.gltf: material 'Plain': baseColorTexture: texture 0 names "
                                "image 3, which does not exist (1 images)"));
}

TEST(GltfTextures, TexCoordTwoIsNotSupported) {
  json g = texturedTriangle(kRgbPng);
  g["materials"][0]["pbrMetallicRoughness"]["baseColorTexture"]["texCoord"] = 2;
  Scene scene = loadOk(writeGltf("texcoord2.gltf", g));
  EXPECT_TRUE(hasWarning(scene, "texcoord2.gltf: material 'Plain': baseColorTexture: TEXCOORD_2 is "
                                "not supported (only TEXCOORD_0 and TEXCOORD_1); the texture is not "
                                "applied"));
  EXPECT_FALSE(scene.materialTextures[0].baseColor.present());
}

TEST(GltfTextures, OneTextureUsedAsColourAndDataBecomesTwo) {
  json g = texturedTriangle(kRgbPng);
  g["materials"][0]["pbrMetallicRoughness"]["metallicRoughnessTexture"] = {{"index", 0}};
  Scene scene = loadOk(writeGltf("twice.gltf", g));
  ASSERT_EQ(scene.textures.size(), 2u);
  EXPECT_TRUE(textureOf(scene, scene.materialTextures[0].baseColor).srgb);
  EXPECT_FALSE(textureOf(scene, scene.materialTextures[0].metallicRoughness).srgb);
}

TEST(GltfTextures, ColorAccessorOfBytesMustBeNormalized) {
  json g = triangleGltf();
  std::vector<uint8_t> bytes = {255, 0, 0, 255, 0, 255, 0, 255, 0, 0, 255, 128};
  g["buffers"].push_back({{"byteLength", bytes.size()},
                          {"uri", "data:application/octet-stream;base64," + test::base64(bytes)}});
  g["bufferViews"].push_back({{"buffer", 1}, {"byteOffset", 0}, {"byteLength", bytes.size()}});
  g["accessors"].push_back({{"bufferView", 2}, {"componentType", 5121}, {"normalized", true},
                            {"count", 3}, {"type", "VEC4"}});
  g["meshes"][0]["primitives"][0]["attributes"]["COLOR_0"] = 2;
  Scene scene = loadOk(writeGltf("colors.gltf", g));
  ASSERT_EQ(scene.meshes[0].colors.size(), 3u);
  EXPECT_EQ(scene.meshes[0].colors[0], glm::vec4(1, 0, 0, 1));
  EXPECT_FLOAT_EQ(scene.meshes[0].colors[2].a, 128.0f / 255.0f);

  g["accessors"][2]["normalized"] = false;
  Result<Scene> bad = loadGltf(writeGltf("colors_raw.gltf", g));
  ASSERT_FALSE(bad.ok());
  EXPECT_EQ(bad.error().message,
            "colors_raw.gltf: mesh 'Tri' (0) primitive 0: COLOR_0 has component type 5121 (not "
            "normalized), expected FLOAT or normalized UNSIGNED_BYTE or UNSIGNED_SHORT");
}

}  // namespace
}  // namespace curtain
