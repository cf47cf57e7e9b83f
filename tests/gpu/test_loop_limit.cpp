// The driver's loop limit (Renderer::addSamples, gpu::COUNTER_FINISHED): lavapipe ends every loop
// of an invocation once all of them together have made 65535 iterations in one dispatch, so a
// dispatch of many samples per pixel used to lose samples silently (glossy.json at 8 x 6 with
// 2048 samples in one call kept 1717 in its glossy rows). Now every pixel gets every sample, in
// index order, with the same bits as small dispatches; and where one sample alone needs more than
// the limit, the pixel keeps what it reached and the renderer counts it (the command warns).
#include <gtest/gtest.h>

#include <cstring>
#include <string>

#include "core/import/json_scene.h"
#include "core/scene_loader.h"
#include "gpu_fixture.h"
#include "render/renderer.h"
#include "support/test_support.h"

namespace curtain::test {
namespace {

class LoopLimit : public GpuTest {
 protected:
  bool limitedDriver() { return ctx().deviceName().find("llvmpipe") != std::string::npos; }
};

TEST_F(LoopLimit, ManySamplesInOneCallAreAllTracedInOrder) {
  Result<Scene> scene = loadScene(sourceDir() / "scenes" / "glossy.json");
  ASSERT_TRUE(scene.ok()) << scene.error().message;
  RenderOptions ro;
  ro.width = 8;
  ro.height = 6;
  auto one = Renderer::create(ctx(), scene.value(), ro);
  auto many = Renderer::create(ctx(), scene.value(), ro);
  ASSERT_TRUE(one.ok() && many.ok());
  one.value()->addSamples(2048);
  for (int i = 0; i < 32; ++i) many.value()->addSamples(64);
  EXPECT_EQ(one.value()->rayCounts().cutSamples, 0u);
  const AccumulationSums a = one.value()->accumulationSums(), b = many.value()->accumulationSums();
  for (size_t i = 0; i < a.all.size(); ++i) ASSERT_EQ(a.all[i].w, 2048.0f) << "pixel " << i;
  // The accumulation contract: the same sums, bit for bit, however the samples were dispatched.
  EXPECT_EQ(std::memcmp(a.all.data(), b.all.data(), a.all.size() * sizeof(glm::vec4)), 0);
  EXPECT_EQ(std::memcmp(a.odd.data(), b.odd.data(), a.odd.size() * sizeof(glm::vec4)), 0);
  std::printf("[loop limit] 2048 samples in one call: %llu pixel dispatches cut and traced again\n",
              (unsigned long long)one.value()->rayCounts().truncated);
  // On lavapipe the call does run into the limit (the path above is exercised): about 94 loop
  // iterations per sample in the glossy rows, 2048 samples.
  if (limitedDriver()) {
    EXPECT_GT(one.value()->rayCounts().truncated, 0u);
  }
}

// 20000 point lights over a plane: one sample of a pixel that sees the plane loops over every
// light (and traverses the tree for each shadow ray), well past 65535 iterations. lavapipe cannot
// trace it whole: the renderer keeps the cut samples and counts every one of them.
TEST_F(LoopLimit, ASampleLongerThanTheLimitIsKeptAndCounted) {
  if (!limitedDriver()) GTEST_SKIP() << "the device has no loop limit: " << ctx().deviceName();
  std::string lights;
  for (int i = 0; i < 20000; ++i) {
    lights += std::string(i ? ", " : "") + R"({"type": "point", "position": [)" +
              std::to_string((i % 200) * 0.05 - 5.0) + ", 3, " + std::to_string((i / 200) * 0.05 - 2.5) +
              R"(], "intensity": 0.001})";
  }
  const std::string text = R"({
  "camera": { "position": [0, 2, 5], "lookAt": [0, 0, 0], "fov": 40 },
  "materials": { "white": { "kd": 0.8 } },
  "lights": [)" + lights + R"(],
  "meshes": [ { "name": "floor", "material": "white",
      "positions": [[-5, 0, -5], [5, 0, -5], [5, 0, 5], [-5, 0, 5]],
      "indices": [0, 2, 1, 0, 3, 2] } ]
})";
  Result<Scene> scene = parseJsonScene(text, "many_lights.json", ".");
  ASSERT_TRUE(scene.ok()) << scene.error().message;
  RenderOptions ro;
  ro.width = 4;
  ro.height = 4;
  ro.maxDepth = 1;
  auto r = Renderer::create(ctx(), scene.value(), ro);
  ASSERT_TRUE(r.ok()) << r.error().message;
  r.value()->addSamples(2);
  EXPECT_EQ(r.value()->samplesDone(), 2u);
  const AccumulationSums s = r.value()->accumulationSums();
  for (size_t i = 0; i < s.all.size(); ++i) ASSERT_EQ(s.all[i].w, 2.0f) << "pixel " << i;
  // Every pixel sees the plane: both samples of all 16 are cut and counted.
  EXPECT_EQ(r.value()->rayCounts().cutSamples, 32u);
  EXPECT_GT(r.value()->rayCounts().truncated, 0u);
}

}  // namespace
}  // namespace curtain::test
