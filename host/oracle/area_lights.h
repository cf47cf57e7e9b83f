// Area lights of docs/distribution.md ("Area lights"): where one sample (u, v) of a rectangle,
// disk, sphere or triangle light lies, with its area and normal, in double precision.
#pragma once

#include <glm/glm.hpp>

#include "../core/scene.h"

namespace curtain::oracle {

bool isAreaLight(const Light& light);

struct AreaLightPoint {
  glm::dvec3 position{0.0};  // y: the sampled point on the emitter
  glm::dvec3 normal{0.0};    // n: unit, the side that emits
  double area = 0.0;         // A: the emitter's whole area (the sample's pdf is 1 / A)
};

// The point of `light` for the sample value u in [0,1)^2. Each map is uniform in area, so that
// intensity * A * cosL / d^2 is an unbiased one-sample estimate of the light's irradiance
// (pbrt-v4 §12.2, area-measure light sampling). CURTAIN_CHECK: an area light.
AreaLightPoint sampleAreaLight(const Light& light, glm::dvec2 u);

}  // namespace curtain::oracle
