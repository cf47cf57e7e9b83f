#include "app/converge_command.h"

#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include "app/command_common.h"
#include "core/gpu_geometry.h"
#include "core/sample_points.h"
#include "oracle/render_image.h"
#include "render/convergence.h"
#include "vk/context.h"

namespace curtain {
namespace {

namespace fs = std::filesystem;

// The reference renders 16x the largest measured spp (the issue's rule): its MSE is then at most
// 1/16 of the last row's for independent samples, so it bends the curves by under 7%.
constexpr uint32_t kReferenceFactor = 16;
// The oracle is brute force (every primitive per ray, double precision): it makes the reference
// only while pixels x spp x primitives stays under this, about a minute on two cores (measured:
// 8e6 in 1 s on soft_shadows.json, 32x24 at 64 spp).
constexpr double kOracleBudget = 5e8;

Status writeText(const fs::path& path, const std::string& text) {
  std::ofstream f(path, std::ios::binary);
  if (!f) return makeError(path.string(), "cannot open for writing");
  f << text;
  if (!f) return makeError(path.string(), "write failed");
  return {};
}

std::string shellQuote(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

// The Python that has flip-evaluator: $CURTAIN_PYTHON, else the venv that
// tools/crosscheck/setup_venv.sh makes beside the binary (the crosscheck tests make it there),
// else python3 on the PATH. Empty when none imports it.
std::string findFlipPython() {
  std::vector<std::string> candidates;
  if (const char* env = std::getenv("CURTAIN_PYTHON")) candidates.push_back(env);
  std::error_code ec;
  fs::path self = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) candidates.push_back((self.parent_path() / "crosscheck-venv/bin/python").string());
  candidates.push_back("python3");
  for (const std::string& py : candidates) {
    if (py.find('/') != std::string::npos && !fs::exists(py)) continue;
    const std::string cmd = shellQuote(py) + " -c 'import flip_evaluator' >/dev/null 2>&1";
    if (std::system(cmd.c_str()) == 0) return py;
  }
  return {};
}

// LDR-FLIP (Andersson et al. 2020) of each measured PNG against the reference PNG: the error a
// viewer sees in the displayed (clamped, sRGB) images. One "mean" line per image, in order.
const char* kFlipScript = R"(# Written by `curtain converge`: mean LDR-FLIP of each image listed in argv[2] against argv[1].
import sys
import flip_evaluator as flip
reference = sys.argv[1]
for line in open(sys.argv[2]):
    test = line.strip()
    if test:
        _, mean, _ = flip.evaluate(reference, test, "LDR")
        print(mean, flush=True)
)";

}  // namespace

