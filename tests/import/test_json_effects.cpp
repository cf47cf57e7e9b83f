// The Curtain JSON format's distribution-effect fields (scenes/FORMAT.md): rectangle, disk and
// sphere area lights with their optional visible surface, and "velocity" and "motion" on spheres,
// meshes and glTF includes. Every field's value and every malformed input's exact message.
#include <gtest/gtest.h>

#include <cmath>

#include "core/import/json_area_lights.h"
#include "core/import/json_scene.h"
#include "core/motion.h"
#include "core/scene_loader.h"
#include "import/import_test_files.h"
#include "support/test_support.h"

namespace curtain {
namespace {

constexpr float kTol = 1e-5f;

void expectVec3(glm::vec3 actual, glm::vec3 expected, float tol = kTol) {
  EXPECT_NEAR(actual.x, expected.x, tol) << "x";
  EXPECT_NEAR(actual.y, expected.y, tol) << "y";
  EXPECT_NEAR(actual.z, expected.z, tol) << "z";
}

Scene parseOk(const std::string& text) {
  Result<Scene> scene = parseJsonScene(text, "scene.json", ".");
  EXPECT_TRUE(scene.ok()) << (scene.ok() ? "" : scene.error().message);
  return scene.ok() ? std::move(scene.value()) : Scene{};
}

std::string parseError(const std::string& text) {
  Result<Scene> scene = parseJsonScene(text, "scene.json", ".");
  EXPECT_FALSE(scene.ok());
  return scene.ok() ? std::string() : scene.error().message;
}

std::string lights(const std::string& list) { return R"({"lights": [)" + list + "]}"; }

// Through loadScene, as `curtain render` loads it (emissive triangles become lights there).
Scene loadThroughLoader(const std::string& text) {
  Result<Scene> r = loadScene(test::writeTextFile("scene.json", text));
  EXPECT_TRUE(r.ok()) << (r.ok() ? "" : r.error().message);
  return r.ok() ? std::move(r).value() : Scene{};
}

glm::vec3 geometricNormal(const Mesh& m, size_t triangle) {
  const glm::vec3 a = m.positions[m.indices[3 * triangle]], b = m.positions[m.indices[3 * triangle + 1]],
                  c = m.positions[m.indices[3 * triangle + 2]];
  return glm::normalize(glm::cross(b - a, c - a));
}

// ---- area lights --------------------------------------------------------------------------------

TEST(JsonAreaLights, RectangleAllFields) {
  Scene s = parseOk(lights(R"({"type": "rectangle", "position": [0, 2, 0], "edgeU": [2, 0, 0],
      "edgeV": [0, 0, 1], "radiance": [4, 5, 6], "visible": false})"));
  ASSERT_EQ(s.lights.size(), 1u);
  const Light& l = s.lights[0];
  EXPECT_EQ(l.type, gpu::LIGHT_RECTANGLE);
  expectVec3(l.position, glm::vec3(0, 2, 0));  // the centre
  expectVec3(l.edgeU, glm::vec3(2, 0, 0));
  expectVec3(l.edgeV, glm::vec3(0, 0, 1));
  expectVec3(l.direction, glm::vec3(0, -1, 0));  // normalize(edgeU x edgeV): the emitting side
  expectVec3(l.intensity, glm::vec3(4, 5, 6));
  EXPECT_EQ(l.flags, 0u);
  EXPECT_TRUE(s.meshes.empty());  // not visible: no geometry, no extra material
  EXPECT_TRUE(s.materials.empty());
}

TEST(JsonAreaLights, DiskAllFields) {
  Scene s = parseOk(lights(R"({"type": "disk", "position": [1, 3, 0], "direction": [0, -2, 0],
      "radius": 0.5, "radiance": 7})"));
  ASSERT_EQ(s.lights.size(), 1u);
  const Light& l = s.lights[0];
  EXPECT_EQ(l.type, gpu::LIGHT_DISK);
  expectVec3(l.position, glm::vec3(1, 3, 0));
  expectVec3(l.direction, glm::vec3(0, -1, 0));  // normalised
  EXPECT_FLOAT_EQ(l.radius, 0.5f);
  expectVec3(l.intensity, glm::vec3(7.0f));
  EXPECT_EQ(l.flags, 0u);
}

TEST(JsonAreaLights, SphereAllFieldsAndDefaultRadiance) {
  Scene s = parseOk(lights(R"({"type": "sphere", "position": [0, 4, 1], "radius": 0.25})"));
  ASSERT_EQ(s.lights.size(), 1u);
  const Light& l = s.lights[0];
  EXPECT_EQ(l.type, gpu::LIGHT_SPHERE);
  expectVec3(l.position, glm::vec3(0, 4, 1));
  EXPECT_FLOAT_EQ(l.radius, 0.25f);
  expectVec3(l.intensity, glm::vec3(1.0f));  // the default radiance
  EXPECT_TRUE(s.spheres.empty());
}

TEST(JsonAreaLightErrors, Messages) {
  EXPECT_EQ(parseError(lights(R"({"type": "rectangle", "position": [0, 0, 0], "edgeU": [1, 0, 0]})")),
            "scene.json: /lights/0: missing required key \"edgeV\"");
  EXPECT_EQ(parseError(lights(R"({"type": "rectangle", "position": [0, 0, 0], "edgeU": [1, 0, 0],
      "edgeV": [2, 0, 0]})")),
            "scene.json: /lights/0: edgeU and edgeV are parallel (or zero): the rectangle has no area");
  EXPECT_EQ(parseError(lights(R"({"type": "rectangle", "centre": [0, 0, 0]})")),
            "scene.json: /lights/0/centre: unknown key (allowed: type, position, edgeU, edgeV, "
            "radiance, visible)");
  EXPECT_EQ(parseError(lights(R"({"type": "disk", "position": [0, 0, 0], "direction": [0, -1, 0],
      "radius": 0})")),
            "scene.json: /lights/0/radius: expected a positive number, got 0");
  EXPECT_EQ(parseError(lights(R"({"type": "disk", "position": [0, 0, 0], "direction": [0, 0, 0],
      "radius": 1})")),
            "scene.json: /lights/0/direction: direction must not be zero");
  EXPECT_EQ(parseError(lights(R"({"type": "disk", "position": [0, 0, 0], "radius": 1})")),
            "scene.json: /lights/0: missing required key \"direction\"");
  EXPECT_EQ(parseError(lights(R"({"type": "disk", "position": [0, 0, 0], "direction": [0, 1, 0],
      "radius": 1, "intensity": 3})")),
            "scene.json: /lights/0/intensity: unknown key (allowed: type, position, direction, "
            "radius, radiance, visible)");
  EXPECT_EQ(parseError(lights(R"({"type": "sphere", "position": [0, 0, 0]})")),
            "scene.json: /lights/0: missing required key \"radius\"");
  EXPECT_EQ(parseError(lights(R"({"type": "sphere", "position": [0, 0, 0], "radius": 1,
      "edgeU": [1, 0, 0]})")),
            "scene.json: /lights/0/edgeU: unknown key (allowed: type, position, radius, radiance, "
            "visible)");
  EXPECT_EQ(parseError(lights(R"({"type": "sphere", "position": [0, 0, 0], "radius": 1,
      "radiance": -1})")),
            "scene.json: /lights/0/radiance: expected a non-negative number or an array of 3 "
            "non-negative numbers, got -1");
  EXPECT_EQ(parseError(lights(R"({"type": "sphere", "position": [0, 0, 0], "radius": 1,
      "visible": "yes"})")),
            "scene.json: /lights/0/visible: expected true or false, got \"yes\"");
}

// ---- visible surfaces -----------------------------------------------------------------------------

TEST(JsonAreaLights, VisibleRectangleIsTwoEmissiveTrianglesFacingItsSide) {
  Scene s = parseOk(lights(R"({"type": "rectangle", "position": [0, 2, 0], "edgeU": [2, 0, 0],
      "edgeV": [0, 0, 1], "radiance": [4, 5, 6], "visible": true})"));
  ASSERT_EQ(s.lights.size(), 1u);
  ASSERT_EQ(s.meshes.size(), 2u);  // the emitting face and its black back
  ASSERT_EQ(s.instances.size(), 2u);
  const Mesh& m = s.meshes[0];
  EXPECT_TRUE(m.lightSurface);
  EXPECT_EQ(m.name, "light /lights/0");
  ASSERT_EQ(m.indices.size(), 6u);
  for (size_t t = 0; t < 2; ++t) expectVec3(geometricNormal(m, t), glm::vec3(0, -1, 0));
  for (glm::vec3 p : m.positions) {
    EXPECT_FLOAT_EQ(p.y, 2.0f);
    EXPECT_FLOAT_EQ(std::abs(p.x), 1.0f);  // centre +- edgeU / 2
    EXPECT_FLOAT_EQ(std::abs(p.z), 0.5f);  // centre +- edgeV / 2
  }
  ASSERT_EQ(s.materials.size(), 2u);
  EXPECT_EQ(s.materialNames[0], "light /lights/0");
  EXPECT_EQ(s.materials[0].emission, glm::vec3(4, 5, 6));
  EXPECT_EQ(s.materials[0].diffuse, glm::vec3(0.0f));
  EXPECT_EQ(m.material, 0u);
  // The back: the rectangle 2% larger, 1e-3 of its size (2) behind, facing the other way, black.
  const Mesh& back = s.meshes[1];
  EXPECT_TRUE(back.lightSurface);
  EXPECT_EQ(back.name, "light /lights/0 back");
  for (size_t t = 0; t < 2; ++t) expectVec3(geometricNormal(back, t), glm::vec3(0, 1, 0));
  for (glm::vec3 p : back.positions) {
    EXPECT_FLOAT_EQ(p.y, 2.0f + kLightBackOffset * 2.0f);
    EXPECT_FLOAT_EQ(std::abs(p.x), 1.0f + kLightBackMargin);
    EXPECT_FLOAT_EQ(std::abs(p.z), 0.5f * (1.0f + kLightBackMargin));
  }
  EXPECT_EQ(s.materialNames[back.material], "light /lights/0 back");
  EXPECT_EQ(s.materials[back.material].emission, glm::vec3(0.0f));
  EXPECT_EQ(s.materials[back.material].diffuse, glm::vec3(0.0f));
}

TEST(JsonAreaLights, VisibleDiskIsAFanOnTheDisk) {
  Scene s = parseOk(lights(R"({"type": "disk", "position": [1, 3, 0], "direction": [1, 1, 0],
      "radius": 0.5, "visible": true})"));
  ASSERT_EQ(s.meshes.size(), 2u);  // the fan and its black back
  const Mesh& m = s.meshes[0];
  EXPECT_TRUE(m.lightSurface);
  EXPECT_TRUE(s.meshes[1].lightSurface);
  ASSERT_EQ(m.indices.size(), 3u * kDiskLightSegments);
  const glm::vec3 n = glm::normalize(glm::vec3(1, 1, 0));
  for (size_t t = 0; t < kDiskLightSegments; ++t) {
    expectVec3(geometricNormal(m, t), n);
    expectVec3(geometricNormal(s.meshes[1], t), -n);
  }
  expectVec3(m.positions[0], glm::vec3(1, 3, 0));
  for (size_t i = 1; i < m.positions.size(); ++i) {
    EXPECT_NEAR(glm::length(m.positions[i] - glm::vec3(1, 3, 0)), 0.5f, kTol);
    EXPECT_NEAR(glm::dot(m.positions[i] - glm::vec3(1, 3, 0), n), 0.0f, kTol);
  }
  EXPECT_EQ(s.materials[0].emission, glm::vec3(1.0f));
}

TEST(JsonAreaLights, VisibleSphereIsAnEmissiveAnalyticSphere) {
  Scene s = parseOk(lights(R"({"type": "sphere", "position": [0, 4, 1], "radius": 0.25,
      "radiance": 9, "visible": true})"));
  ASSERT_EQ(s.spheres.size(), 1u);
  expectVec3(s.spheres[0].center, glm::vec3(0, 4, 1));
  EXPECT_FLOAT_EQ(s.spheres[0].radius, 0.25f);
  ASSERT_EQ(s.materials.size(), 1u);
  EXPECT_EQ(s.materials[s.spheres[0].material].emission, glm::vec3(9.0f));
  EXPECT_TRUE(s.meshes.empty());
}

TEST(JsonAreaLights, VisibleSurfacesAreNotLightsTwice) {
  // loadScene turns emissive triangles into lights, but not a visible light's own surface; an
  // ordinary emissive mesh beside it still becomes two triangle lights.
  Scene s = loadThroughLoader(R"({"materials": {"glow": {"emission": 2}},
      "lights": [
        {"type": "rectangle", "position": [0, 2, 0], "edgeU": [1, 0, 0], "edgeV": [0, 0, 1], "visible": true},
        {"type": "disk", "position": [0, 3, 0], "direction": [0, -1, 0], "radius": 1, "visible": true},
        {"type": "sphere", "position": [0, 5, 0], "radius": 1, "visible": true}],
      "meshes": [{"material": "glow", "positions": [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0]],
                  "indices": [0, 1, 2, 0, 2, 3]}]})");
  ASSERT_EQ(s.lights.size(), 5u);
  EXPECT_EQ(s.lights[0].type, gpu::LIGHT_RECTANGLE);
  EXPECT_EQ(s.lights[1].type, gpu::LIGHT_DISK);
  EXPECT_EQ(s.lights[2].type, gpu::LIGHT_SPHERE);
  EXPECT_EQ(s.lights[3].type, gpu::LIGHT_TRIANGLE);
  EXPECT_EQ(s.lights[4].type, gpu::LIGHT_TRIANGLE);
  EXPECT_EQ(s.meshes.size(), 5u);  // rectangle and disk fan with their backs, the glowing quad
  EXPECT_EQ(s.spheres.size(), 1u);
}

