#include "unit_kernel.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>

#include "../../shaders/shared/config.h"
#include "../../shaders/shared/push_constants.h"
#include "render/embedded_shaders.h"
#include "support/test_support.h"
#include "vk/kernel.h"

namespace curtain::test {

std::vector<uint32_t> runUnitKernel(vk::Context& ctx, const char* kernel,
                                    const std::vector<uint32_t>& input, uint32_t inWords,
                                    uint32_t outWords, uint32_t mode) {
  return runUnitKernel(ctx, kernel, input, inWords, outWords, mode, {});
}

std::vector<uint32_t> runUnitKernel(vk::Context& ctx, const char* kernel,
                                    const std::vector<uint32_t>& input, uint32_t inWords,
                                    uint32_t outWords, uint32_t mode,
                                    const std::vector<UnitBuffer>& extra) {
  const uint32_t count = uint32_t(input.size() / inWords);
  EXPECT_EQ(size_t(count) * inWords, input.size());
  vk::Kernel k(ctx, kernel, curtain_test_shaders_find(kernel));
  auto in = vk::Buffer::create(ctx, input.size() * 4, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT,
                               vk::MemoryKind::DeviceLocal, "unit test input");
  auto out = vk::Buffer::create(ctx, size_t(count) * outWords * 4,
                                VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, vk::MemoryKind::DeviceLocal,
                                "unit test output");
  EXPECT_TRUE(in.ok() && out.ok());
  if (!in.ok() || !out.ok()) return {};
  in->uploadVector(input);
  k.bind(0, in.value());
  k.bind(1, out.value());
  std::vector<vk::Buffer> extraBuffers;
  for (const UnitBuffer& e : extra) {
    const bool texels = e.texelFormat != VK_FORMAT_UNDEFINED;
    // An empty table still needs a buffer behind its descriptor.
    const size_t words = std::max<size_t>(e.words.size(), 4);
    auto b = vk::Buffer::create(ctx, words * 4,
                                texels ? VK_BUFFER_USAGE_UNIFORM_TEXEL_BUFFER_BIT
                                       : VK_BUFFER_USAGE_STORAGE_BUFFER_BIT,
                                vk::MemoryKind::DeviceLocal, "unit test table");
    EXPECT_TRUE(b.ok());
    if (!b.ok()) return {};
    if (!e.words.empty()) b->uploadVector(e.words);
    if (texels) {
      k.bindTexels(e.binding, b.value(), e.texelFormat);
    } else {
      k.bind(e.binding, b.value());
    }
    extraBuffers.push_back(std::move(b.value()));
  }
  const gpu::UnitTestPush params{count, mode};
  ctx.submitAndWait([&](VkCommandBuffer cmd) {
    k.dispatch(cmd, (count + gpu::LINEAR_GROUP_SIZE - 1) / gpu::LINEAR_GROUP_SIZE, 1, 1, params);
    vk::computeBarrier(cmd);
  });
  return out->downloadVector<uint32_t>(size_t(count) * outWords);
}

void reportAndCheck(const FunctionFigures& f) {
  char rel[32];
  if (std::isnan(f.worstRelative)) {
    std::snprintf(rel, sizeof rel, "n/a");
  } else {
    std::snprintf(rel, sizeof rel, "%.2e", f.worstRelative);
  }
  std::printf("[shaderlib] %-30s %8zu inputs  worst rel %9s  worst %.1f ulps-of-conditioning "
              "(bound %.0f)  disagreements %zu (unexplained %zu)%s%s\n",
              f.name.c_str(), f.inputs, rel, f.worstUlps, f.boundUlps,
              f.disagreements, f.unexplained, f.note.empty() ? "" : "  ", f.note.c_str());
  std::filesystem::path dir = outputDir("shaderlib");
  std::string stem = f.name;
  for (char& c : stem) {
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  }
  std::string note;  // a markdown cell: escape the table's separator
  for (char c : f.note) {
    if (c == '|') note += '\\';
    note += c;
  }
  {
    std::ofstream row(dir / (stem + ".row"));
    char buf[512];
    std::snprintf(buf, sizeof buf, "| %s | %zu | %s | %.1f | %.0f | %zu | %zu | %s |\n",
                  f.name.c_str(), f.inputs, rel, f.worstUlps, f.boundUlps,
                  f.disagreements, f.unexplained, note.c_str());
    row << buf;
  }
  // Each test may run in its own process (ctest): rebuild the table from every row written so far.
  std::vector<std::filesystem::path> rows;
  for (const auto& e : std::filesystem::directory_iterator(dir)) {
    if (e.path().extension() == ".row") rows.push_back(e.path());
  }
  std::sort(rows.begin(), rows.end());
  std::ofstream md(dir / "report.md");
  md << "# Shader unit tests: GPU (float, lavapipe) against double-precision references\n\n"
     << "| function | inputs | worst relative error | worst error in ulps of its conditioning | "
        "bound | disagreements | unexplained | note |\n|---|---:|---:|---:|---:|---:|---:|---|\n";
  for (const auto& p : rows) {
    std::ifstream r(p);
    md << r.rdbuf();
  }
  EXPECT_GE(f.inputs, size_t(1) << 20) << f.name << ": at least 1M inputs";
  EXPECT_LE(f.worstUlps, f.boundUlps) << f.name;
  EXPECT_EQ(f.unexplained, 0u) << f.name;
}

}  // namespace curtain::test
