#include "camera_controller.h"

#include <algorithm>
#include <cmath>

namespace curtain {

namespace {
glm::vec3 anyPerpendicular(glm::vec3 n) {
  glm::vec3 a = std::abs(n.x) < 0.9f ? glm::vec3(1, 0, 0) : glm::vec3(0, 1, 0);
  return glm::normalize(glm::cross(n, a));
}
}  // namespace

CameraController::CameraController(const Camera& initial, CameraControlTuning tuning)
    : initial_(initial), tuning_(tuning) {
  glm::vec3 offset = initial.position - initial.target;
  float d = glm::length(offset);
  // A camera on its target has no orbit radius; look down -Z from one unit away instead.
  if (!(d > 0.0f)) {
    offset = glm::vec3(0, 0, 1);
    d = 1.0f;
  }
  glm::vec3 dir = offset / d;
  up_ = glm::length(initial.up) > 0.0f ? glm::normalize(initial.up) : glm::vec3(0, 1, 0);
  glm::vec3 flat = dir - up_ * glm::dot(dir, up_);
  // Looking straight along up: any horizontal axis serves as yaw 0.
  e1_ = glm::length(flat) > 1e-6f ? glm::normalize(flat) : anyPerpendicular(up_);
  e2_ = glm::cross(up_, e1_);
  initialDistance_ = d;
  initialPitch_ = std::asin(std::clamp(glm::dot(dir, up_), -1.0f, 1.0f));
  reset();
  version_ = 0;
}

void CameraController::reset() {
  target_ = initial_.target;
  distance_ = initialDistance_;
  yaw_ = 0.0f;
  pitch_ = std::clamp(initialPitch_, -tuning_.maxPitchRadians, tuning_.maxPitchRadians);
  modified_ = false;
  ++version_;
}

void CameraController::changed() {
  modified_ = true;
  ++version_;
}

glm::vec3 CameraController::offsetDirection() const {
  float c = std::cos(pitch_);
  return c * (std::cos(yaw_) * e1_ + std::sin(yaw_) * e2_) + std::sin(pitch_) * up_;
}

void CameraController::orbit(float dx, float dy) {
  if (dx == 0.0f && dy == 0.0f) return;
  yaw_ -= dx * tuning_.orbitRadiansPerPixel;
  pitch_ = std::clamp(pitch_ + dy * tuning_.orbitRadiansPerPixel, -tuning_.maxPitchRadians,
                      tuning_.maxPitchRadians);
  changed();
}

void CameraController::pan(float dx, float dy, uint32_t viewportHeight) {
  if ((dx == 0.0f && dy == 0.0f) || viewportHeight == 0) return;
  glm::vec3 forward = -offsetDirection();
  glm::vec3 right = glm::normalize(glm::cross(forward, up_));
  glm::vec3 camUp = glm::cross(right, forward);
  float worldPerPixel =
      2.0f * distance_ * std::tan(0.5f * initial_.verticalFovRadians) / float(viewportHeight);
  // Dragging right moves the scene right, so the camera (and its target) move left.
  target_ += (-dx * right + dy * camUp) * worldPerPixel;
  changed();
}

void CameraController::dolly(float steps) {
  if (steps == 0.0f) return;
  distance_ = std::max(distance_ * std::pow(tuning_.dollyFactorPerStep, steps),
                       1e-4f * initialDistance_);
  changed();
}

void CameraController::fly(glm::vec3 move, float seconds) {
  if (move == glm::vec3(0.0f) || seconds <= 0.0f) return;
  glm::vec3 forward = -offsetDirection();
  glm::vec3 right = glm::normalize(glm::cross(forward, up_));
  float step = tuning_.flySpeed * initialDistance_ * seconds;
  target_ += (move.x * right + move.y * up_ + move.z * forward) * step;
  changed();
}

Camera CameraController::camera() const {
  if (!modified_) return initial_;
  Camera c = initial_;
  c.target = target_;
  c.position = target_ + distance_ * offsetDirection();
  c.up = up_;
  return c;
}

}  // namespace curtain
