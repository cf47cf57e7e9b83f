// Camera rays (docs/whitted.md, "Camera rays").
#ifndef CURTAIN_LIB_CAMERA_GLSL
#define CURTAIN_LIB_CAMERA_GLSL
#include "lib/common.glsl"

void pinholeRay(CameraParams cam, uvec2 pixel, uvec2 size, vec2 subPixel,
                out vec3 origin, out vec3 dir) {
  float ndcX = 2.0 * (float(pixel.x) + subPixel.x) / float(size.x) - 1.0;
  float ndcY = 1.0 - 2.0 * (float(pixel.y) + subPixel.y) / float(size.y);
  origin = cam.position;
  dir = normalize(cam.forward + (ndcX * cam.tanHalfFovY * cam.aspect) * cam.right +
                  (ndcY * cam.tanHalfFovY) * cam.up);
}
#endif
