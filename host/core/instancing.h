// Which meshes the two-level BVH traces in their own space (docs/instancing.md), decided from the
// Scene alone so that the kernel variant (core/feature_set.h) and the flattener
// (core/gpu_geometry.h) agree.
#pragma once

#include <string>
#include <vector>

#include "bvh.h"
#include "scene.h"

namespace curtain {

// Per mesh: true when it is placed by two or more instances and every one of them can be traced
// through the top level: still (no motion keys, no velocity while the shutter is open), an
// invertible transform, and a material whose shading reads no triangle geometry in world space
// (no textures, no alpha mask: their level of detail and tangent frames are world-space; those
// meshes are flattened as before).
std::vector<bool> instancedMeshes(const Scene& scene);

// Whether some mesh is instanced (FEATURE_INSTANCES).
bool usesInstancing(const Scene& scene);

// The bottom level: one BVH per GpuGeometry::instancedMeshes entry, over its object-space
// triangles, in the same order.
Result<std::vector<Bvh>> buildInstancedMeshBvhs(const GpuGeometry& geometry,
                                                const BvhBuildOptions& options = {});

// `curtain info`'s lines for the two levels (empty without instances): the instanced meshes'
// triangles stored and placed, and the bottom level's trees.
std::string describeInstancing(const GpuGeometry& geometry, const std::vector<Bvh>& meshBvhs);

}  // namespace curtain
