// The Scene's primitives in the GPU's shapes: world-space triangles (instances flattened), their
// shading normals, spheres, cones and height fields. Numbering follows docs/whitted.md
// ("Primitive references"); each kind's flattening is in core/primitives/.
#pragma once

#include <vector>

#include "scene.h"

namespace curtain {

struct InstancedMesh;

// A placed copy of an instanced mesh (docs/instancing.md); gpu::Instance is made from it at upload,
// relative to the GPU's world origin.
struct PlacedInstance {
  uint32_t mesh = 0;  // index into GpuGeometry::instancedMeshes
  glm::dmat4 objectToWorld{1.0};
};

struct GpuGeometry {
  std::vector<gpu::Triangle> triangles;
  std::vector<gpu::TriangleNormals> triangleNormals;  // empty unless some mesh has normals
  // Empty unless usesSurfaceAttributes(scene): parallel to triangles.
  std::vector<gpu::TriangleAttributes> triangleAttributes;
  std::vector<gpu::Sphere> spheres;
  std::vector<gpu::Cone> cones;
  // Motion keys 1..K of the moving triangles and spheres (gpu_types.h, "Keyframed motion blur"),
  // reached through Triangle::motionFirstKey and Sphere::motion; empty when nothing moves.
  std::vector<gpu::TriangleMotion> triangleMotion;
  std::vector<gpu::SphereMotion> sphereMotion;
  float shutterOpen = 0.0f;  // primitives are bounded over [shutterOpen, shutterClose]
  float shutterClose = 0.0f;
  // Height fields (host/core/heightfield/heightfield_grid.h): headers, world heights of every
  // field, and their min-max quadtrees; empty unless the scene has height fields.
  std::vector<gpu::Heightfield> heightfields;
  std::vector<float> heightfieldHeights;
  std::vector<glm::vec2> heightfieldMinMax;
  // Two-level BVH (docs/instancing.md), empty unless flattenGeometry was asked to instance and
  // some mesh qualifies (core/instancing.h): those meshes' triangles are not in `triangles` above
  // but once each, in their own space, in instancedMeshes; instances are the top level's
  // PRIM_INSTANCE primitives.
  bool instancing = false;  // set by flattenGeometry before any kind runs
  std::vector<InstancedMesh> instancedMeshes;
  std::vector<PlacedInstance> instances;
};

// One instanced mesh in object space: its triangles (with normals and attributes parallel, as in
// GpuGeometry) in `geometry`, which its own BVH is built over; the bounds of its triangles and
// their total area (both sides), for the top level's boxes and occlusion priority.
struct InstancedMesh {
  uint32_t sceneMesh = 0;  // index into Scene::meshes
  GpuGeometry geometry;
  Bounds3 bounds;
  double area = 0.0;
};

// The scene's primitives in the GPU's shapes. instancing: meshes that core/instancing.h picks stay
// in object space under a top level of instances; otherwise every instance is flattened.
GpuGeometry flattenGeometry(const Scene& scene, bool instancing = false);

// Whether the scene has textures, vertex colours or alpha-masked materials, so that triangles carry
// TriangleAttributes and the material texture records are uploaded.
bool usesSurfaceAttributes(const Scene& scene);

// Whether some mesh has a material with glTF alphaMode MASK (FEATURE_ALPHA_MASK): the traversal
// then tests the coverage of its triangles' hits (docs/textures.md, "Alpha").
bool usesAlphaMask(const Scene& scene);

// Twice the area is zero (or not finite): such a triangle is kept for numbering but never hit
// (core/primitives/triangle_primitive.cpp).
bool isDegenerate(const gpu::Triangle& t);

}  // namespace curtain
