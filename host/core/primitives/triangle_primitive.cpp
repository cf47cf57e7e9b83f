// Triangles: every mesh instance flattened to world space (motion keys as displacements from key
// 0, gpu_types.h "Keyframed motion blur"), their bounds, area and clipping for spatial splits.
#include <cmath>
#include <type_traits>

#include "bounds_rounding.h"
#include "core/error.h"
#include "core/instancing.h"
#include "core/motion.h"
#include "primitive_kind.h"

namespace curtain {

namespace {

glm::vec3 transformPoint(const glm::dmat4& m, const glm::vec3& p) {
  return glm::vec3(m * glm::dvec4(glm::dvec3(p), 1.0));
}

// Where key k moves p from key 0, in double and rounded once: a displacement taken between the
// two float world positions would carry their rounding, which far from the origin is coarser
// than the motion (gpu_types.h: displacements, so that moving the scene leaves them unchanged).
glm::vec3 keyDisplacement(const glm::dmat4& key, const glm::dmat4& key0, const glm::vec3& p) {
  const glm::dvec4 q(glm::dvec3(p), 1.0);
  return glm::vec3(glm::dvec3(key * q) - glm::dvec3(key0 * q));
}

// One instance's triangles at key 0, and for a moving instance its keys 1..K as displacements
// from key 0.
void appendInstance(const Scene& scene, const MeshInstance& inst, bool anyNormals, bool attributes,
                    GpuGeometry& g) {
  const Mesh& mesh = scene.meshes[inst.mesh];
  const std::vector<glm::dmat4> keys = instanceMotionKeys(scene.camera, inst);
  const uint32_t segments = static_cast<uint32_t>(keys.size() - 1);
  CURTAIN_CHECK_LE(segments, gpu::MOTION_MAX_SEGMENTS);
  // Normals are stored at key 0; the shader carries them with the triangle's own frame to the
  // ray's time (lib/triangle.glsl carriedNormal; the oracle does the same,
  // host/oracle/surface.cpp).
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
        g.triangleMotion.push_back({keyDisplacement(keys[k], keys[0], mesh.positions[idx[0]]),
                                    keyDisplacement(keys[k], keys[0], mesh.positions[idx[1]]),
                                    keyDisplacement(keys[k], keys[0], mesh.positions[idx[2]])});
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

// Whether the triangle buffer carries TriangleNormals: when any mesh has normals (one decision
// for the whole scene, instanced meshes included, so the buffers they are uploaded into stay
// parallel).
bool anyNormals(const Scene& scene) {
  for (const MeshInstance& inst : scene.instances) {
    if (!scene.meshes[inst.mesh].normals.empty()) return true;
  }
  return false;
}

// The instances of meshes that the two-level BVH leaves in object space are not flattened
// (instance_primitive.cpp places them).
void flatten(const Scene& scene, GpuGeometry& g) {
  const bool normals = anyNormals(scene);
  const bool attributes = usesSurfaceAttributes(scene);
  const std::vector<bool> instanced =
      g.instancing ? instancedMeshes(scene) : std::vector<bool>(scene.meshes.size(), false);
  size_t flattened = 0;
  for (const MeshInstance& inst : scene.instances) {
    if (!instanced[inst.mesh]) flattened += scene.meshes[inst.mesh].indices.size() / 3;
  }
  g.triangles.reserve(flattened);
  for (const MeshInstance& inst : scene.instances) {
    if (!instanced[inst.mesh]) appendInstance(scene, inst, normals, attributes, g);
  }
}

size_t count(const GpuGeometry& g) { return g.triangles.size(); }

bool inTree(const GpuGeometry& g, uint32_t index) { return !isDegenerate(g.triangles[index]); }

// A moving triangle is bounded by the union of its bounds at every key: between two keys each
// vertex moves linearly, so it stays inside their union.
Bounds3 bounds(const GpuGeometry& g, uint32_t index) {
  Bounds3 b;
  const gpu::Triangle& t = g.triangles[index];
  b.extend(t.v0);
  b.extend(t.v1);
  b.extend(t.v2);
  const uint32_t segments = t.flags >> gpu::TRIANGLE_MOTION_SHIFT;
  if (segments > 0) {
    for (uint32_t k = 0; k < segments; ++k) {
      const gpu::TriangleMotion& m = g.triangleMotion[t.motionFirstKey + k];
      b.extend(t.v0 + m.d0);
      b.extend(t.v1 + m.d1);
      b.extend(t.v2 + m.d2);
    }
    // The shader computes v + mix(d_s, d_s+1, f) in float, |d| <= twice the bounds' magnitude:
    // pad by a few of its ulps.
    glm::vec3 pad = 1e-6f * glm::max(glm::abs(b.min), glm::abs(b.max));
    b.min -= pad;
    b.max += pad;
  }
  return b;
}

// Both sides of the flat triangle.
double area(const GpuGeometry& g, uint32_t index) {
  const gpu::Triangle& t = g.triangles[index];
  return glm::length(glm::cross(glm::dvec3(t.v1 - t.v0), glm::dvec3(t.v2 - t.v0)));
}

// Static triangles are cut; moving ones sweep their boxes.
bool splittable(const GpuGeometry& g, uint32_t index) {
  return (g.triangles[index].flags >> gpu::TRIANGLE_MOTION_SHIFT) == 0;
}

// The triangle's polygon within the slab lo <= x_axis <= hi: its vertices inside and its edges'
// crossings of the planes; in double it is rounded outward.
template <typename Real>
Bounds3 clipPolygon(const gpu::Triangle& t, int axis, float lo, float hi) {
  using Vec = glm::vec<3, Real>;
  const Vec v[3] = {Vec(t.v0), Vec(t.v1), Vec(t.v2)};
  Vec mn(INFINITY), mx(-INFINITY);
  for (int e = 0; e < 3; ++e) {
    const Vec a = v[e], b = v[(e + 1) % 3];
    if (a[axis] >= lo && a[axis] <= hi) {
      mn = glm::min(mn, a);
      mx = glm::max(mx, a);
    }
    for (Real plane : {Real(lo), Real(hi)}) {
      if ((a[axis] < plane && b[axis] > plane) || (a[axis] > plane && b[axis] < plane)) {
        Vec q = a + (plane - a[axis]) / (b[axis] - a[axis]) * (b - a);
        q[axis] = plane;
        mn = glm::min(mn, q);
        mx = glm::max(mx, q);
      }
    }
  }
  if (!(mn.x <= mx.x)) return Bounds3{};
  Bounds3 c;
  for (int i = 0; i < 3; ++i) {
    if constexpr (std::is_same_v<Real, double>) {
      c.min[i] = floatDown(mn[i]);
      c.max[i] = floatUp(mx[i]);
    } else {
      c.min[i] = mn[i];
      c.max[i] = mx[i];
    }
  }
  return c;
}

Bounds3 clip(const GpuGeometry& g, uint32_t index, int axis, float lo, float hi, bool exact) {
  const gpu::Triangle& t = g.triangles[index];
  return exact ? clipPolygon<double>(t, axis, lo, hi) : clipPolygon<float>(t, axis, lo, hi);
}

}  // namespace

const PrimitiveKindOps& trianglePrimitive() {
  static const PrimitiveKindOps ops{
      gpu::PRIM_TRIANGLE, "triangle", flatten, count, inTree, bounds, area, splittable, clip};
  return ops;
}

void appendObjectMesh(const Scene& scene, uint32_t mesh, GpuGeometry& g) {
  appendInstance(scene, MeshInstance{mesh}, anyNormals(scene), usesSurfaceAttributes(scene), g);
}

bool isDegenerate(const gpu::Triangle& t) {
  glm::dvec3 e1 = glm::dvec3(t.v1) - glm::dvec3(t.v0);
  glm::dvec3 e2 = glm::dvec3(t.v2) - glm::dvec3(t.v0);
  double area2 = glm::length(glm::cross(e1, e2));
  return !(area2 > 0.0) || !std::isfinite(area2);
}

}  // namespace curtain
