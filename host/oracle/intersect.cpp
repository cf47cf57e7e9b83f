#include "intersect.h"

#include <algorithm>
#include <cmath>

namespace curtain::oracle {

namespace {

bool inRange(double t, double tMin, double tMax) { return t > tMin && t < tMax; }

// Roots of a t^2 + 2 b t + c = 0 (note the half coefficient b), given the discriminant
// disc = b^2 - a c >= 0, without the cancellation of the textbook form (Press et al., Numerical
// Recipes §5.6): q = -(b + sign(b) sqrt(disc)), roots q/a and c/q. Non-finite roots (a = 0 or
// q = 0) come back as NaN, which no range test accepts. Sorted ascending.
void stableRoots(double a, double b, double c, double disc, double& t0, double& t1) {
  double q = -(b + std::copysign(std::sqrt(disc), b));
  t0 = (q != 0.0) ? c / q : (c == 0.0 ? 0.0 : std::nan(""));
  t1 = (a != 0.0) ? q / a : std::nan("");
  if (!std::isfinite(t0)) t0 = std::nan("");
  if (!std::isfinite(t1)) t1 = std::nan("");
  if (t1 < t0) std::swap(t0, t1);
}

}  // namespace

std::optional<double> intersectTriangle(const Ray& ray, const glm::dvec3& v0, const glm::dvec3& v1,
                                        const glm::dvec3& v2, double tMin, double tMax,
                                        glm::dvec2* barycentrics) {
  glm::dvec3 e1 = v1 - v0;
  glm::dvec3 e2 = v2 - v0;
  glm::dvec3 areaNormal = glm::cross(e1, e2);
  if (areaNormal == glm::dvec3(0.0)) return std::nullopt;  // zero area: never hit
  glm::dvec3 pvec = glm::cross(ray.direction, e2);
  double det = glm::dot(e1, pvec);
  if (det == 0.0) return std::nullopt;  // ray parallel to the plane
  double invDet = 1.0 / det;
  glm::dvec3 tvec = ray.origin - v0;
  double u = glm::dot(tvec, pvec) * invDet;
  if (u < 0.0 || u > 1.0) return std::nullopt;
  glm::dvec3 qvec = glm::cross(tvec, e1);
  double v = glm::dot(ray.direction, qvec) * invDet;
  if (v < 0.0 || u + v > 1.0) return std::nullopt;
  double t = glm::dot(e2, qvec) * invDet;
  if (!inRange(t, tMin, tMax)) return std::nullopt;
  if (barycentrics) *barycentrics = glm::dvec2(u, v);
  return t;
}

std::optional<double> intersectSphere(const Ray& ray, const glm::dvec3& center, double radius,
                                      double tMin, double tMax) {
  glm::dvec3 f = ray.origin - center;
  double a = glm::dot(ray.direction, ray.direction);
  if (a == 0.0) return std::nullopt;
  double b = glm::dot(f, ray.direction);  // half the linear coefficient
  double c = glm::dot(f, f) - radius * radius;
  // b^2 - a c = a (r^2 - |f - (b/a) d|^2): the perpendicular form keeps the small discriminant of a
  // far, small sphere accurate (RTG ch. 7, eq. 10).
  glm::dvec3 perp = f - (b / a) * ray.direction;
  double disc = a * (radius * radius - glm::dot(perp, perp));
  if (disc < 0.0) return std::nullopt;
  double t0, t1;
  stableRoots(a, b, c, disc, t0, t1);
  if (inRange(t0, tMin, tMax)) return t0;
  if (inRange(t1, tMin, tMax)) return t1;
  return std::nullopt;
}

std::optional<double> intersectCone(const Ray& ray, const glm::dvec3& base, double baseRadius,
                                    const glm::dvec3& apex, double apexRadius, double tMin,
                                    double tMax) {
  glm::dvec3 axisVec = apex - base;
  double height = glm::length(axisVec);
  if (height == 0.0) return std::nullopt;
  glm::dvec3 axis = axisVec / height;
  double slope = (apexRadius - baseRadius) / height;  // dr/dh
  // Along the ray: h(t) = h0 + t hd, q(t) = q0 + t qd, r(h(t)) = r0 + t rd.
  glm::dvec3 w = ray.origin - base;
  double h0 = glm::dot(w, axis);
  double hd = glm::dot(ray.direction, axis);
  glm::dvec3 q0 = w - h0 * axis;
  glm::dvec3 qd = ray.direction - hd * axis;
  double r0 = baseRadius + slope * h0;
  double rd = slope * hd;
  // |q(t)|^2 = r(t)^2  <=>  a t^2 + 2 b t + c = 0.
  double a = glm::dot(qd, qd) - rd * rd;
  double b = glm::dot(q0, qd) - r0 * rd;
  double c = glm::dot(q0, q0) - r0 * r0;
  double disc = b * b - a * c;
  if (disc < 0.0) return std::nullopt;
  double roots[2];
  stableRoots(a, b, c, disc, roots[0], roots[1]);
  for (double t : roots) {
    if (!inRange(t, tMin, tMax)) continue;
    double h = h0 + t * hd;
    // Within the two disks; there r(h) >= 0, which also rejects the mirrored nappe of the cone.
    if (h >= 0.0 && h <= height) return t;
  }
  return std::nullopt;
}

glm::dvec3 coneNormal(const glm::dvec3& p, const glm::dvec3& base, double baseRadius,
                      const glm::dvec3& apex, double apexRadius) {
  glm::dvec3 axisVec = apex - base;
  double height = glm::length(axisVec);
  glm::dvec3 axis = axisVec / height;
  double slope = (apexRadius - baseRadius) / height;
  glm::dvec3 w = p - base;
  glm::dvec3 q = w - glm::dot(w, axis) * axis;
  double ql = glm::length(q);
  if (ql == 0.0) return slope <= 0.0 ? axis : -axis;
  return glm::normalize(q / ql - slope * axis);
}

double coneAxialFraction(const glm::dvec3& p, const glm::dvec3& base, const glm::dvec3& apex) {
  glm::dvec3 axisVec = apex - base;
  return glm::dot(p - base, axisVec) / glm::dot(axisVec, axisVec);
}

}  // namespace curtain::oracle
