#include "core/camera_basis.h"

#include <glm/glm.hpp>
#include <sstream>

namespace curtain {

namespace {

std::string text(glm::vec3 v) {
  std::ostringstream s;
  s << "(" << v.x << ", " << v.y << ", " << v.z << ")";
  return s.str();
}

}  // namespace

std::string cameraBasisProblem(const Camera& camera) {
  const glm::vec3 view = camera.target - camera.position;
  if (glm::length(view) == 0.0f) return "camera target equals its position";
  if (glm::length(camera.up) == 0.0f) return "camera up is zero";
  const float sine =
      glm::length(glm::cross(glm::normalize(view), glm::normalize(camera.up)));
  if (!(sine >= kMinCameraUpSine)) {
    return "camera up " + text(camera.up) + " is parallel to the view direction " +
           text(glm::normalize(view)) + " (give an up vector at an angle to it)";
  }
  return {};
}

Status validateCameraBasis(const Camera& camera, const std::string& where) {
  const std::string problem = cameraBasisProblem(camera);
  if (problem.empty()) return {};
  return makeError(where, problem);
}

}  // namespace curtain
