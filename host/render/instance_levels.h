// The two-level BVH's buffers (docs/instancing.md): the top level's 4-wide nodes and references
// followed by every instanced mesh's, with the meshes' object-space triangles after the world
// ones, so that one node, reference and triangle buffer serves both levels. The traversal tells
// the levels apart by the reference kind (PRIM_INSTANCE in the top level only) and starts a mesh
// at Instance::meshRoot.
#pragma once

#include <vector>

#include "core/bvh.h"
#include "core/bvh_wide.h"
#include "core/gpu_geometry.h"

namespace curtain {

struct InstanceLevels {
  std::vector<gpu::WideBvhNode> nodes;
  std::vector<uint32_t> primRefs;
  std::vector<gpu::Triangle> triangles;
  std::vector<gpu::TriangleNormals> triangleNormals;
  std::vector<gpu::TriangleAttributes> triangleAttributes;
  std::vector<gpu::Instance> instances;
};

// g: the world geometry already relative to worldOrigin (its instances' transforms are not: they
// are made relative here, in double); top: its tree collapsed; topRefs: its references; meshBvhs:
// core/instancing.h's bottom level. Fails when an index would not fit a child word.
Result<InstanceLevels> mergeInstanceLevels(const GpuGeometry& g, const WideBvh& top,
                                           const std::vector<uint32_t>& topRefs,
                                           const std::vector<Bvh>& meshBvhs,
                                           const glm::dvec3& worldOrigin);

// The GPU record of one placed instance, its transforms relative to worldOrigin.
gpu::Instance makeGpuInstance(const PlacedInstance& placed, uint32_t meshRoot,
                              const glm::dvec3& worldOrigin);

}  // namespace curtain
