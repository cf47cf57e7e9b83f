#include "world.h"

#include "../core/error.h"

namespace curtain::oracle {

namespace {

glm::dvec3 transformPoint(const glm::dmat4& m, const glm::vec3& p) {
  return glm::dvec3(m * glm::dvec4(glm::dvec3(p), 1.0));
}

// Normals transform by the inverse transpose of the linear part, so that they stay perpendicular
// to transformed tangents under non-uniform scale (pbrt-v4 §3.10.3).
glm::dvec3 transformNormal(const glm::dmat3& normalMatrix, const glm::vec3& n) {
  glm::dvec3 r = normalMatrix * glm::dvec3(n);
  double len = glm::length(r);
  return len > 0.0 ? r / len : r;
}

void appendInstance(const Scene& scene, const MeshInstance& instance, World& world) {
  CURTAIN_CHECK_LT(instance.mesh, scene.meshes.size());
  const Mesh& mesh = scene.meshes[instance.mesh];
  CURTAIN_CHECK_LT(mesh.material, scene.materials.size());
  CURTAIN_CHECK_EQ(mesh.indices.size() % 3, size_t(0));
  bool hasNormals = !mesh.normals.empty();
  if (hasNormals) CURTAIN_CHECK_EQ(mesh.normals.size(), mesh.positions.size());
  glm::dmat4 toWorld(instance.objectToWorld);
  glm::dmat3 normalMatrix = glm::transpose(glm::inverse(glm::dmat3(toWorld)));
  for (size_t i = 0; i + 2 < mesh.indices.size(); i += 3) {
    uint32_t idx[3] = {mesh.indices[i], mesh.indices[i + 1], mesh.indices[i + 2]};
    for (uint32_t k : idx) CURTAIN_CHECK_LT(k, mesh.positions.size());
    WorldTriangle tri;
    tri.v0 = transformPoint(toWorld, mesh.positions[idx[0]]);
    tri.v1 = transformPoint(toWorld, mesh.positions[idx[1]]);
    tri.v2 = transformPoint(toWorld, mesh.positions[idx[2]]);
    glm::dvec3 area = glm::cross(tri.v1 - tri.v0, tri.v2 - tri.v0);
    tri.geometricNormal = area == glm::dvec3(0.0) ? area : glm::normalize(area);
    tri.hasNormals = hasNormals;
    if (hasNormals) {
      tri.n0 = transformNormal(normalMatrix, mesh.normals[idx[0]]);
      tri.n1 = transformNormal(normalMatrix, mesh.normals[idx[1]]);
      tri.n2 = transformNormal(normalMatrix, mesh.normals[idx[2]]);
    }
    tri.material = mesh.material;
    tri.velocity = glm::dvec3(instance.velocity);
    world.triangles.push_back(tri);
  }
}

}  // namespace

World flattenScene(const Scene& scene) {
  World world;
  world.triangles.reserve(triangleCount(scene));
  for (const MeshInstance& instance : scene.instances) appendInstance(scene, instance, world);
  for (const SphereDesc& s : scene.spheres) {
    CURTAIN_CHECK_LT(s.material, scene.materials.size());
    world.spheres.push_back(
        {glm::dvec3(s.center), double(s.radius), s.material, glm::dvec3(s.velocity)});
  }
  for (const ConeDesc& c : scene.cones) {
    CURTAIN_CHECK_LT(c.material, scene.materials.size());
    world.cones.push_back({glm::dvec3(c.base), double(c.baseRadius), glm::dvec3(c.apex),
                           double(c.apexRadius), c.material});
  }
  for (const HeightfieldDesc& h : scene.heightfields) {
    CURTAIN_CHECK_LT(h.material, scene.materials.size());
    world.heightfields.push_back(makeWorldHeightfield(h));
  }
  return world;
}

}  // namespace curtain::oracle
