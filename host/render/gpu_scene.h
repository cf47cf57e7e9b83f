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

namespace curtain {

struct GpuBufferInfo {
  std::string name;
  size_t bytes;
};

struct GpuScene {
  vk::Buffer nodes, primRefs, triangles, triangleNormals, spheres, cones, materials, lights;
  vk::Buffer sphereMotion, triangleMotion;  // motion blur only
  vk::Buffer heightfields, heightfieldHeights, heightfieldMinMax;  // height fields only
  vk::Buffer placeholder;  // 16 bytes, bound where the scene has no data for a binding
  const vk::Buffer& bound(const vk::Buffer& b) const { return b.valid() ? b : placeholder; }
  std::vector<GpuBufferInfo> bufferSizes;  // payload bytes per buffer, for `curtain info`
};

// Payload sizes of every scene buffer, computed without a device (for `curtain info`).
std::vector<GpuBufferInfo> sceneBufferSizes(const Scene& scene, const GpuGeometry& geometry,
                                            const Bvh& bvh);

Result<GpuScene> uploadScene(vk::Context& ctx, const Scene& scene, const GpuGeometry& geometry,
                             const Bvh& bvh);

}  // namespace curtain
