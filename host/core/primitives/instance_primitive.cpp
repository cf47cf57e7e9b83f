// Instances (docs/instancing.md): the top level's primitives when the two-level BVH is on. Each
// instanced mesh is appended once, in its own space, to GpuGeometry::instancedMeshes; every
// instance of it becomes a PlacedInstance, bounded by its mesh's box carried to world space.
#include <algorithm>
#include <cmath>
#include <map>

#include "bounds_rounding.h"
#include "core/instancing.h"
#include "primitive_kind.h"

namespace curtain {

namespace {

void flatten(const Scene& scene, GpuGeometry& g) {
  if (!g.instancing) return;
  const std::vector<bool> instanced = instancedMeshes(scene);
  std::map<uint32_t, uint32_t> slot;  // scene mesh -> instancedMeshes index
  for (const MeshInstance& inst : scene.instances) {
    if (!instanced[inst.mesh]) continue;
    auto [it, added] = slot.emplace(inst.mesh, uint32_t(g.instancedMeshes.size()));
    if (added) {
      InstancedMesh m;
      m.sceneMesh = inst.mesh;
      m.geometry.shutterOpen = m.geometry.shutterClose = g.shutterOpen;
      appendObjectMesh(scene, inst.mesh, m.geometry);
      for (const gpu::Triangle& t : m.geometry.triangles) {
        if (isDegenerate(t)) continue;
        m.bounds.extend(t.v0);
        m.bounds.extend(t.v1);
        m.bounds.extend(t.v2);
        m.area += glm::length(glm::cross(glm::dvec3(t.v1 - t.v0), glm::dvec3(t.v2 - t.v0)));
      }
      g.instancedMeshes.push_back(std::move(m));
    }
    g.instances.push_back(PlacedInstance{it->second, glm::dmat4(inst.objectToWorld)});
  }
}

size_t count(const GpuGeometry& g) { return g.instances.size(); }

const InstancedMesh& meshOf(const GpuGeometry& g, uint32_t index) {
  return g.instancedMeshes[g.instances[index].mesh];
}

// A mesh of degenerate triangles only is never hit.
bool inTree(const GpuGeometry& g, uint32_t index) { return !meshOf(g, index).bounds.empty(); }

// The eight corners of the mesh's box carried to world space in double, rounded outward and
// widened by 2^-20 of the box's magnitude: the GPU maps the ray by the float inverse of the
// (camera-relative, float) transform, a few float roundings away from the exact map.
Bounds3 bounds(const GpuGeometry& g, uint32_t index) {
  const Bounds3& box = meshOf(g, index).bounds;
  const glm::dmat4& m = g.instances[index].objectToWorld;
  glm::dvec3 lo(INFINITY), hi(-INFINITY);
  for (int c = 0; c < 8; ++c) {
    const glm::dvec3 p((c & 1) ? box.max.x : box.min.x, (c & 2) ? box.max.y : box.min.y,
                       (c & 4) ? box.max.z : box.min.z);
    const glm::dvec3 w = glm::dvec3(m * glm::dvec4(p, 1.0));
    lo = glm::min(lo, w);
    hi = glm::max(hi, w);
  }
  const glm::dvec3 magnitude = glm::max(glm::abs(lo), glm::abs(hi)) + (hi - lo);
  const glm::dvec3 pad = std::ldexp(1.0, -20) * magnitude;
  Bounds3 b;
  for (int a = 0; a < 3; ++a) {
    b.min[a] = floatDown(lo[a] - pad[a]);
    b.max[a] = floatUp(hi[a] + pad[a]);
  }
  return b;
}

// The mesh's area scaled by the transform's mean areal factor |det|^(2/3) (exact for similarity
// transforms; an estimate for the occlusion order otherwise).
double area(const GpuGeometry& g, uint32_t index) {
  const double det = std::abs(glm::determinant(glm::dmat3(g.instances[index].objectToWorld)));
  return meshOf(g, index).area * std::cbrt(det * det);
}

bool splittable(const GpuGeometry&, uint32_t) { return false; }

}  // namespace

const PrimitiveKindOps& instancePrimitive() {
  static const PrimitiveKindOps ops{
      gpu::PRIM_INSTANCE, "instance", flatten, count, inTree, bounds, area, splittable, nullptr};
  return ops;
}

}  // namespace curtain