// ---- motion -------------------------------------------------------------------------------------

const char* kShutter = R"("camera": {"position": [0, 0, 5], "lookAt": [0, 0, 0], "shutter": [0, 1]})";

TEST(JsonMotion, SphereAndMeshVelocity) {
  Scene s = parseOk(std::string("{") + kShutter + R"(, "materials": {"m": {"kd": 1}},
      "spheres": [{"center": [0, 0, 0], "radius": 1, "material": "m", "velocity": [1, 2, 3]},
                  {"center": [0, 0, 0], "radius": 1, "material": "m"}],
      "meshes": [{"material": "m", "positions": [[0, 0, 0], [1, 0, 0], [0, 1, 0]],
                  "indices": [0, 1, 2], "velocity": [0, -1, 0]},
                 {"material": "m", "positions": [[0, 0, 0], [1, 0, 0], [0, 1, 0]],
                  "indices": [0, 1, 2]}]})");
  ASSERT_EQ(s.spheres.size(), 2u);
  expectVec3(s.spheres[0].velocity, glm::vec3(1, 2, 3));
  expectVec3(s.spheres[1].velocity, glm::vec3(0.0f));  // the default: still
  ASSERT_EQ(s.instances.size(), 2u);
  expectVec3(s.instances[0].velocity, glm::vec3(0, -1, 0));
  expectVec3(s.instances[1].velocity, glm::vec3(0.0f));
  EXPECT_TRUE(hasMotion(s));
  EXPECT_TRUE(s.warnings.empty());
}

