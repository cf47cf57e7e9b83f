#include "world.h"

#include <algorithm>
#include <cmath>

#include "../core/error.h"
#include "../core/motion.h"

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

MotionSpan spanOf(const Scene& scene, size_t keyCount) {
  return {double(scene.camera.shutterOpen), double(scene.camera.shutterClose),
          static_cast<uint32_t>(keyCount - 1)};
}

glm::dvec3 triangleNormal(const glm::dvec3& v0, const glm::dvec3& v1, const glm::dvec3& v2) {
  glm::dvec3 area = glm::cross(v1 - v0, v2 - v0);
  return area == glm::dvec3(0.0) ? area : glm::normalize(area);
}

void appendInstance(const Scene& scene, const MeshInstance& instance, World& world) {
  CURTAIN_CHECK_LT(instance.mesh, scene.meshes.size());
  const Mesh& mesh = scene.meshes[instance.mesh];
  CURTAIN_CHECK_LT(mesh.material, scene.materials.size());
  CURTAIN_CHECK_EQ(mesh.indices.size() % 3, size_t(0));
  bool hasNormals = !mesh.normals.empty();
  if (hasNormals) CURTAIN_CHECK_EQ(mesh.normals.size(), mesh.positions.size());
  // The Scene model's keys (host/core/motion.h); the motion between them is evaluated here.
  const std::vector<glm::dmat4> keys = instanceMotionKeys(scene.camera, instance);
  const glm::dmat4& toWorld = keys[0];
  // Normals are those of key 0; a moving triangle carries them with its own frame
  // (surface.cpp, docs/distribution.md "Motion").
  glm::dmat3 normalMatrix = glm::transpose(glm::inverse(glm::dmat3(toWorld)));
  for (size_t i = 0; i + 2 < mesh.indices.size(); i += 3) {
    uint32_t idx[3] = {mesh.indices[i], mesh.indices[i + 1], mesh.indices[i + 2]};
    for (uint32_t k : idx) CURTAIN_CHECK_LT(k, mesh.positions.size());
    WorldTriangle tri;
    tri.v0 = transformPoint(toWorld, mesh.positions[idx[0]]);
    tri.v1 = transformPoint(toWorld, mesh.positions[idx[1]]);
    tri.v2 = transformPoint(toWorld, mesh.positions[idx[2]]);
    tri.geometricNormal = triangleNormal(tri.v0, tri.v1, tri.v2);
    tri.hasNormals = hasNormals;
    if (hasNormals) {
      tri.n0 = transformNormal(normalMatrix, mesh.normals[idx[0]]);
      tri.n1 = transformNormal(normalMatrix, mesh.normals[idx[1]]);
      tri.n2 = transformNormal(normalMatrix, mesh.normals[idx[2]]);
    }
    if (keys.size() > 1) {
      tri.motion = spanOf(scene, keys.size());
      for (const glm::dmat4& key : keys) {
        for (uint32_t k : idx) tri.keys.push_back(transformPoint(key, mesh.positions[k]));
      }
    }
    for (int k = 0; k < 3; ++k) {
      if (!mesh.uvs.empty()) tri.uv0[k] = glm::dvec2(mesh.uvs[idx[k]]);
      if (!mesh.uvs1.empty()) tri.uv1[k] = glm::dvec2(mesh.uvs1[idx[k]]);
      if (!mesh.colors.empty()) tri.color[k] = glm::dvec4(mesh.colors[idx[k]]);
      if (!mesh.tangents.empty()) {
        const glm::dmat3 m(toWorld);
        const glm::dvec4 t(mesh.tangents[idx[k]]);
        const double flip = glm::determinant(m) < 0.0 ? -1.0 : 1.0;
        tri.tangent[k] = glm::dvec4(glm::normalize(m * glm::dvec3(t)), t.w * flip);
        tri.hasTangents = true;
      }
    }
    tri.material = mesh.material;
    world.triangles.push_back(tri);
  }
}

}  // namespace

void MotionSpan::locate(double t, size_t& s, double& f) const {
  const double u = close > open ? std::clamp((t - open) / (close - open), 0.0, 1.0) : 0.0;
  const double x = u * double(segments);
  s = std::min(static_cast<size_t>(x), size_t(segments) - 1);
  f = x - double(s);
}

glm::dvec3 WorldTriangle::keyedAt(int vertex, double t) const {
  size_t s;
  double f;
  motion.locate(t, s, f);
  return (1.0 - f) * keys[3 * s + size_t(vertex)] + f * keys[3 * (s + 1) + size_t(vertex)];
}

glm::dvec3 WorldTriangle::geometricNormalAt(double t) const {
  return motion.segments == 0 ? geometricNormal : triangleNormal(at(0, t), at(1, t), at(2, t));
}

glm::dvec3 WorldSphere::keyedCenterAt(double t) const {
  size_t s;
  double f;
  motion.locate(t, s, f);
  return glm::dvec3((1.0 - f) * keys[s] + f * keys[s + 1]);
}

double WorldSphere::keyedRadiusAt(double t) const {
  size_t s;
  double f;
  motion.locate(t, s, f);
  return (1.0 - f) * keys[s].w + f * keys[s + 1].w;
}

World flattenScene(const Scene& scene) {
  World world;
  world.triangles.reserve(triangleCount(scene));
  for (const MeshInstance& instance : scene.instances) appendInstance(scene, instance, world);
  for (const SphereDesc& s : scene.spheres) {
    CURTAIN_CHECK_LT(s.material, scene.materials.size());
    const std::vector<SphereMotionKey> keys = sphereMotionKeys(scene.camera, s);
    WorldSphere sphere{keys[0].center, keys[0].radius, s.material, {}, {}};
    if (keys.size() > 1) {
      sphere.motion = spanOf(scene, keys.size());
      for (const SphereMotionKey& k : keys) sphere.keys.emplace_back(k.center, k.radius);
    }
    world.spheres.push_back(sphere);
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
