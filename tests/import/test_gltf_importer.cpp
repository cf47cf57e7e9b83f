// The glTF importer: every supported field on the Khronos sample models (../shared/scenes/gltf)
// and on small inline files for exact values, and every malformed input's exact message.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include <glm/gtc/matrix_transform.hpp>

#include "core/import/gltf_importer.h"
#include "core/import/gltf_material.h"
#include "core/import/gltf_primitive.h"
#include "import/import_test_files.h"
#include "support/test_support.h"

namespace curtain {
namespace {

using nlohmann::json;
using test::sharedScene;
using test::triangleGltf;
using test::writeGltf;

constexpr float kTol = 1e-5f;

void expectVec3(glm::vec3 actual, glm::vec3 expected, float tol = kTol) {
  EXPECT_NEAR(actual.x, expected.x, tol) << "x";
  EXPECT_NEAR(actual.y, expected.y, tol) << "y";
  EXPECT_NEAR(actual.z, expected.z, tol) << "z";
}

void expectMat4(const glm::mat4& actual, const glm::mat4& expected, float tol = kTol) {
  for (int c = 0; c < 4; ++c) {
    for (int r = 0; r < 4; ++r) EXPECT_NEAR(actual[c][r], expected[c][r], tol) << c << "," << r;
  }
}

Scene loadOk(const std::filesystem::path& path) {
  Result<Scene> scene = loadGltf(path);
  EXPECT_TRUE(scene.ok()) << (scene.ok() ? "" : scene.error().message);
  return scene.ok() ? std::move(scene.value()) : Scene{};
}

std::string loadError(const std::filesystem::path& path) {
  Result<Scene> scene = loadGltf(path);
  EXPECT_FALSE(scene.ok());
  return scene.ok() ? std::string() : scene.error().message;
}

bool hasWarning(const Scene& scene, const std::string& text) {
  for (const std::string& w : scene.warnings) {
    if (w == text) return true;
  }
  return false;
}

const Material& materialNamed(const Scene& scene, const std::string& name) {
  for (size_t i = 0; i < scene.materialNames.size(); ++i) {
    if (scene.materialNames[i] == name) return scene.materials[i];
  }
  ADD_FAILURE() << "no material " << name;
  static Material none{};
  return none;
}

// ---- Geometry and the node hierarchy on the sample models -------------------------------------

TEST(GltfImporter, BoxMeshNormalsMaterialAndNodeMatrix) {
  auto path = sharedScene("gltf/Box/glTF/Box.gltf");
  CURTAIN_REQUIRE_SHARED_SCENE(path);
  Scene scene = loadOk(path);
  ASSERT_EQ(scene.meshes.size(), 1u);
  const Mesh& mesh = scene.meshes[0];
  EXPECT_EQ(mesh.name, "Mesh");
  EXPECT_EQ(mesh.positions.size(), 24u);
  EXPECT_EQ(mesh.normals.size(), 24u);
  EXPECT_EQ(mesh.indices.size(), 36u);
  for (glm::vec3 p : mesh.positions) {
    EXPECT_NEAR(std::abs(p.x), 0.5f, kTol);  // object space: the unit cube, untransformed
  }
  for (glm::vec3 n : mesh.normals) EXPECT_NEAR(glm::length(n), 1.0f, kTol);
  // Node 0's matrix (a -90 degree turn about X) above node 1, which holds the mesh.
  ASSERT_EQ(scene.instances.size(), 1u);
  glm::mat4 expected(1.0f);
  expected[1] = glm::vec4(0, 0, -1, 0);
  expected[2] = glm::vec4(0, 1, 0, 0);
  expectMat4(scene.instances[0].objectToWorld, expected);
  ASSERT_EQ(scene.materials.size(), 1u);
  EXPECT_EQ(scene.materialNames[0], "Red");
  EXPECT_EQ(mesh.material, 0u);
  expectVec3(scene.materials[0].diffuse, glm::vec3(0.8f, 0.0f, 0.0f));
  EXPECT_EQ(scene.materials[0].flags, gpu::MATERIAL_NORMALIZED | gpu::MATERIAL_GLTF);
  EXPECT_FALSE(scene.hasCamera);  // no camera in the file: framed, and flagged as framed
  EXPECT_EQ(scene.background, glm::vec3(0.0f));
  EXPECT_TRUE(scene.warnings.empty());
}

TEST(GltfImporter, BinaryAndTextBoxAgree) {
  auto text = sharedScene("gltf/Box/glTF/Box.gltf");
  auto binary = sharedScene("gltf/Box/glTF-Binary/Box.glb");
  CURTAIN_REQUIRE_SHARED_SCENE(text);
  CURTAIN_REQUIRE_SHARED_SCENE(binary);
  Scene a = loadOk(text);
  Scene b = loadOk(binary);
  ASSERT_EQ(a.meshes.size(), 1u);
  ASSERT_EQ(b.meshes.size(), 1u);
  EXPECT_EQ(a.meshes[0].positions, b.meshes[0].positions);
  EXPECT_EQ(a.meshes[0].normals, b.meshes[0].normals);
  EXPECT_EQ(a.meshes[0].indices, b.meshes[0].indices);
}

TEST(GltfImporter, InterleavedBufferViewMatchesPlainBox) {
  auto box = sharedScene("gltf/Box/glTF/Box.gltf");
  auto interleaved = sharedScene("gltf/BoxInterleaved/glTF/BoxInterleaved.gltf");
  CURTAIN_REQUIRE_SHARED_SCENE(box);
  CURTAIN_REQUIRE_SHARED_SCENE(interleaved);
  Scene a = loadOk(box);
  Scene b = loadOk(interleaved);
  ASSERT_EQ(b.meshes.size(), 1u);
  ASSERT_EQ(b.meshes[0].positions.size(), 24u);
  // byteStride: both attributes come from one view, so both must still be unit cube data.
  for (size_t i = 0; i < 24; ++i) {
    EXPECT_NEAR(glm::length(b.meshes[0].normals[i]), 1.0f, kTol);
    EXPECT_NEAR(std::abs(b.meshes[0].positions[i].x), 0.5f, kTol);
  }
  EXPECT_EQ(triangleCount(a), triangleCount(b));
}

TEST(GltfImporter, NonIndexedTriangleGetsSequentialIndicesAndDefaultMaterial) {
  auto path = sharedScene("gltf/TriangleWithoutIndices/glTF/TriangleWithoutIndices.gltf");
  CURTAIN_REQUIRE_SHARED_SCENE(path);
  Scene scene = loadOk(path);
  ASSERT_EQ(scene.meshes.size(), 1u);
  EXPECT_EQ(scene.meshes[0].indices, (std::vector<uint32_t>{0, 1, 2}));
  EXPECT_TRUE(scene.meshes[0].normals.empty());
  // glTF 2.0 §3.9.6: a primitive without material gets white, metallic 1, roughness 1.
  ASSERT_EQ(scene.materials.size(), 1u);
  EXPECT_EQ(scene.materialNames[0], "glTF default material");
  const Material& m = scene.materials[0];
  EXPECT_EQ(m.flags, gpu::MATERIAL_NORMALIZED | gpu::MATERIAL_GLTF);
  expectVec3(m.diffuse, glm::vec3(1.0f));  // the base colour
  EXPECT_FLOAT_EQ(m.metallic, 1.0f);
  EXPECT_FLOAT_EQ(m.roughness, 1.0f);
}

TEST(GltfImporter, IndexedTriangle) {
  auto path = sharedScene("gltf/Triangle/glTF/Triangle.gltf");
  CURTAIN_REQUIRE_SHARED_SCENE(path);
  Scene scene = loadOk(path);
  ASSERT_EQ(scene.meshes.size(), 1u);
  EXPECT_EQ(scene.meshes[0].indices, (std::vector<uint32_t>{0, 1, 2}));
  expectVec3(scene.meshes[0].positions[1], glm::vec3(1, 0, 0));
}

TEST(GltfImporter, SparseAccessorSubstitutesValues) {
  auto path = sharedScene("gltf/SimpleSparseAccessor/glTF/SimpleSparseAccessor.gltf");
  CURTAIN_REQUIRE_SHARED_SCENE(path);
  Scene scene = loadOk(path);
  ASSERT_EQ(scene.meshes.size(), 1u);
  const std::vector<glm::vec3>& p = scene.meshes[0].positions;
  ASSERT_EQ(p.size(), 14u);
  // The dense data is a 7x2 grid with y in {0, 1}; the sparse part moves vertices 8, 10, 12.
  expectVec3(p[7], glm::vec3(0, 1, 0));
  expectVec3(p[8], glm::vec3(1, 2, 0));
  expectVec3(p[9], glm::vec3(2, 1, 0));
  expectVec3(p[10], glm::vec3(3, 3, 0));
  expectVec3(p[12], glm::vec3(5, 4, 0));
  EXPECT_EQ(scene.meshes[0].indices.size(), 36u);
}

TEST(GltfImporter, PrimitiveModesStripsFansAndSkippedLines) {
  auto path = sharedScene("gltf/MeshPrimitiveModes/glTF/MeshPrimitiveModes.gltf");
  CURTAIN_REQUIRE_SHARED_SCENE(path);
  Scene scene = loadOk(path);
  ASSERT_EQ(scene.meshes.size(), 3u);
  EXPECT_EQ(scene.meshes[0].name, "mesh with TRIANGLES");
  EXPECT_EQ(scene.meshes[0].indices.size(), 18u);
  // Strip 2 3 1 4 6 5 and fan 0 1 2 3 4 5 6 1, triangulated per glTF 2.0 §3.7.2.1.
  EXPECT_EQ(scene.meshes[1].indices, (std::vector<uint32_t>{2, 3, 1, 3, 4, 1, 1, 4, 6, 4, 5, 6}));
  EXPECT_EQ(scene.meshes[2].indices,
            (std::vector<uint32_t>{1, 2, 0, 2, 3, 0, 3, 4, 0, 4, 5, 0, 5, 6, 0, 6, 1, 0}));
  EXPECT_EQ(triangleCount(scene), 16u);
  EXPECT_EQ(scene.warnings,
            (std::vector<std::string>{
                "MeshPrimitiveModes.gltf: skipping 4 primitive(s) of points or lines (no surface "
                "to render)"}));
}

TEST(GltfImporter, NodesSharingAMeshShareItsSceneMesh) {
  auto path = sharedScene("gltf/SimpleMeshes/glTF/SimpleMeshes.gltf");
  CURTAIN_REQUIRE_SHARED_SCENE(path);
  Scene scene = loadOk(path);
  ASSERT_EQ(scene.meshes.size(), 1u);
  ASSERT_EQ(scene.instances.size(), 2u);
  EXPECT_EQ(scene.instances[0].mesh, 0u);
  EXPECT_EQ(scene.instances[1].mesh, 0u);
  EXPECT_NE(scene.instances[0].objectToWorld, scene.instances[1].objectToWorld);
}

TEST(GltfImporter, GpuInstancingMakesOneInstanceEach) {
  auto path = sharedScene("gltf/SimpleInstancing/glTF-Binary/SimpleInstancing.glb");
  CURTAIN_REQUIRE_SHARED_SCENE(path);
  Scene scene = loadOk(path);
  EXPECT_EQ(scene.meshes.size(), 1u);
  EXPECT_EQ(scene.instances.size(), 125u);
  EXPECT_EQ(triangleCount(scene), 1500u);
  EXPECT_TRUE(scene.warnings.empty());
}

TEST(GltfImporter, DefaultSceneIsTheOneNamedByScene) {
  auto path = sharedScene("gltf/MultipleScenes/glTF/MultipleScenes.gltf");
  CURTAIN_REQUIRE_SHARED_SCENE(path);
  Scene scene = loadOk(path);
  // "scene": 1 selects the square (mesh 1, two triangles), not the triangle of scene 0.
  EXPECT_EQ(scene.instances.size(), 1u);
  EXPECT_EQ(triangleCount(scene), 2u);
}

TEST(GltfImporter, NegativeScaleKeepsObjectSpaceNormalsAndTheTransform) {
  auto path = sharedScene("gltf/NegativeScaleTest/glTF-Binary/NegativeScaleTest.glb");
  CURTAIN_REQUIRE_SHARED_SCENE(path);
  Scene scene = loadOk(path);
  EXPECT_EQ(triangleCount(scene), 7724u);
  size_t mirrored = 0;
  for (const MeshInstance& inst : scene.instances) {
    if (glm::determinant(glm::mat3(inst.objectToWorld)) < 0.0f) ++mirrored;
  }
  EXPECT_GT(mirrored, 0u);
  for (const Mesh& mesh : scene.meshes) {
    for (glm::vec3 n : mesh.normals) EXPECT_NEAR(glm::length(n), 1.0f, 1e-3f);
  }
}

TEST(GltfImporter, LargeModelWithSharedIndexAccessors) {
  auto path = sharedScene("gltf/MetalRoughSpheresNoTextures/glTF-Binary/MetalRoughSpheresNoTextures.glb");
  CURTAIN_REQUIRE_SHARED_SCENE(path);
  Scene scene = loadOk(path);
  EXPECT_EQ(triangleCount(scene), 1040409u);
  // 98 materials in the file, and the default material for the primitives that name none.
  ASSERT_EQ(scene.materials.size(), 99u);
  EXPECT_EQ(scene.materialNames.back(), "glTF default material");
  // mat_1: base colour 0.6038, metallic 0, roughness 1/6.
  const Material& m = materialNamed(scene, "mat_1");
  EXPECT_EQ(m.flags, gpu::MATERIAL_NORMALIZED | gpu::MATERIAL_GLTF);
  expectVec3(m.diffuse, glm::vec3(0.603827f));
  EXPECT_FLOAT_EQ(m.metallic, 0.0f);
  EXPECT_NEAR(m.roughness, 1.0f / 6.0f, kTol);
  EXPECT_FLOAT_EQ(m.ior, 1.5f);
  expectVec3(m.specular, glm::vec3(1.0f));  // KHR_materials_specular's default colour
  EXPECT_FLOAT_EQ(m.specularWeight, 1.0f);
}

// ---- Cameras and lights on the sample models ---------------------------------------------------

TEST(GltfImporter, FirstPerspectiveCamera) {
  auto path = sharedScene("gltf/Cameras/glTF/Cameras.gltf");
  CURTAIN_REQUIRE_SHARED_SCENE(path);
  Scene scene = loadOk(path);
  ASSERT_TRUE(scene.hasCamera);
  expectVec3(scene.camera.position, glm::vec3(0.5f, 0.5f, 3.0f));
  expectVec3(scene.camera.target, glm::vec3(0.5f, 0.5f, 2.0f));  // looking down -Z
  expectVec3(scene.camera.up, glm::vec3(0, 1, 0));
  EXPECT_FLOAT_EQ(scene.camera.verticalFovRadians, 0.7f);
  EXPECT_EQ(scene.camera.projection, gpu::CAMERA_PINHOLE);
  EXPECT_TRUE(hasWarning(scene, "Cameras.gltf: ignoring 1 orthographic camera(s) (only perspective "
                                "cameras are supported)"));
}

TEST(GltfImporter, PunctualPointLightsWithPositionsAndColours) {
  auto path = sharedScene("gltf/LightsPunctualLamp/glTF/LightsPunctualLamp.gltf");
  CURTAIN_REQUIRE_SHARED_SCENE(path);
  Scene scene = loadOk(path);
  ASSERT_EQ(scene.lights.size(), 5u);
  bool found = false;
  for (const Light& l : scene.lights) {
    EXPECT_EQ(l.type, gpu::LIGHT_POINT);
    EXPECT_EQ(l.flags, gpu::LIGHT_INVERSE_SQUARE);
    // Light "Point": colour (1, 0.63187, 0.23910), intensity 15, on a root node's matrix.
    if (std::abs(l.intensity.x - 15.0f) < 1e-4f) {
      found = true;
      expectVec3(l.intensity, 15.0f * glm::vec3(1.0f, 0.6318749785f, 0.2390997559f), 1e-4f);
      expectVec3(l.position, glm::vec3(0.0462235548f, 0.9077973366f, 0.0066966293f));
    }
  }
  EXPECT_TRUE(found);
  // Light "Point.002" has no colour: white.
  bool white = false;
  for (const Light& l : scene.lights) white = white || l.intensity == glm::vec3(1.5f);
  EXPECT_TRUE(white);
  // Its seven textures are read (tests/import/test_gltf_textures.cpp covers them).
  EXPECT_EQ(scene.textures.size(), 7u);
}

// ---- Material extensions on the sample models --------------------------------------------------

TEST(GltfImporter, TransmissionWithoutVolumeIsThinWalled) {
  auto path = sharedScene("gltf/TransmissionTest/glTF-Binary/TransmissionTest.glb");
  CURTAIN_REQUIRE_SHARED_SCENE(path);
  Scene scene = loadOk(path);
  const Material& m = materialNamed(scene, "YellowTrans");
  const glm::vec3 c(0.8468738198f, 0.8713662624f, 0.0930590331f);
  EXPECT_EQ(m.flags, gpu::MATERIAL_NORMALIZED | gpu::MATERIAL_GLTF | gpu::MATERIAL_THIN_WALLED);
  expectVec3(m.transmission, glm::vec3(1.0f));
  expectVec3(m.diffuse, c);  // the base colour, which tints the transmitted light
  EXPECT_TRUE(scene.hasCamera);
  EXPECT_TRUE(hasWarning(scene, "TransmissionTest.glb: ignoring extension KHR_xmp"));
}

TEST(GltfImporter, VolumeAttenuationBecomesAbsorption) {
  auto path = sharedScene("gltf/AttenuationTest/glTF-Binary/AttenuationTest.glb");
  CURTAIN_REQUIRE_SHARED_SCENE(path);
  Scene scene = loadOk(path);
  const Material& m = materialNamed(scene, "R2_ThicknessFac_1.5");
  // attenuationColor (0.1, 0.5, 0.9) at distance 1: sigma = -ln(colour).
  EXPECT_EQ(m.flags, gpu::MATERIAL_NORMALIZED | gpu::MATERIAL_GLTF);
  expectVec3(m.absorption, glm::vec3(-std::log(0.1f), -std::log(0.5f), -std::log(0.9f)));
  EXPECT_FLOAT_EQ(m.ior, 1.5f);
  expectVec3(m.transmission, glm::vec3(1.0f));
  EXPECT_TRUE(scene.warnings.empty());  // its textures are read now
}

TEST(GltfImporter, IorExtension) {
  auto path = sharedScene("gltf/TransmissionRoughnessTest/glTF-Binary/TransmissionRoughnessTest.glb");
  CURTAIN_REQUIRE_SHARED_SCENE(path);
  Scene scene = loadOk(path);
  EXPECT_FLOAT_EQ(materialNamed(scene, "Mat_IOR_1.33").ior, 1.33f);
  EXPECT_FLOAT_EQ(materialNamed(scene, "Mat_IOR_2.42").ior, 2.42f);
  // These materials leave metallicFactor at its default 1 and put the real metalness in a
  // metallicRoughnessTexture (not yet sampled by the kernel).
  EXPECT_FLOAT_EQ(materialNamed(scene, "Mat_IOR_1.0").metallic, 1.0f);
}

TEST(GltfImporter, SpecularExtensionScalesReflection) {
  auto path = sharedScene("gltf/SpecularTest/glTF-Binary/SpecularTest.glb");
  CURTAIN_REQUIRE_SHARED_SCENE(path);
  Scene scene = loadOk(path);
  EXPECT_FLOAT_EQ(materialNamed(scene, "M1.1_specFac").specularWeight, 0.0f);
  const Material& m = materialNamed(scene, "M1.3_specFac");
  EXPECT_FLOAT_EQ(m.specularWeight, 0.212231f);
  expectVec3(m.specular, glm::vec3(1.0f));
}

TEST(GltfImporter, EmissiveStrengthMultipliesEmissiveFactor) {
  auto path = sharedScene("gltf/EmissiveStrengthTest/glTF-Binary/EmissiveStrengthTest.glb");
  CURTAIN_REQUIRE_SHARED_SCENE(path);
  Scene scene = loadOk(path);
  expectVec3(materialNamed(scene, "Emit1").emission, glm::vec3(0.1f, 0.5f, 0.9f));
  expectVec3(materialNamed(scene, "Emit16").emission, 16.0f * glm::vec3(0.1f, 0.5f, 0.9f), 1e-4f);
}

TEST(GltfImporter, RequiredApproximatedExtensionLoadsWithAWarning) {
  auto path = sharedScene("gltf/IridescenceSuzanne/glTF-Binary/IridescenceSuzanne.glb");
  CURTAIN_REQUIRE_SHARED_SCENE(path);
  Scene scene = loadOk(path);
  EXPECT_TRUE(hasWarning(scene,
                         "IridescenceSuzanne.glb: KHR_materials_iridescence is approximated: "
                         "thin-film interference is not modelled; the base material is rendered "
                         "without it"));
}

TEST(GltfImporter, RequiredUnsupportedExtensionIsAnError) {
  json g = triangleGltf();
  g["extensionsUsed"] = {"KHR_unknown_thing"};
  g["extensionsRequired"] = {"KHR_unknown_thing"};
  EXPECT_EQ(loadError(writeGltf("r.gltf", g)),
            "r.gltf: extension KHR_unknown_thing is required but not supported");
}

// ---- Exact values on inline files --------------------------------------------------------------

TEST(GltfMaterial, DielectricWithEveryExtension) {
  json g = triangleGltf();
  g["extensionsUsed"] = {"KHR_materials_transmission", "KHR_materials_ior", "KHR_materials_volume",
                         "KHR_materials_specular", "KHR_materials_emissive_strength"};
  g["materials"][0] = {
      {"name", "Everything"},
      {"pbrMetallicRoughness",
       {{"baseColorFactor", {0.5, 0.25, 1.0, 1.0}}, {"metallicFactor", 0.2}, {"roughnessFactor", 0.5}}},
      {"emissiveFactor", {1.0, 2.0, 3.0}},
      {"extensions",
       {{"KHR_materials_transmission", {{"transmissionFactor", 0.4}}},
        {"KHR_materials_ior", {{"ior", 2.0}}},
        {"KHR_materials_volume",
         {{"thicknessFactor", 1.0}, {"attenuationDistance", 2.0}, {"attenuationColor", {0.5, 1.0, 0.25}}}},
        {"KHR_materials_specular", {{"specularFactor", 0.5}, {"specularColorFactor", {1.0, 0.5, 0.2}}}},
        {"KHR_materials_emissive_strength", {{"emissiveStrength", 2.0}}}}}};
  Scene scene = loadOk(writeGltf("m.gltf", g));
  ASSERT_EQ(scene.materials.size(), 1u);
  const Material& m = scene.materials[0];
  EXPECT_EQ(m.flags, gpu::MATERIAL_NORMALIZED | gpu::MATERIAL_GLTF);
  expectVec3(m.diffuse, glm::vec3(0.5f, 0.25f, 1.0f));  // the base colour
  EXPECT_FLOAT_EQ(m.metallic, 0.2f);
  expectVec3(m.specular, glm::vec3(1.0f, 0.5f, 0.2f));  // specularColorFactor
  EXPECT_FLOAT_EQ(m.specularWeight, 0.5f);
  expectVec3(m.transmission, glm::vec3(0.4f));
  expectVec3(m.absorption, glm::vec3(std::log(2.0f) / 2.0f, 0.0f, std::log(4.0f) / 2.0f));
  expectVec3(m.emission, glm::vec3(2.0f, 4.0f, 6.0f));
  EXPECT_FLOAT_EQ(m.ior, 2.0f);
  EXPECT_FLOAT_EQ(m.roughness, 0.5f);
  EXPECT_TRUE(scene.warnings.empty());
}

TEST(GltfMaterial, MetallicIsAContinuousMixClampedToItsRange) {
  tinygltf::Material gm;
  gm.pbrMetallicRoughness.baseColorFactor = {0.9, 0.6, 0.3, 1.0};
  gm.pbrMetallicRoughness.metallicFactor = 0.5;  // not binarised
  gm.pbrMetallicRoughness.roughnessFactor = 0.0;
  Material m = convertGltfMaterial(gm);
  EXPECT_EQ(m.flags, gpu::MATERIAL_NORMALIZED | gpu::MATERIAL_GLTF);
  expectVec3(m.diffuse, glm::vec3(0.9f, 0.6f, 0.3f));
  EXPECT_FLOAT_EQ(m.metallic, 0.5f);
  EXPECT_FLOAT_EQ(m.roughness, 0.0f);
  expectVec3(m.transmission, glm::vec3(0.0f));
  gm.pbrMetallicRoughness.metallicFactor = 1.5;
  gm.pbrMetallicRoughness.roughnessFactor = -2.0;
  EXPECT_FLOAT_EQ(convertGltfMaterial(gm).metallic, 1.0f);
  EXPECT_FLOAT_EQ(convertGltfMaterial(gm).roughness, 0.0f);
}

TEST(GltfMaterial, ThinWalledWhenVolumeHasNoThickness) {
  tinygltf::Material gm;
  gm.pbrMetallicRoughness.metallicFactor = 0.0;
  tinygltf::Value::Object transmission{{"transmissionFactor", tinygltf::Value(1.0)}};
  tinygltf::Value::Object volume{{"thicknessFactor", tinygltf::Value(0.0)},
                                 {"attenuationDistance", tinygltf::Value(1.0)}};
  gm.extensions["KHR_materials_transmission"] = tinygltf::Value(transmission);
  gm.extensions["KHR_materials_volume"] = tinygltf::Value(volume);
  Material m = convertGltfMaterial(gm);
  EXPECT_NE(m.flags & gpu::MATERIAL_THIN_WALLED, 0u);
  expectVec3(m.absorption, glm::vec3(0.0f));
  // Without any transmission the material is not thin-walled, whatever the volume says.
  gm.extensions.erase("KHR_materials_transmission");
  EXPECT_EQ(convertGltfMaterial(gm).flags & gpu::MATERIAL_THIN_WALLED, 0u);
}

TEST(GltfMaterial, VolumeWithoutAttenuationDistanceRefractsWithoutAbsorption) {
  tinygltf::Material gm;
  gm.pbrMetallicRoughness.metallicFactor = 0.0;
  gm.extensions["KHR_materials_transmission"] =
      tinygltf::Value(tinygltf::Value::Object{{"transmissionFactor", tinygltf::Value(1.0)}});
  gm.extensions["KHR_materials_volume"] = tinygltf::Value(tinygltf::Value::Object{
      {"thicknessFactor", tinygltf::Value(0.5)}, {"attenuationColor", tinygltf::Value(tinygltf::Value::Array{
          tinygltf::Value(0.5), tinygltf::Value(0.5), tinygltf::Value(0.5)})}});
  Material m = convertGltfMaterial(gm);
  EXPECT_EQ(m.flags, gpu::MATERIAL_NORMALIZED | gpu::MATERIAL_GLTF);
  expectVec3(m.absorption, glm::vec3(0.0f));  // attenuationDistance defaults to infinity
  expectVec3(m.transmission, glm::vec3(1.0f));
}

TEST(GltfMaterial, IorBelowOneReadsAsOne) {
  tinygltf::Material gm;
  gm.extensions["KHR_materials_ior"] =
      tinygltf::Value(tinygltf::Value::Object{{"ior", tinygltf::Value(0.0)}});
  EXPECT_FLOAT_EQ(convertGltfMaterial(gm).ior, 1.0f);
}

TEST(GltfMaterial, PhongExponentFromRoughness) {
  EXPECT_FLOAT_EQ(phongExponentFromRoughness(1.0f), 1.0f);  // 2 - 2 = 0, clamped to 1
  EXPECT_FLOAT_EQ(phongExponentFromRoughness(0.5f), 30.0f);
  EXPECT_FLOAT_EQ(phongExponentFromRoughness(0.0f), 10000.0f);
  EXPECT_NEAR(phongExponentFromRoughness(0.25f), 2.0f / std::pow(0.0625f, 2.0f) - 2.0f, 1e-2f);
}

TEST(GltfPrimitive, Triangulate) {
  const std::vector<uint32_t> v{0, 1, 2, 3, 4};
  EXPECT_EQ(triangulate(v, TINYGLTF_MODE_TRIANGLE_STRIP),
            (std::vector<uint32_t>{0, 1, 2, 1, 3, 2, 2, 3, 4}));
  EXPECT_EQ(triangulate(v, TINYGLTF_MODE_TRIANGLE_FAN),
            (std::vector<uint32_t>{1, 2, 0, 2, 3, 0, 3, 4, 0}));
  EXPECT_TRUE(triangulate({0, 1}, TINYGLTF_MODE_TRIANGLE_STRIP).empty());
  EXPECT_FALSE(isTriangleMode(TINYGLTF_MODE_LINE));
  EXPECT_TRUE(isTriangleMode(-1));  // mode absent: TRIANGLES
}

TEST(GltfImporter, TrsHierarchyComposesParentFirst) {
  json g = triangleGltf();
  g["nodes"] = {{{"children", {1}}, {"translation", {1.0, 2.0, 3.0}}, {"scale", {2.0, 2.0, 2.0}}},
                {{"mesh", 0}, {"rotation", {0.0, 0.0, std::sqrt(0.5), std::sqrt(0.5)}}}};
  Scene scene = loadOk(writeGltf("trs.gltf", g));
  ASSERT_EQ(scene.instances.size(), 1u);
  const glm::mat4& m = scene.instances[0].objectToWorld;
  // Vertex (1, 0, 0): rotated 90 degrees about Z to (0, 1, 0), scaled by 2, moved by (1, 2, 3).
  expectVec3(glm::vec3(m * glm::vec4(1, 0, 0, 1)), glm::vec3(1, 4, 3));
  // Geometry stays in object space.
  expectVec3(scene.meshes[0].positions[1], glm::vec3(1, 0, 0));
}

TEST(GltfImporter, NormalizedIntegerTexcoordsAndNormals) {
  json g = triangleGltf();
  // TEXCOORD_0 as normalised unsigned bytes appended to the buffer: (0,0) (255,0) (0,255).
  std::vector<uint8_t> bytes;
  test::appendBytes(bytes, std::vector<float>{0, 0, 0, 1, 0, 0, 0, 1, 0});
  test::appendBytes(bytes, std::vector<uint16_t>{0, 1, 2});
  const size_t uvOffset = bytes.size();
  test::appendBytes(bytes, std::vector<uint8_t>{0, 0, 255, 0, 0, 255});
  const size_t normalOffset = bytes.size();
  test::appendBytes(bytes, std::vector<float>{0, 0, 1, 0, 0, 1, 0, 0, 1});
  g["buffers"][0] = {{"byteLength", bytes.size()},
                     {"uri", "data:application/octet-stream;base64," + test::base64(bytes)}};
  g["bufferViews"].push_back({{"buffer", 0}, {"byteOffset", uvOffset}, {"byteLength", 6}});
  g["bufferViews"].push_back({{"buffer", 0}, {"byteOffset", normalOffset}, {"byteLength", 36}});
  g["accessors"].push_back({{"bufferView", 2}, {"componentType", 5121}, {"normalized", true},
                            {"count", 3}, {"type", "VEC2"}});
  g["accessors"].push_back({{"bufferView", 3}, {"componentType", 5126}, {"count", 3}, {"type", "VEC3"}});
  g["meshes"][0]["primitives"][0]["attributes"]["TEXCOORD_0"] = 2;
  g["meshes"][0]["primitives"][0]["attributes"]["NORMAL"] = 3;
  Scene scene = loadOk(writeGltf("uv.gltf", g));
  ASSERT_EQ(scene.meshes.size(), 1u);
  EXPECT_EQ(scene.meshes[0].uvs, (std::vector<glm::vec2>{{0, 0}, {1, 0}, {0, 1}}));
  EXPECT_EQ(scene.meshes[0].normals, (std::vector<glm::vec3>(3, glm::vec3(0, 0, 1))));
}

TEST(GltfImporter, SpotDirectionalAndPointLightsFromNodes) {
  json g = triangleGltf();
  g["extensionsUsed"] = {"KHR_lights_punctual"};
  g["extensions"] = {
      {"KHR_lights_punctual",
       {{"lights",
         {{{"type", "spot"}, {"color", {1.0, 0.5, 0.25}}, {"intensity", 4.0},
           {"spot", {{"innerConeAngle", 0.2}, {"outerConeAngle", 0.6}}}},
          {{"type", "directional"}, {"intensity", 3.0}},
          {{"type", "point"}},
          {{"type", "spot"}, {"spot", json::object()}}}}}}};
  // A 90 degree turn about X points the node's -Z axis down (-Y).
  const double h = std::sqrt(0.5);
  g["nodes"] = {{{"mesh", 0}},
                {{"translation", {0.0, 5.0, 0.0}}, {"rotation", {-h, 0.0, 0.0, h}},
                 {"extensions", {{"KHR_lights_punctual", {{"light", 0}}}}}},
                {{"extensions", {{"KHR_lights_punctual", {{"light", 1}}}}}},
                {{"translation", {1.0, 2.0, 3.0}}, {"extensions", {{"KHR_lights_punctual", {{"light", 2}}}}}},
                {{"extensions", {{"KHR_lights_punctual", {{"light", 3}}}}}}};
  g["scenes"][0]["nodes"] = {0, 1, 2, 3, 4};
  Scene scene = loadOk(writeGltf("lights.gltf", g));
  ASSERT_EQ(scene.lights.size(), 4u);
  const Light& spot = scene.lights[0];
  EXPECT_EQ(spot.type, gpu::LIGHT_SPOT);
  EXPECT_EQ(spot.flags, gpu::LIGHT_INVERSE_SQUARE);
  expectVec3(spot.position, glm::vec3(0, 5, 0));
  expectVec3(spot.direction, glm::vec3(0, -1, 0));
  expectVec3(spot.intensity, glm::vec3(4.0f, 2.0f, 1.0f));
  EXPECT_NEAR(spot.spotCosInner, std::cos(0.2f), kTol);
  EXPECT_NEAR(spot.spotCosOuter, std::cos(0.6f), kTol);
  const Light& sun = scene.lights[1];
  EXPECT_EQ(sun.type, gpu::LIGHT_DIRECTIONAL);
  expectVec3(sun.direction, glm::vec3(0, 0, -1));
  expectVec3(sun.intensity, glm::vec3(3.0f));
  const Light& point = scene.lights[2];
  EXPECT_EQ(point.type, gpu::LIGHT_POINT);
  expectVec3(point.position, glm::vec3(1, 2, 3));
  expectVec3(point.intensity, glm::vec3(1.0f));  // colour and intensity default to 1
  // Spot cone defaults: inner 0, outer pi/4.
  EXPECT_NEAR(scene.lights[3].spotCosInner, 1.0f, kTol);
  EXPECT_NEAR(scene.lights[3].spotCosOuter, std::cos(std::numbers::pi_v<float> / 4.0f), kTol);
}

TEST(GltfImporter, CameraUnderRotatedParent) {
  json g = triangleGltf();
  g["cameras"] = {{{"type", "perspective"}, {"perspective", {{"yfov", 0.5}, {"znear", 0.1}}}}};
  const double h = std::sqrt(0.5);
  // Parent turns 90 degrees about Y: the camera's -Z becomes -X.
  g["nodes"] = {{{"mesh", 0}},
                {{"rotation", {0.0, h, 0.0, h}}, {"children", {2}}},
                {{"translation", {0.0, 0.0, 4.0}}, {"camera", 0}}};
  g["scenes"][0]["nodes"] = {0, 1};
  Scene scene = loadOk(writeGltf("camera.gltf", g));
  ASSERT_TRUE(scene.hasCamera);
  expectVec3(scene.camera.position, glm::vec3(4, 0, 0));
  expectVec3(scene.camera.target, glm::vec3(3, 0, 0));
  expectVec3(scene.camera.up, glm::vec3(0, 1, 0));
  EXPECT_FLOAT_EQ(scene.camera.verticalFovRadians, 0.5f);
}

TEST(GltfImporter, UnsupportedUsedExtensionWarnsAndTextureTransformIsRead) {
  json g = triangleGltf();
  g["extensionsUsed"] = {"KHR_materials_clearcoat", "KHR_texture_transform"};
  g["images"] = {{{"uri", "missing.png"}}};
  g["textures"] = {{{"source", 0}}};
  g["materials"][0]["pbrMetallicRoughness"]["baseColorTexture"] = {{"index", 0}};
  Scene scene = loadOk(writeGltf("warn.gltf", g));
  EXPECT_TRUE(hasWarning(scene, "warn.gltf: ignoring extension KHR_materials_clearcoat"));
  EXPECT_FALSE(hasWarning(scene, "warn.gltf: ignoring extension KHR_texture_transform"));
  EXPECT_TRUE(hasWarning(scene, "warn.gltf: material 'Plain': baseColorTexture: image 0 "
                                "'missing.png' has no data (not loaded); the texture is not applied"));
}

TEST(GltfImporter, AppendUnderTransformOffsetsMaterialsAndMeshes) {
  json g = triangleGltf();
  g["nodes"][0]["translation"] = {0.0, 0.0, 1.0};
  auto path = writeGltf("append.gltf", g);
  Scene scene;
  scene.materials.push_back(makeDiffuseMaterial(glm::vec3(1.0f), false));
  scene.materialNames.push_back("existing");
  scene.meshes.push_back(Mesh{});
  const glm::mat4 transform = glm::scale(glm::mat4(1.0f), glm::vec3(2.0f));
  Status status = appendGltf(scene, path, transform);
  ASSERT_TRUE(status.ok()) << status.error().message;
  ASSERT_EQ(scene.meshes.size(), 2u);
  EXPECT_EQ(scene.meshes[1].material, 1u);
  ASSERT_EQ(scene.instances.size(), 1u);
  EXPECT_EQ(scene.instances[0].mesh, 1u);
  expectVec3(glm::vec3(scene.instances[0].objectToWorld * glm::vec4(0, 0, 0, 1)), glm::vec3(0, 0, 2));
  EXPECT_EQ(scene.materialNames[1], "Plain");
}

// ---- Malformed input: exact messages -----------------------------------------------------------

TEST(GltfImporterErrors, MissingFile) {
  std::filesystem::path path = test::outputDir(test::currentTestName()) / "absent.gltf";
  EXPECT_EQ(loadError(path), path.string() + ": file not found");
}

TEST(GltfImporterErrors, MalformedJsonIncludesTinygltfText) {
  auto path = test::writeTextFile("broken.gltf", "{ \"asset\": { \"version\": \"2.0\" ");
  EXPECT_EQ(loadError(path),
            "broken.gltf: malformed glTF: parse error at line 1, "
            "column 31: syntax error while parsing object - unexpected end of input; expected '}'");
}

TEST(GltfImporterErrors, IndexOutOfRange) {
  auto path = writeGltf("bad_index.gltf", triangleGltf({0, 0, 0, 1, 0, 0, 0, 1, 0}, {0, 1, 7}));
  EXPECT_EQ(loadError(path),
            "bad_index.gltf: mesh 'Tri' (0) primitive 0: index 7 at position 2 is out of range "
            "(3 vertices)");
}

TEST(GltfImporterErrors, NanPositionFromDataUri) {
  const float nan = std::nanf("");
  auto path = writeGltf("nan.gltf", triangleGltf({0, 0, 0, nan, 0, 0, 0, 1, 0}));
  EXPECT_EQ(loadError(path), "nan.gltf: mesh 'Tri' (0) primitive 0: position 1 is not finite (nan, 0, 0)");
}

TEST(GltfImporterErrors, RequiredUnknownExtension) {
  json g = triangleGltf();
  g["extensionsUsed"] = {"EXT_made_up"};
  g["extensionsRequired"] = {"EXT_made_up"};
  EXPECT_EQ(loadError(writeGltf("req.gltf", g)),
            "req.gltf: extension EXT_made_up is required but not supported");
}

TEST(GltfImporterErrors, AccessorReadsPastItsBufferView) {
  json g = triangleGltf();
  g["accessors"][0]["count"] = 4;  // the view holds 3 VEC3s
  EXPECT_EQ(loadError(writeGltf("short.gltf", g)),
            "short.gltf: accessor 0: reads 48 bytes of bufferView 0, which has 36");
}

TEST(GltfImporterErrors, TriangleCountNotMultipleOfThree) {
  auto path = writeGltf("four.gltf", triangleGltf({0, 0, 0, 1, 0, 0, 0, 1, 0}, {0, 1, 2, 0}));
  EXPECT_EQ(loadError(path),
            "four.gltf: mesh 'Tri' (0) primitive 0: TRIANGLES primitive has 4 vertices, not a "
            "multiple of 3");
}

TEST(GltfImporterErrors, MaterialOutOfRange) {
  json g = triangleGltf();
  g["meshes"][0]["primitives"][0]["material"] = 3;
  EXPECT_EQ(loadError(writeGltf("mat.gltf", g)),
            "mat.gltf: mesh 'Tri' (0) primitive 0: material 3 is out of range (1 materials)");
}

TEST(GltfImporterErrors, WrongAccessorType) {
  json g = triangleGltf();
  g["accessors"][0]["type"] = "VEC2";
  g["accessors"][0]["count"] = 3;
  EXPECT_EQ(loadError(writeGltf("type.gltf", g)), "type.gltf: accessor 0: has type VEC2, expected VEC3");
}

TEST(GltfImporterErrors, NodeCycle) {
  json g = triangleGltf();
  g["nodes"] = {{{"mesh", 0}, {"children", {1}}}, {{"children", {0}}}};
  EXPECT_EQ(loadError(writeGltf("cycle.gltf", g)), "cycle.gltf: node 0 is its own ancestor");
}

TEST(GltfImporterErrors, ChildNodeOutOfRange) {
  json g = triangleGltf();
  g["nodes"][0]["children"] = {5};
  EXPECT_EQ(loadError(writeGltf("child.gltf", g)),
            "child.gltf: node 0: node 5 is out of range (1 nodes)");
}

TEST(GltfImporterErrors, MissingPosition) {
  json g = triangleGltf();
  g["meshes"][0]["primitives"][0]["attributes"] = {{"NORMAL", 0}};
  EXPECT_EQ(loadError(writeGltf("nopos.gltf", g)),
            "nopos.gltf: mesh 'Tri' (0) primitive 0: has no POSITION attribute");
}

}  // namespace
}  // namespace curtain
