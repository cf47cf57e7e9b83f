// vk/spirv_reflect against what the kernels' GLSL declares: the bindings and descriptor types of
// the trace, trace_rays and resolve kernels, the push-constant sizes of the shared structs, and
// the refusal of modules it cannot read.
#include <gtest/gtest.h>

#include <map>
#include <vector>

#include "../../shaders/shared/bindings.h"
#include "../../shaders/shared/push_constants.h"
#include "render/embedded_shaders.h"
#include "vk/spirv_reflect.h"

namespace curtain::test {
namespace {

std::map<uint32_t, VkDescriptorType> bindingsOf(const vk::KernelInterface& k) {
  std::map<uint32_t, VkDescriptorType> m;
  for (const vk::ReflectedBinding& b : k.bindings) m[b.binding] = b.type;
  return m;
}

TEST(KernelInterface, TraceKernelDeclaresTheSceneAndFrameBindings) {
  auto k = vk::reflectKernel("trace", curtain_shaders_find("trace"));
  ASSERT_TRUE(k.ok()) << k.error().message;
  const auto b = bindingsOf(k.value());
  EXPECT_EQ(b.at(gpu::BINDING_FRAME), VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER);
  for (uint32_t t : {gpu::BINDING_NODES, gpu::BINDING_PRIM_REFS, gpu::BINDING_TRIANGLES,
                     gpu::BINDING_SPHERES, gpu::BINDING_CONES}) {
    EXPECT_EQ(b.at(t), VK_DESCRIPTOR_TYPE_UNIFORM_TEXEL_BUFFER) << "binding " << t;
  }
  for (uint32_t s : {gpu::BINDING_MATERIALS, gpu::BINDING_LIGHTS, gpu::BINDING_SAMPLE_TABLES,
                     gpu::BINDING_ACCUM, gpu::BINDING_ACCUM_ODD, gpu::BINDING_ACCUM_COMPENSATION,
                     gpu::BINDING_COUNTERS}) {
    EXPECT_EQ(b.at(s), VK_DESCRIPTOR_TYPE_STORAGE_BUFFER) << "binding " << s;
  }
  EXPECT_EQ(b.count(gpu::BINDING_TEST_RAYS), 0u);
  EXPECT_EQ(k->pushConstantBytes, 0u);
}

TEST(KernelInterface, PushConstantBlocksMatchTheSharedStructs) {
  auto resolve = vk::reflectKernel("resolve", curtain_shaders_find("resolve"));
  ASSERT_TRUE(resolve.ok()) << resolve.error().message;
  EXPECT_EQ(resolve->pushConstantBytes, sizeof(gpu::ResolvePush));
  EXPECT_EQ(bindingsOf(resolve.value()).size(), 2u);
  auto rays = vk::reflectKernel("trace_rays", curtain_shaders_find("trace_rays"));
  ASSERT_TRUE(rays.ok()) << rays.error().message;
  EXPECT_EQ(rays->pushConstantBytes, sizeof(gpu::TraceRaysPush));
  EXPECT_EQ(bindingsOf(rays.value()).at(gpu::BINDING_TEST_RAYS),
            VK_DESCRIPTOR_TYPE_UNIFORM_TEXEL_BUFFER);
}

TEST(KernelInterface, RefusesWhatIsNotAModule) {
  const std::vector<uint32_t> junk = {1, 2, 3, 4, 5, 6};
  auto r = vk::reflectKernel("junk", junk);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().message, "kernel junk: not a SPIR-V module (bad header)");
  // A real module cut inside an instruction.
  std::span<const uint32_t> trace = curtain_shaders_find("trace");
  std::vector<uint32_t> cut(trace.begin(), trace.begin() + 40);
  cut[40 - 1] = 0x00FF0000u | 5u;  // an OpName claiming 255 words
  auto c = vk::reflectKernel("cut", cut);
  ASSERT_FALSE(c.ok());
  EXPECT_NE(c.error().message.find("runs past the module's end"), std::string::npos)
      << c.error().message;
}

}  // namespace
}  // namespace curtain::test
