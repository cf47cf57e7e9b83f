// Camera rays of docs/whitted.md ("Camera rays"), in double precision. Pinhole only for now.
#pragma once

#include <cstdint>

#include <glm/glm.hpp>

#include "../core/error.h"
#include "../core/scene.h"
#include "ray.h"

namespace curtain::oracle {

struct PinholeCamera {
  glm::dvec3 position{0.0};
  glm::dvec3 forward{0.0, 0.0, -1.0};  // normalize(target - position)
  glm::dvec3 right{1.0, 0.0, 0.0};     // normalize(cross(forward, up))
  glm::dvec3 up{0.0, 1.0, 0.0};        // cross(right, forward)
  double tanHalf = 1.0;                // tan(verticalFov / 2)
  double aspect = 1.0;                 // width / height
  uint32_t width = 1;
  uint32_t height = 1;
};

// An Error for projections other than CAMERA_PINHOLE, a zero-size image, or a camera whose basis
// is undefined (target at the eye, up parallel to the view direction).
Result<PinholeCamera> makePinholeCamera(const Camera& camera, uint32_t width, uint32_t height);

// The unit-direction ray through pixel (x, y) (y = 0 at the top) at sub-pixel position sub in
// [0,1)^2: ndc = (2 (x + sx) / width - 1, 1 - 2 (y + sy) / height).
Ray cameraRay(const PinholeCamera& camera, uint32_t x, uint32_t y, glm::dvec2 sub);

}  // namespace curtain::oracle
