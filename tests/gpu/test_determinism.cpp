// The accumulation contract (shaders/trace.comp): each sample is added to its pixel's running sum
// in sample index order, so the same scene, options and seed give the same bits however the
// samples are split into dispatches (the headless front end sizes dispatches from measured time)
// and however often the render is repeated.
#include <gtest/gtest.h>

#include <cstring>
#include <vector>

#include "core/default_scene.h"
#include "gpu_fixture.h"
#include "render/renderer.h"

namespace curtain::test {
namespace {

class Determinism : public GpuTest {
 protected:
  // The linear image after samples added in dispatches of the given sizes.
  std::vector<glm::vec3> render(const Scene& scene, const std::vector<uint32_t>& splits) {
    RenderOptions ro;
    ro.width = 40;
    ro.height = 30;
    ro.seed = 5;
    auto r = Renderer::create(ctx(), scene, ro);
    EXPECT_TRUE(r.ok()) << (r.ok() ? "" : r.error().message);
    if (!r.ok()) return {};
    for (uint32_t n : splits) r.value()->addSamples(n);
    return r.value()->linearImage().pixels;
  }
};

size_t differingPixels(const std::vector<glm::vec3>& a, const std::vector<glm::vec3>& b) {
  EXPECT_EQ(a.size(), b.size());
  size_t n = 0;
  for (size_t i = 0; i < a.size() && i < b.size(); ++i) {
    if (std::memcmp(&a[i], &b[i], sizeof(glm::vec3)) != 0) ++n;
  }
  return n;
}

TEST_F(Determinism, SameBitsWhateverTheDispatchSplit) {
  const Scene scene = makeWhittedScene();
  const std::vector<glm::vec3> whole = render(scene, {12});
  ASSERT_FALSE(whole.empty());
  EXPECT_EQ(differingPixels(whole, render(scene, std::vector<uint32_t>(12, 1))), 0u);
  EXPECT_EQ(differingPixels(whole, render(scene, {5, 7})), 0u);
  EXPECT_EQ(differingPixels(whole, render(scene, {1, 2, 4, 5})), 0u);
}

TEST_F(Determinism, SameBitsOnARepeatedRender) {
  const Scene scene = makeWhittedScene();
  EXPECT_EQ(differingPixels(render(scene, {3, 9}), render(scene, {3, 9})), 0u);
}

// The check above can fail: a different seed changes most pixels (the sample positions move).
TEST_F(Determinism, AnotherSeedDiffers) {
  const Scene scene = makeWhittedScene();
  RenderOptions ro;
  ro.width = 40;
  ro.height = 30;
  ro.seed = 6;
  auto r = Renderer::create(ctx(), scene, ro);
  ASSERT_TRUE(r.ok());
  r.value()->addSamples(12);
  EXPECT_GT(differingPixels(render(scene, {12}), r.value()->linearImage().pixels), 100u);
}

}  // namespace
}  // namespace curtain::test