TEST(JsonMotion, GltfIncludeMovesAsOneBody) {
  test::writeGltf("tri.gltf", test::triangleGltf());
  Result<Scene> r = loadJsonScene(test::writeTextFile("scene.json", std::string("{") + kShutter +
      R"(, "gltf": [{"file": "tri.gltf", "velocity": [0.5, 0, 0]}]})"));
  ASSERT_TRUE(r.ok()) << r.error().message;
  ASSERT_EQ(r.value().instances.size(), 1u);
  expectVec3(r.value().instances[0].velocity, glm::vec3(0.5f, 0, 0));
}

TEST(JsonMotion, VelocityWithoutShutterWarns) {
  Scene s = parseOk(R"({"materials": {"m": {"kd": 1}},
      "spheres": [{"center": [0, 0, 0], "radius": 1, "material": "m", "velocity": [1, 0, 0]}]})");
  EXPECT_FALSE(hasMotion(s));
  ASSERT_EQ(s.warnings.size(), 1u);
  EXPECT_EQ(s.warnings[0], "scene.json: objects have a \"velocity\" or \"motion\" but the camera's "
                           "shutter interval is empty, so nothing is blurred (give \"shutter\": "
                           "[open, close])");
  // A zero velocity is no motion and no warning.
  EXPECT_TRUE(parseOk(R"({"materials": {"m": {"kd": 1}}, "spheres": [{"center": [0, 0, 0],
      "radius": 1, "material": "m", "velocity": [0, 0, 0]}]})").warnings.empty());
}

