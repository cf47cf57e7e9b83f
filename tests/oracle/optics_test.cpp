// Fresnel, Snell and mirror reflection against closed forms.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "oracle/optics.h"

namespace curtain::oracle {
namespace {

using glm::dvec3;
constexpr double kPi = std::numbers::pi;

TEST(FresnelDielectric, NormalIncidenceIsFourPercentForGlass) {
  // ((n1 - n2) / (n1 + n2))^2 = (0.5 / 2.5)^2, from either side.
  EXPECT_NEAR(fresnelDielectric(1.0, 1.0 / 1.5), 0.04, 1e-15);
  EXPECT_NEAR(fresnelDielectric(1.0, 1.5), 0.04, 1e-15);
  EXPECT_DOUBLE_EQ(fresnelDielectric(1.0, 1.0), 0.0);  // no boundary, no reflection
}

TEST(FresnelDielectric, GrazingIncidenceReflectsEverything) {
  EXPECT_DOUBLE_EQ(fresnelDielectric(0.0, 1.0 / 1.5), 1.0);
  EXPECT_GT(fresnelDielectric(1e-4, 1.0 / 1.5), 0.999);
}

TEST(FresnelDielectric, TotalInternalReflectionBeyondTheCriticalAngle) {
  // Inside glass (eta = 1.5): sin(critical) = 1/1.5.
  double critical = std::asin(1.0 / 1.5);
  EXPECT_DOUBLE_EQ(fresnelDielectric(std::cos(critical + 1e-6), 1.5), 1.0);
  EXPECT_DOUBLE_EQ(fresnelDielectric(std::cos(kPi / 4), 1.5), 1.0);
  EXPECT_LT(fresnelDielectric(std::cos(critical - 1e-3), 1.5), 1.0);
  EXPECT_GT(fresnelDielectric(std::cos(critical - 1e-3), 1.5), 0.5);
}

TEST(FresnelDielectric, MatchesFresnelsSineAndTangentLaws) {
  // rs = -sin(i - t) / sin(i + t), rp = tan(i - t) / tan(i + t) (Born & Wolf §1.5.2, eq. 21a),
  // an independent form of the same equations; at Brewster's angle (tan i = n) rp vanishes.
  const double n = 1.5;
  for (double degrees : {10.0, 30.0, 45.0, std::atan(n) * 180.0 / kPi, 70.0, 85.0}) {
    double i = degrees * kPi / 180.0;
    double t = std::asin(std::sin(i) / n);
    double rs = -std::sin(i - t) / std::sin(i + t);
    double rp = std::tan(i - t) / std::tan(i + t);
    EXPECT_NEAR(fresnelDielectric(std::cos(i), 1.0 / n), 0.5 * (rs * rs + rp * rp), 1e-14)
        << degrees << " degrees";
  }
  double brewster = std::atan(n);
  double t = kPi / 2 - brewster;
  EXPECT_NEAR(fresnelDielectric(std::cos(brewster), 1.0 / n),
              0.5 * std::pow(std::sin(brewster - t), 2.0), 1e-15);
}

TEST(Refract, ObeysSnellsLaw) {
  double i = kPi / 6;  // 30 degrees, into glass
  dvec3 d(std::sin(i), -std::cos(i), 0.0);
  auto t = refract(d, dvec3(0, 1, 0), 1.0 / 1.5);
  ASSERT_TRUE(t);
  EXPECT_NEAR(glm::length(*t), 1.0, 1e-15);
  EXPECT_NEAR(t->x, std::sin(i) / 1.5, 1e-15);  // sin(t) = sin(i) n1 / n2, same plane
  EXPECT_LT(t->y, 0.0);
  EXPECT_DOUBLE_EQ(t->z, 0.0);
  // Normal incidence goes straight through.
  auto straight = refract(dvec3(0, -1, 0), dvec3(0, 1, 0), 1.0 / 1.5);
  ASSERT_TRUE(straight);
  EXPECT_NEAR(glm::length(*straight - dvec3(0, -1, 0)), 0.0, 1e-15);
}

TEST(Refract, NothingOnTotalInternalReflection) {
  double i = kPi / 4;  // beyond the critical angle of glass (41.8 degrees)
  dvec3 d(std::sin(i), -std::cos(i), 0.0);
  EXPECT_FALSE(refract(d, dvec3(0, 1, 0), 1.5));
  EXPECT_TRUE(refract(d, dvec3(0, 1, 0), 1.0 / 1.5));
}

TEST(Reflect, MirrorsAboutTheNormal) {
  dvec3 r = reflect(glm::normalize(dvec3(1, -1, 0)), dvec3(0, 1, 0));
  EXPECT_NEAR(glm::length(r - glm::normalize(dvec3(1, 1, 0))), 0.0, 1e-15);
  // The side of the normal does not matter.
  dvec3 r2 = reflect(glm::normalize(dvec3(1, -1, 0)), dvec3(0, -1, 0));
  EXPECT_NEAR(glm::length(r2 - r), 0.0, 1e-15);
}

}  // namespace
}  // namespace curtain::oracle
