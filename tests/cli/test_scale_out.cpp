// Split renders (docs/scale_out.md): `curtain render --sample-range FIRST:END --partial P.exr`
// and `curtain merge`. A merge of partials equals the single run over the same samples (max
// relative difference <= 1e-6, bit-identical where the additions are the GPU's own), and every
// refusal names the files and the reason.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/image_io.h"
#include "core/partial_image.h"
#include "support/test_support.h"

namespace curtain::test {
namespace {

std::string scene(const std::string& name) { return (sourceDir() / "scenes" / name).string(); }
std::string outPath(const std::string& name) {
  return (outputDir("cli_scale_out") / name).string();
}

std::string readFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

// glossy.json: area lights, glossy reflections to depth 2 or more, so several sample dimensions
// per path. 64 x 48 at 8 spp.
const std::string kScene = "glossy.json";
const std::string kOptions = " --size 64x48 --spp 8 --quiet";

void renderPartial(const std::string& name, const std::string& range,
                   const std::string& sceneName = kScene, const std::string& extra = "") {
  RunResult r = runCurtain("render " + scene(sceneName) + kOptions + " --sample-range " + range +
                           " --partial " + outPath(name) + " " + extra);
  ASSERT_EQ(r.exitCode, 0) << r.output;
}

std::string errorLine(const RunResult& r) {
  const size_t at = r.output.find("estimated error (half-buffers)");
  return at == std::string::npos ? "no error line in:\n" + r.output
                                 : r.output.substr(at, r.output.find('\n', at) - at);
}

// The whole run: PNG, linear EXR, its sums as one partial of [0, 8), --stats, and its summary's
// error line.
std::string renderWhole(const std::string& stem) {
  RunResult r =
      runCurtain("render " + scene(kScene) + " --size 64x48 --spp 8 -o " + outPath(stem + ".png") +
                 " --exr " + outPath(stem + ".exr") + " --stats " + outPath(stem + ".json") +
                 " --partial " + outPath(stem + "_partial.exr"));
  EXPECT_EQ(r.exitCode, 0) << r.output;
  return errorLine(r);
}

RunResult merge(const std::string& parts, const std::string& stem) {
  std::string args = "merge";
  for (size_t start = 0; start < parts.size();) {
    size_t space = std::min(parts.find(' ', start), parts.size());
    args += " " + outPath(parts.substr(start, space - start));
    start = space + 1;
  }
  return runCurtain(args + " -o " + outPath(stem + ".png") + " --exr " + outPath(stem + ".exr"));
}

// Largest |a - b| / max(|a|, |b|) over every channel of two EXRs (0 where both are 0).
double maxRelativeDifference(const std::string& a, const std::string& b) {
  Result<LinearImage> x = readExr(a), y = readExr(b);
  EXPECT_TRUE(x.ok() && y.ok()) << (x.ok() ? "" : x.error().message)
                                << (y.ok() ? "" : y.error().message);
  if (!x.ok() || !y.ok() || x->pixels.size() != y->pixels.size()) return 1e30;
  double worst = 0.0;
  for (size_t i = 0; i < x->pixels.size(); ++i) {
    for (int c = 0; c < 3; ++c) {
      const double u = x->pixels[i][c], v = y->pixels[i][c];
      const double m = std::max(std::fabs(u), std::fabs(v));
      if (m > 0.0) worst = std::max(worst, std::fabs(u - v) / m);
    }
  }
  return worst;
}

// The bound, for any split and sample count: docs/scale_out.md's compensated sums put the
// single run and a merge each within about 2 u of the exact sums (u = 2^-24), a few u apart.
constexpr double kMergeBound = 1e-6;

TEST(ScaleOut, TwoPartialsMergeToTheSingleRun) {
  const std::string wholeError = renderWhole("whole2");
  renderPartial("two_a.exr", "0:3");
  renderPartial("two_b.exr", "3:8");
  RunResult r = merge("two_b.exr two_a.exr", "merged2");  // any order on the command line
  ASSERT_EQ(r.exitCode, 0) << r.output;
  EXPECT_NE(r.output.find("merged 2 partials of "), std::string::npos) << r.output;
  EXPECT_NE(r.output.find(": 8 of 8 samples per pixel"), std::string::npos) << r.output;
  const double d = maxRelativeDifference(outPath("whole2.exr"), outPath("merged2.exr"));
  std::printf("[scale-out] 2 partials [0,3) [3,8): max relative difference %.3g (bound %.1g)\n", d,
              kMergeBound);
  // Measured 1.19e-7 (bound 1e-6, margin 8.4x).
  EXPECT_LE(d, kMergeBound);
  // The merged estimate is the render's own, to the printed digits.
  EXPECT_EQ(errorLine(r), wholeError);
  // The start-up cost of the whole run is in its --stats, and adds up.
  nlohmann::json j = nlohmann::json::parse(readFile(outPath("whole2.json")));
  const nlohmann::json& s = j.at("startup_seconds");
  double sum = 0.0;
  for (const char* k : {"device", "scene_load", "bvh", "sample_tables", "upload_and_kernels"}) {
    EXPECT_GE(s.at(k).get<double>(), 0.0) << k;
    sum += s.at(k).get<double>();
  }
  EXPECT_NEAR(s.at("total").get<double>(), sum, 1e-9);
  EXPECT_GT(s.at("device").get<double>(), 0.0);
  EXPECT_EQ(j.at("sample_range"), nlohmann::json({0, 8}));
}

TEST(ScaleOut, ThreePartialsMergeToTheSingleRun) {
  const std::string wholeError = renderWhole("whole3");
  renderPartial("three_a.exr", "0:2");
  renderPartial("three_b.exr", "2:5");
  renderPartial("three_c.exr", "5:8");
  RunResult r = merge("three_a.exr three_c.exr three_b.exr", "merged3");
  ASSERT_EQ(r.exitCode, 0) << r.output;
  const double d = maxRelativeDifference(outPath("whole3.exr"), outPath("merged3.exr"));
  std::printf(
      "[scale-out] 3 partials [0,2) [2,5) [5,8): max relative difference %.3g (bound %.1g)\n", d,
      kMergeBound);
  // Measured 1.19e-7 (bound 1e-6, margin 8.4x).
  EXPECT_LE(d, kMergeBound);
  EXPECT_EQ(errorLine(r), wholeError);
}

// Many samples per pixel: 1024 at 16 x 12, split unevenly in three. Plain float sums drift apart
// with the number of samples (measured 1.26e-5 here before the sums were compensated); Kahan's
// keep both within a few u of the exact sums.
TEST(ScaleOut, HighSampleCountsMergeWithinTheBound) {
  const std::string opts = " --size 16x12 --spp 1024 --quiet";
  RunResult whole = runCurtain("render " + scene(kScene) + opts + " -o " + outPath("deep.png") +
                               " --exr " + outPath("deep.exr"));
  ASSERT_EQ(whole.exitCode, 0) << whole.output;
  for (const auto& [name, range] : {std::pair{"deep_a.exr", "0:300"}, std::pair{"deep_b.exr", "300:700"},
                                    std::pair{"deep_c.exr", "700:1024"}}) {
    RunResult r = runCurtain("render " + scene(kScene) + opts + " --sample-range " + range +
                             " --partial " + outPath(name));
    ASSERT_EQ(r.exitCode, 0) << r.output;
  }
  RunResult r = merge("deep_c.exr deep_a.exr deep_b.exr", "deep_merged");
  ASSERT_EQ(r.exitCode, 0) << r.output;
  const double d = maxRelativeDifference(outPath("deep.exr"), outPath("deep_merged.exr"));
  std::printf("[scale-out] 1024 spp in [0,300) [300,700) [700,1024): max relative difference %.3g "
              "(bound %.1g)\n", d, kMergeBound);
  EXPECT_LE(d, kMergeBound);  // measured 1.15e-7 (margin 8.7x)
}

TEST(ScaleOut, MergeIsBitIdenticalWhereTheAdditionsAreTheGpus) {
  renderWhole("whole_bits");
  // The whole range as one partial: the merge is a copy.
  RunResult one = merge("whole_bits_partial.exr", "merged_one");
  ASSERT_EQ(one.exitCode, 0) << one.output;
  EXPECT_EQ(readFile(outPath("merged_one.exr")), readFile(outPath("whole_bits.exr")));
  EXPECT_EQ(readFile(outPath("merged_one.png")), readFile(outPath("whole_bits.png")));
  // The range after the first holds one sample: the merge's addition is the one the GPU makes.
  renderPartial("bits_a.exr", "0:7");
  renderPartial("bits_b.exr", "7:8");
  RunResult r = merge("bits_b.exr bits_a.exr", "merged_bits");
  ASSERT_EQ(r.exitCode, 0) << r.output;
  EXPECT_EQ(maxRelativeDifference(outPath("whole_bits.exr"), outPath("merged_bits.exr")), 0.0);
  EXPECT_EQ(readFile(outPath("merged_bits.exr")), readFile(outPath("whole_bits.exr")));
  EXPECT_EQ(readFile(outPath("merged_bits.png")), readFile(outPath("whole_bits.png")));
}

TEST(ScaleOut, PartialRecordsTheRunInItsHeader) {
  // Run in a folder of its own: with --partial and no -o no PNG is written (the tasks of a job
  // array would race for curtain.png).
  const std::filesystem::path dir = outputDir("cli_scale_out_header");
  std::filesystem::remove(dir / "curtain.png");
  RunResult r =
      runShellCommand("cd '" + dir.string() + "' && '" + curtainBinary().string() + "' render " +
                      scene("soft_shadows.json") + kOptions +
                      " --seed 7 --sampler random --sample-range 2:5 --partial header.exr 2>&1");
  ASSERT_EQ(r.exitCode, 0) << r.output;
  EXPECT_FALSE(std::filesystem::exists(dir / "curtain.png"));
  Result<PartialImage> p = readPartialExr(dir / "header.exr");
  ASSERT_TRUE(p.ok()) << p.error().message;
  const PartialInfo& i = p->info;
  EXPECT_EQ(i.first, 2u);
  EXPECT_EQ(i.end, 5u);
  EXPECT_EQ(i.total, 8u);
  EXPECT_EQ(i.sceneHash.size(), 16u);
  EXPECT_EQ(i.options,
            "size=64x48 spp=8 seed=7 sampler=random filter=box max-depth=1/1 "
            "min-contribution=0.0009765625 exposure=0 tonemap=0 time=shutter wavelength=sampled");
  EXPECT_EQ(i.version, "0.1.0");
  EXPECT_NE(i.scene.find("soft_shadows.json"), std::string::npos);
  EXPECT_FALSE(i.device.empty());
  ASSERT_EQ(p->sums.width, 64u);
  ASSERT_EQ(p->sums.height, 48u);
  // Every pixel holds 3 samples, and the odd half some of them.
  for (size_t k = 0; k < p->sums.all.size(); ++k) {
    ASSERT_EQ(p->sums.all[k].w, 3.0f) << k;
    ASSERT_LE(p->sums.odd[k].w, 3.0f) << k;
  }
}

void expectMergeRefused(const std::string& parts, const std::string& message) {
  RunResult r = merge(parts, "refused");
  EXPECT_EQ(r.exitCode, 1) << parts << "\n" << r.output;
  EXPECT_NE(r.output.find("curtain: error: merge: " + message), std::string::npos)
      << "expected '" << message << "' in:\n"
      << r.output;
}

// A partial written here rather than rendered (the merge checks headers and adds sums; no GPU):
// 4 x 2 pixels, each sample of radiance 1, of the given range and options.
std::string writeSyntheticPartial(const std::string& name, uint32_t first, uint32_t end,
                                  const std::string& options = "size=4x2 spp=8 seed=1") {
  PartialImage p;
  p.info.sceneHash = "0123456789abcdef";
  p.info.options = options;
  p.info.first = first;
  p.info.end = end;
  p.info.total = 8;
  p.info.version = "0.1.0";
  p.info.scene = "synthetic";
  p.info.device = "none";
  p.sums.width = 4;
  p.sums.height = 2;
  const float n = float(end - first);
  p.sums.all.assign(8, glm::vec4(n));
  p.sums.odd.assign(8, glm::vec4(0.0f));
  const std::string path = outPath(name);
  Status st = writePartialExr(path, p);
  EXPECT_TRUE(st.ok()) << st.error().message;
  return path;
}

TEST(ScaleOut, MergeRefusesPartialsOfDifferentScenesOrOptions) {
  // Two scenes rendered: their content hashes differ.
  renderPartial("q03.exr", "0:3", "soft_shadows.json");
  renderPartial("q38_scene.exr", "3:8", "anti_aliasing.json");
  const std::string q03 = outPath("q03.exr");
  expectMergeRefused("q03.exr q38_scene.exr", q03 + " and " + outPath("q38_scene.exr") +
                                                  " are partials of different scenes (");
  // The same scene with another option (PartialRecordsTheRunInItsHeader shows the render records
  // them): the first option that differs is named.
  const std::string a = writeSyntheticPartial("s03.exr", 0, 3);
  const std::string b = writeSyntheticPartial("s38_seed.exr", 3, 8, "size=4x2 spp=8 seed=2");
  expectMergeRefused("s03.exr s38_seed.exr",
                     a + " and " + b + " were rendered with different options (seed=1 vs seed=2)");
}

TEST(ScaleOut, MergeRefusesOverlapsAndGapsUnlessAllowed) {
  const std::string p03 = writeSyntheticPartial("p03.exr", 0, 3);
  const std::string p58 = writeSyntheticPartial("p58.exr", 5, 8);
  const std::string p28 = writeSyntheticPartial("p28.exr", 2, 8);
  expectMergeRefused("p03.exr p28.exr",
                     p03 + " [0, 3) and " + p28 + " [2, 8) overlap (samples 2 to 2 are in both)");
  expectMergeRefused("p58.exr p03.exr", "samples 3 to 4 of 8 are in no partial (between " + p03 +
                                            " [0, 3) and " + p58 +
                                            " [5, 8)); --allow-gaps merges what there is");
  expectMergeRefused("p03.exr", "samples 3 to 7 of 8 are in no partial (after " + p03 + " [0, 3))");
  expectMergeRefused("p58.exr",
                     "samples 0 to 4 of 8 are in no partial (before " + p58 + " [5, 8))");
  // --allow-gaps merges what there is, and says how much: 3 + 3 samples of radiance 1.
  RunResult r =
      runCurtain("merge " + p03 + " " + p58 + " --allow-gaps --exr " + outPath("gaps.exr"));
  EXPECT_EQ(r.exitCode, 0) << r.output;
  EXPECT_NE(r.output.find(": 6 of 8 samples per pixel"), std::string::npos) << r.output;
  Result<LinearImage> merged = readExr(outPath("gaps.exr"));
  ASSERT_TRUE(merged.ok()) << merged.error().message;
  EXPECT_EQ(merged->pixels[0], glm::vec3(1.0f));
}

TEST(ScaleOut, BadPartialsAndRangesAreErrorsNamingTheFileOrOption) {
  const std::string image = outPath("not_partial.exr");
  RunResult r =
      runCurtain("render " + scene("soft_shadows.json") + " --size 8x8 --spp 1 --quiet -o " +
                 outPath("not_partial.png") + " --exr " + image);
  ASSERT_EQ(r.exitCode, 0) << r.output;
  r = runCurtain("merge " + image);
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_NE(r.output.find("curtain: error: " + image +
                          ": not a Curtain partial (no curtain.partial "
                          "attribute"),
            std::string::npos)
      << r.output;
  r = runCurtain("merge " + outPath("missing.exr"));
  EXPECT_NE(r.output.find("curtain: error: " + outPath("missing.exr") + ": cannot read partial"),
            std::string::npos)
      << r.output;
  auto expectError = [](const std::string& args, const std::string& message) {
    RunResult e = runCurtain(args);
    EXPECT_EQ(e.exitCode, 1) << args << "\n" << e.output;
    EXPECT_NE(e.output.find("curtain: error: " + message), std::string::npos)
        << "expected '" << message << "' in:\n"
        << e.output;
  };
  expectError("render --sample-range 5:3",
              "--sample-range: 5:3 is empty (END must be greater than FIRST)");
  expectError("render --sample-range 4",
              "--sample-range: expected FIRST:END (samples FIRST to END-1), got '4'");
  expectError(
      "render --size 8x8 --spp 8 --quiet --sample-range 0:9 --partial " + outPath("x.exr"),
      "--sample-range 0:9: END is past the run's 8 samples per pixel (give the whole run's --spp)");
  expectError("render --partial x.exr --target-error 0.1",
              "--target-error cannot be used with --sample-range or --partial");
  expectError("merge", "merge: no partial EXR files given");
  expectError(
      "info --sample-range 0:1",
      "--sample-range, --partial, --time, --frame and --fps are options of `curtain render`");
  expectError("render --allow-gaps", "--allow-gaps and --report are options of `curtain merge`");
}

}  // namespace
}  // namespace curtain::test
