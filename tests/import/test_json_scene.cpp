// The Curtain JSON scene format: every field documented in scenes/FORMAT.md, the repository's
// scenes, the documentation's example, and each malformed input's exact message.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include <glm/gtc/matrix_transform.hpp>

#include "core/import/json_scene.h"
#include "import/import_test_files.h"
#include "support/test_support.h"

namespace curtain {
namespace {

constexpr float kTol = 1e-5f;
constexpr float kDeg = 3.14159265358979f / 180.0f;

void expectVec3(glm::vec3 actual, glm::vec3 expected, float tol = kTol) {
  EXPECT_NEAR(actual.x, expected.x, tol) << "x";
  EXPECT_NEAR(actual.y, expected.y, tol) << "y";
  EXPECT_NEAR(actual.z, expected.z, tol) << "z";
}

Scene parseOk(const std::string& text, const std::filesystem::path& baseDir = ".") {
  Result<Scene> scene = parseJsonScene(text, "scene.json", baseDir);
  EXPECT_TRUE(scene.ok()) << (scene.ok() ? "" : scene.error().message);
  return scene.ok() ? std::move(scene.value()) : Scene{};
}

std::string parseError(const std::string& text, const std::filesystem::path& baseDir = ".") {
  Result<Scene> scene = parseJsonScene(text, "scene.json", baseDir);
  EXPECT_FALSE(scene.ok());
  return scene.ok() ? std::string() : scene.error().message;
}

// A scene with one material "m" and the given extra top-level members.
std::string withMaterial(const std::string& members) {
  return R"({"materials": {"m": {"kd": 0.5}}, )" + members + "}";
}

// ---- Top level ----------------------------------------------------------------------------------

TEST(JsonScene, EmptyDocumentIsAnEmptyFramedScene) {
  Scene s = parseOk("{}");
  EXPECT_EQ(s.source, "scene.json");
  EXPECT_FALSE(s.hasCamera);
  EXPECT_TRUE(s.meshes.empty());
  EXPECT_EQ(s.background, glm::vec3(0.0f));
  EXPECT_EQ(s.ambient, glm::vec3(0.0f));
  EXPECT_EQ(s.settings.width, RenderSettings{}.width);
}

TEST(JsonScene, BackgroundAndAmbientAsArrayOrNumber) {
  Scene s = parseOk(R"({"background": [0.1, 0.2, 0.3], "ambient": 0.25})");
  expectVec3(s.background, glm::vec3(0.1f, 0.2f, 0.3f));
  expectVec3(s.ambient, glm::vec3(0.25f));
  EXPECT_EQ(parseError(R"({"ambient": [0, -1, 0]})"),
            "scene.json: /ambient: expected a non-negative number or an array of 3 non-negative "
            "numbers, got [0,-1,0]");
}

TEST(JsonScene, CommentsAreAllowed) {
  Scene s = parseOk("// a comment\n{ /* inline */ \"ambient\": 1 // trailing\n}");
  expectVec3(s.ambient, glm::vec3(1.0f));
}

TEST(JsonSceneErrors, MalformedJson) {
  EXPECT_EQ(parseError("{\"ambient\": 1,}"),
            "scene.json: malformed JSON: parse error at line 1, column 15: syntax error while "
            "parsing object key - unexpected '}'; expected string literal");
}

TEST(JsonSceneErrors, RootMustBeAnObject) {
  EXPECT_EQ(parseError("[1, 2]"), "scene.json: expected an object, got [1,2]");
}

TEST(JsonSceneErrors, UnknownTopLevelKey) {
  EXPECT_EQ(parseError(R"({"sphere": []})"),
            "scene.json: /sphere: unknown key (allowed: camera, settings, background, ambient, "
            "materials, lights, spheres, cones, meshes, instances, gltf, heightfields, environment, "
            "medium)");
}

TEST(JsonSceneErrors, ListsMustBeArrays) {
  EXPECT_EQ(parseError(R"({"spheres": {}})"), "scene.json: /spheres: expected an array, got {}");
}

// ---- instances (docs/instancing.md) ---------------------------------------------------------

constexpr const char* kTriangleMesh =
    R"("meshes": [{"name": "t", "material": "m", "positions": [[0, 0, 0], [1, 0, 0], [0, 1, 0]],
                   "indices": [0, 1, 2], "placed": false}])";

TEST(JsonScene, InstancesPlaceNamedMeshes) {
  Scene s = parseOk(withMaterial(std::string(kTriangleMesh) + R"(, "instances": [
      {"mesh": "t", "transform": {"translate": [1, 2, 3]}},
      {"mesh": "t", "transform": {"scale": [-1, 2, 1]}, "velocity": [0, 1, 0]}])"));
  ASSERT_EQ(s.meshes.size(), 1u);
  ASSERT_EQ(s.instances.size(), 2u);  // "placed": false: the mesh itself places none
  EXPECT_EQ(s.instances[0].mesh, 0u);
  expectVec3(glm::vec3(s.instances[0].objectToWorld[3]), glm::vec3(1, 2, 3));
  EXPECT_FLOAT_EQ(s.instances[1].objectToWorld[0][0], -1.0f);
  expectVec3(s.instances[1].velocity, glm::vec3(0, 1, 0));
}

