// One instant of the animation and motion timeline (docs/scale_out.md, "Frames"): --time T
// collapses the camera's shutter at T before glTF animations and JSON motion are sampled, and
// --frame N --fps F means --time N / F, so a job array can be one task per frame.
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <string>

#include "core/partial_image.h"
#include "support/test_support.h"

namespace curtain::test {
namespace {

std::string scene(const std::string& name) { return (sourceDir() / "scenes" / name).string(); }
std::string outPath(const std::string& name) {
  return (outputDir("cli_frame_time") / name).string();
}

std::string readFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

// spinning_cube.gltf (a LINEAR half turn about +Y and a CUBICSPLINE bob, scenes/README.md) at
// one instant: its PNG, and the same samples as a partial (for its header).
std::string renderCube(const std::string& stem, const std::string& when) {
  RunResult r =
      runCurtain("render " + scene("spinning_cube.gltf") + " --size 64x48 --spp 2 --quiet -o " +
                 outPath(stem + ".png") + " --partial " + outPath(stem + ".exr") + " " + when);
  EXPECT_EQ(r.exitCode, 0) << r.output;
  return readFile(outPath(stem + ".png"));
}

PartialInfo header(const std::string& stem) {
  Result<PartialImage> p = readPartialExr(outPath(stem + ".exr"));
  EXPECT_TRUE(p.ok()) << p.error().message;
  return p.ok() ? p->info : PartialInfo{};
}

TEST(FrameTime, FramesOfAnAnimatedGltfDifferAndDoNotMerge) {
  const std::string frame0 = renderCube("frame0", "--frame 0 --fps 4");
  const std::string frame1 = renderCube("frame1", "--frame 1 --fps 4");  // t = 0.25
  ASSERT_FALSE(frame0.empty());
  EXPECT_NE(frame0, frame1);
  // Another instant is another scene (its poses differ), so their partials never merge.
  EXPECT_NE(header("frame0").sceneHash, header("frame1").sceneHash);
  RunResult r = runCurtain("merge " + outPath("frame0.exr") + " " + outPath("frame1.exr") +
                           " --exr " + outPath("refused.exr"));
  EXPECT_EQ(r.exitCode, 1) << r.output;
  EXPECT_NE(r.output.find("are partials of different scenes"), std::string::npos) << r.output;
}

TEST(FrameTime, FrameOverFpsIsThatTime) {
  // 3 / 24 = 0.125 exactly in binary: the same instant, the same bits and the same header, so
  // partials of one frame merge whichever way each task named the instant.
  EXPECT_EQ(renderCube("frame3_24", "--frame 3 --fps 24"), renderCube("time0125", "--time 0.125"));
  const PartialInfo a = header("frame3_24"), b = header("time0125");
  EXPECT_EQ(a.sceneHash, b.sceneHash);
  EXPECT_EQ(a.options, b.options);
  EXPECT_NE(a.options.find(" time=0.125"), std::string::npos) << a.options;
}

TEST(FrameTime, TimeCollapsesTheShutterSoNothingIsBlurred) {
  // motion_blur.json has a shutter and moving spheres: at one instant the kernel variant has no
  // motion blur and the sample tables no time dimension.
  const std::string stats = outPath("instant.json");
  RunResult r =
      runCurtain("render " + scene("motion_blur.json") + " --size 32x24 --spp 1 --quiet -o " +
                 outPath("instant.png") + " --time 0.25 --stats " + stats);
  ASSERT_EQ(r.exitCode, 0) << r.output;
  EXPECT_EQ(r.output.find("shutter interval is empty"), std::string::npos) << r.output;
  nlohmann::json j = nlohmann::json::parse(readFile(stats));
  EXPECT_EQ(j.at("time"), 0.25);
  const nlohmann::json& features = j.at("variant").at("features");
  EXPECT_EQ(std::find(features.begin(), features.end(), "motion-blur"), features.end()) << features;
  EXPECT_EQ(j.at("sampling").at("tables").at("dimensions"), nlohmann::json({"pixel"}));
}

TEST(FrameTime, BadFrameOptionsAreErrors) {
  auto expectError = [](const std::string& args, const std::string& message) {
    RunResult r = runCurtain(args);
    EXPECT_EQ(r.exitCode, 1) << args << "\n" << r.output;
    EXPECT_NE(r.output.find("curtain: error: " + message), std::string::npos)
        << "expected '" << message << "' in:\n"
        << r.output;
  };
  expectError("render --frame 3", "--frame N needs --fps F (and --fps a --frame)");
  expectError("render --fps 24", "--frame N needs --fps F (and --fps a --frame)");
  expectError("render --time 1 --frame 3 --fps 24",
              "--time and --frame/--fps: give one or the other");
  expectError("render --frame 1 --fps 0", "--fps: ");
  expectError("render --time nan", "--time: ");
  expectError(
      "view --time 1",
      "--sample-range, --partial, --time, --frame and --fps are options of `curtain render`");
}

}  // namespace
}  // namespace curtain::test
