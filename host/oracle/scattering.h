// Weights and directions of the secondary rays at a hit (docs/whitted.md step 5).
#pragma once

#include <optional>

#include <glm/glm.hpp>

#include "../core/scene.h"
#include "surface.h"

namespace curtain::oracle {

struct SecondaryWeights {
  glm::dvec3 reflection{0.0};    // wR
  glm::dvec3 transmission{0.0};  // wT (0 on total internal reflection)
  // Direction of the transmitted ray: Snell's law, the incident direction for thin-walled
  // materials, nothing on total internal reflection.
  std::optional<glm::dvec3> refractedDirection;
  bool thinWalled = false;
};

// cosI = max(0, dot(V, N)), eta = n1/n2 (entering ? 1/ior : ior; thin-walled: always 1/ior), then
//   MATERIAL_FRESNEL_DIELECTRIC: wR = reflection F, wT = transmission (1 - F), F exact;
//   MATERIAL_SCHLICK_CONDUCTOR:  wR = reflection + (1 - reflection)(1 - cosI)^5, wT = 0;
//   otherwise:                   wR = reflection, wT = transmission, and on total internal
//                                reflection wT moves to wR.
SecondaryWeights secondaryWeights(const Material& m, const glm::dvec3& rayDirection,
                                  const SurfaceFrame& frame);

}  // namespace curtain::oracle
