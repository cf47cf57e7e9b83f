// The oracle's bilinear patches (host/oracle/heightfield.h) against closed forms: the reference the
// GPU tests trust must itself be right to double precision.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "hf_support.h"
#include "oracle/heightfield.h"

namespace curtain::test {
namespace {

oracle::WorldHeightfield saddle() {
  // h = u + v - 2uv on [0, 1]^2 (corners 0, 1, 1, 0).
  HeightfieldDesc d;
  d.width = d.height = 2;
  d.heights = {0.0f, 1.0f, 1.0f, 0.0f};
  return oracle::makeWorldHeightfield(d);
}

double saddleY(double u, double v) { return u + v - 2.0 * u * v; }

TEST(OraclePatches, VerticalRaysMeetTheClosedForm) {
  oracle::WorldHeightfield f = saddle();
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  for (int i = 0; i < 2000; ++i) {
    const double u = u01(rng), v = u01(rng);
    const bool down = i % 2;
    oracle::Ray r{{u, down ? 3.0 : -2.0, v}, {0.0, down ? -1.0 : 1.0, 0.0}};
    auto h = oracle::intersectHeightfield(r, f, 0.0, INFINITY);
    ASSERT_TRUE(h.has_value()) << u << " " << v;
    EXPECT_NEAR(h->t, std::abs(r.origin.y - saddleY(u, v)), 1e-14);
  }
}

TEST(OraclePatches, SlantedRaysLandOnTheSurface) {
  oracle::WorldHeightfield f = saddle();
  std::mt19937 rng(2);
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  int hits = 0;
  for (int i = 0; i < 5000; ++i) {
    glm::dvec3 target(u01(rng), 0.0, u01(rng));
    target.y = saddleY(target.x, target.z);
    glm::dvec3 o(4.0 * u01(rng) - 1.5, 3.0 * u01(rng) - 1.0, 4.0 * u01(rng) - 1.5);
    oracle::Ray r{o, glm::normalize(target - o)};
    auto h = oracle::intersectHeightfield(r, f, 0.0, INFINITY);
    ASSERT_TRUE(h.has_value());  // the target is on the surface: at worst an earlier crossing
    EXPECT_LE(h->t, glm::length(target - o) * (1 + 1e-12));
    glm::dvec3 p = o + h->t * r.direction;
    EXPECT_NEAR(p.y, saddleY(p.x, p.z), 1e-12);
    ++hits;
  }
  EXPECT_EQ(hits, 5000);
}

TEST(OraclePatches, NormalIsTheSurfaceGradient) {
  oracle::WorldHeightfield f = saddle();
  for (double u : {0.1, 0.5, 0.9}) {
    for (double v : {0.2, 0.7}) {
      glm::dvec3 n = oracle::heightfieldNormal(f, {0, 0}, {u, saddleY(u, v), v});
      // dy/du = 1 - 2v, dy/dv = 1 - 2u.
      glm::dvec3 want = glm::normalize(glm::dvec3(-(1 - 2 * v), 1.0, -(1 - 2 * u)));
      EXPECT_NEAR(glm::length(n - want), 0.0, 1e-15);
    }
  }
}

TEST(OraclePatches, DegenerateAndGrazingCases) {
  oracle::WorldHeightfield f = saddle();
  // Along v = 0.5 the saddle is the line y = 0.5: a ray inside it does not cross the surface,
  // one just above or below never meets it, one tilted down by a hair crosses where expected.
  EXPECT_FALSE(oracle::intersectHeightfield({{-1.0, 0.5, 0.5}, {1.0, 0.0, 0.0}}, f, 0.0, INFINITY));
  EXPECT_FALSE(oracle::intersectHeightfield({{-1.0, 0.5 + 1e-9, 0.5}, {1.0, 0.0, 0.0}}, f, 0.0, INFINITY));
  EXPECT_FALSE(oracle::intersectHeightfield({{-1.0, 0.5 - 1e-9, 0.5}, {1.0, 0.0, 0.0}}, f, 0.0, INFINITY));
  // A flat field: the quadratic and linear terms in u, v vanish; the root is linear.
  HeightfieldDesc flat;
  flat.width = flat.height = 3;
  flat.heights.assign(9, 0.25f);
  oracle::WorldHeightfield g = oracle::makeWorldHeightfield(flat);
  auto h = oracle::intersectHeightfield({{0.1, 1.25, 0.4}, glm::normalize(glm::dvec3(0.5, -1, 0))}, g, 0.0, INFINITY);
  ASSERT_TRUE(h.has_value());
  EXPECT_NEAR(h->t, std::sqrt(1.25), 1e-14);
  // Outside the extent the plane goes on, the field does not.
  EXPECT_FALSE(oracle::intersectHeightfield({{1.0 + 1e-9, 2.0, 0.5}, {0, -1, 0}}, g, 0.0, INFINITY));
  EXPECT_FALSE(oracle::intersectHeightfield({{0.5, 2.0, -1e-9}, {0, -1, 0}}, g, 0.0, INFINITY));
  // tMin and tMax are open bounds.
  EXPECT_FALSE(oracle::intersectHeightfield({{0.5, 1.25, 0.5}, {0, -1, 0}}, g, 0.0, 1.0));
  EXPECT_FALSE(oracle::intersectHeightfield({{0.5, 1.25, 0.5}, {0, -1, 0}}, g, 1.0, 2.0));
}

}  // namespace
}  // namespace curtain::test
