// The oracle's triangles: the ray test and the hit record.
#include <algorithm>
#include <cmath>
#include <numbers>

#include "intersect.h"
#include "primitive_kinds.h"
#include "quadratic.h"

namespace curtain::oracle {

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

namespace {

// The rotation of a moving triangle's frame (unit edge v0 -> v1, unit normal, their cross product)
// from key 0 to `time`, applied to a key-0 shading normal (docs/distribution.md, "Motion").
glm::dvec3 carried(const WorldTriangle& tri, double time, const glm::dvec3& n) {
  const glm::dvec3 a0 = tri.v0, a1 = tri.v1;
  const glm::dvec3 b0 = tri.at(0, time), b1 = tri.at(1, time);
  const glm::dvec3 edge0 = glm::normalize(a1 - a0), edge1 = glm::normalize(b1 - b0);
  const glm::dvec3 normal0 = tri.geometricNormal, normal1 = tri.geometricNormalAt(time);
  const glm::dvec3 side0 = glm::cross(normal0, edge0), side1 = glm::cross(normal1, edge1);
  return glm::normalize(glm::dot(n, edge0) * edge1 + glm::dot(n, normal0) * normal1 +
                        glm::dot(n, side0) * side1);
}

void fillTriangle(const WorldTriangle& tri, glm::dvec2 bary, double time, Hit& hit) {
  hit.u = bary.x;
  hit.v = bary.y;
  hit.geometricNormal = tri.geometricNormalAt(time);  // a turning triangle turns its normal
  hit.shadingNormal = hit.geometricNormal;
  if (tri.hasNormals) {
    glm::dvec3 n = (1.0 - bary.x - bary.y) * tri.n0 + bary.x * tri.n1 + bary.y * tri.n2;
    double len = glm::length(n);
    if (len > 0.0) hit.shadingNormal = n / len;  // opposite normals can cancel: keep Ng then
    if (len > 0.0 && tri.motion.segments != 0)
      hit.shadingNormal = carried(tri, time, hit.shadingNormal);
  }
  hit.material = tri.material;
}

size_t triangleCount(const World& w) { return w.triangles.size(); }

std::optional<double> triangleIntersect(const World& w, uint32_t i, const Ray& ray, double tMin,
                                        double tMax, double time, glm::dvec2* bary) {
  const WorldTriangle& tri = w.triangles[i];
  return intersectTriangle(ray, tri.at(0, time), tri.at(1, time), tri.at(2, time), tMin, tMax,
                           bary);
}

void triangleSurface(const World& w, uint32_t i, const glm::dvec3&, glm::dvec2 bary, double time,
                     Hit& hit) {
  fillTriangle(w.triangles[i], bary, time, hit);
}

}  // namespace

const OracleKind& oracleTriangles() {
  static const OracleKind kind{gpu::PRIM_TRIANGLE, true, triangleCount, triangleIntersect,
                               triangleSurface};
  return kind;
}

}  // namespace curtain::oracle
