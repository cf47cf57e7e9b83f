// The Scene on the GPU: BVH nodes, primitive references, primitive buffers, materials, lights.
// A buffer whose array is empty (a primitive kind or shading normals the scene lacks) is not
// created: the kernel's variant compiles its code out, and the renderer binds one shared 16-byte
// placeholder in its place (Vulkan wants a buffer behind every binding of the layout).
#pragma once

#include <string>
#include <vector>

#include "core/bvh.h"
#include "core/scene.h"
#include "vk/buffer.h"
#include "vk/kernel.h"

namespace curtain {

struct GpuBufferInfo {
  std::string name;
  size_t bytes;
};

struct GpuScene {
  vk::Buffer nodes, primRefs, triangles, triangleNormals, spheres, cones, materials, lights;
  vk::Buffer sphereMotion, triangleMotion;  // motion blur only
  vk::Buffer media;  // Medium[] (shared/media.h), scenes with media only
  vk::Buffer heightfields, heightfieldHeights, heightfieldMinMax;  // height fields only
  // Textures and vertex colours only (shared/textures.h): per-triangle attributes, texture
  // infos, every level's RGBA8 texels (an R8G8B8A8_UNORM texel view), material texture slots.
  vk::Buffer triangleAttributes, textureInfos, texels, materialTextures;
  vk::Buffer instances;  // the two-level BVH only (render/instance_levels.h)
  vk::Buffer dispersion;  // spectral tables + dispersion, spectral scenes only (shared/dispersion.h)
  vk::Buffer placeholder;  // 16 bytes, bound where the scene has no data for a storage binding
  // Bound where the scene has no data for a texel binding: a texel-only buffer, so that its size
  // is kept off a power of two like the others' (vk/buffer.cpp).
  vk::Buffer texelPlaceholder;
  const vk::Buffer& bound(const vk::Buffer& b) const { return b.valid() ? b : placeholder; }
  const vk::Buffer& boundTexels(const vk::Buffer& b) const {
    return b.valid() ? b : texelPlaceholder;
  }
  std::vector<GpuBufferInfo> bufferSizes;  // payload bytes per buffer, for `curtain info`
  glm::dvec3 worldOrigin{0.0};  // the scene point that is (0, 0, 0) on the GPU (uploadScene)
};

// The geometry the traversal reads per step, bound as uniform texel buffers (integer views of the
// same buffers; lib/scene_buffers.glsl says why): nodes, primitive references, triangles, spheres,
// cones, with their view formats. Every kernel that includes lib/scene_buffers.glsl has these.
void bindSceneTexels(vk::Kernel& kernel, const GpuScene& scene);
// The surface-attribute, texture and material-texture buffers of the trace kernel.
void bindSceneTextures(vk::Kernel& kernel, const GpuScene& scene);

// Payload sizes of every scene buffer, computed without a device (for `curtain info`).
// With instances, meshBvhs is the bottom level (core/instancing.h), as for uploadScene.
std::vector<GpuBufferInfo> sceneBufferSizes(const Scene& scene, const GpuGeometry& geometry,
                                            const Bvh& bvh, const std::vector<Bvh>& meshBvhs = {});

// Every position goes to the GPU relative to worldOrigin: the renderer passes the camera's
// position (camera-relative coordinates, docs/whitted.md "Robust offsets"), so that a scene far
// from the origin keeps float precision where the camera looks; x - o is taken in double from the
// float inputs, exact when x is within a factor of 2 of o. The BVH's boxes are rounded outward so
// that they still hold their (rounded) primitives. Directions, radii and motion (displacements)
// do not change; the default origin leaves every value as it is (the batch tracer's world rays).
// With instances (geometry.instances not empty) bvh is the top level and meshBvhs the bottom
// level (core/instancing.h), merged into the same buffers (render/instance_levels.h).
Result<GpuScene> uploadScene(vk::Context& ctx, const Scene& scene, const GpuGeometry& geometry,
                             const Bvh& bvh, const glm::dvec3& worldOrigin = glm::dvec3(0.0),
                             const std::vector<Bvh>& meshBvhs = {});

}  // namespace curtain
