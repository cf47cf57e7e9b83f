// Scene camera -> the GPU's CameraParams (docs/whitted.md, "Camera rays").
#pragma once

#include "core/scene.h"

namespace curtain {

// The position relative to worldOrigin, the scene point the GPU scene was uploaded around
// (uploadScene); the default keeps world coordinates.
gpu::CameraParams makeCameraParams(const Camera& camera, uint32_t width, uint32_t height,
                                   const glm::dvec3& worldOrigin = glm::dvec3(0.0));

}  // namespace curtain
