// Direct lighting of docs/whitted.md step 4 on a single plane, against closed forms.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "oracle/analytic_scenes.h"
#include "oracle/oracle.h"

namespace curtain::oracle {
namespace {

using glm::dvec3;
constexpr double kPi = std::numbers::pi;
const TraceOptions kDirectOnly{1, 0.0};

// Radiance leaving the plane y = 0 at (x, 0, z), seen from straight above.
dvec3 radianceAt(const Oracle& oracle, double x, double z = 0.0) {
  return oracle.radiance(Ray{{x, 1.0, z}, {0, -1, 0}}, kDirectOnly);
}

void expectNear(const dvec3& actual, const dvec3& expected, double relative) {
  for (int c = 0; c < 3; ++c) {
    EXPECT_NEAR(actual[c], expected[c], relative * std::abs(expected[c])) << "channel " << c;
  }
}

TEST(DirectLight, NormalizedLambertUnderInverseSquarePointLight) {
  // L = a/pi * E with E = I cos / d^2 = I h / (h^2 + x^2)^1.5.
  const dvec3 a(0.5, 0.25, 0.75);
  const double I = 10.0, h = 2.0;
  Scene scene = diffusePlaneScene(glm::vec3(a), true);
  scene.lights.push_back(makePointLight({0, float(h), 0}, glm::vec3(float(I)), true));
  Oracle oracle(scene);
  expectNear(radianceAt(oracle, 0.0), a / kPi * I / (h * h), 1e-14);
  for (double x : {0.5, 1.5, 7.0}) {
    expectNear(radianceAt(oracle, x), a / kPi * I * h / std::pow(h * h + x * x, 1.5), 1e-14);
  }
}

TEST(DirectLight, ClassicLambertWithAndWithoutFalloff) {
  const dvec3 a(0.5, 0.25, 0.75);
  const double I = 3.0, h = 2.0, x = 1.5;
  Scene scene = diffusePlaneScene(glm::vec3(a), false);
  scene.lights.push_back(makePointLight({0, float(h), 0}, glm::vec3(float(I)), true));
  {
    Oracle oracle(scene);  // classic terms: no 1/pi
    expectNear(radianceAt(oracle, x), a * I * h / std::pow(h * h + x * x, 1.5), 1e-14);
  }
  scene.lights[0].flags = 0;  // NFF lights do not fall off: E = I, D = cos
  Oracle oracle(scene);
  expectNear(radianceAt(oracle, 0.0), a * I, 1e-14);
  expectNear(radianceAt(oracle, x), a * I * h / std::sqrt(h * h + x * x), 1e-14);
}

TEST(DirectLight, AmbientAndEmissionAdd) {
  const dvec3 a(0.5, 0.25, 0.75), ambient(0.125, 0.5, 1.0), emission(0.25, 0.0, 2.0);
  Scene scene = diffusePlaneScene(glm::vec3(a), true);
  scene.ambient = glm::vec3(ambient);
  scene.materials[0].emission = glm::vec3(emission);
  Oracle oracle(scene);
  expectNear(radianceAt(oracle, 3.0), emission + ambient * a, 1e-15);
}

TEST(DirectLight, DirectionalLightIsUniform) {
  const dvec3 a(0.5, 0.5, 0.5);
  const double E = 2.0;
  glm::dvec3 dir = glm::normalize(dvec3(1, -2, 0));  // the way the light travels
  Scene scene = diffusePlaneScene(glm::vec3(a), true);
  scene.lights.push_back(makeDirectionalLight(glm::vec3(dir), glm::vec3(float(E))));
  Oracle oracle(scene);
  double cosL = glm::dot(dvec3(0, 1, 0), -glm::normalize(dvec3(glm::vec3(dir))));
  for (double x : {-50.0, 0.0, 3.0}) expectNear(radianceAt(oracle, x), a / kPi * E * cosL, 1e-14);
}

TEST(DirectLight, LightBelowTheSurfaceDoesNotCount) {
  Scene scene = diffusePlaneScene(glm::vec3(0.5f), true);
  scene.lights.push_back(makePointLight({0, -1, 0}, glm::vec3(10.0f), true));
  Oracle oracle(scene);
  Stats stats;
  EXPECT_EQ(oracle.radiance(Ray{{0, 1, 0}, {0, -1, 0}}, kDirectOnly, &stats), dvec3(0.0));
  EXPECT_EQ(stats.shadowRays, 0u);  // dot(N, Ldir) <= 0: no shadow ray at all
}

TEST(DirectLight, SpotLightFalloffIsSquaredRamp) {
  const double h = 2.0, I = 8.0;
  Scene scene = diffusePlaneScene(glm::vec3(1.0f), true);
  scene.lights.push_back(makeSpotLight({0, float(h), 0}, {0, -1, 0}, glm::vec3(float(I)), 0.2f,
                                       0.6f));
  const Light& spot = scene.lights[0];
  Oracle oracle(scene);
  for (double x : {0.0, 0.2, 0.6, 1.0, 2.0}) {
    double d2 = h * h + x * x;
    double cosTheta = h / std::sqrt(d2);
    double s = std::clamp((cosTheta - double(spot.spotCosOuter)) /
                              (double(spot.spotCosInner) - double(spot.spotCosOuter)),
                          0.0, 1.0);
    double expected = I / d2 * cosTheta / kPi * s * s;
    EXPECT_NEAR(radianceAt(oracle, x).x, expected, 1e-14 * std::max(expected, 1e-300)) << x;
  }
  EXPECT_EQ(radianceAt(oracle, 2.0).x, 0.0);  // beyond the outer cone
}

TEST(DirectLight, PhongHighlightClassicAndNormalized) {
  // Light and viewer mirror each other about the normal: R = V, so max(0, R.V)^p = 1.
  const double h = 2.0, x = 1.0, I = 5.0, p = 20.0;
  for (bool normalized : {false, true}) {
    Scene scene = diffusePlaneScene(glm::vec3(0.0f), normalized);
    scene.materials[0].specular = glm::vec3(0.5f);
    scene.materials[0].phongExponent = float(p);
    scene.lights.push_back(makePointLight({float(-x), float(h), 0}, glm::vec3(float(I)), false));
    Oracle oracle(scene);
    dvec3 dir = glm::normalize(dvec3(-x, -h, 0));  // from (x, h) to the origin
    double l = oracle.radiance(Ray{{x, h, 0}, dir}, kDirectOnly).x;
    double cosL = h / std::sqrt(h * h + x * x);
    double expected = normalized ? I * 0.5 * (p + 2) / (2 * kPi) * cosL : I * 0.5;
    EXPECT_NEAR(l, expected, 1e-13) << (normalized ? "normalized" : "classic");
  }
}

TEST(DirectLight, ShadowRayBlockedBySphere) {
  const double ambient = 0.125, a = 0.5;
  Scene scene = diffusePlaneScene(glm::vec3(float(a)), true);
  scene.ambient = glm::vec3(float(ambient));
  scene.lights.push_back(makePointLight({0, 2, 0}, glm::vec3(10.0f), true));
  scene.spheres.push_back(SphereDesc{{0, 1, 0}, 0.25f, 0});
  Oracle oracle(scene);
  Stats stats;
  // Straight under the sphere: only ambient. Seen from the side, since the sphere hides the top.
  dvec3 under = oracle.radiance(Ray{{3, 1, 0}, glm::normalize(dvec3(-3, -1, 0))}, kDirectOnly,
                                &stats);
  EXPECT_NEAR(under.x, ambient * a, 1e-15);
  // At x = 1.5 the segment to the light passes 0.6 from the sphere's centre: lit.
  dvec3 lit = radianceAt(oracle, 1.5);
  EXPECT_NEAR(lit.x, ambient * a + a / kPi * 10.0 * 2.0 / std::pow(4.0 + 2.25, 1.5), 1e-14);
  EXPECT_EQ(stats.shadowRays, 1u);  // the blocked one was still cast
  EXPECT_TRUE(oracle.occluded(Ray{{0, 0, 0}, {0, 1, 0}}, 2.0));
  EXPECT_FALSE(oracle.occluded(Ray{{0, 0, 0}, {0, 1, 0}}, 0.7));  // stops short of the sphere
  EXPECT_FALSE(oracle.occluded(Ray{{1.5, 0, 0}, glm::normalize(dvec3(-1.5, 2, 0))}, 2.5));
}

}  // namespace
}  // namespace curtain::oracle

