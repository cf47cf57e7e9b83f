// The distribution-effect side of the command line: --sampler and --filter (their errors, their
// plumbing into the render, and what --stats and the summary say about the sample tables), and
// the sample dimensions `curtain info` lists for the effect scenes in scenes/.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <array>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <string>

#include "support/test_support.h"

namespace curtain::test {
namespace {


std::string scene(const std::string& name) { return (sourceDir() / "scenes" / name).string(); }
std::string outPath(const std::string& name) { return (outputDir("cli_effects") / name).string(); }

std::string readFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

void expectErrorLine(const std::string& args, const std::string& message) {
  RunResult r = runCurtain(args);
  EXPECT_EQ(r.exitCode, 1) << "curtain " << args << "\n" << r.output;
  EXPECT_NE(r.output.find("curtain: error: " + message), std::string::npos)
      << "expected '" << message << "' in:\n" << r.output;
}

// A small, quick render of the soft-shadow scene (area lights: pixel and light tables).
const std::string kQuick = "--size 32x24 --spp 4 --quiet";

TEST(CliEffects, SamplerAndFilterErrorsNameTheOptionAndTheValidValues) {
  expectErrorLine("render --sampler sobol",
                  "--sampler: unknown sampler 'sobol' (valid: random, stratified, bluenoise)");
  expectErrorLine("render --filter gauss", "--filter: unknown pixel filter 'gauss' (valid: box, tent)");
  expectErrorLine("render --sampler", "--sampler: missing value");
  expectErrorLine("render --filter", "--filter: missing value");
  expectErrorLine("info --sampler random", "--sampler and --filter are options of `curtain render`");
  expectErrorLine("info --filter tent", "--sampler and --filter are options of `curtain render`");
}

TEST(CliEffects, HelpListsTheOptions) {
  RunResult r = runCurtain("help");
  EXPECT_EQ(r.exitCode, 0);
  EXPECT_NE(r.output.find("[--sampler random|stratified|bluenoise] [--filter box|tent]"), std::string::npos)
      << r.output;
}

TEST(CliEffects, StatsNameTheSamplerFilterAndTables) {
  const std::string stats = outPath("bluenoise.json");
  const auto start = std::chrono::steady_clock::now();
  RunResult r = runCurtain("render " + scene("soft_shadows.json") + " -o " + outPath("bluenoise.png") +
                           " --size 32x24 --spp 4 --sampler bluenoise --filter tent --stats " + stats);
  const double wallSeconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  ASSERT_EQ(r.exitCode, 0) << r.output;
  // The text summary on stderr.
  EXPECT_NE(r.output.find("sampling: bluenoise sampler, tent filter; 2 tables of 1024 points, built in "),
            std::string::npos) << r.output;
  EXPECT_NE(r.output.find("(pixel light[0])"), std::string::npos) << r.output;
  nlohmann::json j = nlohmann::json::parse(readFile(stats));
  const nlohmann::json& s = j.at("sampling");
  EXPECT_EQ(s.at("sampler"), "bluenoise");
  EXPECT_EQ(s.at("filter"), "tent");
  EXPECT_EQ(s.at("tables").at("count"), 2);
  EXPECT_EQ(s.at("tables").at("size"), 1024);  // best candidate is O(N^2): smaller tables
  EXPECT_EQ(s.at("tables").at("dimensions"), nlohmann::json({"pixel", "light[0]"}));
  // A measured time: positive (best candidate over 2 x 1024 points takes milliseconds), inside
  // the whole command's wall time, and the figure the summary printed ("built in %.3f s").
  const double buildSeconds = s.at("tables").at("build_seconds").get<double>();
  const size_t at = r.output.find("points, built in ");
  ASSERT_NE(at, std::string::npos) << r.output;
  const double printed = std::stod(r.output.substr(at + 17));
  std::printf("[cli] sample tables built in %.6f s (printed %.3f s) of a %.3f s command\n",
              buildSeconds, printed, wallSeconds);
  EXPECT_GT(buildSeconds, 0.0);
  EXPECT_LT(buildSeconds, wallSeconds);
  EXPECT_NEAR(printed, buildSeconds, 0.0005 + 1e-9);  // %.3f rounds to half a millisecond
}

TEST(CliEffects, DefaultsAreStratifiedAndBox) {
  const std::string stats = outPath("defaults.json");
  RunResult r = runCurtain("render " + scene("soft_shadows.json") + " -o " + outPath("defaults.png") +
                           " " + kQuick + " --stats " + stats);
  ASSERT_EQ(r.exitCode, 0) << r.output;
  nlohmann::json s = nlohmann::json::parse(readFile(stats)).at("sampling");
  EXPECT_EQ(s.at("sampler"), "stratified");
  EXPECT_EQ(s.at("filter"), "box");
  EXPECT_EQ(s.at("tables").at("size"), 4096);
}

TEST(CliEffects, SamplerAndFilterChangeTheImage) {
  // The options reach the kernel: each one alone changes the pixels of the same render.
  auto render = [](const std::string& name, const std::string& extra) {
    RunResult r = runCurtain("render " + scene("soft_shadows.json") + " -o " + outPath(name) + " " +
                             kQuick + " " + extra);
    EXPECT_EQ(r.exitCode, 0) << r.output;
    return readFile(outPath(name));
  };
  const std::string base = render("base.png", "--sampler stratified --filter box");
  EXPECT_FALSE(base.empty());
  EXPECT_EQ(base, render("base_again.png", "--sampler stratified --filter box"));  // deterministic
  EXPECT_NE(base, render("tent.png", "--filter tent"));
  EXPECT_NE(base, render("random.png", "--sampler random"));
}

// `curtain info`'s "sample dimensions" line for a scene.
std::string dimensionsLine(const std::string& file) {
  RunResult r = runCurtain("info " + scene(file));
  EXPECT_EQ(r.exitCode, 0) << r.output;
  const size_t at = r.output.find("sample dimensions: ");
  if (at == std::string::npos) return "missing in:\n" + r.output;
  return r.output.substr(at, r.output.find('\n', at) - at);
}

TEST(CliEffects, InfoListsTheSampleDimensionsEachSceneNeeds) {
  EXPECT_EQ(dimensionsLine("soft_shadows.json"), "sample dimensions: 2 (pixel light[0])");
  EXPECT_EQ(dimensionsLine("depth_of_field.json"), "sample dimensions: 2 (pixel lens)");
  EXPECT_EQ(dimensionsLine("motion_blur.json"), "sample dimensions: 2 (pixel time)");
  EXPECT_EQ(dimensionsLine("anti_aliasing.json"), "sample dimensions: 1 (pixel)");
  EXPECT_EQ(dimensionsLine("cameras_panorama.json"), "sample dimensions: 1 (pixel)");
  const std::string glossy = dimensionsLine("glossy.json");
  EXPECT_NE(glossy.find("(pixel gloss[0]"), std::string::npos) << glossy;
}

TEST(CliEffects, InfoShowsAreaLightsWithTheirRadiance) {
  const std::string file = outPath("area_lights.json");
  std::ofstream(file) << R"({"lights": [
      {"type": "rectangle", "position": [-2, 3, 0], "edgeU": [1, 0, 0], "edgeV": [0, 0, 1],
       "radiance": [4, 5, 6], "visible": true},
      {"type": "disk", "position": [0, 3, 0], "direction": [0, -1, 0], "radius": 1, "radiance": 2},
      {"type": "sphere", "position": [2, 3, 0], "radius": 0.5, "radiance": 7, "visible": true}]})";
  RunResult r = runCurtain("info " + file);
  ASSERT_EQ(r.exitCode, 0) << r.output;
  EXPECT_NE(r.output.find("rectangle   at (-2, 3, 0) radiance (4, 5, 6)\n"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("disk        at (0, 3, 0) radiance (2, 2, 2)\n"), std::string::npos);
  EXPECT_NE(r.output.find("sphere      at (2, 3, 0) radiance (7, 7, 7)\n"), std::string::npos);
  EXPECT_NE(r.output.find("lights: 3\n"), std::string::npos);  // visible surfaces are not lights again
}

}  // namespace
}  // namespace curtain
