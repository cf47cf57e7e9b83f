// The oracle's spheres: the ray test and the hit record.
#include <algorithm>
#include <cmath>
#include <numbers>

#include "intersect.h"
#include "primitive_kinds.h"
#include "quadratic.h"

namespace curtain::oracle {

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

namespace {

void fillSphere(const WorldSphere& s, const glm::dvec3& p, double time, Hit& hit) {
  glm::dvec3 n = glm::normalize(p - s.centerAt(time));
  hit.geometricNormal = n;
  hit.shadingNormal = n;
  double phi = std::atan2(n.z, n.x);
  if (phi < 0.0) phi += 2.0 * std::numbers::pi;
  hit.u = phi / (2.0 * std::numbers::pi);
  hit.v = std::acos(std::clamp(n.y, -1.0, 1.0)) / std::numbers::pi;
  hit.material = s.material;
}

size_t sphereCount(const World& w) { return w.spheres.size(); }

std::optional<double> sphereIntersect(const World& w, uint32_t i, const Ray& ray, double tMin,
                                      double tMax, double time, glm::dvec2*) {
  const WorldSphere& s = w.spheres[i];
  return intersectSphere(ray, s.centerAt(time), s.radiusAt(time), tMin, tMax);
}

void sphereSurface(const World& w, uint32_t i, const glm::dvec3& p, glm::dvec2, double time,
                   Hit& hit) {
  fillSphere(w.spheres[i], p, time, hit);
}

}  // namespace

const OracleKind& oracleSpheres() {
  static const OracleKind kind{gpu::PRIM_SPHERE, false, sphereCount, sphereIntersect,
                               sphereSurface};
  return kind;
}

}  // namespace curtain::oracle