constexpr double kPi = 3.14159265358979;

std::string meshWithMotion(const std::string& motion, const std::string& extra = "") {
  return std::string("{") + kShutter + R"(, "materials": {"m": {"kd": 1}},
      "meshes": [{"material": "m", "positions": [[0, 0, 0], [1, 0, 0], [0, 1, 0]],
                  "indices": [0, 1, 2], "motion": )" + motion + extra + "}]}";
}

TEST(JsonMotion, MeshTurnsWithSlerpedRotationSampledIntoKeys) {
  // A quarter turn about +Y while moving up by 2 and growing to twice the size, on top of the
  // mesh's own transform (a shift of 1 along x).
  Scene s = parseOk(meshWithMotion(R"({"open": {"translate": [0, 0, 0]},
      "close": {"translate": [0, 2, 0], "rotate": {"axis": [0, 1, 0], "angle": 90}, "scale": 2}})",
                                   R"(, "transform": {"translate": [1, 0, 0]})"));
  ASSERT_EQ(s.instances.size(), 1u);
  const std::vector<glm::mat4>& keys = s.instances[0].motionKeys;
  ASSERT_EQ(keys.size(), 19u);  // 18 segments: the chord rule for a quarter turn
  EXPECT_TRUE(hasMotion(s));
  for (size_t k = 0; k < keys.size(); ++k) {
    // pbrt's AnimatedTransform at u = k / 18: T(0, 2u, 0) R_y(u pi/2) S(1 + u), applied to the
    // transformed vertex (1, 0, 0) + (1, 0, 0) = (2, 0, 0).
    const double u = double(k) / 18.0, a = u * kPi / 2.0, r = 2.0 * (1.0 + u);
    expectVec3(glm::vec3(keys[k] * glm::vec4(1, 0, 0, 1)),
               glm::vec3(float(r * std::cos(a)), float(2.0 * u), float(-r * std::sin(a))));
  }
  // "segments" overrides the rule; a translation alone needs one.
  EXPECT_EQ(parseOk(meshWithMotion(R"({"close": {"rotate": {"axis": [0, 1, 0], "angle": 90}},
      "segments": 4})")).instances[0].motionKeys.size(), 5u);
  EXPECT_EQ(parseOk(meshWithMotion(R"({"close": {"translate": [3, 0, 0]}})")).instances[0].motionKeys.size(),
            2u);
}

