// Keyframed motion blur (docs/distribution.md, "Motion"): how an object's motion over the shutter
// becomes the K + 1 keys of the Scene model (MeshInstance::motionKeys, SphereDesc::motionKeys),
// and how many segments K a rotation needs. Between keys every point moves linearly (Embree's
// multi-segment motion blur), so a rotation is approximated by K chords of its arc.
#pragma once

#include <cstdint>
#include <vector>

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

#include "scene.h"

namespace curtain {

// A transform as translation * rotation * scale (glTF's and the JSON format's order).
struct TrsTransform {
  glm::dvec3 translation{0.0};
  glm::dquat rotation{1.0, 0.0, 0.0, 0.0};  // unit
  glm::dvec3 scale{1.0};
  glm::dmat4 matrix() const;
};

// pbrt-v4's AnimatedTransform between two TRS transforms: translation and scale lerped, rotation
// slerped along the shorter arc; f = 0 gives a, f = 1 gives b.
TrsTransform interpolateTrs(const TrsTransform& a, const TrsTransform& b, double f);

// K + 1 = segments + 1 keys (MeshInstance::motionKeys) of the motion from `open` to `close`:
// interpolateTrs at k / K.
std::vector<glm::mat4> trsMotionKeys(const TrsTransform& open, const TrsTransform& close,
                                     uint32_t segments);

// The angle (radians, in [0, pi]) of the rotation that takes a to b, the shorter way round.
double rotationAngle(const glm::dquat& a, const glm::dquat& b);

// Chord tolerance of the segment choice: a point at distance r from the rotation axis, swept
// through angle theta by one linear segment, leaves its arc by r (1 - cos(theta / 2)) at most;
// K is the least number of segments that keeps this under kMotionChordTolerance * r (so under
// that fraction of the object's size), capped at gpu::MOTION_MAX_SEGMENTS. 1e-3 allows 0.0894
// radians per segment: 18 segments for a quarter turn, the cap of 64 from 5.72 radians (328
// degrees) on, beyond which the chord error grows past the tolerance.
constexpr double kMotionChordTolerance = 1e-3;
uint32_t segmentsForRotation(double sweptRadians);

// Scene time of key k of K over the camera's shutter.
double motionKeyTime(const Camera& camera, uint32_t k, uint32_t segments);

// An instance's object-to-world transforms over the shutter, velocity applied: one transform when
// it stands still for this render (no velocity and no keys, or an empty shutter: then its pose at
// shutter open), else the K + 1 keys.
std::vector<glm::dmat4> instanceMotionKeys(const Camera& camera, const MeshInstance& instance);
// A sphere's centre and radius at one key, in double: the velocity is applied in double, so that
// a sphere far from the origin moves by its velocity and not by the float steps of its position.
struct SphereMotionKey {
  glm::dvec3 center{0.0};
  double radius = 1.0;
};
std::vector<SphereMotionKey> sphereMotionKeys(const Camera& camera, const SphereDesc& sphere);

// The piecewise-linear transform of `keys` (K + 1 over [0, 1]) at shutter fraction u: between two
// keys it is their lerp, which moves every point linearly as the model says.
glm::dmat4 keyedTransformAt(const std::vector<glm::dmat4>& keys, double u);

}  // namespace curtain
