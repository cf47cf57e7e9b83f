// The Scene on the GPU: BVH nodes, primitive references, primitive buffers, materials, lights.
// Buffers for primitive kinds the scene lacks hold 16 placeholder bytes (Vulkan needs a buffer
// bound to every declared binding); issue 5's specialised kernels drop them altogether.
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
  std::vector<GpuBufferInfo> bufferSizes;  // payload bytes per buffer, for `curtain info`
};

// Payload sizes of every scene buffer, computed without a device (for `curtain info`).
std::vector<GpuBufferInfo> sceneBufferSizes(const Scene& scene, const GpuGeometry& geometry,
                                            const Bvh& bvh);

Result<GpuScene> uploadScene(vk::Context& ctx, const Scene& scene, const GpuGeometry& geometry,
                             const Bvh& bvh);

}  // namespace curtain
