#include "instance_levels.h"

#include <string>

namespace curtain {

namespace {

// A child word of a tree whose nodes now start at nodeOffset and references at refOffset.
uint32_t rebasedWord(uint32_t word, uint32_t nodeOffset, uint32_t refOffset) {
  if (word == gpu::BVH_WIDE_EMPTY) return word;
  const uint32_t count = word >> gpu::BVH_PACKED_COUNT_SHIFT;
  const uint32_t first = word & gpu::BVH_PACKED_FIRST_MASK;
  if (count == 0) return first + nodeOffset;
  return (count << gpu::BVH_PACKED_COUNT_SHIFT) | (first + refOffset);
}

void rows(const glm::dmat4& m, glm::vec4 out[3]) {
  for (int r = 0; r < 3; ++r) out[r] = glm::vec4(m[0][r], m[1][r], m[2][r], m[3][r]);
}

}  // namespace

gpu::Instance makeGpuInstance(const PlacedInstance& placed, uint32_t meshRoot,
                              const glm::dvec3& worldOrigin) {
  glm::dmat4 toWorld = placed.objectToWorld;
  toWorld[3] -= glm::dvec4(worldOrigin, 0.0);
  gpu::Instance inst{};
  rows(toWorld, inst.objectToWorld);
  rows(glm::inverse(toWorld), inst.worldToObject);
  inst.meshRoot = meshRoot;
  inst.mesh = placed.mesh;
  return inst;
}

Result<InstanceLevels> mergeInstanceLevels(const GpuGeometry& g, const WideBvh& top,
                                           const std::vector<uint32_t>& topRefs,
                                           const std::vector<Bvh>& meshBvhs,
                                           const glm::dvec3& worldOrigin) {
  InstanceLevels out;
  out.nodes = top.nodes;
  out.primRefs = topRefs;
  out.triangles = g.triangles;
  out.triangleNormals = g.triangleNormals;
  out.triangleAttributes = g.triangleAttributes;
  std::vector<uint32_t> meshRoots;
  for (size_t m = 0; m < g.instancedMeshes.size(); ++m) {
    const GpuGeometry& mesh = g.instancedMeshes[m].geometry;
    Result<WideBvh> wide = collapseToWide(meshBvhs[m]);
    if (!wide.ok()) return Error{"instanced mesh " + std::to_string(m) + ": " + wide.error().message};
    const uint64_t nodeOffset = out.nodes.size(), refOffset = out.primRefs.size();
    const uint64_t triangleOffset = out.triangles.size();
    if (nodeOffset + wide->nodes.size() > gpu::BVH_PACKED_FIRST_MASK ||
        refOffset + meshBvhs[m].primRefs.size() > gpu::BVH_PACKED_FIRST_MASK ||
        triangleOffset + mesh.triangles.size() > gpu::PRIM_INDEX_MASK) {
      return Error{"the two-level BVH needs more nodes, references or triangles than the "
                   "traversal can index (" + std::to_string(gpu::BVH_PACKED_FIRST_MASK) + ")"};
    }
    meshRoots.push_back(uint32_t(nodeOffset));
    for (gpu::WideBvhNode n : wide->nodes) {
      for (int k = 0; k < 4; ++k) {
        n.children[k] = rebasedWord(n.children[k], uint32_t(nodeOffset), uint32_t(refOffset));
      }
      out.nodes.push_back(n);
    }
    for (uint32_t ref : meshBvhs[m].primRefs) {
      out.primRefs.push_back((ref & ~gpu::PRIM_INDEX_MASK) |
                             ((ref & gpu::PRIM_INDEX_MASK) + uint32_t(triangleOffset)));
    }
    out.triangles.insert(out.triangles.end(), mesh.triangles.begin(), mesh.triangles.end());
    out.triangleNormals.insert(out.triangleNormals.end(), mesh.triangleNormals.begin(),
                               mesh.triangleNormals.end());
    out.triangleAttributes.insert(out.triangleAttributes.end(), mesh.triangleAttributes.begin(),
                                  mesh.triangleAttributes.end());
  }
  out.instances.reserve(g.instances.size());
  for (const PlacedInstance& p : g.instances) {
    out.instances.push_back(makeGpuInstance(p, meshRoots[p.mesh], worldOrigin));
  }
  return out;
}

}  // namespace curtain