TEST(JsonSceneErrors, InstanceOfAnUnknownMesh) {
  EXPECT_EQ(parseError(withMaterial(std::string(kTriangleMesh) +
                                    R"(, "instances": [{"mesh": "u"}])")),
            "scene.json: /instances/0/mesh: no mesh is named 'u'");
  EXPECT_EQ(parseError(withMaterial(std::string(kTriangleMesh) + R"(, "instances": [{}])")),
            "scene.json: /instances/0: missing required key \"mesh\"");
}

TEST(JsonSceneErrors, MeshNamedTwice) {
  EXPECT_EQ(parseError(withMaterial(R"("meshes": [
      {"name": "t", "material": "m", "positions": [[0, 0, 0]], "indices": []},
      {"name": "t", "material": "m", "positions": [[0, 0, 0]], "indices": []}])")),
            "scene.json: /meshes/1/name: mesh name 't' is used twice");
}

// ---- camera -------------------------------------------------------------------------------------

TEST(JsonScene, CameraAllFields) {
  Scene s = parseOk(R"({"camera": {"position": [1, 2, 3], "lookAt": [1, 2, 0], "up": [0, 2, 0],
      "fov": 60, "aperture": 0.1, "focusDistance": 2.5, "projection": "fisheye",
      "fisheyeFov": 190, "shutter": [0.25, 0.75]}})");
  ASSERT_TRUE(s.hasCamera);
  expectVec3(s.camera.position, glm::vec3(1, 2, 3));
  expectVec3(s.camera.target, glm::vec3(1, 2, 0));
  expectVec3(s.camera.up, glm::vec3(0, 1, 0));  // normalised
  EXPECT_NEAR(s.camera.verticalFovRadians, 60.0f * kDeg, kTol);
  EXPECT_FLOAT_EQ(s.camera.lensRadius, 0.1f);
  EXPECT_FLOAT_EQ(s.camera.focusDistance, 2.5f);
  EXPECT_EQ(s.camera.projection, gpu::CAMERA_FISHEYE);
  EXPECT_NEAR(s.camera.fisheyeFovRadians, 190.0f * kDeg, kTol);
  EXPECT_FLOAT_EQ(s.camera.shutterOpen, 0.25f);
  EXPECT_FLOAT_EQ(s.camera.shutterClose, 0.75f);
}

TEST(JsonScene, CameraDefaults) {
  Scene s = parseOk(R"({"camera": {"position": [0, 0, 4], "lookAt": [0, 0, 0]}})");
  expectVec3(s.camera.up, glm::vec3(0, 1, 0));
  EXPECT_NEAR(s.camera.verticalFovRadians, 45.0f * kDeg, kTol);
  EXPECT_FLOAT_EQ(s.camera.lensRadius, 0.0f);
  EXPECT_FLOAT_EQ(s.camera.focusDistance, 4.0f);  // |lookAt - position|
  EXPECT_EQ(s.camera.projection, gpu::CAMERA_PINHOLE);
  EXPECT_NEAR(s.camera.fisheyeFovRadians, 180.0f * kDeg, kTol);
  EXPECT_FLOAT_EQ(s.camera.shutterOpen, 0.0f);
  EXPECT_FLOAT_EQ(s.camera.shutterClose, 0.0f);
  // An aperture alone selects the thin lens.
  s = parseOk(R"({"camera": {"position": [0, 0, 4], "lookAt": [0, 0, 0], "aperture": 0.05}})");
  EXPECT_EQ(s.camera.projection, gpu::CAMERA_THIN_LENS);
}

TEST(JsonScene, CameraProjections) {
  const std::pair<const char*, uint32_t> cases[] = {{"pinhole", gpu::CAMERA_PINHOLE},
                                                    {"thinlens", gpu::CAMERA_THIN_LENS},
                                                    {"fisheye", gpu::CAMERA_FISHEYE},
                                                    {"equirectangular", gpu::CAMERA_EQUIRECTANGULAR},
                                                    {"dome", gpu::CAMERA_DOME}};
  for (const auto& [name, value] : cases) {
    Scene s = parseOk(std::string(R"({"camera": {"position": [0, 0, 1], "lookAt": [0, 0, 0], "projection": ")") +
                      name + "\"}}");
    EXPECT_EQ(s.camera.projection, value) << name;
  }
  EXPECT_EQ(parseError(R"({"camera": {"position": [0, 0, 1], "lookAt": [0, 0, 0], "projection": "ortho"}})"),
            "scene.json: /camera/projection: expected one of \"pinhole\", \"thinlens\", "
            "\"fisheye\", \"equirectangular\", \"dome\", got \"ortho\"");
}

