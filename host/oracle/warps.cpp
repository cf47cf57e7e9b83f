#include "warps.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace curtain::oracle {

glm::dvec2 concentricDisk(glm::dvec2 u) {
  const double a = 2.0 * u.x - 1.0;
  const double b = 2.0 * u.y - 1.0;
  if (a == 0.0 && b == 0.0) return glm::dvec2(0.0);
  // The square's concentric rings map to circles: the larger coordinate is the radius, the ratio
  // of the two the angle within the ring's octant pair.
  const double quarter = std::numbers::pi / 4.0;
  double r, phi;
  if (std::abs(a) > std::abs(b)) {
    r = a;
    phi = quarter * (b / a);
  } else {
    r = b;
    phi = 2.0 * quarter - quarter * (a / b);
  }
  return glm::dvec2(r * std::cos(phi), r * std::sin(phi));
}

void orthonormalBasis(const glm::dvec3& n, glm::dvec3& t, glm::dvec3& b) {
  const double sign = n.z >= 0.0 ? 1.0 : -1.0;
  const double a = -1.0 / (sign + n.z);
  const double c = n.x * n.y * a;
  t = glm::dvec3(1.0 + sign * n.x * n.x * a, sign * c, -sign * n.x);
  b = glm::dvec3(c, sign + n.y * n.y * a, -n.y);
}

glm::dvec3 sampleCosineHemisphere(const glm::dvec3& n, glm::dvec2 u) {
  const glm::dvec2 d = concentricDisk(u);
  const double height = std::sqrt(std::max(0.0, 1.0 - glm::dot(d, d)));
  glm::dvec3 t, b;
  orthonormalBasis(n, t, b);
  return d.x * t + d.y * b + height * n;
}

double tentWarp(double u) {
  return 0.5 + (u < 0.5 ? std::sqrt(2.0 * u) - 1.0 : 1.0 - std::sqrt(2.0 - 2.0 * u));
}

glm::dvec3 samplePhongLobe(const glm::dvec3& r, double g, glm::dvec2 u) {
  const double cosA = std::pow(u.x, 1.0 / (g + 1.0));
  const double sinA = std::sqrt(std::max(0.0, 1.0 - cosA * cosA));
  const double phi = 2.0 * std::numbers::pi * u.y;
  glm::dvec3 t, b;
  orthonormalBasis(r, t, b);
  return glm::normalize(sinA * std::cos(phi) * t + sinA * std::sin(phi) * b + cosA * r);
}

double phongLobeExponent(double roughness) {
  const double alpha = std::max(roughness * roughness, 1e-4);
  return std::max(2.0 / (alpha * alpha) - 2.0, 0.0);
}

}  // namespace curtain::oracle
