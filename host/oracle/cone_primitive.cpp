// The oracle's cones: the ray test, the normal and the hit record.
#include <algorithm>
#include <cmath>
#include <numbers>

#include "intersect.h"
#include "primitive_kinds.h"
#include "quadratic.h"

namespace curtain::oracle {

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

namespace {

void fillCone(const WorldCone& c, const glm::dvec3& p, Hit& hit) {
  glm::dvec3 n = coneNormal(p, c.base, c.baseRadius, c.apex, c.apexRadius);
  hit.geometricNormal = n;
  hit.shadingNormal = n;
  hit.u = 0.0;
  hit.v = coneAxialFraction(p, c.base, c.apex);
  hit.material = c.material;
}

size_t coneCount(const World& w) { return w.cones.size(); }

std::optional<double> coneIntersect(const World& w, uint32_t i, const Ray& ray, double tMin,
                                    double tMax, double, glm::dvec2*) {
  const WorldCone& c = w.cones[i];
  return intersectCone(ray, c.base, c.baseRadius, c.apex, c.apexRadius, tMin, tMax);
}

void coneSurface(const World& w, uint32_t i, const glm::dvec3& p, glm::dvec2, double, Hit& hit) {
  fillCone(w.cones[i], p, hit);
}

}  // namespace

const OracleKind& oracleCones() {
  static const OracleKind kind{gpu::PRIM_CONE, false, coneCount, coneIntersect, coneSurface};
  return kind;
}

}  // namespace curtain::oracle
