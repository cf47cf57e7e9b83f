// The pure parts of `curtain converge` (host/render/convergence.h), on made-up measurements whose
// answers are known exactly: the error metrics, the log-log fit, the time to a target, the files.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "render/convergence.h"
#include "report/convergence_report.h"

namespace curtain {
namespace {

using sampling::SamplerKind;

LinearImage constantImage(uint32_t w, uint32_t h, glm::vec3 v) {
  return LinearImage{w, h, std::vector<glm::vec3>(size_t(w) * h, v)};
}

TEST(ConvergenceMath, ImageErrorsOfKnownDifferences) {
  LinearImage ref = constantImage(4, 2, glm::vec3(1.0f, 0.0f, 0.5f));
  LinearImage img = ref;
  for (glm::vec3& p : img.pixels) p += glm::vec3(0.1f, 0.2f, -0.1f);
  Result<ImageErrors> e = measureImageErrors(img, ref);
  ASSERT_TRUE(e.ok()) << e.error().message;
  const double se = (0.01 + 0.04 + 0.01) / 3.0;
  EXPECT_NEAR(e->rmse, std::sqrt(se), 1e-6);
  EXPECT_NEAR(e->meanAbs, 0.4 / 3.0, 1e-6);
  EXPECT_NEAR(e->relMse, (0.01 / 1.01 + 0.04 / 0.01 + 0.01 / 0.26) / 3.0, 1e-5);

  LinearImage small = constantImage(2, 2, glm::vec3(0.0f));
  EXPECT_FALSE(measureImageErrors(small, ref).ok());
  img.pixels[3].y = std::nanf("");
  Result<ImageErrors> nan = measureImageErrors(img, ref);
  ASSERT_FALSE(nan.ok());
  EXPECT_NE(nan.error().message.find("(3, 0)"), std::string::npos) << nan.error().message;
}

TEST(ConvergenceMath, LogLogFitRecoversAPowerLaw) {
  std::vector<double> x, y;
  for (double n = 1; n <= 1024; n *= 2) {
    x.push_back(n);
    y.push_back(3.0 * std::pow(n, -1.5));
  }
  x.push_back(0.0);  // ignored: not positive
  y.push_back(1.0);
  LogLogFit f = fitLogLog(x, y);
  EXPECT_EQ(f.points, 11u);
  EXPECT_NEAR(f.slope, -1.5, 1e-12);
  EXPECT_NEAR(f.intercept, std::log10(3.0), 1e-12);
  EXPECT_EQ(fitLogLog({1.0}, {1.0}).points, 1u);
  EXPECT_EQ(fitLogLog({1.0}, {1.0}).slope, 0.0);
}

// relMSE = 0.1 / spp, time = 0.5 s per spp: 1% at exactly 10 spp and 5 s.
std::vector<ConvergencePoint> powerLawPoints(SamplerKind kind, uint32_t maxSpp, double perSpp) {
  std::vector<ConvergencePoint> pts;
  for (uint32_t n = 1; n <= maxSpp; n *= 2) {
    ConvergencePoint p;
    p.sampler = kind;
    p.spp = n;
    p.wallSeconds = perSpp * n;
    p.gpuSeconds = 0.4 * n;
    p.error.relMse = 0.1 / n;
    pts.push_back(p);
  }
  return pts;
}

TEST(ConvergenceMath, TimeToTargetInterpolatesAndExtrapolates) {
  std::optional<TimeToError> t = timeToRelMse(powerLawPoints(SamplerKind::Random, 64, 0.5), 0.01);
  ASSERT_TRUE(t);
  EXPECT_TRUE(t->reached);
  EXPECT_NEAR(t->seconds, 5.0, 1e-9);
  EXPECT_NEAR(t->spp, 10.0, 1e-9);
  std::optional<TimeToError> gpu = timeToRelMse(powerLawPoints(SamplerKind::Random, 64, 0.5), 0.01, true);
  ASSERT_TRUE(gpu);
  EXPECT_NEAR(gpu->seconds, 4.0, 1e-9);
  // Only up to 4 spp: the last two points extrapolate to the same answer, marked as such.
  std::optional<TimeToError> e = timeToRelMse(powerLawPoints(SamplerKind::Random, 4, 0.5), 0.01);
  ASSERT_TRUE(e);
  EXPECT_FALSE(e->reached);
  EXPECT_NEAR(e->seconds, 5.0, 1e-9);
  // An error that stops decreasing cannot be extrapolated.
  std::vector<ConvergencePoint> flat = powerLawPoints(SamplerKind::Random, 4, 0.5);
  flat.back().error.relMse = flat[flat.size() - 2].error.relMse;
  EXPECT_FALSE(timeToRelMse(flat, 0.01));
}

TEST(ConvergenceMath, SummaryCsvSvgAndMarkdown) {
  std::vector<ConvergencePoint> pts = powerLawPoints(SamplerKind::Random, 64, 0.5);
  for (ConvergencePoint p : powerLawPoints(SamplerKind::Stratified, 64, 0.6)) {
    p.error.relMse = 0.1 * std::pow(double(p.spp), -1.5);  // faster: wins despite costing more
    pts.push_back(p);
  }
  pts.back().flip = 0.125;
  std::vector<SamplerSummary> s = summarizeConvergence(pts, 0.01);
  ASSERT_EQ(s.size(), 2u);
  EXPECT_NEAR(s[0].vsSpp.slope, -1.0, 1e-9);
  EXPECT_NEAR(s[1].vsSpp.slope, -1.5, 1e-9);
  EXPECT_NEAR(s[1].vsTime.slope, -1.5, 1e-9);  // time proportional to spp: the same slope
  ASSERT_TRUE(s[1].toTarget && s[0].toTarget);
  EXPECT_LT(s[1].toTarget->seconds, s[0].toTarget->seconds);

  const std::string csv = convergenceCsv(pts);
  EXPECT_EQ(csv.rfind("sampler,spp,wall_seconds,", 0), 0u);
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 1 + 14);
  EXPECT_NE(csv.find("stratified,64,38.4,"), std::string::npos) << csv;
  EXPECT_NE(csv.find(",0.125\n"), std::string::npos);

  const std::string svg = convergenceSvg(pts, "<built-in: whitted> & co", 0.01);
  EXPECT_NE(svg.find("&lt;built-in: whitted&gt; &amp; co"), std::string::npos);
  EXPECT_EQ(svg.rfind("<?xml", 0), 0u);
  size_t lines = 0;
  for (size_t at = svg.find("<polyline"); at != std::string::npos; at = svg.find("<polyline", at + 1)) ++lines;
  EXPECT_EQ(lines, 4u);  // two samplers in two panels
  EXPECT_NE(svg.find("stratified, slope -1.50"), std::string::npos);
  EXPECT_EQ(svg.find("nan"), std::string::npos);

  ConvergenceReport report;
  report.scene = "made up";
  report.reference = "none";
  report.flipNote = "test";
  const std::string md = convergenceMarkdown(report, pts);
  EXPECT_NE(md.find("**stratified**"), std::string::npos) << md;
  EXPECT_NE(md.find("| random | -1.00 |"), std::string::npos) << md;
}

}  // namespace
}  // namespace curtain
