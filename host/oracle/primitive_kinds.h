// The oracle's primitive kinds: one table entry per gpu::PRIM_* kind, each kind's ray test and hit
// record in its own file (triangle_primitive.cpp, sphere_, cone_, heightfield_primitive.cpp), so
// that the brute-force loops (oracle.cpp) and the hit record (surface.cpp) never switch on the
// kind. Adding a kind: docs/architecture.md.
#pragma once

#include <cstdint>
#include <glm/glm.hpp>
#include <optional>
#include <span>

#include "ray.h"
#include "world.h"

namespace curtain::oracle {

struct OracleKind {
  uint32_t kind;  // gpu::PRIM_*; also its place in oracleKinds()
  // A flat primitive cannot meet a ray that leaves it again, so the excluded primitive of a
  // spawned ray is skipped; a curved one (a sphere from inside, a cone, a field) can.
  bool skipsExcluded;
  size_t (*count)(const World& world);
  // The smallest t in (tMin, tMax) where the ray meets primitive `index` at scene time `time`;
  // bary, when given, receives what the hit record needs (triangles: barycentrics of v1 and v2;
  // height fields: the cell).
  std::optional<double> (*intersect)(const World& world, uint32_t index, const Ray& ray,
                                     double tMin, double tMax, double time, glm::dvec2* bary);
  // Fills the hit record's normals, surface coordinates and material at point p.
  void (*surface)(const World& world, uint32_t index, const glm::dvec3& p, glm::dvec2 bary,
                  double time, Hit& hit);
};

// Every kind, indexed by gpu::PRIM_*.
std::span<const OracleKind> oracleKinds();

const OracleKind& oracleTriangles();
const OracleKind& oracleSpheres();
const OracleKind& oracleCones();
const OracleKind& oracleHeightfields();

}  // namespace curtain::oracle