TEST(JsonSceneErrors, CameraMessages) {
  EXPECT_EQ(parseError(R"({"camera": {"lookAt": [0, 0, 0]}})"),
            "scene.json: /camera: missing required key \"position\"");
  EXPECT_EQ(parseError(R"({"camera": {"position": [0, 0, 0], "lookAt": [0, 0, 0]}})"),
            "scene.json: /camera/lookAt: coincides with position");
  EXPECT_EQ(parseError(R"({"camera": {"position": [0, 1, 0], "lookAt": [0, 0, 0]}})"),
            "scene.json: /camera: the default up [0, 1, 0] is parallel to the view direction; "
            "give \"up\"");
  EXPECT_EQ(parseError(R"({"camera": {"position": [0, 0, 0], "lookAt": [1, 0, 0], "up": [-2, 0, 0]}})"),
            "scene.json: /camera/up: is parallel to the view direction");
  EXPECT_EQ(parseError(R"({"camera": {"position": [0, 0, 1], "lookAt": [0, 0, 0], "fov": 180}})"),
            "scene.json: /camera/fov: expected an angle in degrees greater than 0 and at most "
            "179, got 180");
  EXPECT_EQ(parseError(R"({"camera": {"position": [0, 0, 1], "lookAt": [0, 0, 0], "fov": "wide"}})"),
            "scene.json: /camera/fov: expected an angle in degrees greater than 0 and at most "
            "179, got \"wide\"");
  EXPECT_EQ(parseError(R"({"camera": {"position": [0, 0, 1], "lookAt": [0, 0, 0], "shutter": [1, 0]}})"),
            "scene.json: /camera/shutter: closes (0) before it opens (1)");
  EXPECT_EQ(parseError(R"({"camera": {"position": [0, 0], "lookAt": [0, 0, 0]}})"),
            "scene.json: /camera/position: expected an array of 3 numbers, got [0,0]");
  EXPECT_EQ(parseError(R"({"camera": {"position": [0, 0, 1], "lookAt": [0, 0, 0], "aperture": -1}})"),
            "scene.json: /camera/aperture: expected a non-negative number, got -1");
  EXPECT_EQ(parseError(R"({"camera": {"position": [0, 0, 1], "lookAt": [0, 0, 0], "focusDistance": 0}})"),
            "scene.json: /camera/focusDistance: expected a positive number, got 0");
  EXPECT_EQ(parseError(R"({"camera": {"position": [0, 0, 1], "lookAt": [0, 0, 0], "fovy": 30}})"),
            "scene.json: /camera/fovy: unknown key (allowed: position, lookAt, up, fov, aperture, "
            "focusDistance, projection, fisheyeFov, shutter)");
}

// ---- settings -----------------------------------------------------------------------------------

TEST(JsonScene, SettingsAllFields) {
  Scene s = parseOk(R"({"settings": {"width": 320, "height": 200, "spp": 64, "maxDepth": 3,
      "seed": 4000000000, "minContribution": 0.01}})");
  EXPECT_EQ(s.settings.width, 320u);
  EXPECT_EQ(s.settings.height, 200u);
  EXPECT_EQ(s.settings.samplesPerPixel, 64u);
  EXPECT_EQ(s.settings.maxDepth, 3u);
  EXPECT_EQ(s.settings.seed, 4000000000u);
  EXPECT_FLOAT_EQ(s.settings.minContribution, 0.01f);
  // Absent keys keep the defaults.
  Scene d = parseOk(R"({"settings": {"width": 10}})");
  EXPECT_EQ(d.settings.height, RenderSettings{}.height);
  EXPECT_EQ(d.settings.maxDepth, gpu::DEFAULT_MAX_DEPTH);
}

TEST(JsonSceneErrors, SettingsMessages) {
  EXPECT_EQ(parseError(R"({"settings": {"width": 0}})"),
            "scene.json: /settings/width: expected an integer from 1 to 65536, got 0");
  EXPECT_EQ(parseError(R"({"settings": {"spp": 1.5}})"),
            "scene.json: /settings/spp: expected an integer from 1 to 16777216, got 1.5");
  EXPECT_EQ(parseError(R"({"settings": {"maxDepth": 129}})"),
            "scene.json: /settings/maxDepth: expected an integer from 1 to 128, got 129");
  EXPECT_EQ(parseError(R"({"settings": {"minContribution": -0.5}})"),
            "scene.json: /settings/minContribution: expected a non-negative number, got -0.5");
  EXPECT_EQ(parseError(R"({"settings": {"samples": 4}})"),
            "scene.json: /settings/samples: unknown key (allowed: width, height, spp, maxDepth, "
            "seed, minContribution)");
}

// ---- materials ----------------------------------------------------------------------------------

TEST(JsonScene, MaterialAllFields) {
  Scene s = parseOk(R"({"materials": {"glass": {"kd": [0.1, 0.2, 0.3], "ks": 0.5, "shininess": 50,
      "kr": [0.9, 0.8, 0.7], "kt": 0.6, "ior": 1.33, "absorption": [0.5, 0, 0],
      "emission": [1, 2, 3], "roughness": 0.25, "fresnel": true, "normalized": true, "thin": true}}})");
  ASSERT_EQ(s.materials.size(), 1u);
  EXPECT_EQ(s.materialNames[0], "glass");
  const Material& m = s.materials[0];
  expectVec3(m.diffuse, glm::vec3(0.1f, 0.2f, 0.3f));
  expectVec3(m.specular, glm::vec3(0.5f));
  EXPECT_FLOAT_EQ(m.phongExponent, 50.0f);
  expectVec3(m.reflection, glm::vec3(0.9f, 0.8f, 0.7f));
  expectVec3(m.transmission, glm::vec3(0.6f));
  EXPECT_FLOAT_EQ(m.ior, 1.33f);
  expectVec3(m.absorption, glm::vec3(0.5f, 0.0f, 0.0f));
  expectVec3(m.emission, glm::vec3(1.0f, 2.0f, 3.0f));
  EXPECT_FLOAT_EQ(m.roughness, 0.25f);
  EXPECT_EQ(m.flags, gpu::MATERIAL_FRESNEL_DIELECTRIC | gpu::MATERIAL_NORMALIZED |
                         gpu::MATERIAL_THIN_WALLED);
}

