// Scene camera -> the GPU's CameraParams (docs/whitted.md, "Camera rays").
#pragma once

#include "core/scene.h"

namespace curtain {

gpu::CameraParams makeCameraParams(const Camera& camera, uint32_t width, uint32_t height);

}  // namespace curtain
