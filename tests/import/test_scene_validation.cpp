// validateScene and its parts: each check, with its exact message.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "core/import/scene_validation.h"

namespace curtain {
namespace {

const float kNan = std::numeric_limits<float>::quiet_NaN();
const float kInf = std::numeric_limits<float>::infinity();

// A valid scene: one triangle mesh instanced once, one sphere, one cone, one light.
Scene validScene() {
  Scene s;
  s.source = "/some/folder/test.json";
  s.materials.push_back(makeDiffuseMaterial(glm::vec3(0.5f), false));
  s.materialNames.push_back("grey");
  Mesh m;
  m.name = "tri";
  m.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  m.normals = {{0, 0, 1}, {0, 0, 1}, {0, 0, 1}};
  m.indices = {0, 1, 2};
  s.meshes.push_back(m);
  s.instances.push_back(MeshInstance{0, glm::mat4(1.0f)});
  s.spheres.push_back(SphereDesc{glm::vec3(0.0f), 1.0f, 0});
  s.cones.push_back(ConeDesc{});
  s.lights.push_back(makePointLight(glm::vec3(0, 5, 0), glm::vec3(1.0f), true));
  return s;
}

std::string failure(const Scene& s) {
  Status status = validateScene(s);
  EXPECT_FALSE(status.ok());
  return status.ok() ? std::string() : status.error().message;
}

TEST(SceneValidation, ValidSceneAndEmptySceneAreOk) {
  EXPECT_TRUE(validateScene(validScene()).ok());
  EXPECT_TRUE(validateScene(Scene{}).ok());
}

TEST(SceneValidation, IndexOutOfRangeNamesMeshAndPosition) {
  Scene s = validScene();
  s.meshes[0].indices = {0, 1, 2, 2, 1, 7};
  EXPECT_EQ(failure(s), "test.json: mesh 0 'tri': index 7 at position 5 is out of range (3 vertices)");
}

TEST(SceneValidation, IndexCountNotMultipleOfThree) {
  Scene s = validScene();
  s.meshes[0].indices = {0, 1, 2, 0};
  EXPECT_EQ(failure(s), "test.json: mesh 0 'tri': index count 4 is not a multiple of 3");
}

TEST(SceneValidation, NanPositionAndInfiniteNormal) {
  Scene s = validScene();
  s.meshes[0].positions[1].y = kNan;
  EXPECT_EQ(failure(s), "test.json: mesh 0 'tri': position 1 is not finite (1, nan, 0)");
  s = validScene();
  s.meshes[0].normals[2].z = kInf;
  EXPECT_EQ(failure(s), "test.json: mesh 0 'tri': normal 2 is not finite (0, 0, inf)");
}

TEST(SceneValidation, NormalAndUvCountsMatchPositions) {
  Scene s = validScene();
  s.meshes[0].normals.pop_back();
  EXPECT_EQ(failure(s), "test.json: mesh 0 'tri': has 2 normals for 3 positions");
  s = validScene();
  s.meshes[0].uvs = {{0, 0}};
  EXPECT_EQ(failure(s), "test.json: mesh 0 'tri': has 1 uvs for 3 positions");
}

TEST(SceneValidation, MaterialIndexOutOfRange) {
  Scene s = validScene();
  s.meshes[0].material = 2;
  EXPECT_EQ(failure(s), "test.json: mesh 0 'tri': material 2 is out of range (1 materials)");
  s = validScene();
  s.spheres[0].material = 1;
  EXPECT_EQ(failure(s), "test.json: sphere 0: material 1 is out of range (1 materials)");
}

TEST(SceneValidation, InstanceMeshAndTransform) {
  Scene s = validScene();
  s.instances.push_back(MeshInstance{3, glm::mat4(1.0f)});
  EXPECT_EQ(failure(s), "test.json: instance 1: mesh 3 is out of range (1 meshes)");
  s = validScene();
  s.instances[0].objectToWorld[3][0] = kNan;
  EXPECT_EQ(failure(s), "test.json: instance 0: transform is not finite");
}

TEST(SceneValidation, SphereCentreAndRadius) {
  Scene s = validScene();
  s.spheres[0].center.x = kInf;
  EXPECT_EQ(failure(s), "test.json: sphere 0: centre is not finite (inf, 0, 0)");
  s = validScene();
  s.spheres[0].radius = -1.0f;
  EXPECT_EQ(failure(s), "test.json: sphere 0: radius -1 is not positive");
  s.spheres[0].radius = kNan;
  EXPECT_EQ(failure(s), "test.json: sphere 0: radius nan is not positive");
}

TEST(SceneValidation, ConeGeometry) {
  Scene s = validScene();
  s.cones[0].apex = s.cones[0].base;
  EXPECT_EQ(failure(s), "test.json: cone 0: base and apex coincide");
  s = validScene();
  s.cones[0].baseRadius = 0.0f;
  EXPECT_EQ(failure(s), "test.json: cone 0: radii 0 and 0 must be non-negative and not both zero");
}

TEST(SceneValidation, MaterialValues) {
  Scene s = validScene();
  s.materials[0].ior = 0.0f;
  EXPECT_EQ(failure(s), "test.json: material 0 'grey': ior 0 is not positive");
  s = validScene();
  s.materials[0].emission.y = kNan;
  EXPECT_EQ(failure(s), "test.json: material 0 'grey': emission is not finite (0, nan, 0)");
  s = validScene();
  s.materials[0].phongExponent = -2.0f;
  EXPECT_EQ(failure(s), "test.json: material 0 'grey': phong exponent -2 is not a non-negative number");
}

TEST(SceneValidation, LightValues) {
  Scene s = validScene();
  s.lights[0].intensity.x = kInf;
  EXPECT_EQ(failure(s), "test.json: light 0: intensity is not finite (inf, 1, 1)");
}

TEST(SceneValidation, PartsTakeTheirPlaceFromTheCaller) {
  EXPECT_EQ(validateIndices({0, 5}, 4, "x.gltf: mesh 'M' (2) primitive 1").error().message,
            "x.gltf: mesh 'M' (2) primitive 1: index 5 at position 1 is out of range (4 vertices)");
  Mesh m;
  m.positions = {{0, 0, 0}};
  m.indices = {0, 0, 0};
  EXPECT_TRUE(validateMesh(m, 1, "here").ok());
  EXPECT_EQ(validateMesh(m, 0, "here").error().message,
            "here: material 0 is out of range (0 materials)");
}

TEST(SceneValidation, SourceDisplayName) {
  EXPECT_EQ(sourceDisplayName("/a/b/scene.json"), "scene.json");
  EXPECT_EQ(sourceDisplayName("<built-in: whitted>"), "<built-in: whitted>");
  EXPECT_EQ(formatVec(glm::vec3(1.5f, -2.0f, 0.0f)), "(1.5, -2, 0)");
}

}  // namespace
}  // namespace curtain
