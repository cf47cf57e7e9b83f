#include "camera.h"

#include <cmath>
#include <string>

namespace curtain::oracle {

Result<PinholeCamera> makePinholeCamera(const Camera& camera, uint32_t width, uint32_t height) {
  if (camera.projection != gpu::CAMERA_PINHOLE) {
    return makeError("oracle", "camera projection " + std::to_string(camera.projection) +
                                   " is not supported (only pinhole, CAMERA_PINHOLE = 0)");
  }
  if (width == 0 || height == 0) return makeError("oracle", "image size must be positive");
  PinholeCamera c;
  c.position = glm::dvec3(camera.position);
  glm::dvec3 view = glm::dvec3(camera.target) - c.position;
  if (glm::length(view) == 0.0) return makeError("oracle", "camera target equals its position");
  c.forward = glm::normalize(view);
  glm::dvec3 side = glm::cross(c.forward, glm::dvec3(camera.up));
  if (glm::length(side) == 0.0) {
    return makeError("oracle", "camera up is parallel to the view direction");
  }
  c.right = glm::normalize(side);
  c.up = glm::cross(c.right, c.forward);
  c.tanHalf = std::tan(0.5 * double(camera.verticalFovRadians));
  c.aspect = double(width) / double(height);
  c.width = width;
  c.height = height;
  return c;
}

Ray cameraRay(const PinholeCamera& c, uint32_t x, uint32_t y, glm::dvec2 sub) {
  double ndcX = 2.0 * (double(x) + sub.x) / double(c.width) - 1.0;
  double ndcY = 1.0 - 2.0 * (double(y) + sub.y) / double(c.height);
  glm::dvec3 dir = c.forward + ndcX * c.tanHalf * c.aspect * c.right + ndcY * c.tanHalf * c.up;
  return Ray{c.position, glm::normalize(dir)};
}

}  // namespace curtain::oracle
