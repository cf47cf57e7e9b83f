#include "camera_params.h"

#include <algorithm>
#include <cmath>

#include "core/camera_basis.h"

namespace curtain {

gpu::CameraParams makeCameraParams(const Camera& c, uint32_t width, uint32_t height,
                                   const glm::dvec3& worldOrigin) {
  gpu::CameraParams p{};
  p.position = glm::vec3(glm::dvec3(c.position) - worldOrigin);
  p.forward = glm::normalize(c.target - c.position);
  // Scene loading and Renderer::create refuse a camera breaking the rule (core/camera_basis.h).
  CURTAIN_CHECK(cameraBasisProblem(c).empty());
  p.right = glm::normalize(glm::cross(p.forward, c.up));
  p.up = glm::cross(p.right, p.forward);
  p.projection = c.projection;
  p.tanHalfFovY = std::tan(0.5f * c.verticalFovRadians);
  p.aspect = float(width) / float(height);
  p.lensRadius = c.lensRadius;
  p.focusDistance = c.focusDistance;
  p.shutterOpen = c.shutterOpen;
  p.shutterClose = c.shutterClose;
  p.fisheyeFov = c.fisheyeFovRadians;
  return p;
}

float pixelSpreadAngle(const Camera& c, uint32_t height) {
  const float h = float(std::max(height, 1u));
  switch (c.projection) {
    case gpu::CAMERA_FISHEYE: return c.fisheyeFovRadians / h;
    case gpu::CAMERA_EQUIRECTANGULAR:
    case gpu::CAMERA_DOME: return 3.14159265f / h;
    default: return 2.0f * std::tan(0.5f * c.verticalFovRadians) / h;
  }
}

}  // namespace curtain
