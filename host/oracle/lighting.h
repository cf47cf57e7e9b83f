// Direct lighting terms of docs/whitted.md step 4: what each punctual light delivers to a point,
// and the classic or energy-normalised Phong response to it.
#pragma once

#include <glm/glm.hpp>

#include "../core/scene.h"

namespace curtain::oracle {

// Point, spot and directional lights (area lights: area_lights.h).
bool isPunctualLight(const Light& light);

struct LightSample {
  glm::dvec3 direction{0.0};   // Ldir: unit, from the point toward the light
  double distance = 0.0;       // shadow-ray length (infinite for directional lights)
  glm::dvec3 irradiance{0.0};  // E: intensity, with 1/d^2 and the spot factor where they apply
};
// The light as seen from p (CURTAIN_CHECK: a punctual light).
LightSample sampleLight(const Light& light, const glm::dvec3& p);

// diffuse * D + specular * S for a light from unit direction l, with N the oriented shading
// normal, V the unit direction to the viewer and cosL = dot(N, l) > 0.
// Classic:    D = cosL,      S = max(0, R.V)^p.
// Normalised: D = cosL / pi, S = (p + 2) / (2 pi) max(0, R.V)^p cosL (MATERIAL_NORMALIZED).
glm::dvec3 phongTerms(const Material& m, const glm::dvec3& n, const glm::dvec3& l,
                      const glm::dvec3& v, double cosL);

}  // namespace curtain::oracle