TEST(JsonMotion, SphereMotionMovesItsCentreAndScalesItsRadius) {
  Scene s = parseOk(std::string("{") + kShutter + R"(, "materials": {"m": {"kd": 1}},
      "spheres": [{"center": [1, 0, 0], "radius": 0.5, "material": "m",
                   "motion": {"close": {"rotate": {"axis": [0, 0, 1], "angle": 90}, "scale": 3},
                              "segments": 2}}]})");
  ASSERT_EQ(s.spheres.size(), 1u);
  const std::vector<SphereKey>& keys = s.spheres[0].motionKeys;
  ASSERT_EQ(keys.size(), 3u);
  expectVec3(keys[0].center, glm::vec3(1, 0, 0));
  EXPECT_NEAR(keys[0].radius, 0.5f, kTol);
  // Halfway: 45 degrees about +Z and a scale of 2.
  expectVec3(keys[1].center, glm::vec3(float(2 * std::cos(kPi / 4)), float(2 * std::sin(kPi / 4)), 0));
  EXPECT_NEAR(keys[1].radius, 1.0f, kTol);
  expectVec3(keys[2].center, glm::vec3(0, 3, 0));
  EXPECT_NEAR(keys[2].radius, 1.5f, kTol);
}

TEST(JsonMotion, GltfIncludeMotionComposesWithItsFile) {
  test::writeGltf("tri.gltf", test::triangleGltf());
  Result<Scene> r = loadJsonScene(test::writeTextFile("scene.json", std::string("{") + kShutter +
      R"(, "gltf": [{"file": "tri.gltf", "transform": {"translate": [1, 0, 0]},
                     "motion": {"close": {"translate": [0, 0, 4]}, "segments": 2}}]})"));
  ASSERT_TRUE(r.ok()) << r.error().message;
  ASSERT_EQ(r.value().instances.size(), 1u);
  const std::vector<glm::mat4>& keys = r.value().instances[0].motionKeys;
  ASSERT_EQ(keys.size(), 3u);
  expectVec3(glm::vec3(keys[1] * glm::vec4(0, 1, 0, 1)), glm::vec3(1, 1, 2));
}

