// Ray-primitive intersections against hand-computed values.
#include <gtest/gtest.h>

#include <cmath>

#include "oracle/intersect.h"

namespace curtain::oracle {
namespace {

constexpr double kInf = 1e300;
using glm::dvec3;

// ---- Triangles --------------------------------------------------------------------------------

TEST(IntersectTriangle, HitsInteriorWithBarycentrics) {
  glm::dvec2 bary;
  auto t = intersectTriangle(Ray{{0.25, 0.5, 1.0}, {0, 0, -1}}, {0, 0, 0}, {1, 0, 0}, {0, 1, 0},
                             0.0, kInf, &bary);
  ASSERT_TRUE(t);
  EXPECT_DOUBLE_EQ(*t, 1.0);
  EXPECT_DOUBLE_EQ(bary.x, 0.25);  // weight of v1 = (1, 0, 0)
  EXPECT_DOUBLE_EQ(bary.y, 0.5);   // weight of v2 = (0, 1, 0)
}

TEST(IntersectTriangle, IsTwoSidedAndScalesWithDirectionLength) {
  auto below = intersectTriangle(Ray{{0.2, 0.2, -3.0}, {0, 0, 2}}, {0, 0, 0}, {1, 0, 0},
                                 {0, 1, 0}, 0.0, kInf);
  ASSERT_TRUE(below);
  EXPECT_DOUBLE_EQ(*below, 1.5);  // t in units of |d| = 2
}

TEST(IntersectTriangle, EdgesCountAsInsideAndOutsideMisses) {
  dvec3 v0(0, 0, 0), v1(1, 0, 0), v2(0, 1, 0);
  EXPECT_TRUE(intersectTriangle(Ray{{0.5, 0.5, 1}, {0, 0, -1}}, v0, v1, v2, 0.0, kInf));
  EXPECT_TRUE(intersectTriangle(Ray{{0.0, 0.0, 1}, {0, 0, -1}}, v0, v1, v2, 0.0, kInf));
  EXPECT_FALSE(intersectTriangle(Ray{{0.6, 0.6, 1}, {0, 0, -1}}, v0, v1, v2, 0.0, kInf));
  EXPECT_FALSE(intersectTriangle(Ray{{-0.1, 0.5, 1}, {0, 0, -1}}, v0, v1, v2, 0.0, kInf));
}

TEST(IntersectTriangle, RespectsOpenInterval) {
  Ray r{{0.2, 0.2, 1.0}, {0, 0, -1}};
  dvec3 v0(0, 0, 0), v1(1, 0, 0), v2(0, 1, 0);
  EXPECT_FALSE(intersectTriangle(r, v0, v1, v2, 0.0, 1.0));  // t == tMax excluded
  EXPECT_FALSE(intersectTriangle(r, v0, v1, v2, 1.0, kInf));  // t == tMin excluded
  EXPECT_FALSE(intersectTriangle(Ray{{0.2, 0.2, -1.0}, {0, 0, -1}}, v0, v1, v2, 0.0, kInf));
}

TEST(IntersectTriangle, DegenerateAndParallelNeverHit) {
  // Collinear vertices: zero area, even for a ray straight through the segment.
  EXPECT_FALSE(intersectTriangle(Ray{{0.5, 0, 1}, {0, 0, -1}}, {0, 0, 0}, {1, 0, 0}, {2, 0, 0},
                                 0.0, kInf));
  // Two equal vertices.
  EXPECT_FALSE(intersectTriangle(Ray{{0, 0, 1}, {0, 0, -1}}, {0, 0, 0}, {0, 0, 0}, {0, 1, 0},
                                 0.0, kInf));
  // A ray in the triangle's plane.
  EXPECT_FALSE(intersectTriangle(Ray{{-1, 0.2, 0}, {1, 0, 0}}, {0, 0, 0}, {1, 0, 0}, {0, 1, 0},
                                 0.0, kInf));
}

// ---- Spheres ----------------------------------------------------------------------------------

TEST(IntersectSphere, NearSideFromOutsideFarSideFromInside) {
  auto outside = intersectSphere(Ray{{0, 0, 5}, {0, 0, -1}}, {0, 0, 0}, 1.0, 0.0, kInf);
  ASSERT_TRUE(outside);
  EXPECT_DOUBLE_EQ(*outside, 4.0);
  auto inside = intersectSphere(Ray{{0, 0, 0}, {0, 0, -1}}, {0, 0, 0}, 1.0, 0.0, kInf);
  ASSERT_TRUE(inside);
  EXPECT_DOUBLE_EQ(*inside, 1.0);
  // tMin past the near root: the far root.
  auto far = intersectSphere(Ray{{0, 0, 5}, {0, 0, -1}}, {0, 0, 0}, 1.0, 4.5, kInf);
  ASSERT_TRUE(far);
  EXPECT_DOUBLE_EQ(*far, 6.0);
}

TEST(IntersectSphere, OffAxisAndNonUnitDirection) {
  // Offset 0.6 from the axis: the chord half-length is 0.8, so t = 5 - 0.8.
  auto t = intersectSphere(Ray{{0.6, 0, 5}, {0, 0, -1}}, {0, 0, 0}, 1.0, 0.0, kInf);
  ASSERT_TRUE(t);
  EXPECT_NEAR(*t, 4.2, 1e-15);
  auto scaled = intersectSphere(Ray{{0, 0, 5}, {0, 0, -4}}, {0, 0, 0}, 1.0, 0.0, kInf);
  ASSERT_TRUE(scaled);
  EXPECT_DOUBLE_EQ(*scaled, 1.0);
}

TEST(IntersectSphere, MissesBesideAndBehind) {
  EXPECT_FALSE(intersectSphere(Ray{{1.000001, 0, 5}, {0, 0, -1}}, {0, 0, 0}, 1.0, 0.0, kInf));
  EXPECT_FALSE(intersectSphere(Ray{{0, 0, 5}, {0, 0, 1}}, {0, 0, 0}, 1.0, 0.0, kInf));
  EXPECT_FALSE(intersectSphere(Ray{{0, 0, 5}, {0, 0, -1}}, {0, 0, 0}, 1.0, 0.0, 3.9));
}

TEST(IntersectSphere, FarTinySphereKeepsRelativePrecision) {
  // Radius 1e-3 at distance 1e6, ray 0.6e-3 off centre: chord half-length 0.8e-3 exactly. The
  // textbook discriminant b^2 - c loses all digits here (b^2 ~ 1e12, r^2 ~ 1e-6).
  const double d = 1e6, r = 1e-3;
  auto t = intersectSphere(Ray{{0.6e-3, 0, 0}, {0, 0, -1}}, {0, 0, -d}, r, 0.0, kInf);
  ASSERT_TRUE(t);
  EXPECT_NEAR(*t, d - 0.8e-3, 1e-9);
  EXPECT_FALSE(intersectSphere(Ray{{1.01e-3, 0, 0}, {0, 0, -1}}, {0, 0, -d}, r, 0.0, kInf));
}

// ---- Cones and cylinders ----------------------------------------------------------------------

TEST(IntersectCone, CylinderFromOutsideAndInside) {
  dvec3 base(0, 0, 0), apex(0, 2, 0);
  auto outside = intersectCone(Ray{{5, 1, 0}, {-1, 0, 0}}, base, 1.0, apex, 1.0, 0.0, kInf);
  ASSERT_TRUE(outside);
  EXPECT_DOUBLE_EQ(*outside, 4.0);
  auto inside = intersectCone(Ray{{0, 1, 0}, {1, 0, 0}}, base, 1.0, apex, 1.0, 0.0, kInf);
  ASSERT_TRUE(inside);
  EXPECT_DOUBLE_EQ(*inside, 1.0);
  dvec3 n = coneNormal({1, 1, 0}, base, 1.0, apex, 1.0);
  EXPECT_NEAR(glm::length(n - dvec3(1, 0, 0)), 0.0, 1e-15);
}

TEST(IntersectCone, CylinderIsOpenAndFinite) {
  dvec3 base(0, 0, 0), apex(0, 2, 0);
  // Above the top rim, and straight down the axis through both open ends.
  EXPECT_FALSE(intersectCone(Ray{{5, 2.5, 0}, {-1, 0, 0}}, base, 1.0, apex, 1.0, 0.0, kInf));
  EXPECT_FALSE(intersectCone(Ray{{0, 5, 0}, {0, -1, 0}}, base, 1.0, apex, 1.0, 0.0, kInf));
  // In through the top opening, onto the inner wall at (1, 1, 0): t = 2 |(0.5, -1, 0)|.
  auto t = intersectCone(Ray{{0, 3, 0}, {0.5, -1, 0}}, base, 1.0, apex, 1.0, 0.0, kInf);
  ASSERT_TRUE(t);
  EXPECT_NEAR(*t, 2.0, 1e-15);  // t in units of |d|
}

TEST(IntersectCone, PointedConeHitAndSlantedNormal) {
  // Radius 1 at y = 0 down to 0 at y = 1: radius 0.5 at y = 0.5.
  dvec3 base(0, 0, 0), apex(0, 1, 0);
  auto t = intersectCone(Ray{{5, 0.5, 0}, {-1, 0, 0}}, base, 1.0, apex, 0.0, 0.0, kInf);
  ASSERT_TRUE(t);
  EXPECT_NEAR(*t, 4.5, 1e-15);
  dvec3 n = coneNormal({0.5, 0.5, 0}, base, 1.0, apex, 0.0);
  EXPECT_NEAR(glm::length(n - glm::normalize(dvec3(1, 1, 0))), 0.0, 1e-15);
  // Beyond either disk only the mirrored nappe or the extension would be hit: rejected.
  EXPECT_FALSE(intersectCone(Ray{{5, 1.5, 0}, {-1, 0, 0}}, base, 1.0, apex, 0.0, 0.0, kInf));
  EXPECT_FALSE(intersectCone(Ray{{5, -0.5, 0}, {-1, 0, 0}}, base, 1.0, apex, 0.0, 0.0, kInf));
}

TEST(IntersectCone, TruncatedConeAndTiltedCylinder) {
  // Radius 1 -> 0.5 over height 1: 0.75 at y = 0.5; normal (1, 0.5, 0) normalised.
  auto t = intersectCone(Ray{{5, 0.5, 0}, {-1, 0, 0}}, {0, 0, 0}, 1.0, {0, 1, 0}, 0.5, 0.0, kInf);
  ASSERT_TRUE(t);
  EXPECT_NEAR(*t, 4.25, 1e-15);
  dvec3 n = coneNormal({0.75, 0.5, 0}, {0, 0, 0}, 1.0, {0, 1, 0}, 0.5);
  EXPECT_NEAR(glm::length(n - glm::normalize(dvec3(1, 0.5, 0))), 0.0, 1e-15);
  // A cylinder of radius 0.5 along (1, 1, 0): the line x = y = 1 meets it at z = +-0.5.
  auto tilted = intersectCone(Ray{{1, 1, 5}, {0, 0, -1}}, {0, 0, 0}, 0.5, {3, 3, 0}, 0.5, 0.0,
                              kInf);
  ASSERT_TRUE(tilted);
  EXPECT_NEAR(*tilted, 4.5, 1e-14);
  EXPECT_NEAR(coneAxialFraction({1, 1, 0.5}, {0, 0, 0}, {3, 3, 0}), 1.0 / 3.0, 1e-15);
}

TEST(IntersectCone, ZeroLengthAxisAndParallelRaysMiss) {
  EXPECT_FALSE(intersectCone(Ray{{5, 0, 0}, {-1, 0, 0}}, {0, 0, 0}, 1.0, {0, 0, 0}, 1.0, 0.0,
                             kInf));
  // Parallel to the axis outside a cylinder: the quadratic degenerates (a = b = 0).
  EXPECT_FALSE(intersectCone(Ray{{2, 5, 0}, {0, -1, 0}}, {0, 0, 0}, 1.0, {0, 2, 0}, 1.0, 0.0,
                             kInf));
  // Parallel to a slant line of the cone (a = 0), so only the linear root remains: with
  // r = 1 - y, the ray (-2.5 + s, -2 + s, 0) runs beside the left slant x = -(1 - y) and meets the
  // right one, x = 1 - y, at s = 2.75 (y = 0.75, inside the cone's height).
  auto t = intersectCone(Ray{{-2.5, -2, 0}, {1, 1, 0}}, {0, 0, 0}, 1.0, {0, 1, 0}, 0.0, 0.0, kInf);
  ASSERT_TRUE(t);
  EXPECT_NEAR(*t, 2.75, 1e-14);
}

}  // namespace
}  // namespace curtain::oracle
