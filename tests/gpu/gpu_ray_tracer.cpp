#include "gpu_ray_tracer.h"

#include <gtest/gtest.h>

#include "../../shaders/shared/bindings.h"
#include "render/embedded_shaders.h"

namespace curtain::test {

GpuRayTracer::GpuRayTracer(vk::Context& ctx, const Scene& scene) : ctx_(ctx) {
  GpuGeometry g = flattenGeometry(scene);
  Result<Bvh> bvh = buildBinnedSahBvh(g);
  EXPECT_TRUE(bvh.ok()) << (bvh.ok() ? "" : bvh.error().message);
  if (!bvh.ok()) return;
  bvh_ = std::move(bvh.value());
  Result<GpuScene> s = uploadScene(ctx, scene, g, bvh_);
  EXPECT_TRUE(s.ok());
  if (s.ok()) gpu_ = std::move(s.value());
}

std::vector<gpu::TestHit> GpuRayTracer::run(const std::vector<gpu::TestRay>& rays, uint32_t mode) {
  const VkDescriptorType S = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
  vk::Kernel kernel(ctx_, "trace_rays", curtain_test_shaders_find("trace_rays"),
                    {{gpu::BINDING_NODES, S}, {gpu::BINDING_PRIM_REFS, S}, {gpu::BINDING_TRIANGLES, S},
                     {gpu::BINDING_TRIANGLE_NORMALS, S}, {gpu::BINDING_SPHERES, S},
                     {gpu::BINDING_CONES, S}, {gpu::BINDING_TEST_RAYS, S}, {gpu::BINDING_TEST_HITS, S}},
                    {}, 2 * sizeof(uint32_t));
  auto rayBuf = vk::Buffer::create(ctx_, rays.size() * sizeof(gpu::TestRay),
                                   VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, vk::MemoryKind::DeviceLocal, "rays");
  auto hitBuf = vk::Buffer::create(ctx_, rays.size() * sizeof(gpu::TestHit),
                                   VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, vk::MemoryKind::DeviceLocal, "hits");
  EXPECT_TRUE(rayBuf.ok() && hitBuf.ok());
  rayBuf->uploadVector(rays);
  kernel.bind(gpu::BINDING_NODES, gpu_.bound(gpu_.nodes));
  kernel.bind(gpu::BINDING_PRIM_REFS, gpu_.bound(gpu_.primRefs));
  kernel.bind(gpu::BINDING_TRIANGLES, gpu_.bound(gpu_.triangles));
  kernel.bind(gpu::BINDING_TRIANGLE_NORMALS, gpu_.bound(gpu_.triangleNormals));
  kernel.bind(gpu::BINDING_SPHERES, gpu_.bound(gpu_.spheres));
  kernel.bind(gpu::BINDING_CONES, gpu_.bound(gpu_.cones));
  kernel.bind(gpu::BINDING_TEST_RAYS, rayBuf.value());
  kernel.bind(gpu::BINDING_TEST_HITS, hitBuf.value());
  uint32_t params[2] = {uint32_t(rays.size()), mode};
  ctx_.submitAndWait([&](VkCommandBuffer cmd) {
    kernel.dispatch(cmd, (params[0] + gpu::LINEAR_GROUP_SIZE - 1) / gpu::LINEAR_GROUP_SIZE, 1, 1, params);
    vk::computeBarrier(cmd);
  });
  return hitBuf->downloadVector<gpu::TestHit>(rays.size());
}

std::vector<gpu::TestHit> GpuRayTracer::closestHits(const std::vector<gpu::TestRay>& rays) {
  return run(rays, 0);
}

std::vector<bool> GpuRayTracer::occluded(const std::vector<gpu::TestRay>& rays) {
  std::vector<gpu::TestHit> h = run(rays, 1);
  std::vector<bool> out(h.size());
  for (size_t i = 0; i < h.size(); ++i) out[i] = h[i].primRef != 0;
  return out;
}

}  // namespace curtain::test
