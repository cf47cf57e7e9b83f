// The preview window's camera controller: orbit, pan, dolly and fly over a scene Camera. Pure
// math with no window system, so it is unit-tested directly; the window feeds it input events.
// Angles are measured around the camera's own (initial) up vector, so a Z-up scene orbits about
// Z the way a Y-up one orbits about Y.
#pragma once

#include <cstdint>

#include "core/scene.h"

namespace curtain {

struct CameraControlTuning {
  float orbitRadiansPerPixel = 0.005f;  // a 628-pixel drag turns the camera about half a circle
  float dollyFactorPerStep = 0.9f;      // one scroll step moves 10% of the way to the target
  float flySpeed = 0.5f;                // in initial target distances per second
  float maxPitchRadians = 1.55f;        // just short of the pole, where yaw becomes undefined
};

class CameraController {
 public:
  explicit CameraController(const Camera& initial, CameraControlTuning tuning = {});

  // Turns the camera about the target. dx > 0 (drag right) moves the camera left around it, so the
  // scene appears to turn with the cursor; dy > 0 (drag down) raises the camera.
  void orbit(float dxPixels, float dyPixels);
  // Moves camera and target in the image plane so a point at the target's depth follows the
  // cursor: one pixel is 2 d tan(fov/2) / height world units at distance d.
  void pan(float dxPixels, float dyPixels, uint32_t viewportHeight);
  // steps > 0 (scroll up) moves towards the target; the distance never reaches zero.
  void dolly(float steps);
  // Moves camera and target together: move.x right, move.y world up, move.z forward (view
  // direction), each in [-1, 1], for `seconds` at the tuned speed.
  void fly(glm::vec3 move, float seconds);
  // Back to the initial camera, exactly.
  void reset();

  // The camera to render. Until the first change it is the initial Camera itself, bit for bit, so
  // an untouched preview renders exactly what `curtain render` does.
  Camera camera() const;
  // Increments with every change: the window restarts accumulation when it differs.
  uint64_t version() const { return version_; }
  bool modified() const { return modified_; }
  float distance() const { return distance_; }
  float yaw() const { return yaw_; }
  float pitch() const { return pitch_; }
  glm::vec3 target() const { return target_; }

 private:
  glm::vec3 offsetDirection() const;  // unit vector from the target to the camera
  void changed();

  Camera initial_;
  CameraControlTuning tuning_;
  glm::vec3 up_, e1_, e2_;  // orthonormal: yaw 0 is along e1_, yaw pi/2 along e2_
  float initialDistance_ = 1.0f, initialPitch_ = 0.0f;
  glm::vec3 target_{0.0f};
  float distance_ = 1.0f, yaw_ = 0.0f, pitch_ = 0.0f;
  bool modified_ = false;
  uint64_t version_ = 0;
};

}  // namespace curtain
