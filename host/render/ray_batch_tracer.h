// Traces batches of rays through the renderer's own BVH traversal (shaders/lib/bvh.glsl, run by
// shaders/trace_rays.comp): closest hit or any hit per ray. The GPU tests compare its hits with
// the CPU oracle and with Embree; tools/bench_trace times it against Embree on the same rays.
#pragma once

#include <memory>
#include <vector>

#include "core/bvh.h"
#include "render/gpu_scene.h"
#include "vk/kernel.h"

namespace curtain {

enum class TraceMode : uint32_t {
  ClosestHit = 0,  // TestHit: t, primRef (INVALID_INDEX on a miss), barycentrics
  AnyHit = 1,      // TestHit.primRef: 1 when something lies within (0, tMax), else 0
};

struct TraceTiming {
  double seconds = 0.0;     // one dispatch over the whole batch
  bool fromTimestamps = false;  // true: Vulkan timestamp queries around the dispatch; false: wall
                                // time of submit-and-wait (the device has no timestamps)
};

class RayBatchTracer {
 public:
  // Flattens the scene, builds the BVH with `options` and uploads everything; makes one kernel per
  // query (closest hit and any hit), both through the renderer's lib/bvh.glsl traversal.
  static Result<std::unique_ptr<RayBatchTracer>> create(vk::Context& ctx, const Scene& scene,
                                                        const BvhBuildOptions& options = {});
  ~RayBatchTracer();
  RayBatchTracer(const RayBatchTracer&) = delete;
  RayBatchTracer& operator=(const RayBatchTracer&) = delete;

  // One-shot forms: upload, trace, download.
  std::vector<gpu::TestHit> closestHits(const std::vector<gpu::TestRay>& rays);
  std::vector<bool> occluded(const std::vector<gpu::TestRay>& rays);

  // Benchmark form: upload a batch once, trace it any number of times, download the last result.
  Status setRays(const std::vector<gpu::TestRay>& rays);
  TraceTiming trace(TraceMode mode);
  std::vector<gpu::TestHit> hits();

  const Bvh& bvh() const { return bvh_; }
  const GpuGeometry& geometry() const { return geometry_; }
  const GpuScene& gpuScene() const { return gpu_; }

 private:
  RayBatchTracer(vk::Context& ctx) : ctx_(ctx) {}
  vk::Context& ctx_;
  GpuGeometry geometry_;
  Bvh bvh_;
  GpuScene gpu_;
  std::vector<std::unique_ptr<vk::Kernel>> kernels_;  // [TraceMode]
  vk::Buffer rays_, hits_;
  uint32_t rayCount_ = 0;
  VkQueryPool queries_ = VK_NULL_HANDLE;
};

}  // namespace curtain
