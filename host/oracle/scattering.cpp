#include "scattering.h"

#include <algorithm>
#include <cmath>

#include "optics.h"

namespace curtain::oracle {

SecondaryWeights secondaryWeights(const Material& m, const glm::dvec3& rayDirection,
                                  const SurfaceFrame& frame) {
  SecondaryWeights w;
  w.thinWalled = (m.flags & gpu::MATERIAL_THIN_WALLED) != 0;
  double ior = m.ior;
  double cosI = std::max(0.0, glm::dot(-rayDirection, frame.n));
  double eta = (w.thinWalled || frame.entering) ? 1.0 / ior : ior;
  w.refractedDirection = w.thinWalled ? std::optional<glm::dvec3>(rayDirection)
                                      : refract(rayDirection, frame.n, eta);
  glm::dvec3 reflection(m.reflection);
  glm::dvec3 transmission(m.transmission);
  if (m.flags & gpu::MATERIAL_FRESNEL_DIELECTRIC) {
    double f = fresnelDielectric(cosI, eta);
    w.reflection = reflection * f;
    w.transmission = transmission * (1.0 - f);
  } else if (m.flags & gpu::MATERIAL_SCHLICK_CONDUCTOR) {
    // Schlick 1994, "An Inexpensive BRDF Model for Physically-based Rendering", with F0 = reflection.
    w.reflection = reflection + (1.0 - reflection) * std::pow(1.0 - cosI, 5.0);
    w.transmission = glm::dvec3(0.0);
  } else {
    w.reflection = reflection;
    w.transmission = transmission;
    if (!w.refractedDirection) w.reflection += w.transmission;  // light that cannot leave
  }
  if (!w.refractedDirection) w.transmission = glm::dvec3(0.0);
  return w;
}

}  // namespace curtain::oracle
