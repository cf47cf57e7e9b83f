// glTF node animation sampled over the shutter (host/core/import/gltf_animation.h): LINEAR, STEP
// and CUBICSPLINE samplers against hand-computed values, the motion keys the importer makes from
// them, and the exact messages for malformed animations. The files are written here (no shared
// sample model is animated).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/import/gltf_animation.h"
#include "core/import/gltf_importer.h"
#include "import/import_test_files.h"

namespace curtain {
namespace {

using nlohmann::json;
constexpr double kPi = std::numbers::pi;

struct TestSampler {
  std::string path;           // channel target path
  std::string interpolation;  // LINEAR, STEP, CUBICSPLINE
  std::vector<float> times;
  std::vector<float> values;
  int node = 0;
};

// The one-triangle file (positions (0,0,0) (1,0,0) (0,1,0)) with one animation whose channel i
// uses sampler i; accessors 2 + 2 i (times) and 3 + 2 i (values).
json animatedTriangle(const std::vector<TestSampler>& samplers) {
  json g = test::triangleGltf();
  std::vector<uint8_t> bytes;
  test::appendBytes(bytes, std::vector<float>{0, 0, 0, 1, 0, 0, 0, 1, 0});
  test::appendBytes(bytes, std::vector<uint16_t>{0, 1, 2});
  json channels = json::array(), jsonSamplers = json::array();
  for (size_t i = 0; i < samplers.size(); ++i) {
    const TestSampler& s = samplers[i];
    const int width = s.path == "rotation" ? 4 : 3;
    for (const std::vector<float>* data : {&s.times, &s.values}) {
      const size_t offset = bytes.size();
      test::appendBytes(bytes, *data);
      g["bufferViews"].push_back({{"buffer", 0}, {"byteOffset", offset}, {"byteLength", data->size() * 4}});
      const bool times = data == &s.times;
      g["accessors"].push_back({{"bufferView", g["bufferViews"].size() - 1}, {"componentType", 5126},
                                {"count", times ? data->size() : data->size() / size_t(width)},
                                {"type", times ? "SCALAR" : width == 4 ? "VEC4" : "VEC3"}});
    }
    jsonSamplers.push_back({{"input", 2 + 2 * i}, {"output", 3 + 2 * i}, {"interpolation", s.interpolation}});
    channels.push_back({{"sampler", i}, {"target", {{"node", s.node}, {"path", s.path}}}});
  }
  g["buffers"][0] = {{"byteLength", bytes.size()},
                     {"uri", "data:application/octet-stream;base64," + test::base64(bytes)}};
  g["animations"] = {{{"channels", channels}, {"samplers", jsonSamplers}}};
  return g;
}

// A quarter turn about +Y from t = 0 to t = 1: quaternions (x, y, z, w).
TestSampler quarterTurn(const std::string& interpolation = "LINEAR") {
  const float h = float(std::sqrt(0.5));
  return {"rotation", interpolation, {0.0f, 1.0f}, {0, 0, 0, 1, 0, h, 0, h}};
}

Result<GltfAnimation> readAnimation(const json& g, std::vector<std::string>& warnings) {
  tinygltf::TinyGLTF loader;
  tinygltf::Model model;
  std::string err, warn;
  const std::string text = g.dump();
  EXPECT_TRUE(loader.LoadASCIIFromString(&model, &err, &warn, text.c_str(),
                                         static_cast<unsigned int>(text.size()), ""))
      << err;
  return GltfAnimation::read(model, "t.gltf", warnings);
}

// The node-0 translation of `g`'s animation at time t.
glm::dvec3 translationAt(const json& g, double t) {
  std::vector<std::string> warnings;
  Result<GltfAnimation> a = readAnimation(g, warnings);
  EXPECT_TRUE(a.ok()) << (a.ok() ? "" : a.error().message);
  if (!a.ok()) return glm::dvec3(NAN);
  tinygltf::Node node;
  return a->localAt(node, 0, t).translation;
}

void expectNear(glm::dvec3 a, glm::dvec3 b, double tol = 1e-6) {
  EXPECT_NEAR(a.x, b.x, tol);
  EXPECT_NEAR(a.y, b.y, tol);
  EXPECT_NEAR(a.z, b.z, tol);
}

// Imports `g` into a scene whose shutter is [open, close].
Scene importWithShutter(const json& g, float open, float close) {
  Scene scene;
  scene.materials.push_back(makeDiffuseMaterial(glm::vec3(0.5f), true));
  scene.camera.shutterOpen = open;
  scene.camera.shutterClose = close;
  Status s = appendGltf(scene, test::writeGltf("anim.gltf", g), glm::mat4(1.0f));
  EXPECT_TRUE(s.ok()) << (s.ok() ? "" : s.error().message);
  return scene;
}

TEST(GltfAnimation, LinearRotationBecomesKeysOverTheShutter) {
  Scene scene = importWithShutter(animatedTriangle({quarterTurn()}), 0.0f, 1.0f);
  ASSERT_EQ(scene.instances.size(), 1u);
  const std::vector<glm::mat4>& keys = scene.instances[0].motionKeys;
  ASSERT_EQ(keys.size(), 19u);  // a quarter turn needs 18 segments (core/motion.h)
  for (size_t k = 0; k < keys.size(); ++k) {
    // Vertex (1, 0, 0) turned by theta about +Y is (cos theta, 0, -sin theta).
    const double theta = 0.5 * kPi * double(k) / 18.0;
    expectNear(glm::dvec3(keys[k] * glm::vec4(1, 0, 0, 1)), {std::cos(theta), 0.0, -std::sin(theta)});
  }
  EXPECT_TRUE(hasMotion(scene));
  // Half the shutter: the angle from pi/8 to 3 pi/8, a quarter of the turn (9 segments).
  Scene half = importWithShutter(animatedTriangle({quarterTurn()}), 0.25f, 0.75f);
  ASSERT_EQ(half.instances[0].motionKeys.size(), 10u);
  expectNear(glm::dvec3(half.instances[0].motionKeys.front() * glm::vec4(1, 0, 0, 1)),
             {std::cos(kPi / 8), 0.0, -std::sin(kPi / 8)});
  expectNear(glm::dvec3(half.instances[0].motionKeys.back() * glm::vec4(1, 0, 0, 1)),
             {std::cos(3 * kPi / 8), 0.0, -std::sin(3 * kPi / 8)});
}

TEST(GltfAnimation, EmptyShutterTakesThePoseAtItsOpenTime) {
  Scene scene = importWithShutter(animatedTriangle({quarterTurn()}), 0.5f, 0.5f);
  ASSERT_EQ(scene.instances.size(), 1u);
  EXPECT_TRUE(scene.instances[0].motionKeys.empty());
  expectNear(glm::dvec3(scene.instances[0].objectToWorld * glm::vec4(1, 0, 0, 1)),
             {std::cos(kPi / 4), 0.0, -std::sin(kPi / 4)});
  // Outside the key times a sampler holds its end values: after t = 1 the turn is complete.
  Scene late = importWithShutter(animatedTriangle({quarterTurn()}), 3.0f, 4.0f);
  EXPECT_TRUE(late.instances[0].motionKeys.empty());
  expectNear(glm::dvec3(late.instances[0].objectToWorld * glm::vec4(1, 0, 0, 1)), {0.0, 0.0, -1.0});
}

TEST(GltfAnimation, LinearStepAndCubicSplineValues) {
  // LINEAR translation: halfway between (0, 0, 0) at t = 1 and (2, 4, 0) at t = 3 at t = 2.
  const json linear = animatedTriangle({{"translation", "LINEAR", {1, 3}, {0, 0, 0, 2, 4, 0}}});
  expectNear(translationAt(linear, 2.0), {1.0, 2.0, 0.0});
  expectNear(translationAt(linear, 0.0), {0.0, 0.0, 0.0});  // before the first key
  expectNear(translationAt(linear, 9.0), {2.0, 4.0, 0.0});  // after the last
  // STEP: each value holds until the next key time.
  const json step = animatedTriangle({{"translation", "STEP", {0, 0.5f, 1}, {0, 0, 0, 1, 0, 0, 5, 0, 0}}});
  expectNear(translationAt(step, 0.25), {0.0, 0.0, 0.0});
  expectNear(translationAt(step, 0.5), {1.0, 0.0, 0.0});
  expectNear(translationAt(step, 0.99), {1.0, 0.0, 0.0});
  expectNear(translationAt(step, 1.0), {5.0, 0.0, 0.0});
  // CUBICSPLINE, keys t = 0 and 2 (td = 2), elements (in-tangent, value, out-tangent) per key:
  // v0 = 0, b0 = 3, a1 = -1, v1 = 2. Hermite at s = (t - 0) / 2:
  // p = h00 v0 + td h10 b0 + h01 v1 + td h11 a1, h10 = s^3 - 2 s^2 + s, h01 = -2 s^3 + 3 s^2,
  // h11 = s^3 - s^2. s = 1/2: 2 (1/8) 3 + (1/2) 2 + 2 (-1/8) (-1) = 2; s = 1/4: 2 (9/64) 3 +
  // (5/32) 2 + 2 (-3/64) (-1) = 1.25.
  const json cubic = animatedTriangle(
      {{"translation", "CUBICSPLINE", {0, 2}, {0, 0, 0, 0, 0, 0, 3, 0, 0, -1, 0, 0, 2, 0, 0, 0, 0, 0}}});
  expectNear(translationAt(cubic, 1.0), {2.0, 0.0, 0.0});
  expectNear(translationAt(cubic, 0.5), {1.25, 0.0, 0.0});
  expectNear(translationAt(cubic, 2.0), {2.0, 0.0, 0.0});
  // LINEAR rotation slerps: 45 degrees at t = 0.5; STEP holds the first quaternion.
  std::vector<std::string> warnings;
  const json turn = animatedTriangle({quarterTurn()});
  Result<GltfAnimation> a = readAnimation(turn, warnings);
  ASSERT_TRUE(a.ok());
  tinygltf::Node node;
  glm::dvec3 p = glm::mat3_cast(a->localAt(node, 0, 0.5).rotation) * glm::dvec3(1, 0, 0);
  expectNear(p, {std::cos(kPi / 4), 0.0, -std::sin(kPi / 4)});
  Result<GltfAnimation> s = readAnimation(animatedTriangle({quarterTurn("STEP")}), warnings);
  ASSERT_TRUE(s.ok());
  expectNear(glm::mat3_cast(s->localAt(node, 0, 0.9).rotation) * glm::dvec3(1, 0, 0), {1.0, 0.0, 0.0});
}

TEST(GltfAnimation, AnimatedParentMovesItsChildAndStaticNodesStayStill) {
  json g = animatedTriangle({{"translation", "LINEAR", {0, 1}, {0, 0, 0, 0, 3, 0}, 0}});
  // Node 0 (animated, no mesh) holds node 1 (the mesh, scaled by 2); node 2 is a still copy.
  g["nodes"] = {{{"children", {1}}}, {{"mesh", 0}, {"scale", {2.0, 2.0, 2.0}}}, {{"mesh", 0}}};
  g["scenes"][0]["nodes"] = {0, 2};
  Scene scene = importWithShutter(g, 0.0f, 1.0f);
  ASSERT_EQ(scene.instances.size(), 2u);
  const std::vector<glm::mat4>& keys = scene.instances[0].motionKeys;
  ASSERT_EQ(keys.size(), 2u);  // a translation along one key interval: one segment
  expectNear(glm::dvec3(keys[0] * glm::vec4(1, 0, 0, 1)), {2.0, 0.0, 0.0});
  expectNear(glm::dvec3(keys[1] * glm::vec4(1, 0, 0, 1)), {2.0, 3.0, 0.0});
  EXPECT_TRUE(scene.instances[1].motionKeys.empty());
}

TEST(GltfAnimationErrors, Messages) {
  auto error = [](const json& g) {
    Scene scene;
    scene.camera.shutterClose = 1.0f;
    Status s = appendGltf(scene, test::writeGltf("t.gltf", g), glm::mat4(1.0f));
    EXPECT_FALSE(s.ok());
    return s.ok() ? std::string() : s.error().message;
  };
  EXPECT_EQ(error(animatedTriangle({{"translation", "LINEAR", {0, 1}, {0, 0, 0, 1, 0, 0, 2, 0, 0}}})),
            "t.gltf: animation 0 sampler 0: output accessor 3 has 3 elements for 2 key times "
            "(LINEAR needs 2)");
  EXPECT_EQ(error(animatedTriangle({{"translation", "CUBICSPLINE", {0, 1}, {0, 0, 0, 1, 0, 0}}})),
            "t.gltf: animation 0 sampler 0: output accessor 3 has 2 elements for 2 key times "
            "(CUBICSPLINE needs 6)");
  json badAccessor = animatedTriangle({quarterTurn()});
  badAccessor["animations"][0]["samplers"][0]["output"] = 9;
  EXPECT_EQ(error(badAccessor),
            "t.gltf: animation 0 sampler 0: output: accessor 9 is out of range (4 accessors)");
  json wrongType = animatedTriangle({quarterTurn()});
  wrongType["animations"][0]["channels"][0]["target"]["path"] = "translation";  // VEC4 output
  EXPECT_EQ(error(wrongType),
            "t.gltf: animation 0 sampler 0: output: accessor 3: has type VEC4, expected VEC3");
  EXPECT_EQ(error(animatedTriangle({{"translation", "LINEAR", {1, 0.5f}, {0, 0, 0, 1, 0, 0}}})),
            "t.gltf: animation 0 sampler 0: input key times must increase strictly (key 1)");
  json badSampler = animatedTriangle({quarterTurn()});
  badSampler["animations"][0]["channels"][0]["sampler"] = 4;
  EXPECT_EQ(error(badSampler), "t.gltf: animation 0 channel 0: sampler 4 is out of range (1 samplers)");
  json badNode = animatedTriangle({quarterTurn()});
  badNode["animations"][0]["channels"][0]["target"]["node"] = 7;
  EXPECT_EQ(error(badNode), "t.gltf: animation 0 channel 0: target node 7 is out of range (1 nodes)");
  json badInterpolation = animatedTriangle({quarterTurn()});
  badInterpolation["animations"][0]["samplers"][0]["interpolation"] = "SMOOTH";
  EXPECT_EQ(error(badInterpolation), "t.gltf: animation 0 sampler 0: unknown interpolation \"SMOOTH\"");
  json matrixNode = animatedTriangle({quarterTurn()});
  matrixNode["nodes"][0]["matrix"] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
  EXPECT_EQ(error(matrixNode), "t.gltf: animation 0 channel 0: target node 0 has a matrix, which "
                               "must not be animated (spec 3.11)");
  json twice = animatedTriangle({quarterTurn(), quarterTurn()});
  EXPECT_EQ(error(twice), "t.gltf: animation 0 channel 1: targets node 0 rotation a second time");
}

}  // namespace
}  // namespace curtain
