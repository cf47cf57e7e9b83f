// Spheres: flattened with their motion keys (gpu_types.h "Keyframed motion blur"), their bounds
// and area. Never cut by spatial splits: a sphere's parts cost a whole test each.
#include <cmath>

#include "core/error.h"
#include "core/motion.h"
#include "primitive_kind.h"

namespace curtain {

namespace {

void appendSphere(const Scene& scene, const SphereDesc& s, GpuGeometry& g) {
  const std::vector<SphereMotionKey> keys = sphereMotionKeys(scene.camera, s);
  const uint32_t segments = static_cast<uint32_t>(keys.size() - 1);
  CURTAIN_CHECK_LE(segments, gpu::MOTION_MAX_SEGMENTS);
  gpu::Sphere sphere{glm::vec3(keys[0].center), float(keys[0].radius), s.material, 0u};
  if (segments > 0) {
    // The first key shares the word with K: a documented limit of 2^24 sphere keys per scene.
    CURTAIN_CHECK_LE(g.sphereMotion.size() + segments, size_t(gpu::SPHERE_MOTION_FIRST_MASK));
    sphere.motion = (segments << gpu::SPHERE_MOTION_SHIFT) | uint32_t(g.sphereMotion.size());
    for (uint32_t k = 1; k <= segments; ++k) {
      // The displacement from key 0 in double, rounded once (gpu_types.h: displacements, so
      // that moving the whole scene leaves them unchanged).
      g.sphereMotion.push_back({glm::vec3(keys[k].center - keys[0].center), float(keys[k].radius)});
    }
  }
  g.spheres.push_back(sphere);
}

void flatten(const Scene& scene, GpuGeometry& g) {
  for (const SphereDesc& s : scene.spheres) appendSphere(scene, s, g);
}

size_t count(const GpuGeometry& g) { return g.spheres.size(); }

bool inTree(const GpuGeometry&, uint32_t) { return true; }

// A moving sphere is bounded by the union of its bounds at every key: between two keys its centre
// and radius move linearly.
Bounds3 bounds(const GpuGeometry& g, uint32_t index) {
  Bounds3 b;
  const gpu::Sphere& s = g.spheres[index];
  const uint32_t segments = s.motion >> gpu::SPHERE_MOTION_SHIFT;
  const uint32_t first = s.motion & gpu::SPHERE_MOTION_FIRST_MASK;
  for (uint32_t k = 0; k <= segments; ++k) {
    const gpu::SphereMotion key =
        k == 0 ? gpu::SphereMotion{glm::vec3(0.0f), s.radius} : g.sphereMotion[first + k - 1];
    const glm::vec3 c = s.center + key.offset;
    // Pad by a relative 1e-6 so that float rounding of centre +- radius never clips the surface.
    glm::vec3 rr(key.radius * (1.0f + 1e-6f) + 1e-6f * glm::length(c));
    rr += 1e-6f * (glm::abs(c) + glm::abs(key.offset));
    b.extend(c - rr);
    b.extend(c + rr);
  }
  return b;
}

double area(const GpuGeometry& g, uint32_t index) {
  return 4.0 * M_PI * double(g.spheres[index].radius) * g.spheres[index].radius;
}

bool splittable(const GpuGeometry&, uint32_t) { return false; }

}  // namespace

const PrimitiveKindOps& spherePrimitive() {
  static const PrimitiveKindOps ops{gpu::PRIM_SPHERE, "sphere", flatten,    count,  inTree,
                                    bounds,           area,     splittable, nullptr};
  return ops;
}

}  // namespace curtain
