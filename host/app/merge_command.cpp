#include "app/merge_command.h"

#include <chrono>
#include <cmath>
#include <cstdio>

#include "../../shaders/shared/bindings.h"
#include "../../shaders/shared/config.h"
#include "../../shaders/shared/push_constants.h"
#include "app/command_common.h"
#include "app/partial_render.h"
#include "core/image_io.h"
#include "core/parse_number.h"
#include "core/partial_image.h"
#include "render/embedded_shaders.h"
#include "render/renderer.h"
#include "vk/buffer.h"
#include "vk/kernel.h"

namespace curtain {

namespace {

// The display image of merged sums: the resolve kernel over them, as Renderer::srgbImage does.
Result<std::vector<uint8_t>> resolveOnDevice(vk::Context& ctx, const AccumulationSums& sums,
                                             float exposureEv, uint32_t tonemap) {
  const uint32_t pixels = sums.width * sums.height;
  const VkBufferUsageFlags storage = VK_BUFFER_USAGE_STORAGE_BUFFER_BIT;
  Result<vk::Buffer> accum = vk::Buffer::create(ctx, size_t(pixels) * sizeof(glm::vec4), storage,
                                                vk::MemoryKind::HostVisible, "merged sums");
  if (!accum.ok()) return accum.error();
  Result<vk::Buffer> out = vk::Buffer::create(ctx, size_t(pixels) * sizeof(uint32_t), storage,
                                              vk::MemoryKind::HostVisible, "display image");
  if (!out.ok()) return out.error();
  accum->uploadVector(sums.all);
  vk::Kernel resolve(ctx, "resolve", curtain_shaders_find("resolve"));
  resolve.bind(gpu::BINDING_ACCUM, accum.value());
  resolve.bind(gpu::BINDING_OUTPUT, out.value());
  const gpu::ResolvePush params{pixels, 0u, std::exp2(exposureEv), tonemap};
  ctx.submitAndWait([&](VkCommandBuffer cmd) {
    resolve.dispatch(cmd, (pixels + gpu::LINEAR_GROUP_SIZE - 1) / gpu::LINEAR_GROUP_SIZE, 1, 1,
                     params);
    vk::computeBarrier(cmd);
  });
  std::vector<uint8_t> rgba(size_t(pixels) * 4);
  out->download(rgba.data(), rgba.size());
  return rgba;
}

}  // namespace

int runMerge(const CliOptions& o) {
  using Clock = std::chrono::steady_clock;
  const auto start = Clock::now();
  Result<MergeResult> merged = mergePartialFiles(o.inputs, o.allowGaps);
  if (!merged.ok()) return fail(merged.error());
  const MergeResult& m = merged.value();
  if (o.report) {
    std::printf("%-40s %8s %8s  %s\n", "partial", "first", "end", "scene hash, device, version");
    for (const PartialHeader& p : m.parts) {
      const PartialInfo& i = p.info;
      std::printf("%-40s %8u %8u  %s, %s, %s %s\n", p.file.c_str(), i.first, i.end,
                  i.sceneHash.c_str(), i.device.c_str(), i.version.c_str(), i.commit.c_str());
    }
  }
  for (const std::string& note : m.notes)
    std::fprintf(stderr, "curtain: warning: %s\n", note.c_str());
  LinearImage linear{m.sums.width, m.sums.height, meanRadiance(m.sums)};
  if (o.exr) {
    if (Status st = writeImage(*o.exr, linear); !st.ok()) return fail(st.error());
  }
  uint64_t validationMessages = 0;
  if (o.outputGiven || !o.exr) {
    Result<double> ev =
        parseFiniteNumber("exposure", optionValue(m.info.options, "exposure"), -64, 64);
    Result<uint32_t> tonemap =
        parseUnsigned("tonemap", optionValue(m.info.options, "tonemap"), 0, 0xFFFFFFFFu);
    if (!ev.ok() || !tonemap.ok()) {
      return fail(makeError(o.inputs.front(), "curtain.options has no valid exposure and tonemap"));
    }
    auto ctx = vk::Context::create(deviceOptions(o));
    if (!ctx.ok()) return fail(ctx.error());
    Result<std::vector<uint8_t>> rgba =
        resolveOnDevice(*ctx.value(), m.sums, float(ev.value()), tonemap.value());
    if (!rgba.ok()) return fail(rgba.error());
    if (Status st = writePng(o.output, m.sums.width, m.sums.height, rgba.value()); !st.ok()) {
      return fail(st.error());
    }
    validationMessages = ctx.value()->validationMessageCount();
  }
  // After the files are written: the wall time is the whole merge's (reading, adding, writing).
  const ErrorEstimate e = estimateErrorFromSums(m.sums);
  std::printf("merged %zu partial%s of %s: %u of %u samples per pixel, wall %.3f s\n",
              o.inputs.size(), o.inputs.size() == 1 ? "" : "s", m.info.scene.c_str(), m.samples,
              m.info.total, std::chrono::duration<double>(Clock::now() - start).count());
  std::printf("estimated error (half-buffers): RMSE %.3g, relMSE %.3g\n", e.rmse, e.relMse);
  if (o.report) std::printf("options: %s\n", m.info.options.c_str());
  return validationStatus(validationMessages);
}

}  // namespace curtain