TEST(JsonScene, MaterialDefaultsAreClassicWhitted) {
  Scene s = parseOk(R"({"materials": {"plain": {}, "metal": {"kr": 0.9, "conductor": true}}})");
  ASSERT_EQ(s.materials.size(), 2u);
  const Material& m = s.materials[0];
  EXPECT_EQ(m.flags, 0u);  // classic: no normalisation, constant weights
  expectVec3(m.diffuse, glm::vec3(0.0f));
  expectVec3(m.specular, glm::vec3(0.0f));
  expectVec3(m.reflection, glm::vec3(0.0f));
  expectVec3(m.transmission, glm::vec3(0.0f));
  expectVec3(m.absorption, glm::vec3(0.0f));
  expectVec3(m.emission, glm::vec3(0.0f));
  EXPECT_FLOAT_EQ(m.phongExponent, 1.0f);
  EXPECT_FLOAT_EQ(m.ior, 1.0f);
  EXPECT_FLOAT_EQ(m.roughness, 0.0f);
  EXPECT_EQ(s.materials[1].flags, gpu::MATERIAL_SCHLICK_CONDUCTOR);
}

TEST(JsonScene, MaterialsAreNumberedInFileOrder) {
  Scene s = parseOk(R"({"materials": {"zebra": {}, "apple": {}, "mango": {}},
      "spheres": [{"center": [0, 0, 0], "radius": 1, "material": "apple"}]})");
  EXPECT_EQ(s.materialNames, (std::vector<std::string>{"zebra", "apple", "mango"}));
  EXPECT_EQ(s.spheres[0].material, 1u);
}

TEST(JsonSceneErrors, MaterialMessages) {
  EXPECT_EQ(parseError(R"({"materials": {"a": {"fresnel": true, "conductor": true}}})"),
            "scene.json: /materials/a: \"fresnel\" and \"conductor\" exclude each other");
  EXPECT_EQ(parseError(R"({"materials": {"a": {"fresnel": 1}}})"),
            "scene.json: /materials/a/fresnel: expected true or false, got 1");
  EXPECT_EQ(parseError(R"({"materials": {"a": {"ior": 0}}})"),
            "scene.json: /materials/a/ior: expected a positive number, got 0");
  EXPECT_EQ(parseError(R"({"materials": {"a": {"roughness": 2}}})"),
            "scene.json: /materials/a/roughness: expected a number from 0 to 1, got 2");
  EXPECT_EQ(parseError(R"({"materials": {"a": {"kd": "red"}}})"),
            "scene.json: /materials/a/kd: expected a non-negative number or an array of 3 "
            "non-negative numbers, got \"red\"");
  EXPECT_EQ(parseError(R"({"materials": {"a/b": {"kdd": 1}}})"),
            "scene.json: /materials/a~1b/kdd: unknown key (allowed: kd, ks, shininess, kr, kt, "
            "ior, absorption, emission, roughness, fresnel, conductor, normalized, thin, dispersion, "
            "medium)");
  EXPECT_EQ(parseError(R"({"materials": {"": {}}})"),
            "scene.json: /materials/: material names must not be empty");
  EXPECT_EQ(parseError(R"({"materials": [1]})"),
            "scene.json: /materials: expected an object of named materials, got [1]");
}

// ---- lights -------------------------------------------------------------------------------------

TEST(JsonScene, PointLights) {
  Scene s = parseOk(R"({"lights": [
      {"type": "point", "position": [1, 2, 3], "intensity": [4, 5, 6]},
      {"type": "point", "position": [0, 1, 0], "intensity": 2, "falloff": "none"},
      {"type": "point", "position": [0, 1, 0], "falloff": "inverse-square"}]})");
  ASSERT_EQ(s.lights.size(), 3u);
  EXPECT_EQ(s.lights[0].type, gpu::LIGHT_POINT);
  expectVec3(s.lights[0].position, glm::vec3(1, 2, 3));
  expectVec3(s.lights[0].intensity, glm::vec3(4, 5, 6));
  EXPECT_EQ(s.lights[0].flags, gpu::LIGHT_INVERSE_SQUARE);  // the default falloff
  EXPECT_EQ(s.lights[1].flags, 0u);
  expectVec3(s.lights[1].intensity, glm::vec3(2.0f));
  EXPECT_EQ(s.lights[2].flags, gpu::LIGHT_INVERSE_SQUARE);
  expectVec3(s.lights[2].intensity, glm::vec3(1.0f));  // default intensity
}

TEST(JsonScene, SpotLight) {
  Scene s = parseOk(R"({"lights": [
      {"type": "spot", "position": [0, 5, 0], "direction": [0, -2, 0], "intensity": 3,
       "innerAngle": 10, "outerAngle": 20},
      {"type": "spot", "position": [0, 5, 0], "direction": [1, 0, 0]}]})");
  ASSERT_EQ(s.lights.size(), 2u);
  const Light& l = s.lights[0];
  EXPECT_EQ(l.type, gpu::LIGHT_SPOT);
  EXPECT_EQ(l.flags, gpu::LIGHT_INVERSE_SQUARE);
  expectVec3(l.position, glm::vec3(0, 5, 0));
  expectVec3(l.direction, glm::vec3(0, -1, 0));
  expectVec3(l.intensity, glm::vec3(3.0f));
  EXPECT_NEAR(l.spotCosInner, std::cos(10.0f * kDeg), kTol);
  EXPECT_NEAR(l.spotCosOuter, std::cos(20.0f * kDeg), kTol);
  EXPECT_NEAR(s.lights[1].spotCosInner, 1.0f, kTol);  // inner 0
  EXPECT_NEAR(s.lights[1].spotCosOuter, std::cos(45.0f * kDeg), kTol);
}

