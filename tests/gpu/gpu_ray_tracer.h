// Runs batches of rays through the GPU traversal (tests/shaders/trace_rays.comp).
#pragma once

#include <vector>

#include "core/bvh.h"
#include "render/gpu_scene.h"
#include "vk/kernel.h"

namespace curtain::test {

class GpuRayTracer {
 public:
  // Builds the BVH and uploads the scene; fails the calling test on an error.
  GpuRayTracer(vk::Context& ctx, const Scene& scene);
  std::vector<gpu::TestHit> closestHits(const std::vector<gpu::TestRay>& rays);
  std::vector<bool> occluded(const std::vector<gpu::TestRay>& rays);
  const Bvh& bvh() const { return bvh_; }

 private:
  std::vector<gpu::TestHit> run(const std::vector<gpu::TestRay>& rays, uint32_t mode);
  vk::Context& ctx_;
  Bvh bvh_;
  GpuScene gpu_;
};

}  // namespace curtain::test
