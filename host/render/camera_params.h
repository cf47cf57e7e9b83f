// Scene camera -> the GPU's CameraParams (docs/whitted.md, "Camera rays").
#pragma once

#include "core/scene.h"

namespace curtain {

// The position relative to worldOrigin, the scene point the GPU scene was uploaded around
// (uploadScene); the default keeps world coordinates.
// The angle one pixel of a `height`-pixel image subtends at the camera, the spread of the ray
// cones that choose texture levels (docs/textures.md): 2 tan(fov/2) / height for pinhole and thin
// lens, the fisheye's fov / height, pi / height for the equirectangular and dome cameras.
float pixelSpreadAngle(const Camera& camera, uint32_t height);

gpu::CameraParams makeCameraParams(const Camera& camera, uint32_t width, uint32_t height,
                                   const glm::dvec3& worldOrigin = glm::dvec3(0.0));

}  // namespace curtain
