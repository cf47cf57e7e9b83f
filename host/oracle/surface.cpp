#include "surface.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "../core/error.h"
#include "primitive_kinds.h"

namespace curtain::oracle {

Hit makeHit(const World& world, const Ray& ray, double t, uint32_t primRef, glm::dvec2 bary,
            double time) {
  Hit hit;
  hit.hit = true;
  hit.t = t;
  hit.primRef = primRef;
  glm::dvec3 p = ray.origin + t * ray.direction;
  const uint32_t kind = primKind(primRef);
  CURTAIN_CHECK_LT(kind, oracleKinds().size());
  oracleKinds()[kind].surface(world, primIndex(primRef), p, bary, time, hit);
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
