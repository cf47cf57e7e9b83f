#include "gpu_geometry.h"

#include <cmath>

#include "error.h"
#include "heightfield/heightfield_grid.h"
#include "motion.h"

namespace curtain {

namespace {

glm::vec3 transformPoint(const glm::dmat4& m, const glm::vec3& p) {
  return glm::vec3(m * glm::dvec4(glm::dvec3(p), 1.0));
}

// One instance's triangles at key 0, and for a moving instance its keys 1..K as displacements
// from key 0 (gpu_types.h, "Keyframed motion blur").
void appendInstance(const Scene& scene, const MeshInstance& inst, bool anyNormals,
                    bool attributes, GpuGeometry& g) {
  const Mesh& mesh = scene.meshes[inst.mesh];
  const std::vector<glm::dmat4> keys = instanceMotionKeys(scene.camera, inst);
  const uint32_t segments = static_cast<uint32_t>(keys.size() - 1);
  CURTAIN_CHECK_LE(segments, gpu::MOTION_MAX_SEGMENTS);
  // Normals are stored at key 0; the shader carries them with the triangle's own frame to the
  // ray's time (lib/shading.glsl carriedNormal; the oracle does the same, host/oracle/surface.cpp).
  const bool keepNormals = !mesh.normals.empty();
  const glm::mat3 normalMatrix = glm::transpose(glm::inverse(glm::mat3(glm::mat4(keys[0]))));
  // Tangents follow the surface as positions do; a mirroring transform flips the bitangent.
  const glm::mat3 tangentMatrix = glm::mat3(glm::mat4(keys[0]));
  const float handedness = glm::determinant(tangentMatrix) < 0.0f ? -1.0f : 1.0f;
  for (size_t i = 0; i + 2 < mesh.indices.size(); i += 3) {
    gpu::Triangle t{};
    const uint32_t idx[3] = {mesh.indices[i], mesh.indices[i + 1], mesh.indices[i + 2]};
    t.v0 = transformPoint(keys[0], mesh.positions[idx[0]]);
    t.v1 = transformPoint(keys[0], mesh.positions[idx[1]]);
    t.v2 = transformPoint(keys[0], mesh.positions[idx[2]]);
    t.material = mesh.material;
    if (anyNormals) {
      gpu::TriangleNormals n{};
      if (keepNormals) {
        n.n0 = glm::normalize(normalMatrix * mesh.normals[idx[0]]);
        n.n1 = glm::normalize(normalMatrix * mesh.normals[idx[1]]);
        n.n2 = glm::normalize(normalMatrix * mesh.normals[idx[2]]);
        t.flags |= gpu::TRIANGLE_HAS_NORMALS;
      }
      g.triangleNormals.push_back(n);
    }
    if (segments > 0) {
      t.motionFirstKey = static_cast<uint32_t>(g.triangleMotion.size());
      t.flags |= segments << gpu::TRIANGLE_MOTION_SHIFT;
      for (uint32_t k = 1; k <= segments; ++k) {
        g.triangleMotion.push_back({transformPoint(keys[k], mesh.positions[idx[0]]) - t.v0,
                                    transformPoint(keys[k], mesh.positions[idx[1]]) - t.v1,
                                    transformPoint(keys[k], mesh.positions[idx[2]]) - t.v2});
      }
    }
    g.triangles.push_back(t);
    if (attributes) {
      gpu::TriangleAttributes a{};
      for (int k = 0; k < 3; ++k) {
        a.uv0[k] = mesh.uvs.empty() ? glm::vec2(0.0f) : mesh.uvs[idx[k]];
        a.uv1[k] = mesh.uvs1.empty() ? glm::vec2(0.0f) : mesh.uvs1[idx[k]];
        a.color[k] = mesh.colors.empty() ? glm::vec4(1.0f) : mesh.colors[idx[k]];
        if (!mesh.tangents.empty()) {
          const glm::vec4 t = mesh.tangents[idx[k]];
          a.tangent[k] = glm::vec4(glm::normalize(tangentMatrix * glm::vec3(t)), t.w * handedness);
        }
      }
      g.triangleAttributes.push_back(a);
    }
  }
}

void appendSphere(const Scene& scene, const SphereDesc& s, GpuGeometry& g) {
  const std::vector<SphereKey> keys = sphereMotionKeys(scene.camera, s);
  const uint32_t segments = static_cast<uint32_t>(keys.size() - 1);
  CURTAIN_CHECK_LE(segments, gpu::MOTION_MAX_SEGMENTS);
  gpu::Sphere sphere{keys[0].center, keys[0].radius, s.material, 0u};
  if (segments > 0) {
    // The first key shares the word with K: a documented limit of 2^24 sphere keys per scene.
    CURTAIN_CHECK_LE(g.sphereMotion.size() + segments, size_t(gpu::SPHERE_MOTION_FIRST_MASK));
    sphere.motion = (segments << gpu::SPHERE_MOTION_SHIFT) | uint32_t(g.sphereMotion.size());
    for (uint32_t k = 1; k <= segments; ++k) {
      g.sphereMotion.push_back({keys[k].center - keys[0].center, keys[k].radius});
    }
  }
  g.spheres.push_back(sphere);
}

}  // namespace

GpuGeometry flattenGeometry(const Scene& scene) {
  GpuGeometry g;
  const bool motion = hasMotion(scene);
  g.shutterOpen = scene.camera.shutterOpen;
  g.shutterClose = motion ? scene.camera.shutterClose : scene.camera.shutterOpen;
  bool anyNormals = false;
  for (const MeshInstance& inst : scene.instances) anyNormals |= !scene.meshes[inst.mesh].normals.empty();
  g.triangles.reserve(triangleCount(scene));
  const bool attributes = usesSurfaceAttributes(scene);
  for (const MeshInstance& inst : scene.instances) {
    appendInstance(scene, inst, anyNormals, attributes, g);
  }
  for (const SphereDesc& s : scene.spheres) appendSphere(scene, s, g);
  for (const ConeDesc& c : scene.cones) {
    g.cones.push_back(gpu::Cone{c.base, c.baseRadius, c.apex, c.apexRadius, c.material, 0u});
  }
  for (const HeightfieldDesc& h : scene.heightfields) {
    appendGpuHeightfield(h, g.heightfields, g.heightfieldHeights, g.heightfieldMinMax);
  }
  return g;
}

bool usesSurfaceAttributes(const Scene& scene) {
  if (!scene.textures.empty()) return true;
  for (const MeshInstance& inst : scene.instances) {
    if (!scene.meshes[inst.mesh].colors.empty()) return true;
  }
  return false;
}

bool isDegenerate(const gpu::Triangle& t) {
  glm::dvec3 e1 = glm::dvec3(t.v1) - glm::dvec3(t.v0);
  glm::dvec3 e2 = glm::dvec3(t.v2) - glm::dvec3(t.v0);
  double area2 = glm::length(glm::cross(e1, e2));
  return !(area2 > 0.0) || !std::isfinite(area2);
}

}  // namespace curtain
