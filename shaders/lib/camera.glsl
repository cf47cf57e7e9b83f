// Camera rays (docs/whitted.md and docs/distribution.md, "Camera rays"). Projections the scene
// does not use are compiled out (lib/features.glsl).
#ifndef CURTAIN_LIB_CAMERA_GLSL
#define CURTAIN_LIB_CAMERA_GLSL
#include "lib/common.glsl"
#include "lib/features.glsl"
#include "lib/warps.glsl"

void pinholeRay(CameraParams cam, uvec2 pixel, uvec2 size, vec2 subPixel,
                out vec3 origin, out vec3 dir) {
  float ndcX = 2.0 * (float(pixel.x) + subPixel.x) / float(size.x) - 1.0;
  float ndcY = 1.0 - 2.0 * (float(pixel.y) + subPixel.y) / float(size.y);
  origin = cam.position;
  dir = normalize(cam.forward + (ndcX * cam.tanHalfFovY * cam.aspect) * cam.right +
                  (ndcY * cam.tanHalfFovY) * cam.up);
}

// Equidistant fisheye: false outside the image circle (no ray, radiance 0).
bool fisheyeRay(CameraParams cam, uvec2 pixel, uvec2 size, vec2 subPixel, float fov, out vec3 dir) {
  float px = (2.0 * (float(pixel.x) + subPixel.x) / float(size.x) - 1.0) * cam.aspect;
  float py = 1.0 - 2.0 * (float(pixel.y) + subPixel.y) / float(size.y);
  float r = sqrt(px * px + py * py);
  dir = cam.forward;
  if (r > 1.0) return false;
  float theta = r * 0.5 * fov;
  float phi = atan(py, px);
  dir = cos(theta) * cam.forward + sin(theta) * (cos(phi) * cam.right + sin(phi) * cam.up);
  return true;
}

vec3 equirectangularDir(CameraParams cam, uvec2 pixel, uvec2 size, vec2 subPixel) {
  float u = (float(pixel.x) + subPixel.x) / float(size.x);
  float v = (float(pixel.y) + subPixel.y) / float(size.y);
  float phi = 2.0 * PI * (u - 0.5), theta = PI * v;
  return sin(theta) * sin(phi) * cam.right + cos(theta) * cam.up + sin(theta) * cos(phi) * cam.forward;
}

// The camera ray of one sample; false when the sample falls outside a fisheye's circle.
bool cameraRay(CameraParams cam, uvec2 pixel, uvec2 size, vec2 subPixel, vec2 lensSample,
               out vec3 origin, out vec3 dir) {
  origin = cam.position;
  if (HAS_CAMERA_FISHEYE && cam.projection == CAMERA_FISHEYE) {
    return fisheyeRay(cam, pixel, size, subPixel, cam.fisheyeFov, dir);
  }
  if (HAS_CAMERA_DOME && cam.projection == CAMERA_DOME) {
    return fisheyeRay(cam, pixel, size, subPixel, PI, dir);
  }
  if (HAS_CAMERA_PANORAMA && cam.projection == CAMERA_EQUIRECTANGULAR) {
    dir = equirectangularDir(cam, pixel, size, subPixel);
    return true;
  }
  pinholeRay(cam, pixel, size, subPixel, origin, dir);
  if (HAS_DEPTH_OF_FIELD && cam.lensRadius > 0.0) {
    vec3 focus = cam.position + dir * (cam.focusDistance / dot(dir, cam.forward));
    vec2 l = cam.lensRadius * concentricDisk(lensSample);
    origin = cam.position + l.x * cam.right + l.y * cam.up;
    dir = normalize(focus - origin);
  }
  return true;
}
#endif
