#include "area_lights.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "../core/error.h"
#include "warps.h"

namespace curtain::oracle {

bool isAreaLight(const Light& light) {
  return light.type == gpu::LIGHT_RECTANGLE || light.type == gpu::LIGHT_DISK ||
         light.type == gpu::LIGHT_SPHERE || light.type == gpu::LIGHT_TRIANGLE;
}

AreaLightPoint sampleAreaLight(const Light& light, glm::dvec2 u) {
  CURTAIN_CHECK(isAreaLight(light));
  const glm::dvec3 centre(light.position);
  const glm::dvec3 edgeU(light.edgeU), edgeV(light.edgeV);
  const double radius = light.radius;
  AreaLightPoint s;
  switch (light.type) {
    case gpu::LIGHT_RECTANGLE: {
      // position is the centre; the two edges span the whole rectangle.
      const glm::dvec3 c = glm::cross(edgeU, edgeV);
      s.area = glm::length(c);
      s.normal = c / s.area;
      s.position = centre + (u.x - 0.5) * edgeU + (u.y - 0.5) * edgeV;
      break;
    }
    case gpu::LIGHT_TRIANGLE: {
      // Uniform barycentrics by the square-root map (Osada et al. 2002, "Shape Distributions",
      // §4.2): (1 - sqrt(u), sqrt(u) (1 - v), sqrt(u) v) over (v0, v1, v2).
      const glm::dvec3 c = glm::cross(edgeU, edgeV);
      const double twice = glm::length(c);
      s.area = 0.5 * twice;
      s.normal = c / twice;
      const double su = std::sqrt(u.x);
      s.position = centre + su * (1.0 - u.y) * edgeU + su * u.y * edgeV;
      break;
    }
    case gpu::LIGHT_DISK: {
      // The disk faces `direction` (a unit vector in the Light layout; renormalised in double).
      const glm::dvec3 n = glm::normalize(glm::dvec3(light.direction));
      const glm::dvec2 d = radius * concentricDisk(u);
      glm::dvec3 t, b;
      orthonormalBasis(n, t, b);
      s.position = centre + d.x * t + d.y * b;
      s.area = std::numbers::pi * radius * radius;
      s.normal = n;
      break;
    }
    default: {  // LIGHT_SPHERE: z uniform in [-1, 1] is uniform in area (Archimedes' hat-box).
      const double z = 1.0 - 2.0 * u.x;
      const double r = std::sqrt(std::max(0.0, 1.0 - z * z));
      const double phi = 2.0 * std::numbers::pi * u.y;
      s.normal = glm::dvec3(r * std::cos(phi), r * std::sin(phi), z);
      s.position = centre + radius * s.normal;
      s.area = 4.0 * std::numbers::pi * radius * radius;
      break;
    }
  }
  return s;
}

}  // namespace curtain::oracle
