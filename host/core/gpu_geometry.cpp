#include "gpu_geometry.h"

#include <cmath>

#include "heightfield/heightfield_grid.h"

namespace curtain {

GpuGeometry flattenGeometry(const Scene& scene) {
  GpuGeometry g;
  const bool motion = hasMotion(scene);
  g.shutterOpen = scene.camera.shutterOpen;
  g.shutterClose = motion ? scene.camera.shutterClose : scene.camera.shutterOpen;
  bool anyNormals = false;
  for (const MeshInstance& inst : scene.instances) anyNormals |= !scene.meshes[inst.mesh].normals.empty();
  g.triangles.reserve(triangleCount(scene));
  for (const MeshInstance& inst : scene.instances) {
    const Mesh& mesh = scene.meshes[inst.mesh];
    const glm::mat4& m = inst.objectToWorld;
    glm::mat3 normalMatrix = glm::transpose(glm::inverse(glm::mat3(m)));
    for (size_t i = 0; i + 2 < mesh.indices.size(); i += 3) {
      gpu::Triangle t{};
      const uint32_t i0 = mesh.indices[i], i1 = mesh.indices[i + 1], i2 = mesh.indices[i + 2];
      t.v0 = glm::vec3(m * glm::vec4(mesh.positions[i0], 1.0f));
      t.v1 = glm::vec3(m * glm::vec4(mesh.positions[i1], 1.0f));
      t.v2 = glm::vec3(m * glm::vec4(mesh.positions[i2], 1.0f));
      t.material = mesh.material;
      if (anyNormals) {
        gpu::TriangleNormals n{};
        if (!mesh.normals.empty()) {
          n.n0 = glm::normalize(normalMatrix * mesh.normals[i0]);
          n.n1 = glm::normalize(normalMatrix * mesh.normals[i1]);
          n.n2 = glm::normalize(normalMatrix * mesh.normals[i2]);
          t.flags |= gpu::TRIANGLE_HAS_NORMALS;
        }
        g.triangleNormals.push_back(n);
      }
      g.triangles.push_back(t);
      if (motion) g.triangleMotion.push_back({inst.velocity, inst.velocity, inst.velocity});
    }
  }
  for (const SphereDesc& s : scene.spheres) {
    g.spheres.push_back(gpu::Sphere{s.center, s.radius, s.material, 0u});
    if (motion) g.sphereMotion.push_back({s.velocity});
  }
  for (const ConeDesc& c : scene.cones) {
    g.cones.push_back(gpu::Cone{c.base, c.baseRadius, c.apex, c.apexRadius, c.material, 0u});
  }
  for (const HeightfieldDesc& h : scene.heightfields) {
    appendGpuHeightfield(h, g.heightfields, g.heightfieldHeights, g.heightfieldMinMax);
  }
  return g;
}

bool isDegenerate(const gpu::Triangle& t) {
  glm::dvec3 e1 = glm::dvec3(t.v1) - glm::dvec3(t.v0);
  glm::dvec3 e2 = glm::dvec3(t.v2) - glm::dvec3(t.v0);
  double area2 = glm::length(glm::cross(e1, e2));
  return !(area2 > 0.0) || !std::isfinite(area2);
}

}  // namespace curtain
