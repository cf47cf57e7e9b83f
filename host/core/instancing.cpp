#include "instancing.h"

#include "gpu_geometry.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace curtain {

namespace {

bool stillInstance(const Scene& scene, const MeshInstance& inst) {
  if (!inst.motionKeys.empty()) return false;
  if (hasMotion(scene) && inst.velocity != glm::vec3(0.0f)) return false;
  const double det = glm::determinant(glm::dmat3(glm::dmat4(inst.objectToWorld)));
  return std::isfinite(det) && det != 0.0;
}

bool worldFreeMaterial(const Scene& scene, uint32_t material) {
  if (material >= scene.materialTextures.size()) return true;
  const MaterialTextures& t = scene.materialTextures[material];
  return t.alphaMode != gpu::ALPHA_MODE_MASK && !t.anyTexture();
}

}  // namespace

std::vector<bool> instancedMeshes(const Scene& scene) {
  std::vector<uint32_t> uses(scene.meshes.size(), 0);
  std::vector<bool> eligible(scene.meshes.size(), true);
  for (const MeshInstance& inst : scene.instances) {
    if (inst.mesh >= scene.meshes.size()) continue;
    ++uses[inst.mesh];
    if (!stillInstance(scene, inst)) eligible[inst.mesh] = false;
  }
  std::vector<bool> instanced(scene.meshes.size(), false);
  for (size_t m = 0; m < scene.meshes.size(); ++m) {
    const Mesh& mesh = scene.meshes[m];
    instanced[m] = uses[m] >= 2 && eligible[m] && mesh.tangents.empty() &&
                   worldFreeMaterial(scene, mesh.material);
  }
  return instanced;
}

bool usesInstancing(const Scene& scene) {
  for (bool b : instancedMeshes(scene)) {
    if (b) return true;
  }
  return false;
}

Result<std::vector<Bvh>> buildInstancedMeshBvhs(const GpuGeometry& geometry,
                                                const BvhBuildOptions& options) {
  std::vector<Bvh> bvhs;
  bvhs.reserve(geometry.instancedMeshes.size());
  for (const InstancedMesh& m : geometry.instancedMeshes) {
    Result<Bvh> b = buildBinnedSahBvh(m.geometry, options);
    if (!b.ok()) {
      return Error{"instanced mesh " + std::to_string(m.sceneMesh) + ": " + b.error().message};
    }
    bvhs.push_back(std::move(b.value()));
  }
  return bvhs;
}

std::string describeInstancing(const GpuGeometry& g, const std::vector<Bvh>& meshBvhs) {
  if (g.instances.empty()) return "";
  std::vector<size_t> placements(g.instancedMeshes.size(), 0);
  for (const PlacedInstance& p : g.instances) ++placements[p.mesh];
  size_t stored = 0, placed = 0, nodes = 0;
  uint32_t depth = 0;
  for (size_t m = 0; m < g.instancedMeshes.size(); ++m) {
    const size_t n = g.instancedMeshes[m].geometry.triangles.size();
    stored += n;
    placed += n * placements[m];
    if (m < meshBvhs.size()) {
      nodes += meshBvhs[m].stats.nodeCount;
      depth = std::max(depth, meshBvhs[m].stats.maxDepth);
    }
  }
  char text[512];
  std::snprintf(text, sizeof(text),
                "instancing: %zu instances of %zu meshes place %zu triangles, %zu stored "
                "(%.1fx less); %zu bytes per instance on the GPU\n"
                "bottom level: %zu trees, %zu nodes in all, deepest %u\n",
                g.instances.size(), g.instancedMeshes.size(), placed, stored,
                stored > 0 ? double(placed) / double(stored) : 0.0, sizeof(gpu::Instance),
                g.instancedMeshes.size(), nodes, depth);
  return text;
}

}  // namespace curtain
