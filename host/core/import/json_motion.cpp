#include "json_motion.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include "json_scene_parts.h"

namespace curtain {

Result<JsonMotion> parseJsonMotion(const JsonNode& node) {
  CURTAIN_TRY(checkKeys(node, {"open", "close", "segments"}));
  JsonMotion m;
  CURTAIN_TRY(readOptionalKey(node, "open", m.open, parseJsonTrs));
  CURTAIN_TRY(readOptionalKey(node, "close", m.close, parseJsonTrs));
  m.segments = segmentsForRotation(rotationAngle(m.open.rotation, m.close.rotation));
  CURTAIN_TRY(readOptionalKey(node, "segments", m.segments, [](const JsonNode& n) {
    return readInteger(n, 1, gpu::MOTION_MAX_SEGMENTS);
  }));
  return m;
}

std::vector<glm::mat4> meshMotionKeys(const JsonMotion& motion, const glm::mat4& transform) {
  std::vector<glm::mat4> keys;
  for (uint32_t k = 0; k <= motion.segments; ++k) {
    keys.emplace_back(motion.at(double(k) / motion.segments) * glm::dmat4(transform));
  }
  return keys;
}

std::vector<glm::mat4> composeMotionKeys(const JsonMotion& motion, const MeshInstance& instance) {
  std::vector<glm::dmat4> own;
  for (const glm::mat4& m : instance.motionKeys) own.emplace_back(m);
  if (own.empty()) own.emplace_back(instance.objectToWorld);
  const uint32_t segments = std::max(motion.segments, static_cast<uint32_t>(own.size() - 1));
  std::vector<glm::mat4> keys;
  for (uint32_t k = 0; k <= segments; ++k) {
    const double u = double(k) / segments;
    keys.emplace_back(motion.at(u) * keyedTransformAt(own, u));
  }
  return keys;
}

Result<std::vector<SphereKey>> sphereMotionKeys(const JsonMotion& motion, const SphereDesc& sphere,
                                                const JsonNode& motionNode) {
  const std::pair<const char*, glm::dvec3> ends[] = {{"open", motion.open.scale},
                                                     {"close", motion.close.scale}};
  for (const auto& [end, s] : ends) {
    if (s.x != s.y || s.y != s.z) {
      return motionNode.child(end).child("scale").error(
          "a sphere's motion must scale uniformly, got " +
          describeJson(motionNode.child(end).child("scale").value));
    }
  }
  std::vector<SphereKey> keys;
  for (uint32_t k = 0; k <= motion.segments; ++k) {
    const double u = double(k) / motion.segments;
    const TrsTransform trs = interpolateTrs(motion.open, motion.close, u);
    keys.push_back({glm::vec3(trs.matrix() * glm::dvec4(glm::dvec3(sphere.center), 1.0)),
                    float(sphere.radius * std::fabs(trs.scale.x))});
  }
  return keys;
}

}  // namespace curtain