TEST(JsonScene, DirectionalLight) {
  Scene s = parseOk(R"({"lights": [{"type": "directional", "direction": [0, 0, -3], "irradiance": [1, 2, 3]},
      {"type": "directional", "direction": [0, -1, 0]}]})");
  ASSERT_EQ(s.lights.size(), 2u);
  EXPECT_EQ(s.lights[0].type, gpu::LIGHT_DIRECTIONAL);
  expectVec3(s.lights[0].direction, glm::vec3(0, 0, -1));
  expectVec3(s.lights[0].intensity, glm::vec3(1, 2, 3));
  expectVec3(s.lights[1].intensity, glm::vec3(1.0f));
}

TEST(JsonSceneErrors, LightMessages) {
  EXPECT_EQ(parseError(R"({"lights": [{"position": [0, 0, 0]}]})"),
            "scene.json: /lights/0: missing required key \"type\"");
  EXPECT_EQ(parseError(R"({"lights": [{"type": "area"}]})"),
            "scene.json: /lights/0/type: expected one of \"point\", \"spot\", \"directional\", "
            "\"rectangle\", \"disk\", \"sphere\", got \"area\"");
  EXPECT_EQ(parseError(R"({"lights": [{"type": "point", "position": [0, 0, 0], "irradiance": 1}]})"),
            "scene.json: /lights/0/irradiance: unknown key (allowed: type, position, intensity, "
            "falloff)");
  EXPECT_EQ(parseError(R"({"lights": [{"type": "point"}]})"),
            "scene.json: /lights/0: missing required key \"position\"");
  EXPECT_EQ(parseError(R"({"lights": [{"type": "point", "position": [0, 0, 0], "falloff": "linear"}]})"),
            "scene.json: /lights/0/falloff: expected one of \"inverse-square\", \"none\", got "
            "\"linear\"");
  EXPECT_EQ(parseError(R"({"lights": [{"type": "directional", "direction": [0, 0, 0]}]})"),
            "scene.json: /lights/0/direction: direction must not be zero");
  EXPECT_EQ(parseError(R"({"lights": [{"type": "spot", "position": [0, 0, 0], "direction": [0, -1, 0],
      "innerAngle": 30, "outerAngle": 20}]})"),
            "scene.json: /lights/0: innerAngle 30 must be less than outerAngle 20");
  EXPECT_EQ(parseError(R"({"lights": [{"type": "spot", "position": [0, 0, 0], "direction": [0, -1, 0],
      "outerAngle": 100}]})"),
            "scene.json: /lights/0/outerAngle: expected an angle in degrees greater than 0 and at "
            "most 90, got 100");
  EXPECT_EQ(parseError(R"({"lights": [3]})"), "scene.json: /lights/0: expected an object, got 3");
}

// ---- spheres and cones ----------------------------------------------------------------------------

TEST(JsonScene, Spheres) {
  Scene s = parseOk(withMaterial(R"("spheres": [{"center": [1, 2, 3], "radius": 0.5, "material": "m"}])"));
  ASSERT_EQ(s.spheres.size(), 1u);
  expectVec3(s.spheres[0].center, glm::vec3(1, 2, 3));
  EXPECT_FLOAT_EQ(s.spheres[0].radius, 0.5f);
  EXPECT_EQ(s.spheres[0].material, 0u);
}

TEST(JsonSceneErrors, SphereMessages) {
  EXPECT_EQ(parseError(withMaterial(R"("spheres": [{"center": [0, 0, 0], "radius": 1, "material": "m"},
      {"center": [0, 0, 0], "radius": 1, "material": "m"},
      {"center": [0, 0, 0], "radius": -1, "material": "m"}])")),
            "scene.json: /spheres/2/radius: expected a positive number, got -1");
  EXPECT_EQ(parseError(withMaterial(R"("spheres": [{"center": [0, 0, 0], "radius": 1, "material": "gold"}])")),
            "scene.json: /spheres/0/material: unknown material \"gold\" (defined: m)");
  EXPECT_EQ(parseError(withMaterial(R"("spheres": [{"center": [0, 0, 0], "radius": 1}])")),
            "scene.json: /spheres/0: missing required key \"material\"");
  EXPECT_EQ(parseError(withMaterial(R"("spheres": [{"centre": [0, 0, 0], "radius": 1, "material": "m"}])")),
            "scene.json: /spheres/0/centre: unknown key (allowed: center, radius, material, "
            "velocity, motion)");
}

TEST(JsonScene, Cones) {
  Scene s = parseOk(withMaterial(R"("cones": [{"base": [0, 0, 0], "baseRadius": 1, "apex": [0, 2, 0],
      "apexRadius": 0, "material": "m"}])"));
  ASSERT_EQ(s.cones.size(), 1u);
  expectVec3(s.cones[0].base, glm::vec3(0, 0, 0));
  EXPECT_FLOAT_EQ(s.cones[0].baseRadius, 1.0f);
  expectVec3(s.cones[0].apex, glm::vec3(0, 2, 0));
  EXPECT_FLOAT_EQ(s.cones[0].apexRadius, 0.0f);
  EXPECT_EQ(s.cones[0].material, 0u);
}

