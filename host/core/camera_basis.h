// The one rule for a Camera's orientation, shared by scene loading (scene_loader.cpp), the GPU
// camera (render/camera_params.cpp) and the oracle (oracle/camera.cpp): the basis is defined when
// the view direction (target - position) is not zero and the up vector is neither zero nor
// parallel to it. "Parallel" means the sine of the angle between them is below kMinCameraUpSine.
// A camera breaking the rule is refused, never repaired (no silent swap of the up vector).
#pragma once

#include <string>

#include "core/error.h"
#include "core/scene.h"

namespace curtain {

// float32 resolves directions about 6e-8 apart; 1e-6 leaves a basis whose right vector
// normalize(cross(forward, up)) keeps about 4 significant digits.
inline constexpr float kMinCameraUpSine = 1e-6f;

// Empty when the rule holds, else the reason ("camera up (0, 1, 0) is parallel to the view
// direction (0, -1, 0)", "camera target equals its position", "camera up is zero").
std::string cameraBasisProblem(const Camera& camera);

// "<where>: <cameraBasisProblem>" as an Error, or ok.
Status validateCameraBasis(const Camera& camera, const std::string& where);

}  // namespace curtain
