// `curtain view` in a real window (Xvfb, lavapipe): what the swapchain showed against the headless
// renderer, scripted camera input, a resize under the validation layer, and the no-display error.
#include <gtest/gtest.h>

#include <cstdio>

#include "support/test_support.h"
#include "window/window_test_support.h"

namespace curtain::test {
namespace {

// Both paths trace the same sample indices with the same kernel, so the accumulations agree up to
// float summation order (a frame's samples are summed in one dispatch, the headless schedule
// groups them differently); after 8-bit rounding that is at most one level, in few pixels
// (support/image_compare.h, in 8-bit levels).
void expectSameRender(const Rgba8& window, const Rgba8& headless) {
  ASSERT_GT(window.width, 0u);
  ASSERT_GT(headless.width, 0u);
  const ImageDiff d = compareImages(window, headless, 0.5);  // any level differs
  std::printf("[window] against the headless render, in levels: %s\n", describe(d).c_str());
  // Measured identical in every test (0 pixels differ by any level, max 0): bounds at most 1
  // level anywhere, in at most 2 pixels (summed error 2 levels, mean 1e-4 levels).
  EXPECT_LE(d.maxAbs, 1.0);
  EXPECT_TRUE(withinBounds(d, {2, 2.0, 1e-4}));
}

std::string validationFree(const RunResult& r) {
  return r.output.find("[vulkan validation]") == std::string::npos ? "" : r.output;
}

TEST(ViewWindow, ScreenshotMatchesHeadlessRender) {
  auto dir = outputDir("view_matches_render");
  RunResult v = runCurtainIn(dir, "view --size 160x120 --frames 6 --spp-per-frame 2 --screenshot view.png");
  ASSERT_EQ(v.exitCode, 0) << v.output;
  EXPECT_NE(v.output.find("6 frames, 12 spp"), std::string::npos) << v.output;
  RunResult r = runCurtainIn(dir, "render --size 160x120 --spp 12 -o render.png --quiet", false);
  ASSERT_EQ(r.exitCode, 0) << r.output;
  expectSameRender(readPng8(dir / "view.png"), readPng8(dir / "render.png"));
}

TEST(ViewWindow, ProjectSceneWithAdaptiveSamplesMatchesHeadlessRender) {
  auto dir = outputDir("view_scene_matches_render");
  std::string scene = (sourceDir() / "scenes/glass_and_mirror.json").string();
  RunResult v = runCurtainIn(dir, "view " + scene + " --size 96x64 --frames 4 --screenshot view.png");
  ASSERT_EQ(v.exitCode, 0) << v.output;
  // Adaptive sizing picks the samples per frame; the summary says how many were taken in all.
  size_t at = v.output.find("4 frames, ");
  ASSERT_NE(at, std::string::npos) << v.output;
  unsigned spp = std::stoul(v.output.substr(at + 10));
  ASSERT_GE(spp, 4u);
  RunResult r = runCurtainIn(dir, "render " + scene + " --size 96x64 --spp " + std::to_string(spp) +
                                      " -o render.png --quiet", false);
  ASSERT_EQ(r.exitCode, 0) << r.output;
  expectSameRender(readPng8(dir / "view.png"), readPng8(dir / "render.png"));
}

TEST(ViewWindow, ScriptedCameraRestartsAccumulationAndMovesTheImage) {
  auto dir = outputDir("view_camera_script");
  writeText(dir / "events.txt", R"(# orbit away and back, fly, reset
frame 3
key P
screenshot start.png
drag left 100 60 160 60
frame 2
key P
screenshot orbited.png
drag left 160 60 100 60
frame 3
screenshot back.png
key W 6
screenshot flown.png
key Home
frame 3
screenshot home.png
scroll 3
frame 1
screenshot dollied.png
)");
  RunResult v = runCurtainIn(dir, "view --size 160x120 --spp-per-frame 1 --script events.txt");
  ASSERT_EQ(v.exitCode, 0) << v.output;
  // P saves the accumulation with its sample count: 3 before the orbit, 2 after it (restarted).
  EXPECT_TRUE(std::filesystem::exists(dir / "whitted_3spp.png")) << v.output;
  EXPECT_TRUE(std::filesystem::exists(dir / "whitted_3spp.exr"));
  EXPECT_TRUE(std::filesystem::exists(dir / "whitted_2spp.png")) << v.output;
  EXPECT_TRUE(std::filesystem::exists(dir / "whitted_2spp.exr"));
  Rgba8 start = readPng8(dir / "start.png");
  // The screenshot and the P save are the same 3-sample accumulation.
  expectSameRender(start, readPng8(dir / "whitted_3spp.png"));
  // An orbit of 60 pixels (0.3 rad), 0.2 s of flying forward (10% of the way to the target) and
  // three scroll steps each move the spheres: much of the image changes.
  for (const char* moved : {"orbited.png", "flown.png", "dollied.png"}) {
    const ImageDiff d = compareImages(start, readPng8(dir / moved), 2.0);
    std::printf("[window] %s against start.png (> 2 levels): %s\n", moved, describe(d).c_str());
    // Measured 35% to 62% of the pixels more than 2 levels off, mean 13 to 30 levels.
    EXPECT_GT(d.fractionDiverged(), 0.2) << moved << ": " << describe(d);
    EXPECT_GT(d.meanAbs, 5.0) << moved << ": " << describe(d);
  }
  // Orbiting back lands on the same camera up to rounding of the recomputed position: only
  // pixels a sub-ulp shift can flip (on silhouettes) may differ. Home restores it exactly.
  const ImageDiff back = compareImages(start, readPng8(dir / "back.png"), 2.0);
  std::printf("[window] back.png against start.png (> 2 levels): %s\n", describe(back).c_str());
  // Measured 0 pixels more than 2 levels off (one pixel 1 level off: mean 1.7e-5, max 1):
  // bounds 2 flipped silhouette pixels of up to 100 levels (summed 200, mean 0.02).
  EXPECT_TRUE(withinBounds(back, {2, 200.0, 0.02}));
  expectSameRender(start, readPng8(dir / "home.png"));
  EXPECT_EQ(compareImages(start, readPng8(dir / "home.png"), 0.5).maxAbs, 0.0);
}

TEST(ViewWindow, ResizeUnderValidationLayers) {
  auto dir = outputDir("view_resize");
  writeText(dir / "events.txt", "frame 2\nresize 200 150\nframe 2\nresize 96 160\nframe 3\nscreenshot small.png\n");
  RunResult v = runCurtainIn(dir, "view --size 160x120 --spp-per-frame 1 --validation --script events.txt");
  ASSERT_EQ(v.exitCode, 0) << v.output;
  EXPECT_EQ(validationFree(v), "");
  Rgba8 shot = readPng8(dir / "small.png");
  ASSERT_EQ(shot.width, 96u);
  ASSERT_EQ(shot.height, 160u);
  // The resized accumulation restarted at the new size and aspect: 3 frames, 3 samples.
  RunResult r = runCurtainIn(dir, "render --size 96x160 --spp 3 -o render.png --quiet", false);
  ASSERT_EQ(r.exitCode, 0) << r.output;
  expectSameRender(shot, readPng8(dir / "render.png"));
}

TEST(ViewWindow, DepthChangeAndPauseKeys) {
  auto dir = outputDir("view_keys");
  writeText(dir / "events.txt", "frame 2\nkey Minus\nkey Space\nframe 3\nkey P\nkey Space\nframe 1\nkey P\n");
  RunResult v = runCurtainIn(dir, "view --size 64x48 --max-depth 3 --spp-per-frame 1 --script events.txt");
  ASSERT_EQ(v.exitCode, 0) << v.output;
  EXPECT_NE(v.output.find("max depth 2"), std::string::npos) << v.output;
  // '-' re-created the renderer (0 samples) and Space paused it for 3 frames; resuming adds one.
  EXPECT_TRUE(std::filesystem::exists(dir / "whitted_0spp.png")) << v.output;
  EXPECT_TRUE(std::filesystem::exists(dir / "whitted_1spp.png")) << v.output;
  RunResult r = runCurtainIn(dir, "render --size 64x48 --max-depth 2 --spp 1 -o render.png --quiet", false);
  ASSERT_EQ(r.exitCode, 0) << r.output;
  expectSameRender(readPng8(dir / "whitted_1spp.png"), readPng8(dir / "render.png"));
}

TEST(ViewWindow, NoDisplayIsAClearError) {
  auto dir = outputDir("view_no_display");
  RunResult v = runCurtainIn(dir, "view --frames 1", false);
  EXPECT_EQ(v.exitCode, 1) << v.output;
  EXPECT_NE(v.output.find("curtain: error: "), std::string::npos) << v.output;
  EXPECT_NE(v.output.find("needs a display"), std::string::npos) << v.output;
  EXPECT_NE(v.output.find("curtain render"), std::string::npos) << v.output;
}

TEST(ViewWindow, BadScriptNamesTheLine) {
  auto dir = outputDir("view_bad_script");
  writeText(dir / "bad.txt", "frame 1\nkey NoSuchKey\n");
  RunResult v = runCurtainIn(dir, "view --script bad.txt");
  EXPECT_EQ(v.exitCode, 1) << v.output;
  EXPECT_NE(v.output.find("bad.txt:2"), std::string::npos) << v.output;
  EXPECT_NE(v.output.find("unknown key 'NoSuchKey'"), std::string::npos) << v.output;
  RunResult m = runCurtainIn(dir, "render --frames 3", false);
  EXPECT_EQ(m.exitCode, 1) << m.output;
  EXPECT_NE(m.output.find("options of `curtain view`"), std::string::npos) << m.output;
}

}  // namespace
}  // namespace curtain::test