TEST(JsonSceneErrors, ConeMessages) {
  EXPECT_EQ(parseError(withMaterial(R"("cones": [{"base": [0, 0, 0], "baseRadius": 1, "apex": [0, 0, 0],
      "apexRadius": 1, "material": "m"}])")),
            "scene.json: /cones/0/apex: coincides with base");
  EXPECT_EQ(parseError(withMaterial(R"("cones": [{"base": [0, 0, 0], "baseRadius": 0, "apex": [0, 1, 0],
      "apexRadius": 0, "material": "m"}])")),
            "scene.json: /cones/0: baseRadius and apexRadius must not both be 0");
  EXPECT_EQ(parseError(withMaterial(R"("cones": [{"base": [0, 0, 0], "baseRadius": -1, "apex": [0, 1, 0],
      "apexRadius": 0, "material": "m"}])")),
            "scene.json: /cones/0/baseRadius: expected a non-negative number, got -1");
}

// ---- meshes -------------------------------------------------------------------------------------

TEST(JsonScene, MeshAllFields) {
  Scene s = parseOk(withMaterial(R"("meshes": [{"name": "quad", "material": "m",
      "positions": [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0]], "indices": [0, 1, 2, 0, 2, 3],
      "normals": [[0, 0, 2], [0, 0, 1], [0, 0, 1], [0, 0, 1]],
      "transform": {"translate": [0, 0, -5]}},
      {"material": "m", "positions": [[0, 0, 0], [1, 0, 0], [0, 1, 0]], "indices": [0, 1, 2]}])"));
  ASSERT_EQ(s.meshes.size(), 2u);
  const Mesh& m = s.meshes[0];
  EXPECT_EQ(m.name, "quad");
  EXPECT_EQ(m.positions.size(), 4u);
  EXPECT_EQ(m.indices, (std::vector<uint32_t>{0, 1, 2, 0, 2, 3}));
  expectVec3(m.normals[0], glm::vec3(0, 0, 1));  // normalised
  EXPECT_EQ(m.material, 0u);
  ASSERT_EQ(s.instances.size(), 2u);
  EXPECT_EQ(s.instances[0].mesh, 0u);
  expectVec3(glm::vec3(s.instances[0].objectToWorld * glm::vec4(0, 0, 0, 1)), glm::vec3(0, 0, -5));
  EXPECT_EQ(s.meshes[1].name, "mesh 1");
  EXPECT_TRUE(s.meshes[1].normals.empty());
  EXPECT_EQ(s.instances[1].objectToWorld, glm::mat4(1.0f));
  EXPECT_EQ(triangleCount(s), 3u);
}

TEST(JsonSceneErrors, MeshMessages) {
  const std::string tri = R"("positions": [[0, 0, 0], [1, 0, 0], [0, 1, 0]])";
  EXPECT_EQ(parseError(withMaterial(R"("meshes": [{"material": "m", )" + tri + R"(, "indices": [0, 1, 3]}])")),
            "scene.json: /meshes/0/indices/2: index 3 is out of range (3 vertices)");
  EXPECT_EQ(parseError(withMaterial(R"("meshes": [{"material": "m", )" + tri + R"(, "indices": [0, 1]}])")),
            "scene.json: /meshes/0/indices: has 2 indices, not a multiple of 3");
  EXPECT_EQ(parseError(withMaterial(R"("meshes": [{"material": "m", )" + tri + R"(, "indices": [0, 1, -2]}])")),
            "scene.json: /meshes/0/indices/2: expected an integer from 0 to 4294967294, got -2");
  EXPECT_EQ(parseError(withMaterial(R"("meshes": [{"material": "m", )" + tri +
                                    R"(, "indices": [0, 1, 2], "normals": [[0, 0, 1]]}])")),
            "scene.json: /meshes/0/normals: has 1 normals for 3 positions");
  EXPECT_EQ(parseError(withMaterial(R"("meshes": [{"material": "m", )" + tri +
                                    R"(, "indices": [0, 1, 2], "normals": [[0, 0, 1], [0, 0, 0], [0, 0, 1]]}])")),
            "scene.json: /meshes/0/normals/1: normal is zero");
  EXPECT_EQ(parseError(withMaterial(R"("meshes": [{"material": "m", "positions": [], "indices": []}])")),
            "scene.json: /meshes/0/positions: must not be empty");
  EXPECT_EQ(parseError(withMaterial(R"("meshes": [{"material": "m", )" + tri + R"(}])")),
            "scene.json: /meshes/0: missing required key \"indices\"");
  EXPECT_EQ(parseError(withMaterial(R"("meshes": [{"material": "m", "positions": [[0, 0, 0], [1, 0]],
      "indices": []}])")),
            "scene.json: /meshes/0/positions/1: expected an array of 3 numbers, got [1,0]");
}

// ---- transforms ---------------------------------------------------------------------------------

