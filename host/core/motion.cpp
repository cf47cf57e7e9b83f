#include "motion.h"

#include <algorithm>
#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

#include "error.h"

namespace curtain {

glm::dmat4 TrsTransform::matrix() const {
  return glm::translate(glm::dmat4(1.0), translation) * glm::mat4_cast(rotation) *
         glm::scale(glm::dmat4(1.0), scale);
}

std::vector<glm::mat4> trsMotionKeys(const TrsTransform& open, const TrsTransform& close,
                                     uint32_t segments) {
  CURTAIN_CHECK_LT(0u, segments);
  std::vector<glm::mat4> keys;
  for (uint32_t k = 0; k <= segments; ++k) {
    keys.emplace_back(interpolateTrs(open, close, double(k) / segments).matrix());
  }
  return keys;
}

TrsTransform interpolateTrs(const TrsTransform& a, const TrsTransform& b, double f) {
  TrsTransform r;
  r.translation = glm::mix(a.translation, b.translation, f);
  r.scale = glm::mix(a.scale, b.scale, f);
  // q and -q are the same rotation: flip b onto a's hemisphere so the slerp takes the short arc.
  glm::dquat qb = glm::dot(a.rotation, b.rotation) < 0.0 ? -b.rotation : b.rotation;
  r.rotation = glm::normalize(glm::slerp(a.rotation, qb, f));
  return r;
}

double rotationAngle(const glm::dquat& a, const glm::dquat& b) {
  const double c = std::min(1.0, std::fabs(glm::dot(glm::normalize(a), glm::normalize(b))));
  return 2.0 * std::acos(c);
}

uint32_t segmentsForRotation(double sweptRadians) {
  const double perSegment = 2.0 * std::acos(1.0 - kMotionChordTolerance);
  const double k = std::ceil(std::max(sweptRadians, 0.0) / perSegment);
  return static_cast<uint32_t>(std::clamp(k, 1.0, double(gpu::MOTION_MAX_SEGMENTS)));
}

double motionKeyTime(const Camera& camera, uint32_t k, uint32_t segments) {
  const double open = camera.shutterOpen, close = camera.shutterClose;
  return segments == 0 ? open : open + (close - open) * double(k) / double(segments);
}

namespace {

bool shutterIsOpen(const Camera& camera) { return camera.shutterClose > camera.shutterOpen; }

}  // namespace

std::vector<glm::dmat4> instanceMotionKeys(const Camera& camera, const MeshInstance& instance) {
  const glm::dvec3 v(instance.velocity);
  std::vector<glm::dmat4> keys;
  for (const glm::mat4& m : instance.motionKeys) keys.emplace_back(m);
  if (keys.empty()) keys.emplace_back(instance.objectToWorld);
  if (!shutterIsOpen(camera)) {
    return {glm::translate(glm::dmat4(1.0), double(camera.shutterOpen) * v) * keys[0]};
  }
  if (keys.size() == 1) {
    if (v == glm::dvec3(0.0)) return keys;
    keys.push_back(keys[0]);  // the K = 1 case: translation only
  }
  const uint32_t segments = static_cast<uint32_t>(keys.size() - 1);
  for (uint32_t k = 0; k <= segments; ++k) {
    keys[k] = glm::translate(glm::dmat4(1.0), motionKeyTime(camera, k, segments) * v) * keys[k];
  }
  return keys;
}

std::vector<SphereMotionKey> sphereMotionKeys(const Camera& camera, const SphereDesc& sphere) {
  const glm::dvec3 v(sphere.velocity);
  std::vector<SphereMotionKey> keys;
  for (const SphereKey& k : sphere.motionKeys) keys.push_back({glm::dvec3(k.center), k.radius});
  if (keys.empty()) keys.push_back({glm::dvec3(sphere.center), sphere.radius});
  if (!shutterIsOpen(camera)) {
    keys.resize(1);
    keys[0].center += double(camera.shutterOpen) * v;
    return keys;
  }
  if (keys.size() == 1) {
    if (v == glm::dvec3(0.0)) return keys;
    keys.push_back(keys[0]);
  }
  const uint32_t segments = static_cast<uint32_t>(keys.size() - 1);
  for (uint32_t k = 0; k <= segments; ++k) {
    keys[k].center += motionKeyTime(camera, k, segments) * v;
  }
  return keys;
}

glm::dmat4 keyedTransformAt(const std::vector<glm::dmat4>& keys, double u) {
  if (keys.size() == 1) return keys[0];
  const double segments = double(keys.size() - 1);
  const double x = std::clamp(u, 0.0, 1.0) * segments;
  const size_t s = static_cast<size_t>(std::min(std::floor(x), segments - 1.0));
  const double f = x - double(s);
  return (1.0 - f) * keys[s] + f * keys[s + 1];
}

}  // namespace curtain
