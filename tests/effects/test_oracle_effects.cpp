// The oracle's distribution building blocks on the CPU: area-light sample points, the warps, motion
// at a given time, the fisheye's circle, and the two renderImage forms agreeing.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/sample_tables.h"
#include "effect_scenes.h"
#include "oracle/analytic_scenes.h"
#include "oracle/area_lights.h"
#include "oracle/camera.h"
#include "oracle/render_image.h"
#include "oracle/warps.h"

namespace curtain::test {
namespace {

using glm::dvec2;
using glm::dvec3;

// Uniform points of [0,1)^2 from the host's own hash (independent of the tables under test).
dvec2 hashPoint(uint32_t i) {
  const uint32_t h = pcgHash(i * 2654435761u + 17u);
  return {hashToUnitFloat(h), hashToUnitFloat(pcgHash(h))};
}

TEST(OracleAreaLights, PointsLieOnTheShapeAndAreUniform) {
  const uint32_t n = 20000;
  for (uint32_t type : {gpu::LIGHT_RECTANGLE, gpu::LIGHT_DISK, gpu::LIGHT_SPHERE, gpu::LIGHT_TRIANGLE}) {
    Light l = makeAreaLight(type, {1.0f, 2.0f, 3.0f}, 0.5f, glm::vec3(1.0f));
    if (type == gpu::LIGHT_TRIANGLE) l.direction = glm::normalize(glm::cross(l.edgeU, l.edgeV));
    dvec3 mean(0.0);
    double meanR2 = 0.0;
    const dvec3 c(l.position);
    for (uint32_t i = 0; i < n; ++i) {
      oracle::AreaLightPoint p = oracle::sampleAreaLight(l, hashPoint(i));
      mean += p.position;
      const dvec3 q = p.position - c;
      meanR2 += glm::dot(q, q);
      EXPECT_NEAR(glm::length(p.normal), 1.0, 1e-12);
      if (type == gpu::LIGHT_SPHERE) {
        EXPECT_NEAR(glm::length(q), 0.5, 1e-12);
        EXPECT_NEAR(glm::dot(p.normal, q / 0.5), 1.0, 1e-12);
      } else {
        EXPECT_NEAR(glm::dot(q, p.normal), 0.0, 1e-6);  // in the emitter's plane
        EXPECT_NEAR(p.normal.y, -1.0, 1e-12);            // facing down, as built
      }
      if (type == gpu::LIGHT_DISK) {
        EXPECT_LE(glm::length(q), 0.5 + 1e-12);
      }
    }
    mean /= double(n);
    meanR2 /= double(n);
    // Uniform in area: the centroid and the mean squared distance of the shape (the triangle
    // (v0, v0 + eU, v0 + eV) has its centroid at v0 + (eU + eV) / 3).
    dvec3 centroid = c;
    double r2 = 0.0;
    switch (type) {
      case gpu::LIGHT_RECTANGLE: r2 = 2.0 * (1.0 / 3.0) * 0.25; break;    // (2s)^2 / 12 per axis
      case gpu::LIGHT_DISK: r2 = 0.25 / 2.0; break;                       // r^2 / 2
      case gpu::LIGHT_SPHERE: r2 = 0.25; break;
      default: {
        const dvec3 u(l.edgeU), v(l.edgeV);
        centroid = c + (u + v) / 3.0;
        r2 = (glm::dot(u, u) + glm::dot(v, v) + glm::dot(u, v)) / 6.0;  // E|a eU + b eV|^2
        break;
      }
    }
    EXPECT_NEAR(glm::length(mean - centroid), 0.0, 0.01) << type;
    EXPECT_NEAR(meanR2 / r2, 1.0, 0.02) << type;
  }
}

TEST(OracleWarps, ConcentricDiskBasisTentAndLobe) {
  // The concentric map: onto the unit disk, corners to the rim, uniform (mean r^2 = 1/2).
  double meanR2 = 0.0;
  for (uint32_t i = 0; i < 20000; ++i) {
    dvec2 d = oracle::concentricDisk(hashPoint(i));
    EXPECT_LE(glm::length(d), 1.0 + 1e-15);
    meanR2 += glm::dot(d, d) / 20000.0;
  }
  EXPECT_NEAR(meanR2, 0.5, 0.01);
  EXPECT_NEAR(glm::length(oracle::concentricDisk({1.0, 0.5})), 1.0, 1e-15);
  EXPECT_EQ(oracle::concentricDisk({0.5, 0.5}), dvec2(0.0));
  // Duff et al.'s basis: orthonormal and right-handed for normals on both hemispheres.
  for (dvec3 n : {dvec3(0, 0, 1), dvec3(0, 0, -1), glm::normalize(dvec3(1, -2, 0.3)),
                  glm::normalize(dvec3(-0.2, 0.1, -3))}) {
    dvec3 t, b;
    oracle::orthonormalBasis(n, t, b);
    EXPECT_NEAR(glm::dot(t, b), 0.0, 1e-15);
    EXPECT_NEAR(glm::dot(t, n), 0.0, 1e-15);
    EXPECT_NEAR(glm::length(t), 1.0, 1e-15);
    EXPECT_NEAR(glm::length(glm::cross(t, b) - n), 0.0, 1e-14);
  }
  // The tent: the pixel centre stays put, the ends reach one pixel out, the CDF of the tent.
  EXPECT_DOUBLE_EQ(oracle::tentWarp(0.5), 0.5);
  EXPECT_DOUBLE_EQ(oracle::tentWarp(0.0), -0.5);
  EXPECT_NEAR(oracle::tentWarp(0.125), 0.0, 1e-15);  // CDF of the tent at -0.5 from the centre
  // The Phong lobe: mean cos = (g + 1) / (g + 2) for density (g + 1) / (2 pi) cos^g.
  const double g = oracle::phongLobeExponent(0.5);
  EXPECT_NEAR(g, 2.0 / 0.0625 - 2.0, 1e-12);
  const dvec3 axis = glm::normalize(dvec3(0.3, 0.9, -0.2));
  double meanCos = 0.0;
  for (uint32_t i = 0; i < 20000; ++i) meanCos += glm::dot(oracle::samplePhongLobe(axis, g, hashPoint(i)), axis) / 20000.0;
  EXPECT_NEAR(meanCos, (g + 1.0) / (g + 2.0), 1e-3);
  EXPECT_NEAR(oracle::phongLobeExponent(0.0) / (2.0 / 1e-8 - 2.0), 1.0, 1e-12);  // alpha >= 1e-4
}

TEST(OracleMotion, PrimitivesMoveWithTime) {
  Scene scene = motionBlurScene();
  oracle::Oracle o(scene);
  // The fast sphere (centre (-1.5, 0.5, 0), radius 0.5) moves at 1.2 per unit time along x: a ray
  // 0.4 above its centre meets it at z = 0.3 with normal (0, 0.8, 0.6), whenever it is in the
  // shutter [0.25, 1.25] (its motion keys span the shutter; a time outside takes the nearer end).
  for (double t : {0.25, 0.6, 1.25}) {
    const double cx = -1.5 + double(1.2f) * t;
    oracle::Hit hit = o.closestHit(oracle::Ray{{cx, 0.9, 5.0}, {0, 0, -1}}, 0.0, 1e30, t);
    ASSERT_TRUE(hit.hit);
    EXPECT_NEAR(hit.t, 4.7, 1e-7);
    EXPECT_NEAR(glm::length(hit.geometricNormal - dvec3(0, 0.8, 0.6)), 0.0, 1e-6);
  }
  // The box instance (x in [0.3, 0.9] at t = 0) moves at -0.8 along x.
  oracle::Ray down{{0.6 - 0.8 * 1.0, 2.0, 1.1}, {0, -1, 0}};
  EXPECT_NEAR(o.closestHit(down, 0.0, 1e30, 1.0).t, 2.0 - 0.6, 1e-6);  // its top at y = 0.6
  EXPECT_NEAR(o.closestHit(down, 0.0, 1e30, 0.25).t, 2.0, 1e-6);  // the floor: the box is not there yet
  EXPECT_NEAR(o.closestHit(down, 0.0, 1e30, 0.0).t, 2.0, 1e-6);   // before the shutter: as at open
}

TEST(OracleCamera, FisheyeOutsideItsCircleSendsNoRay) {
  Scene scene = allAroundScene(gpu::CAMERA_FISHEYE);
  const uint32_t w = 32, h = 16, spp = 2;
  SampleTables tables = makeSampleTables(sampling::SamplerKind::Stratified, 1, {gpu::SAMPLE_DIM_PIXEL});
  auto image = oracle::renderImage(scene, w, h, spp, tables, gpu::FILTER_BOX, oracle::TraceOptions{});
  ASSERT_TRUE(image.ok()) << image.error().message;
  // The image circle has radius h / 2 pixels: the left and right quarters lie outside it.
  EXPECT_EQ(image->at(0, h / 2), dvec3(0.0));
  EXPECT_EQ(image->at(w - 1, 0), dvec3(0.0));
  EXPECT_GT(image->at(w / 2, h / 2).x, 0.0);
  // The circle covers pi (h/2)^2 / (w h) = pi / 8 of the image.
  EXPECT_NEAR(double(image->stats.cameraRays) / (w * h * spp), std::numbers::pi / 8.0, 0.03);
  // The dome is the 180-degree fisheye.
  auto model = oracle::makeCameraModel(allAroundScene(gpu::CAMERA_DOME).camera, w, h);
  ASSERT_TRUE(model.ok());
  EXPECT_DOUBLE_EQ(model->fisheyeFov, std::numbers::pi);
}

TEST(OracleRenderImage, FoundationFormEqualsDefaultTables) {
  // The pixel-table form builds stratified tables for the other dimensions: with the default
  // renderer's pixel table it is the SampleTables form, sample for sample.
  Scene scene = everyEffectScene();
  const uint32_t seed = 4;
  oracle::TraceOptions to;
  SampleTables tables = makeSampleTables(sampling::SamplerKind::Stratified, seed,
                                         neededDimensions(analyzeScene(scene, to.maxDepth)));
  auto a = oracle::renderImage(scene, 12, 9, 3, tables, gpu::FILTER_BOX, to);
  auto b = oracle::renderImage(scene, 12, 9, 3, makeStratified02Table(gpu::SAMPLE_TABLE_SIZE, seed),
                               seed, to);
  ASSERT_TRUE(a.ok() && b.ok());
  EXPECT_EQ(a->pixels, b->pixels);
  EXPECT_EQ(a->stats.totalRays(), b->stats.totalRays());
  // Missing dimensions are an error, not an abort.
  SampleTables pixelOnly = makeSampleTables(sampling::SamplerKind::Stratified, seed, {gpu::SAMPLE_DIM_PIXEL});
  auto missing = oracle::renderImage(scene, 4, 4, 1, pixelOnly, gpu::FILTER_BOX, to);
  ASSERT_FALSE(missing.ok());
  EXPECT_NE(missing.error().message.find("lack dimension"), std::string::npos);
}

}  // namespace
}  // namespace curtain::test
