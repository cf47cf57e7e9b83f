// Whole images: the camera ray rule, box-filtered samples, ray counts, errors, threads.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/sample_tables.h"
#include "oracle/analytic_scenes.h"
#include "oracle/camera.h"
#include "oracle/render_image.h"

namespace curtain::oracle {
namespace {

using glm::dvec3;

TEST(Camera, RaysFollowTheContract) {
  Camera cam;
  cam.position = {1, 2, 3};
  cam.target = {1, 2, -7};
  cam.up = {0, 1, 0};
  cam.verticalFovRadians = 1.0f;
  auto c = makePinholeCamera(cam, 40, 20);
  ASSERT_TRUE(c) << c.error().message;
  EXPECT_EQ(c->forward, dvec3(0, 0, -1));
  EXPECT_EQ(c->right, dvec3(1, 0, 0));
  EXPECT_EQ(c->up, dvec3(0, 1, 0));
  // The image centre looks straight ahead; the top-left corner at (-tan * aspect, +tan).
  Ray centre = cameraRay(c.value(), 20, 10, {0.0, 0.0});
  EXPECT_EQ(centre.origin, dvec3(1, 2, 3));
  EXPECT_NEAR(glm::length(centre.direction - dvec3(0, 0, -1)), 0.0, 1e-15);
  double t = std::tan(0.5);
  Ray corner = cameraRay(c.value(), 0, 0, {0.0, 0.0});
  EXPECT_NEAR(glm::length(corner.direction - glm::normalize(dvec3(-2 * t, t, -1))), 0.0, 1e-15);
  Ray last = cameraRay(c.value(), 39, 19, {1.0, 1.0});  // sub-pixel 1 reaches the opposite corner
  EXPECT_NEAR(glm::length(last.direction - glm::normalize(dvec3(2 * t, -t, -1))), 0.0, 1e-15);
}

TEST(Camera, RejectsDegenerateAndUnsupportedCameras) {
  Camera cam;
  cam.projection = gpu::CAMERA_FISHEYE;
  auto fisheye = makePinholeCamera(cam, 4, 4);
  ASSERT_FALSE(fisheye);
  EXPECT_NE(fisheye.error().message.find("projection 2"), std::string::npos);
  cam.projection = gpu::CAMERA_PINHOLE;
  cam.target = cam.position;
  EXPECT_FALSE(makePinholeCamera(cam, 4, 4));
  cam.target = {0, 0, 0};
  cam.position = {0, 5, 0};
  EXPECT_FALSE(makePinholeCamera(cam, 4, 4));  // up parallel to the view
}

TEST(RenderImage, EmptySceneIsBackgroundEverywhere) {
  Scene scene;
  scene.background = glm::vec3(0.25f, 0.5f, 1.0f);
  auto table = makeStratified02Table(16, 1);
  auto image = renderImage(scene, 7, 5, 3, table, 1, TraceOptions{});
  ASSERT_TRUE(image) << image.error().message;
  ASSERT_EQ(image->pixels.size(), 35u);
  for (const dvec3& p : image->pixels) EXPECT_EQ(p, dvec3(0.25, 0.5, 1.0));
  EXPECT_EQ(image->stats.cameraRays, 7u * 5u * 3u);
  EXPECT_EQ(image->stats.cameraHits, 0u);
  EXPECT_EQ(image->stats.shadowRays, 0u);
}

TEST(RenderImage, UniformlyLitPlaneIsUniform) {
  // A directional light on a Lambertian plane filling the view: L = a/pi E cos everywhere.
  Scene scene = diffusePlaneScene(glm::vec3(0.5f), true);
  glm::vec3 dir = glm::normalize(glm::vec3(0.0f, -1.0f, -1.0f));
  scene.lights.push_back(makeDirectionalLight(dir, glm::vec3(4.0f)));
  auto table = makeStratified02Table(64, 7);
  auto image = renderImage(scene, 16, 12, 4, table, 7, TraceOptions{});
  ASSERT_TRUE(image) << image.error().message;
  double cosL = -glm::normalize(dvec3(scene.lights[0].direction)).y;  // the oracle renormalises
  double expected = 0.5 / std::numbers::pi * 4.0 * cosL;
  for (const dvec3& p : image->pixels) EXPECT_NEAR(p.x, expected, 1e-14);
  const uint64_t samples = 16u * 12u * 4u;
  EXPECT_EQ(image->stats.cameraRays, samples);
  EXPECT_EQ(image->stats.cameraHits, samples);
  EXPECT_EQ(image->stats.shadowRays, samples);
  EXPECT_EQ(image->stats.reflectedRays + image->stats.refractedRays, 0u);
}

TEST(RenderImage, PixelIsTheMeanOfItsSamples) {
  // A half-plane edge through the image: each pixel value equals the mean of the radiance of the
  // rays through its own sample positions, recomputed here one by one.
  Scene scene;
  Material lamp = makeDiffuseMaterial(glm::vec3(0.0f), true);
  lamp.emission = glm::vec3(1.0f);
  addMaterial(scene, lamp, "lamp");
  addQuad(scene, glm::vec3(0.03f, -10, -1), glm::vec3(10, 0, 0), glm::vec3(0, 20, 0), 0);
  scene.camera.position = {0, 0, 1};
  scene.camera.target = {0, 0, 0};
  auto table = makeStratified02Table(32, 3);
  const TraceOptions options{};
  auto image = renderImage(scene, 9, 3, 8, table, 3, options);
  ASSERT_TRUE(image) << image.error().message;
  auto cam = makePinholeCamera(scene.camera, 9, 3);
  ASSERT_TRUE(cam);
  Oracle oracle(scene);
  bool sawPartial = false;
  for (uint32_t y = 0; y < 3; ++y) {
    for (uint32_t x = 0; x < 9; ++x) {
      double sum = 0.0;
      for (uint32_t s = 0; s < 8; ++s) {
        glm::dvec2 sub(pixelSamplePosition(table, x, y, s, 3));
        sum += oracle.radiance(cameraRay(cam.value(), x, y, sub), options).x;
      }
      EXPECT_DOUBLE_EQ(image->at(x, y).x, sum / 8.0);
      sawPartial |= image->at(x, y).x > 0.0 && image->at(x, y).x < 1.0;
    }
  }
  EXPECT_TRUE(sawPartial);  // the edge does cut through some pixel
}

TEST(RenderImage, ThreadCountDoesNotChangeTheResult) {
  Scene scene = diffusePlaneScene(glm::vec3(0.5f), true);
  scene.lights.push_back(makePointLight({0, 3, 0}, glm::vec3(20.0f), true));
  Material mirror = makeDiffuseMaterial(glm::vec3(0.2f), true);
  mirror.reflection = glm::vec3(0.5f);
  scene.materials.push_back(mirror);
  scene.spheres.push_back(SphereDesc{{0.5f, 1, 0}, 0.5f, 1});
  scene.cones.push_back(ConeDesc{{-1, 0, 0}, 0.3f, {-1, 1, 0}, 0.1f, 1});
  auto table = makeStratified02Table(16, 2);
  auto one = renderImage(scene, 12, 10, 2, table, 2, TraceOptions{}, 1);
  auto two = renderImage(scene, 12, 10, 2, table, 2, TraceOptions{}, 2);
  ASSERT_TRUE(one && two);
  EXPECT_EQ(one->pixels, two->pixels);
  EXPECT_EQ(one->stats.totalRays(), two->stats.totalRays());
  EXPECT_EQ(one->stats.reflectedRays, two->stats.reflectedRays);
  EXPECT_GT(one->stats.reflectedRays, 0u);
}

TEST(RenderImage, ReportsUnsupportedInput) {
  Scene scene = diffusePlaneScene(glm::vec3(0.5f), true);
  auto table = makeStratified02Table(4, 1);
  scene.camera.projection = gpu::CAMERA_DOME + 1;  // every CAMERA_* is supported
  auto projection = renderImage(scene, 4, 4, 1, table, 1, TraceOptions{});
  ASSERT_FALSE(projection);
  EXPECT_NE(projection.error().message.find("not supported"), std::string::npos);
  scene.camera.projection = gpu::CAMERA_PINHOLE;
  Light unknown{};
  unknown.type = gpu::LIGHT_TRIANGLE + 1;  // every LIGHT_* is supported
  scene.lights.push_back(unknown);
  auto light = renderImage(scene, 4, 4, 1, table, 1, TraceOptions{});
  ASSERT_FALSE(light);
  EXPECT_NE(light.error().message.find("light 0"), std::string::npos);
  scene.lights.clear();
  EXPECT_FALSE(renderImage(scene, 4, 4, 0, table, 1, TraceOptions{}));
  EXPECT_FALSE(renderImage(scene, 4, 4, 1, std::vector<glm::vec2>{}, 1, TraceOptions{}));
  EXPECT_FALSE(renderImage(scene, 0, 4, 1, table, 1, TraceOptions{}));
}

}  // namespace
}  // namespace curtain::oracle
