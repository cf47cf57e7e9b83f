#include "ray_batch_tracer.h"

#include <algorithm>
#include <chrono>

#include "../../shaders/shared/bindings.h"
#include "../../shaders/shared/features.h"
#include "../../shaders/shared/push_constants.h"
#include "embedded_shaders.h"
#include "vk/check.h"

namespace curtain {

namespace {

// The feature mask for the kinds the BVH's leaves actually reference, so the kernel compiles
// only their intersection code (lib/features.glsl), as the renderer's specialised variant does.
uint32_t primitiveFeatureMask(const Bvh& bvh) {
  uint32_t mask = gpu::FEATURE_ALL & ~(gpu::FEATURE_TRIANGLES | gpu::FEATURE_SPHERES | gpu::FEATURE_CONES |
                                       gpu::FEATURE_HEIGHTFIELDS | gpu::FEATURE_MOTION_BLUR);
  for (uint32_t ref : bvh.primRefs) {
    switch (ref >> gpu::PRIM_KIND_SHIFT) {
      case gpu::PRIM_TRIANGLE: mask |= gpu::FEATURE_TRIANGLES; break;
      case gpu::PRIM_SPHERE: mask |= gpu::FEATURE_SPHERES; break;
      case gpu::PRIM_CONE: mask |= gpu::FEATURE_CONES; break;
      case gpu::PRIM_HEIGHTFIELD: mask |= gpu::FEATURE_HEIGHTFIELDS; break;
      default: break;
    }
  }
  return mask;
}

}  // namespace

Result<std::unique_ptr<RayBatchTracer>> RayBatchTracer::create(vk::Context& ctx, const Scene& scene,
                                                               const BvhBuildOptions& options) {
  std::unique_ptr<RayBatchTracer> t(new RayBatchTracer(ctx));
  t->geometry_ = flattenGeometry(scene);
  Result<Bvh> bvh = buildBinnedSahBvh(t->geometry_, options);
  if (!bvh.ok()) return makeError(scene.source, bvh.error().message);
  t->bvh_ = std::move(bvh.value());
  Result<GpuScene> s = uploadScene(ctx, scene, t->geometry_, t->bvh_);
  if (!s.ok()) return s.error();
  t->gpu_ = std::move(s.value());

  const GpuScene& g = t->gpu_;
  for (TraceMode mode : {TraceMode::ClosestHit, TraceMode::AnyHit}) {
    auto kernel = std::make_unique<vk::Kernel>(
        ctx, "trace_rays", curtain_shaders_find("trace_rays"),
        // Specialisation constant 1, the feature mask: only the primitive kinds the scene has,
        // and no motion (test rays carry no time), so the traversal is the renderer's
        // specialised one. Constant 2 picks the query (one pipeline each: trace_rays.comp says
        // why).
        std::vector<uint32_t>{0u, primitiveFeatureMask(t->bvh_), uint32_t(mode)});
    bindSceneTexels(*kernel, g);
    // Static rays only: the kernel traces at stillTime() (lib/motion.glsl), these are never read.
    kernel->bind(gpu::BINDING_SPHERE_MOTION, g.bound(g.sphereMotion));
    kernel->bind(gpu::BINDING_TRIANGLE_MOTION, g.bound(g.triangleMotion));
    kernel->bind(gpu::BINDING_HEIGHTFIELDS, g.bound(g.heightfields));
    kernel->bind(gpu::BINDING_HEIGHTFIELD_HEIGHTS, g.bound(g.heightfieldHeights));
    kernel->bind(gpu::BINDING_HEIGHTFIELD_MINMAX, g.bound(g.heightfieldMinMax));
    t->kernels_.push_back(std::move(kernel));
  }

  if (ctx.timestampPeriodNs() > 0.0) {
    VkQueryPoolCreateInfo qci{VK_STRUCTURE_TYPE_QUERY_POOL_CREATE_INFO};
    qci.queryType = VK_QUERY_TYPE_TIMESTAMP;
    qci.queryCount = 2;
    VK_CHECK(vkCreateQueryPool(ctx.device(), &qci, nullptr, &t->queries_));
  }
  return t;
}

RayBatchTracer::~RayBatchTracer() {
  if (queries_) vkDestroyQueryPool(ctx_.device(), queries_, nullptr);
}

Status RayBatchTracer::setRays(const std::vector<gpu::TestRay>& rays) {
  CURTAIN_CHECK(!rays.empty());
  const uint64_t maxTexels = ctx_.properties().limits.maxTexelBufferElements;
  if (2 * uint64_t(rays.size()) > maxTexels) {
    return Error{"ray batch: " + std::to_string(rays.size()) + " rays need " +
                 std::to_string(2 * uint64_t(rays.size())) + " texels, more than the device's " +
                 std::to_string(maxTexels) + " (maxTexelBufferElements)"};
  }
  if (rays.size() != rayCount_) {
    rays_ = {};
    hits_ = {};
    Result<vk::Buffer> r = vk::Buffer::create(ctx_, rays.size() * sizeof(gpu::TestRay),
                                              VK_BUFFER_USAGE_UNIFORM_TEXEL_BUFFER_BIT,
                                              vk::MemoryKind::DeviceLocal, "test rays");
    if (!r.ok()) return r.error();
    Result<vk::Buffer> h = vk::Buffer::create(ctx_, rays.size() * sizeof(gpu::TestHit),
                                              VK_BUFFER_USAGE_STORAGE_BUFFER_BIT,
                                              vk::MemoryKind::DeviceLocal, "test hits");
    if (!h.ok()) return h.error();
    rays_ = std::move(r.value());
    hits_ = std::move(h.value());
    for (auto& kernel : kernels_) {
      // Rays are read as two RGBA32UI texels each (bit-exact): on lavapipe a texel fetch is
      // branch-free, a storage-buffer load a loop over the SIMD lanes (lib/scene_buffers.glsl).
      kernel->bindTexels(gpu::BINDING_TEST_RAYS, rays_, VK_FORMAT_R32G32B32A32_UINT);
      kernel->bind(gpu::BINDING_TEST_HITS, hits_);
    }
    rayCount_ = uint32_t(rays.size());
  }
  rays_.uploadVector(rays);
  return {};
}

TraceTiming RayBatchTracer::trace(TraceMode mode) {
  CURTAIN_CHECK(rayCount_ > 0 && uint32_t(mode) < kernels_.size());
  const gpu::TraceRaysPush params{rayCount_};
  const uint32_t groups = (rayCount_ + gpu::LINEAR_GROUP_SIZE - 1) / gpu::LINEAR_GROUP_SIZE;
  const auto start = std::chrono::steady_clock::now();
  ctx_.submitAndWait([&](VkCommandBuffer cmd) {
    if (queries_) {
      vkCmdResetQueryPool(cmd, queries_, 0, 2);
      vkCmdWriteTimestamp(cmd, VK_PIPELINE_STAGE_TOP_OF_PIPE_BIT, queries_, 0);
    }
    kernels_[uint32_t(mode)]->dispatch(cmd, groups, 1, 1, params);
    if (queries_) vkCmdWriteTimestamp(cmd, VK_PIPELINE_STAGE_BOTTOM_OF_PIPE_BIT, queries_, 1);
    vk::computeBarrier(cmd);
  });
  TraceTiming timing;
  timing.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (queries_) {
    uint64_t ts[2] = {0, 0};
    VK_CHECK(vkGetQueryPoolResults(ctx_.device(), queries_, 0, 2, sizeof(ts), ts, sizeof(uint64_t),
                                   VK_QUERY_RESULT_64_BIT | VK_QUERY_RESULT_WAIT_BIT));
    timing.seconds = double(ts[1] - ts[0]) * ctx_.timestampPeriodNs() * 1e-9;
    timing.fromTimestamps = true;
  }
  return timing;
}

std::vector<gpu::TestHit> RayBatchTracer::hits() { return hits_.downloadVector<gpu::TestHit>(rayCount_); }

std::vector<gpu::TestHit> RayBatchTracer::closestHits(const std::vector<gpu::TestRay>& rays) {
  Status s = setRays(rays);
  CURTAIN_CHECK(s.ok());
  trace(TraceMode::ClosestHit);
  return hits();
}

std::vector<bool> RayBatchTracer::occluded(const std::vector<gpu::TestRay>& rays) {
  Status s = setRays(rays);
  CURTAIN_CHECK(s.ok());
  trace(TraceMode::AnyHit);
  std::vector<gpu::TestHit> h = hits();
  std::vector<bool> out(h.size());
  for (size_t i = 0; i < h.size(); ++i) out[i] = h[i].primRef != 0;
  return out;
}

}  // namespace curtain
