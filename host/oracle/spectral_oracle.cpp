#include "spectral_oracle.h"

#include "../core/spectral/spectrum.h"

namespace curtain::oracle {
namespace {

glm::vec3 liftReflectance(const glm::vec3& rgb, const glm::dvec3& l) {
  return glm::vec3(glm::dvec3(spectral::liftReflectance(glm::dvec3(rgb), l.x),
                              spectral::liftReflectance(glm::dvec3(rgb), l.y),
                              spectral::liftReflectance(glm::dvec3(rgb), l.z)));
}

}  // namespace

glm::dvec3 spectralRadiance(const glm::dvec3& rgb, const glm::dvec3& l) {
  return {spectral::liftEmission(rgb, l.x), spectral::liftEmission(rgb, l.y),
          spectral::liftEmission(rgb, l.z)};
}

Material spectralMaterial(const Material& m, const glm::dvec3& l) {
  Material s = m;
  s.diffuse = liftReflectance(m.diffuse, l);
  s.specular = liftReflectance(m.specular, l);
  s.reflection = liftReflectance(m.reflection, l);
  s.transmission = liftReflectance(m.transmission, l);
  s.absorption = liftReflectance(m.absorption, l);
  s.emission = glm::vec3(spectralRadiance(glm::dvec3(m.emission), l));
  return s;
}

}  // namespace curtain::oracle