glm::mat4 meshTransform(const std::string& transform) {
  Scene s = parseOk(withMaterial(R"("meshes": [{"material": "m", "positions": [[0, 0, 0], [1, 0, 0], [0, 1, 0]],
      "indices": [0, 1, 2], "transform": )" + transform + "}]"));
  return s.instances.empty() ? glm::mat4(0.0f) : s.instances[0].objectToWorld;
}

TEST(JsonScene, TransformTranslateRotateScaleInGltfOrder) {
  const glm::mat4 m = meshTransform(
      R"({"translate": [1, 2, 3], "rotate": {"axis": [0, 0, 1], "angle": 90}, "scale": [2, 3, 4]})");
  // (1, 0, 0): scaled to (2, 0, 0), turned to (0, 2, 0), moved to (1, 4, 3).
  expectVec3(glm::vec3(m * glm::vec4(1, 0, 0, 1)), glm::vec3(1, 4, 3));
  expectVec3(glm::vec3(m * glm::vec4(0, 1, 0, 1)), glm::vec3(-2, 2, 3));  // (0,3,0) -> (-3,0,0)+t
  const glm::mat4 uniform = meshTransform(R"({"scale": 2})");
  expectVec3(glm::vec3(uniform * glm::vec4(1, 1, 1, 1)), glm::vec3(2, 2, 2));
  const glm::mat4 mirror = meshTransform(R"({"scale": [-1, 1, 1]})");
  EXPECT_LT(glm::determinant(glm::mat3(mirror)), 0.0f);
}

TEST(JsonScene, TransformQuaternionAndMatrix) {
  const float h = std::sqrt(0.5f);
  // 90 degrees about Y, (x, y, z, w) order; not normalised on purpose.
  std::ostringstream q;
  q << R"({"rotate": {"quaternion": [0, )" << 2 * h << ", 0, " << 2 * h << "]}}";
  const glm::mat4 r = meshTransform(q.str());
  expectVec3(glm::vec3(r * glm::vec4(1, 0, 0, 1)), glm::vec3(0, 0, -1));
  const glm::mat4 m = meshTransform(R"({"matrix": [2, 0, 0, 0, 0, 2, 0, 0, 0, 0, 2, 0, 5, 6, 7, 1]})");
  expectVec3(glm::vec3(m * glm::vec4(1, 1, 1, 1)), glm::vec3(7, 8, 9));  // column-major
}

TEST(JsonSceneErrors, TransformMessages) {
  auto error = [](const std::string& transform) {
    return parseError(withMaterial(R"("meshes": [{"material": "m", "positions": [[0, 0, 0], [1, 0, 0], [0, 1, 0]],
        "indices": [0, 1, 2], "transform": )" + transform + "}]"));
  };
  EXPECT_EQ(error(R"({"matrix": [1, 0, 0, 1, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]})"),
            "scene.json: /meshes/0/transform/matrix: is not affine (elements 3, 7, 11, 15 must be "
            "0, 0, 0, 1)");
  EXPECT_EQ(error(R"({"matrix": [1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]})"),
            "scene.json: /meshes/0/transform/matrix: is singular");
  EXPECT_EQ(error(R"({"matrix": [1, 0, 0]})"),
            "scene.json: /meshes/0/transform/matrix: expected an array of 16 numbers, got [1,0,0]");
  EXPECT_EQ(error(R"({"matrix": [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1], "scale": 2})"),
            "scene.json: /meshes/0/transform/scale: unknown key (allowed: matrix)");
  EXPECT_EQ(error(R"({"scale": [1, 0, 1]})"),
            "scene.json: /meshes/0/transform/scale: expected a non-zero number or an array of 3 "
            "non-zero numbers, got [1,0,1]");
  EXPECT_EQ(error(R"({"rotate": {"axis": [0, 1, 0]}})"),
            "scene.json: /meshes/0/transform/rotate: missing required key \"angle\"");
  EXPECT_EQ(error(R"({"rotate": {"quaternion": [0, 0, 0, 0]}})"),
            "scene.json: /meshes/0/transform/rotate/quaternion: quaternion must not be zero");
  EXPECT_EQ(error(R"({"rotate": {"axis": [0, 1, 0], "degrees": 3}})"),
            "scene.json: /meshes/0/transform/rotate/degrees: unknown key (allowed: axis, angle)");
  EXPECT_EQ(error(R"({"translation": [0, 1, 0]})"),
            "scene.json: /meshes/0/transform/translation: unknown key (allowed: translate, rotate, "
            "scale, matrix)");
}

// ---- gltf includes ------------------------------------------------------------------------------

