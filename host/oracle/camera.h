// Camera rays of docs/whitted.md and docs/distribution.md ("Camera rays"), in double precision:
// pinhole, thin lens, equidistant fisheye, dome and equirectangular panorama.
#pragma once

#include <cstdint>
#include <optional>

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

// Any projection: the pinhole basis plus what the other projections need.
struct CameraModel {
  PinholeCamera basis;
  uint32_t projection = gpu::CAMERA_PINHOLE;  // CAMERA_*
  double lensRadius = 0.0;      // > 0: thin lens (pinhole and thin-lens projections only)
  double focusDistance = 1.0;
  double fisheyeFov = 0.0;      // full field of view of the fisheye; pi for the dome
  double shutterOpen = 0.0;
  double shutterClose = 0.0;
  bool usesLens() const { return lensRadius > 0.0 && (projection == gpu::CAMERA_PINHOLE ||
                                                      projection == gpu::CAMERA_THIN_LENS); }
};

// An Error for an unknown projection, a zero-size image or an undefined basis.
Result<CameraModel> makeCameraModel(const Camera& camera, uint32_t width, uint32_t height);

// The camera ray of one sample: sub-pixel position `sub` (already filtered, may leave [0,1)^2
// with the tent filter) and lens sample `lens` in [0,1)^2 (read only with a thin lens). Nothing
// when the sample falls outside a fisheye's or dome's image circle (radiance 0, no ray).
std::optional<Ray> cameraRay(const CameraModel& camera, uint32_t x, uint32_t y, glm::dvec2 sub,
                             glm::dvec2 lens);

}  // namespace curtain::oracle
