#include "lighting.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "../core/error.h"

namespace curtain::oracle {

namespace {

// KHR_lights_punctual's spot falloff: a linear ramp in cos(theta) between the outer and inner cone,
// squared. A hard-edged spot (cosInner <= cosOuter) is full inside the outer cone, dark outside.
double spotFactor(const Light& light, const glm::dvec3& toLight) {
  double cosTheta = glm::dot(-toLight, glm::normalize(glm::dvec3(light.direction)));
  double cosInner = light.spotCosInner;
  double cosOuter = light.spotCosOuter;
  if (cosInner <= cosOuter) return cosTheta >= cosOuter ? 1.0 : 0.0;
  double s = std::clamp((cosTheta - cosOuter) / (cosInner - cosOuter), 0.0, 1.0);
  return s * s;
}

}  // namespace

bool isPunctualLight(const Light& light) {
  return light.type == gpu::LIGHT_POINT || light.type == gpu::LIGHT_SPOT ||
         light.type == gpu::LIGHT_DIRECTIONAL;
}

LightSample sampleLight(const Light& light, const glm::dvec3& p) {
  CURTAIN_CHECK(isPunctualLight(light));
  LightSample s;
  glm::dvec3 intensity(light.intensity);
  if (light.type == gpu::LIGHT_DIRECTIONAL) {
    s.direction = -glm::normalize(glm::dvec3(light.direction));
    s.distance = std::numeric_limits<double>::infinity();
    s.irradiance = intensity;
    return s;
  }
  glm::dvec3 toLight = glm::dvec3(light.position) - p;
  s.distance = glm::length(toLight);
  s.direction = toLight / s.distance;
  s.irradiance = intensity;
  if (light.flags & gpu::LIGHT_INVERSE_SQUARE) s.irradiance /= s.distance * s.distance;
  if (light.type == gpu::LIGHT_SPOT) s.irradiance *= spotFactor(light, s.direction);
  return s;
}

glm::dvec3 phongTerms(const Material& m, const glm::dvec3& n, const glm::dvec3& l,
                      const glm::dvec3& v, double cosL) {
  glm::dvec3 r = 2.0 * cosL * n - l;
  double exponent = m.phongExponent;
  double lobe = std::pow(std::max(0.0, glm::dot(r, v)), exponent);
  double diffuse, specular;
  if (m.flags & gpu::MATERIAL_NORMALIZED) {
    diffuse = cosL / std::numbers::pi;
    specular = (exponent + 2.0) / (2.0 * std::numbers::pi) * lobe * cosL;
  } else {
    diffuse = cosL;
    specular = lobe;
  }
  return glm::dvec3(m.diffuse) * diffuse + glm::dvec3(m.specular) * specular;
}

}  // namespace curtain::oracle