TEST(JsonScene, GltfIncludeRelativeToTheSceneFileUnderTransform) {
  auto gltfPath = test::writeGltf("tri.gltf", test::triangleGltf());
  auto scenePath = test::writeTextFile("scene.json", withMaterial(R"("spheres": [{"center": [0, 0, 0], "radius": 1, "material": "m"}],
      "gltf": [{"file": "tri.gltf", "transform": {"translate": [0, 0, 7]}}])"));
  Result<Scene> loaded = loadJsonScene(scenePath);
  ASSERT_TRUE(loaded.ok()) << loaded.error().message;
  const Scene& s = loaded.value();
  EXPECT_EQ(s.source, scenePath.string());
  ASSERT_EQ(s.materials.size(), 2u);  // the scene's "m", then the glTF's "Plain"
  EXPECT_EQ(s.materialNames[1], "Plain");
  ASSERT_EQ(s.meshes.size(), 1u);
  EXPECT_EQ(s.meshes[0].material, 1u);
  ASSERT_EQ(s.instances.size(), 1u);
  expectVec3(glm::vec3(s.instances[0].objectToWorld * glm::vec4(1, 0, 0, 1)), glm::vec3(1, 0, 7));
  EXPECT_EQ(s.spheres[0].material, 0u);
  // An absolute path works too.
  Scene abs = parseOk(R"({"gltf": [{"file": ")" + gltfPath.string() + R"("}]})");
  EXPECT_EQ(abs.meshes.size(), 1u);
}

TEST(JsonSceneErrors, GltfIncludeMessages) {
  auto dir = test::outputDir(test::currentTestName());
  EXPECT_EQ(parseError(R"({"gltf": [{"file": "absent.gltf"}]})", dir),
            "scene.json: /gltf/0/file: " + (dir / "absent.gltf").string() + ": file not found");
  test::writeGltf("bad.gltf", test::triangleGltf({0, 0, 0, 1, 0, 0, 0, 1, 0}, {0, 1, 9}));
  EXPECT_EQ(parseError(R"({"gltf": [{"file": "bad.gltf"}]})", dir),
            "scene.json: /gltf/0/file: bad.gltf: mesh 'Tri' (0) primitive 0: index 9 at position 2 "
            "is out of range (3 vertices)");
  EXPECT_EQ(parseError(R"({"gltf": [{"path": "bad.gltf"}]})", dir),
            "scene.json: /gltf/0/path: unknown key (allowed: file, transform, velocity, motion)");
  EXPECT_EQ(parseError(R"({"gltf": [{"file": 3}]})", dir),
            "scene.json: /gltf/0/file: expected a string, got 3");
}

// ---- files --------------------------------------------------------------------------------------

TEST(JsonSceneErrors, MissingFile) {
  auto path = test::outputDir(test::currentTestName()) / "absent.json";
  Result<Scene> s = loadJsonScene(path);
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.error().message, path.string() + ": file not found");
}

TEST(JsonSceneErrors, FileErrorsUseTheFileName) {
  auto path = test::writeTextFile("typo.json", R"({"spheres": [{"center": [0, 0, 0], "radius": -1, "material": "x"}]})");
  Result<Scene> s = loadJsonScene(path);
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.error().message, "typo.json: /spheres/0/radius: expected a positive number, got -1");
}

TEST(JsonScene, RepositoryLambertPlane) {
  Result<Scene> loaded = loadJsonScene(test::sourceDir() / "scenes/lambert_plane.json");
  ASSERT_TRUE(loaded.ok()) << loaded.error().message;
  const Scene& s = loaded.value();
  EXPECT_TRUE(s.hasCamera);
  ASSERT_EQ(s.lights.size(), 1u);
  EXPECT_EQ(s.lights[0].flags, gpu::LIGHT_INVERSE_SQUARE);
  ASSERT_EQ(s.materials.size(), 1u);
  EXPECT_EQ(s.materials[0].flags, gpu::MATERIAL_NORMALIZED);
  expectVec3(s.materials[0].specular, glm::vec3(0.0f));
  EXPECT_EQ(triangleCount(s), 2u);
  EXPECT_TRUE(s.spheres.empty());
  EXPECT_EQ(s.ambient, glm::vec3(0.0f));
}

TEST(JsonScene, RepositoryGlassAndMirror) {
  Result<Scene> loaded = loadJsonScene(test::sourceDir() / "scenes/glass_and_mirror.json");
  ASSERT_TRUE(loaded.ok()) << loaded.error().message;
  const Scene& s = loaded.value();
  EXPECT_TRUE(s.hasCamera);
  EXPECT_EQ(s.spheres.size(), 3u);
  EXPECT_EQ(triangleCount(s), 2u);
  for (const Material& m : s.materials) EXPECT_EQ(m.flags, 0u);  // classic Whitted throughout
  for (const Light& l : s.lights) EXPECT_EQ(l.flags, 0u);
}

// The example of scenes/FORMAT.md parses, with a stand-in for the glTF file it names.
TEST(JsonScene, FormatDocumentationExampleParses) {
  std::ifstream doc(test::sourceDir() / "scenes/FORMAT.md");
  std::stringstream text;
  text << doc.rdbuf();
  const std::string md = text.str();
  const size_t start = md.find("```json\n");
  ASSERT_NE(start, std::string::npos);
  const size_t end = md.find("```", start + 8);
  ASSERT_NE(end, std::string::npos);
  const std::string example = md.substr(start + 8, end - start - 8);
  auto dir = test::outputDir(test::currentTestName());
  std::filesystem::create_directories(dir / "models");
  std::ofstream(dir / "models/box.gltf") << test::triangleGltf().dump();
  Scene s = parseOk(example, dir);
  EXPECT_TRUE(s.hasCamera);
  EXPECT_EQ(s.lights.size(), 7u);  // four punctual, three area lights
  EXPECT_EQ(s.spheres.size(), 2u);
  EXPECT_EQ(s.cones.size(), 1u);
  EXPECT_EQ(s.meshes.size(), 5u);     // with the visible rectangle light's face and back
  EXPECT_EQ(s.materials.size(), 9u);  // six named, the glTF's, the rectangle light's two
  EXPECT_EQ(s.settings.width, 800u);
}

}  // namespace
}  // namespace curtain