namespace curtain::oracle {
namespace {

TEST(DirectLight, FacetBlocksLightBelowItsOwnPlane) {
  // Shading normals tilted 60 degrees toward +X on a facet with Ng = +Y: a light low on the +X
  // side is above N but below the facet's plane, so the facet itself shadows it (the GPU's shadow
  // ray, offset along Nf, would cross the facet). A light straight above still lights it.
  Scene scene = diffusePlaneScene(glm::vec3(1.0f), true);
  scene.meshes[0].normals.assign(4, glm::vec3(std::sin(1.0472f), std::cos(1.0472f), 0.0f));
  scene.ambient = glm::vec3(0.25f);
  scene.lights.push_back(makePointLight({10, -0.5f, 0}, glm::vec3(100.0f), false));
  Oracle oracle(scene);
  Stats stats;
  glm::dvec3 l = oracle.radiance(Ray{{0, 1, 0}, {0, -1, 0}}, TraceOptions{1, 0.0}, &stats);
  EXPECT_EQ(l, glm::dvec3(0.25));
  EXPECT_EQ(stats.shadowRays, 1u);  // cast (dot(N, Ldir) > 0), and blocked
  scene.lights[0].position = glm::vec3(0, 10, 0);
  Oracle above(scene);
  EXPECT_GT(above.radiance(Ray{{0, 1, 0}, {0, -1, 0}}, TraceOptions{1, 0.0}).x, 0.25);
}

}  // namespace
}  // namespace curtain::oracle