int runConverge(const CliOptions& o) {
  Result<Scene> loaded = loadCommandScene(o);
  if (!loaded.ok()) return fail(loaded.error());
  Scene& scene = loaded.value();

  ConvergenceOptions co;
  Result<RenderOptions> render = renderOptionsFor(o, scene);
  if (!render.ok()) return fail(render.error());
  co.render = render.value();
  if (!o.samplers.empty()) co.samplers = o.samplers;
  co.maxSpp = o.maxSpp.value_or(256);
  const fs::path out = *o.outDir;
  std::error_code ec;
  fs::create_directories(out / "images", ec);
  if (ec) return fail(makeError(out.string(), "cannot create: " + ec.message()));

  auto ctx = vk::Context::create(deviceOptions(o));
  if (!ctx.ok()) return fail(ctx.error());
  std::fprintf(stderr, "curtain: device %s\n", ctx.value()->deviceName().c_str());

  // The reference.
  ConvergenceReport report;
  report.scene = scene.source;
  report.device = ctx.value()->deviceName();
  report.width = co.render.width;
  report.height = co.render.height;
  LinearImage reference;
  if (o.reference) {
    Result<LinearImage> r = readExr(*o.reference);
    if (!r.ok()) return fail(r.error());
    reference = std::move(r.value());
    report.reference = "the file " + *o.reference;
  } else {
    const uint32_t refSpp = kReferenceFactor * co.maxSpp;
    // Another seed gives another table and other per-pixel shifts (docs/distribution.md): the
    // reference's error is independent of every measured render's, so it adds to their MSE
    // instead of cancelling. Random samples: their error is pure variance, which the half-buffer
    // estimate measures without bias (renderer.h), so the floor printed below is the true one
    // (the estimate is conservative for stratified and blue-noise samples).
    const uint32_t refSeed = co.render.seed ^ 0x5EEDF00Du;
    const GpuGeometry g = flattenGeometry(scene);
    const double primitives = double(g.triangles.size() + g.spheres.size() + g.cones.size());
    const double cost = double(co.render.width) * co.render.height * refSpp * primitives;
    bool done = false;
    if (cost <= kOracleBudget) {
      std::fprintf(stderr, "curtain: reference: oracle, %u spp (seed %u)...\n", refSpp, refSeed);
      const auto start = std::chrono::steady_clock::now();
      const FeatureSet f = analyzeScene(scene, co.render.maxDepth);
      const SampleTables tables = makeSampleTables(sampling::SamplerKind::Random, refSeed, neededDimensions(f));
      oracle::TraceOptions to;
      to.maxDepth = co.render.maxDepth;
      to.minContribution = co.render.minContribution;
      Result<oracle::OracleImage> img =
          oracle::renderImage(scene, co.render.width, co.render.height, refSpp, tables,
                              co.render.pixelFilter, to, std::max(1u, std::thread::hardware_concurrency()));
      if (img.ok()) {
        reference = LinearImage{img->width, img->height, {}};
        for (const glm::dvec3& p : img->pixels) reference.pixels.push_back(glm::vec3(p));
        const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        report.reference = "the CPU oracle (host/oracle, double precision), " + std::to_string(refSpp) +
                           " spp, random, seed " + std::to_string(refSeed) + ", " +
                           std::to_string(int(s + 0.5)) + " s";
        done = true;
      } else {
        std::fprintf(stderr, "curtain: the oracle cannot render this scene (%s); the GPU makes the reference\n",
                     img.error().message.c_str());
      }
    }
    if (!done) {
      std::fprintf(stderr, "curtain: reference: GPU, %u spp (seed %u)...\n", refSpp, refSeed);
      RenderOptions ro = co.render;
      ro.seed = refSeed;
      ro.sampler = sampling::SamplerKind::Random;
      Result<GpuReference> r = renderGpuReference(*ctx.value(), scene, ro, refSpp);
      if (!r.ok()) return fail(r.error());
      reference = std::move(r->image);
      report.referenceRelMse = r->estimate.relMse;
      char buf[64];
      std::snprintf(buf, sizeof(buf), "%.0f s", r->seconds);
      report.reference = "an independent GPU render, " + std::to_string(refSpp) +
                         " spp, random, seed " + std::to_string(refSeed) + ", " + buf;
    }
    if (Status st = writeExr(out / "reference.exr", reference); !st.ok()) return fail(st.error());
    report.reference += " (saved as reference.exr)";
  }
  std::fprintf(stderr, "curtain: reference is %s\n", report.reference.c_str());
  if (Status st = writePng(out / "images/reference.png", reference.width, reference.height,
                           encodeSrgb8(reference));
      !st.ok()) {
    return fail(st.error());
  }

  std::vector<fs::path> pngs;
  auto progress = [&](const ConvergencePoint& p, const LinearImage& image) {
    const fs::path png = out / "images" /
                         (std::string(sampling::samplerKindName(p.sampler)) + "_" + std::to_string(p.spp) + ".png");
    if (Status st = writePng(png, image.width, image.height, encodeSrgb8(image)); !st.ok()) {
      std::fprintf(stderr, "curtain: warning: %s\n", st.error().message.c_str());
    }
    pngs.push_back(png);
    std::fprintf(stderr, "curtain: %-10s %6u spp  %8.3f s  relMSE %.4g  (estimated %.4g)\n",
                 std::string(sampling::samplerKindName(p.sampler)).c_str(), p.spp, p.wallSeconds,
                 p.error.relMse, p.estimate.relMse);
  };
  Result<std::vector<ConvergencePoint>> measured =
      measureConvergence(*ctx.value(), scene, co, reference, progress);
  if (!measured.ok()) return fail(measured.error());
  std::vector<ConvergencePoint>& points = measured.value();

  // FLIP, where some Python has flip-evaluator (optional: the other metrics need nothing).
  const std::string python = findFlipPython();
  if (python.empty()) {
    report.flipNote = "not computed: no Python with the flip-evaluator package (set CURTAIN_PYTHON, "
                      "or run tools/crosscheck/setup_venv.sh BUILD/crosscheck-venv)";
  } else {
    std::string list;
    for (const fs::path& p : pngs) list += p.string() + "\n";
    Status st = writeText(out / "flip_eval.py", kFlipScript);
    if (st.ok()) st = writeText(out / "images/measured.txt", list);
    const std::string cmd = shellQuote(python) + " " + shellQuote((out / "flip_eval.py").string()) + " " +
                            shellQuote((out / "images/reference.png").string()) + " " +
                            shellQuote((out / "images/measured.txt").string());
    std::vector<double> flips;
    if (st.ok()) {
      if (FILE* pipe = popen(cmd.c_str(), "r")) {
        double v;
        while (std::fscanf(pipe, "%lf", &v) == 1) flips.push_back(v);
        pclose(pipe);
      }
    }
    if (flips.size() == points.size()) {
      for (size_t i = 0; i < points.size(); ++i) points[i].flip = flips[i];
      report.flipNote = "mean LDR-FLIP of each sRGB PNG against the reference's (flip-evaluator, " + python + ")";
    } else {
      report.flipNote = "failed: " + cmd + " gave " + std::to_string(flips.size()) + " of " +
                        std::to_string(points.size()) + " values";
    }
  }

  const std::string title = "relMSE of " + fs::path(scene.source).filename().string() + ", " +
                            std::to_string(co.render.width) + "x" + std::to_string(co.render.height) +
                            ", on " + report.device;
  for (const auto& [file, text] :
       {std::pair<const char*, std::string>{"convergence.csv", convergenceCsv(points)},
        {"convergence.svg", convergenceSvg(points, title, report.target)},
        {"summary.md", convergenceMarkdown(report, points)}}) {
    if (Status st = writeText(out / file, text); !st.ok()) return fail(st.error());
  }
  // A PNG of the plot for viewers without SVG, where librsvg's converter is installed.
  if (std::system("command -v rsvg-convert >/dev/null 2>&1") == 0) {
    const std::string cmd = "rsvg-convert -o " + shellQuote((out / "convergence.png").string()) + " " +
                            shellQuote((out / "convergence.svg").string());
    if (std::system(cmd.c_str()) != 0) std::fprintf(stderr, "curtain: warning: %s failed\n", cmd.c_str());
  }

  for (const SamplerSummary& s : summarizeConvergence(points, report.target)) {
    std::printf("%-10s slope vs spp %6.2f  vs time %6.2f  relMSE %.4g at %u spp  ",
                std::string(sampling::samplerKindName(s.sampler)).c_str(), s.vsSpp.slope, s.vsTime.slope,
                s.last.error.relMse, s.last.spp);
    if (s.toTarget) {
      std::printf("relMSE %g after %.3g s (%.0f spp%s)\n", report.target, s.toTarget->seconds,
                  s.toTarget->spp, s.toTarget->reached ? "" : ", extrapolated");
    } else {
      std::printf("relMSE %g not reached\n", report.target);
    }
  }
  std::printf("wrote %s/{convergence.csv,convergence.svg,summary.md}\n", out.string().c_str());
  return validationStatus(ctx.value()->validationMessageCount());
}

}  // namespace curtain
