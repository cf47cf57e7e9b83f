#include "emissive_lights.h"

#include <algorithm>
#include <string>

namespace curtain {

void appendEmissiveTriangleLights(Scene& scene) {
  size_t added = 0, skipped = 0;
  for (const MeshInstance& inst : scene.instances) {
    const Mesh& mesh = scene.meshes[inst.mesh];
    if (mesh.lightSurface) continue;  // its area light is already in Scene::lights
    if (mesh.material >= scene.materials.size()) continue;
    const Material& m = scene.materials[mesh.material];
    if (!(std::max({m.emission.r, m.emission.g, m.emission.b}) > 0.0f)) continue;
    for (size_t i = 0; i + 2 < mesh.indices.size(); i += 3) {
      glm::vec3 v0 = glm::vec3(inst.objectToWorld * glm::vec4(mesh.positions[mesh.indices[i]], 1.0f));
      glm::vec3 v1 = glm::vec3(inst.objectToWorld * glm::vec4(mesh.positions[mesh.indices[i + 1]], 1.0f));
      glm::vec3 v2 = glm::vec3(inst.objectToWorld * glm::vec4(mesh.positions[mesh.indices[i + 2]], 1.0f));
      if (!(glm::length(glm::cross(v1 - v0, v2 - v0)) > 0.0f)) continue;
      if (added == kMaxEmissiveTriangleLights) {
        ++skipped;
        continue;
      }
      Light l{};
      l.type = gpu::LIGHT_TRIANGLE;
      l.position = v0;
      l.edgeU = v1 - v0;
      l.edgeV = v2 - v0;
      l.direction = glm::normalize(glm::cross(l.edgeU, l.edgeV));
      l.intensity = m.emission;
      scene.lights.push_back(l);
      ++added;
    }
  }
  if (skipped > 0) {
    scene.warnings.push_back(scene.source + ": " + std::to_string(skipped) +
                             " emissive triangles beyond the first " +
                             std::to_string(kMaxEmissiveTriangleLights) +
                             " light nothing (they are still seen)");
  }
}

}  // namespace curtain