TEST(JsonMotion, MotionWithoutShutterTakesTheOpenPose) {
  Scene s = parseOk(R"({"materials": {"m": {"kd": 1}}, "meshes": [{"material": "m",
      "positions": [[0, 0, 0], [1, 0, 0], [0, 1, 0]], "indices": [0, 1, 2],
      "motion": {"open": {"translate": [0, 5, 0]}, "close": {"translate": [9, 9, 9]}}}]})");
  EXPECT_FALSE(hasMotion(s));
  ASSERT_EQ(s.warnings.size(), 1u);
  const std::vector<glm::dmat4> keys = instanceMotionKeys(s.camera, s.instances[0]);
  ASSERT_EQ(keys.size(), 1u);
  expectVec3(glm::vec3(keys[0] * glm::dvec4(1, 0, 0, 1)), glm::vec3(1, 5, 0));
}

TEST(JsonMotionErrors, MotionMessages) {
  EXPECT_EQ(parseError(meshWithMotion(R"({"open": {"matrix": [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]}})")),
            "scene.json: /meshes/0/motion/open/matrix: a motion key takes translate, rotate and "
            "scale, not a matrix");
  EXPECT_EQ(parseError(meshWithMotion(R"({"start": {}})")),
            "scene.json: /meshes/0/motion/start: unknown key (allowed: open, close, segments)");
  EXPECT_EQ(parseError(meshWithMotion(R"({"close": {"rotate": {"axis": [0, 0, 0], "angle": 9}}})")),
            "scene.json: /meshes/0/motion/close/rotate/axis: direction must not be zero");
  EXPECT_EQ(parseError(meshWithMotion(R"({"segments": 65})")),
            "scene.json: /meshes/0/motion/segments: expected an integer from 1 to 64, got 65");
  EXPECT_EQ(parseError(meshWithMotion("[1, 2]")),
            "scene.json: /meshes/0/motion: expected an object, got [1,2]");
  EXPECT_EQ(parseError(std::string("{") + kShutter + R"(, "materials": {"m": {"kd": 1}},
      "spheres": [{"center": [0, 0, 0], "radius": 1, "material": "m",
                   "motion": {"close": {"scale": [1, 2, 1]}}}]})"),
            "scene.json: /spheres/0/motion/close/scale: a sphere's motion must scale uniformly, "
            "got [1,2,1]");
}

TEST(JsonMotionErrors, Messages) {
  EXPECT_EQ(parseError(R"({"materials": {"m": {"kd": 1}}, "spheres": [{"center": [0, 0, 0],
      "radius": 1, "material": "m", "velocity": 1}]})"),
            "scene.json: /spheres/0/velocity: expected an array of 3 numbers, got 1");
  EXPECT_EQ(parseError(R"({"materials": {"m": {"kd": 1}}, "meshes": [{"material": "m",
      "positions": [[0, 0, 0], [1, 0, 0], [0, 1, 0]], "indices": [0, 1, 2], "velocity": [0, "a", 0]}]})"),
            "scene.json: /meshes/0/velocity/1: expected a number, got \"a\"");
  EXPECT_EQ(parseError(R"({"gltf": [{"file": "x.gltf", "velocity": [1, 2]}]})"),
            "scene.json: /gltf/0/velocity: expected an array of 3 numbers, got [1,2]");
}

}  // namespace
}  // namespace curtain
