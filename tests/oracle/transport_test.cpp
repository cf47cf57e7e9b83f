// Secondary rays (docs/whitted.md steps 5-6): mirror series, Beer-Lambert, Fresnel, the depth and
// contribution limits, and the ray counts they imply.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "oracle/analytic_scenes.h"
#include "oracle/oracle.h"
#include "oracle/optics.h"

namespace curtain::oracle {
namespace {

using glm::dvec3;
constexpr double kPi = std::numbers::pi;

void expectNear(const dvec3& actual, const dvec3& expected, double relative) {
  for (int c = 0; c < 3; ++c) {
    EXPECT_NEAR(actual[c], expected[c], relative * std::abs(expected[c])) << "channel " << c;
  }
}

// Between mirrors at z = 0 and z = 1, looking down -Z: e * sum_{k < depth} 0.5^k.
TEST(Transport, FacingMirrorsSumTheGeometricSeries) {
  const dvec3 e(0.25, 0.5, 1.0);  // powers of two: every partial sum is exact in double
  Scene scene = facingMirrorsScene(glm::vec3(e), glm::vec3(0.5f), 1.0f);
  Oracle oracle(scene);
  Ray ray{{0, 0, 0.5}, {0, 0, -1}};
  for (uint32_t depth : {1u, 2u, 3u, 20u}) {
    Stats stats;
    dvec3 l = oracle.radiance(ray, TraceOptions{depth, 0.0}, &stats);
    EXPECT_EQ(l, e * (2.0 - std::ldexp(2.0, -int(depth))));
    EXPECT_EQ(stats.reflectedRays, depth - 1);
    EXPECT_EQ(stats.refractedRays, 0u);  // zero weight: never traced
    EXPECT_EQ(stats.cameraHits, 1u);
  }
}

TEST(Transport, MinContributionCutsTheSeries) {
  // Throughput after k bounces is 2^-k; rays with 2^-k >= 1/1024 are traced: k = 1..10.
  const dvec3 e(1.0);
  Scene scene = facingMirrorsScene(glm::vec3(e), glm::vec3(0.5f), 1.0f);
  Oracle oracle(scene);
  Stats stats;
  dvec3 l = oracle.radiance(Ray{{0, 0, 0.5}, {0, 0, -1}}, TraceOptions{128, 1.0 / 1024.0}, &stats);
  EXPECT_EQ(l, e * (2.0 - std::ldexp(1.0, -10)));
  EXPECT_EQ(stats.reflectedRays, 10u);
}

TEST(Transport, BeerLambertThroughAbsorbingSlabAtNormalIncidence) {
  const dvec3 sigma(0.5, 1.0, 2.0), background(1.0, 0.5, 0.25);
  const double d = 0.5;
  Scene scene = absorbingSlabScene(glm::vec3(sigma), float(d), 1.5f, glm::vec3(background), 0);
  Oracle oracle(scene);
  Stats stats;
  dvec3 l = oracle.radiance(Ray{{0, 0, 1}, {0, 0, -1}}, TraceOptions{3, 0.0}, &stats);
  expectNear(l, background * glm::exp(-sigma * d), 1e-14);
  EXPECT_EQ(stats.refractedRays, 2u);
  EXPECT_EQ(stats.reflectedRays, 0u);
  // Depth 2: the ray inside reaches the back face but may not leave it; nothing else lights it.
  EXPECT_EQ(oracle.radiance(Ray{{0, 0, 1}, {0, 0, -1}}, TraceOptions{2, 0.0}), dvec3(0.0));
}

TEST(Transport, BeerLambertAlongTheRefractedPath) {
  // At 30 degrees into n = 1.5 the path inside is d / cos(t) with sin(t) = sin(30) / 1.5.
  const dvec3 sigma(0.5, 1.0, 2.0), background(1.0);
  const double d = 0.5, sinT = 0.5 / 1.5;
  Scene scene = absorbingSlabScene(glm::vec3(sigma), float(d), 1.5f, glm::vec3(background), 0);
  Oracle oracle(scene);
  dvec3 dir(std::sin(kPi / 6), 0.0, -std::cos(kPi / 6));
  dvec3 l = oracle.radiance(Ray{dvec3(0, 0, 1), dir}, TraceOptions{3, 0.0});
  expectNear(l, background * glm::exp(-sigma * d / std::sqrt(1.0 - sinT * sinT)), 1e-13);
}

TEST(Transport, FresnelSlabReflectsFourPercentAtDepthTwo) {
  // Depth 2: the camera ray's reflection (F = 0.04) sees the background, its transmitted child
  // reaches the back face and stops there.
  const dvec3 background(1.0, 2.0, 4.0);
  Scene scene = absorbingSlabScene(glm::vec3(0.0f), 0.5f, 1.5f, glm::vec3(background),
                                   gpu::MATERIAL_FRESNEL_DIELECTRIC);
  Oracle oracle(scene);
  dvec3 l = oracle.radiance(Ray{{0, 0, 1}, {0, 0, -1}}, TraceOptions{2, 0.0});
  expectNear(l, 0.04 * background, 1e-14);
}

TEST(Transport, FresnelSlabInUniformLightConservesEnergy) {
  // A lossless dielectric in a uniform surrounding (a white furnace) returns exactly the
  // surrounding radiance in the limit; the cut-off tree loses at most its dropped weights.
  const dvec3 background(1.0);
  Scene scene = absorbingSlabScene(glm::vec3(0.0f), 0.5f, 1.5f, glm::vec3(background),
                                   gpu::MATERIAL_FRESNEL_DIELECTRIC);
  Oracle oracle(scene);
  for (double degrees : {0.0, 40.0, 80.0}) {
    double i = degrees * kPi / 180.0;
    dvec3 l = oracle.radiance(Ray{{0, 0, 1}, {std::sin(i), 0, -std::cos(i)}},
                              TraceOptions{64, 1e-12});
    EXPECT_NEAR(l.x, 1.0, 1e-10) << degrees;
  }
}

TEST(Transport, GlassSphereInUniformLightConservesEnergy) {
  Scene scene;
  Material glass = makeDiffuseMaterial(glm::vec3(0.0f), false);
  glass.reflection = glm::vec3(1.0f);
  glass.transmission = glm::vec3(1.0f);
  glass.ior = 1.5f;
  glass.flags = gpu::MATERIAL_FRESNEL_DIELECTRIC;
  scene.materials.push_back(glass);
  scene.spheres.push_back(SphereDesc{{0, 0, 0}, 1.0f, 0});
  scene.background = glm::vec3(1.0f);
  Oracle oracle(scene);
  for (double offset : {0.0, 0.3, 0.7, 0.95}) {
    Stats stats;
    dvec3 l = oracle.radiance(Ray{{offset, 0, 5}, {0, 0, -1}}, TraceOptions{64, 1e-9}, &stats);
    EXPECT_NEAR(l.x, 1.0, 1e-6) << offset;
    EXPECT_GT(stats.refractedRays, 1u);
  }
}

// One glass face z = 0 (normal +Z) in a uniform background.
Scene singleFaceScene(const Material& m, glm::vec3 background) {
  Scene scene;
  scene.materials.push_back(m);
  addQuad(scene, glm::vec3(-1000, -1000, 0), glm::vec3(2000, 0, 0), glm::vec3(0, 2000, 0), 0);
  scene.background = background;
  return scene;
}

TEST(Transport, ClassicTotalInternalReflectionMovesTransmissionToReflection) {
  // Leaving classic glass (kr = 0.25, kt = 0.5) at 60 degrees, beyond the critical 41.8: nothing
  // refracts, so the mirror ray carries kr + kt = 0.75 of the background.
  Material glass = makeDiffuseMaterial(glm::vec3(0.0f), false);
  glass.reflection = glm::vec3(0.25f);
  glass.transmission = glm::vec3(0.5f);
  glass.ior = 1.5f;
  Oracle oracle(singleFaceScene(glass, glm::vec3(1.0f)));
  double i = kPi / 3;
  Stats stats;
  dvec3 l = oracle.radiance(Ray{{0, 0, -1}, {std::sin(i), 0, std::cos(i)}}, TraceOptions{2, 0.0},
                            &stats);
  EXPECT_NEAR(l.x, 0.75, 1e-15);
  EXPECT_EQ(stats.reflectedRays, 1u);
  EXPECT_EQ(stats.refractedRays, 0u);
}

TEST(Transport, SchlickConductor) {
  Material metal = makeDiffuseMaterial(glm::vec3(0.0f), true);
  metal.reflection = glm::vec3(0.5f);
  metal.flags |= gpu::MATERIAL_SCHLICK_CONDUCTOR;
  Oracle oracle(singleFaceScene(metal, glm::vec3(1.0f)));
  double i = kPi / 3;  // cos = 0.5: F = F0 + (1 - F0) (1 - cos)^5
  dvec3 l = oracle.radiance(Ray{{0, 0, 1}, {std::sin(i), 0, -std::cos(i)}}, TraceOptions{2, 0});
  EXPECT_NEAR(l.x, 0.5 + 0.5 * std::pow(0.5, 5.0), 1e-14);
}

TEST(Transport, ThinWalledGlassTransmitsUndeviatedFromEitherSide) {
  // F uses eta = 1/ior from both sides and the transmitted ray keeps its direction: a small lamp
  // straight along the incident direction, behind the face, is seen with weight 1 - F.
  Material thin = makeDiffuseMaterial(glm::vec3(0.0f), true);
  thin.reflection = glm::vec3(1.0f);
  thin.transmission = glm::vec3(1.0f);
  thin.ior = 1.5f;
  thin.flags |= gpu::MATERIAL_FRESNEL_DIELECTRIC | gpu::MATERIAL_THIN_WALLED;
  Material lamp = makeDiffuseMaterial(glm::vec3(0.0f), true);
  lamp.emission = glm::vec3(1.0f);
  double i = kPi / 3;
  double f = fresnelDielectric(0.5, 1.0 / 1.5);
  for (double side : {1.0, -1.0}) {
    Scene scene = singleFaceScene(thin, glm::vec3(0.0f));
    scene.materials.push_back(lamp);
    dvec3 o(0, 0, side);
    dvec3 d(std::sin(i), 0, -side * std::cos(i));
    scene.spheres.push_back(SphereDesc{glm::vec3(o + 10.0 * d), 0.01f, 1});
    Oracle oracle(scene);
    EXPECT_NEAR(oracle.radiance(Ray{o, d}, TraceOptions{2, 0}).x, 1.0 - f, 1e-14) << side;
  }
}

}  // namespace
}  // namespace curtain::oracle
