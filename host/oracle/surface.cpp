#include "surface.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "../core/error.h"
#include "intersect.h"

namespace curtain::oracle {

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
    if (len > 0.0 && tri.motion.segments != 0) hit.shadingNormal = carried(tri, time, hit.shadingNormal);
  }
  hit.material = tri.material;
}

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

void fillCone(const WorldCone& c, const glm::dvec3& p, Hit& hit) {
  glm::dvec3 n = coneNormal(p, c.base, c.baseRadius, c.apex, c.apexRadius);
  hit.geometricNormal = n;
  hit.shadingNormal = n;
  hit.u = 0.0;
  hit.v = coneAxialFraction(p, c.base, c.apex);
  hit.material = c.material;
}

// bary carries the cell; u, v become the hit's continuous grid coordinates.
void fillHeightfield(const WorldHeightfield& f, glm::dvec2 cell, const glm::dvec3& p, Hit& hit) {
  glm::dvec2 grid;
  glm::dvec3 n = heightfieldNormal(f, glm::ivec2(cell), p, &grid);
  hit.geometricNormal = n;
  hit.shadingNormal = n;
  hit.u = grid.x;
  hit.v = grid.y;
  hit.material = f.material;
}

}  // namespace

Hit makeHit(const World& world, const Ray& ray, double t, uint32_t primRef, glm::dvec2 bary,
            double time) {
  Hit hit;
  hit.hit = true;
  hit.t = t;
  hit.primRef = primRef;
  glm::dvec3 p = ray.origin + t * ray.direction;
  uint32_t index = primIndex(primRef);
  switch (primKind(primRef)) {
    case gpu::PRIM_TRIANGLE: fillTriangle(world.triangles[index], bary, time, hit); break;
    case gpu::PRIM_SPHERE: fillSphere(world.spheres[index], p, time, hit); break;
    case gpu::PRIM_CONE: fillCone(world.cones[index], p, hit); break;
    case gpu::PRIM_HEIGHTFIELD: fillHeightfield(world.heightfields[index], bary, p, hit); break;
    default: CURTAIN_CHECK(!"unknown primitive kind");
  }
  return hit;
}

SurfaceFrame orientSurface(const glm::dvec3& rayDirection, const Hit& hit) {
  SurfaceFrame f;
  f.entering = glm::dot(rayDirection, hit.geometricNormal) < 0.0;
  f.n = f.entering ? hit.shadingNormal : -hit.shadingNormal;
  f.nFace = f.entering ? hit.geometricNormal : -hit.geometricNormal;
  return f;
}

}  // namespace curtain::oracle
