#include "camera.h"

#include <cmath>
#include <numbers>
#include <string>

#include "core/camera_basis.h"
#include "warps.h"

namespace curtain::oracle {

namespace {

Result<PinholeCamera> makeBasis(const Camera& camera, uint32_t width, uint32_t height) {
  if (width == 0 || height == 0) return makeError("oracle", "image size must be positive");
  PinholeCamera c;
  c.position = glm::dvec3(camera.position);
  // The rule every consumer of a Camera shares (core/camera_basis.h); the basis itself is
  // computed here in double precision.
  CURTAIN_TRY(validateCameraBasis(camera, "oracle"));
  c.forward = glm::normalize(glm::dvec3(camera.target) - c.position);
  c.right = glm::normalize(glm::cross(c.forward, glm::dvec3(camera.up)));
  c.up = glm::cross(c.right, c.forward);
  c.tanHalf = std::tan(0.5 * double(camera.verticalFovRadians));
  c.aspect = double(width) / double(height);
  c.width = width;
  c.height = height;
  return c;
}

glm::dvec2 ndc(const PinholeCamera& c, uint32_t x, uint32_t y, glm::dvec2 sub) {
  return {2.0 * (double(x) + sub.x) / double(c.width) - 1.0,
          1.0 - 2.0 * (double(y) + sub.y) / double(c.height)};
}

// Equidistant fisheye: the angle from the axis grows linearly with the distance from the image
// centre, reaching fov / 2 on the inscribed circle (r = 1 in height-normalised units).
std::optional<Ray> fisheyeRay(const PinholeCamera& c, uint32_t x, uint32_t y, glm::dvec2 sub,
                              double fov) {
  const glm::dvec2 n = ndc(c, x, y, sub);
  const double px = n.x * c.aspect, py = n.y;
  const double r = std::sqrt(px * px + py * py);
  if (r > 1.0) return std::nullopt;
  const double theta = r * fov / 2.0;
  const double phi = std::atan2(py, px);
  glm::dvec3 dir = std::cos(theta) * c.forward +
                   std::sin(theta) * (std::cos(phi) * c.right + std::sin(phi) * c.up);
  return Ray{c.position, glm::normalize(dir)};
}

// Equirectangular: longitude phi in [-pi, pi) across the width (0 straight ahead), colatitude
// theta in [0, pi] down the height (0 toward up).
Ray panoramaRay(const PinholeCamera& c, uint32_t x, uint32_t y, glm::dvec2 sub) {
  const double u = (double(x) + sub.x) / double(c.width);
  const double v = (double(y) + sub.y) / double(c.height);
  const double phi = 2.0 * std::numbers::pi * (u - 0.5);
  const double theta = std::numbers::pi * v;
  glm::dvec3 dir = std::sin(theta) * std::sin(phi) * c.right + std::cos(theta) * c.up +
                   std::sin(theta) * std::cos(phi) * c.forward;
  return Ray{c.position, glm::normalize(dir)};
}

}  // namespace

Result<PinholeCamera> makePinholeCamera(const Camera& camera, uint32_t width, uint32_t height) {
  if (camera.projection != gpu::CAMERA_PINHOLE) {
    return makeError("oracle", "camera projection " + std::to_string(camera.projection) +
                                   " is not supported (only pinhole, CAMERA_PINHOLE = 0)");
  }
  return makeBasis(camera, width, height);
}

Ray cameraRay(const PinholeCamera& c, uint32_t x, uint32_t y, glm::dvec2 sub) {
  const glm::dvec2 n = ndc(c, x, y, sub);
  glm::dvec3 dir = c.forward + n.x * c.tanHalf * c.aspect * c.right + n.y * c.tanHalf * c.up;
  return Ray{c.position, glm::normalize(dir)};
}

Result<CameraModel> makeCameraModel(const Camera& camera, uint32_t width, uint32_t height) {
  if (camera.projection > gpu::CAMERA_DOME) {
    return makeError("oracle", "camera projection " + std::to_string(camera.projection) +
                                   " is not supported (CAMERA_PINHOLE 0 .. CAMERA_DOME 4)");
  }
  Result<PinholeCamera> basis = makeBasis(camera, width, height);
  if (!basis) return basis.error();
  CameraModel m;
  m.basis = basis.value();
  m.projection = camera.projection;
  m.lensRadius = camera.lensRadius;
  m.focusDistance = camera.focusDistance;
  m.fisheyeFov = camera.projection == gpu::CAMERA_DOME ? std::numbers::pi
                                                       : double(camera.fisheyeFovRadians);
  m.shutterOpen = camera.shutterOpen;
  m.shutterClose = camera.shutterClose;
  return m;
}

std::optional<Ray> cameraRay(const CameraModel& m, uint32_t x, uint32_t y, glm::dvec2 sub,
                             glm::dvec2 lens) {
  switch (m.projection) {
    case gpu::CAMERA_FISHEYE:
    case gpu::CAMERA_DOME: return fisheyeRay(m.basis, x, y, sub, m.fisheyeFov);
    case gpu::CAMERA_EQUIRECTANGULAR: return panoramaRay(m.basis, x, y, sub);
    default: break;
  }
  Ray pinhole = cameraRay(m.basis, x, y, sub);
  if (!m.usesLens()) return pinhole;
  // Thin lens: every ray through the lens disk toward the point where the pinhole ray meets the
  // plane in focus (at distance focusDistance along forward) converges there (Cook, Porter &
  // Carpenter 1984, "Distributed Ray Tracing"; Kolb et al. 1995 for the thin-lens geometry).
  const PinholeCamera& c = m.basis;
  const glm::dvec3 focus =
      c.position + pinhole.direction * (m.focusDistance / glm::dot(pinhole.direction, c.forward));
  const glm::dvec2 l = m.lensRadius * concentricDisk(lens);
  const glm::dvec3 origin = c.position + l.x * c.right + l.y * c.up;
  return Ray{origin, glm::normalize(focus - origin)};
}

}  // namespace curtain::oracle
