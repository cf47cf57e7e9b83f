// The "motion" key of meshes, glTF includes and spheres in the Curtain JSON format
// (scenes/FORMAT.md, docs/distribution.md "Motion"): the object's transform at shutter open and
// at shutter close, interpolated over the shutter as pbrt's AnimatedTransform does (translation
// and scale lerped, rotation slerped the shorter way), then sampled into the Scene model's K + 1
// keys (host/core/motion.h).
#pragma once

#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "../error.h"
#include "../motion.h"
#include "json_fields.h"

namespace curtain {

struct JsonMotion {
  TrsTransform open;
  TrsTransform close;
  uint32_t segments = 1;  // "segments", else segmentsForRotation of the rotation between the ends
  // The animated transform at shutter fraction u in [0, 1].
  glm::dmat4 at(double u) const { return interpolateTrs(open, close, u).matrix(); }
};

// {"open": transform, "close": transform, "segments": 1..MOTION_MAX_SEGMENTS}; an absent "open" or
// "close" is the identity. Transforms are {"translate", "rotate", "scale"} as in "transform".
Result<JsonMotion> parseJsonMotion(const JsonNode& node);

// Keys k = 0..K of a mesh: motion.at(k / K) * transform.
std::vector<glm::mat4> meshMotionKeys(const JsonMotion& motion, const glm::mat4& transform);

// Keys of a glTF include's instance: the include's motion applied on top of the instance's own
// keys (its file's animation) or its objectToWorld, with K the larger of the two; own keys are
// resampled at the new key times by their piecewise-linear motion.
std::vector<glm::mat4> composeMotionKeys(const JsonMotion& motion, const MeshInstance& instance);

// Keys of a sphere: centre through motion.at(k / K), radius times the (uniform) scale. A scale
// that is not uniform would make an ellipsoid: "<pointer>: a sphere's motion must scale
// uniformly, got [1,2,1]".
Result<std::vector<SphereKey>> sphereMotionKeys(const JsonMotion& motion, const SphereDesc& sphere,
                                                const JsonNode& motionNode);

}  // namespace curtain
