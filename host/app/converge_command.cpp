#include "app/converge_command.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <thread>

#include "app/command_common.h"
#include "core/gpu_geometry.h"
#include "core/sample_points.h"
#include "oracle/render_image.h"
#include "render/convergence.h"
#include "report/convergence_report.h"
#include "vk/context.h"

namespace curtain {
namespace {

namespace fs = std::filesystem;

// The reference renders 16x the largest measured spp: for independent samples its MSE is then at
// most 1/16 of the last row's, so it bends the curves by under 7%.
constexpr uint32_t kReferenceFactor = 16;
// The oracle is brute force (every primitive per ray, double precision): it makes the reference
// only while pixels x spp x primitives stays under this: about a minute on two cores
// (bench/results.md, "Oracle reference budget").
constexpr double kOracleBudget = 5e8;

// The measured renders' settings: the scene's and the command line's, the samplers and the spp.
Result<ConvergenceOptions> convergenceOptionsFor(const CliOptions& o, const Scene& scene) {
  ConvergenceOptions co;
  Result<RenderOptions> render = renderOptionsFor(o, scene);
  if (!render.ok()) return render.error();
  co.render = render.value();
  if (!o.samplers.empty()) co.samplers = o.samplers;
  co.maxSpp = o.maxSpp.value_or(256);
  return co;
}

Status makeOutputFolders(const fs::path& out) {
  std::error_code ec;
  fs::create_directories(out / "images", ec);
  if (ec) return makeError(out.string(), "cannot create: " + ec.message());
  return {};
}

// What a rendered reference is made with. Another seed gives another table and other per-pixel
// shifts (docs/distribution.md): the reference's error is independent of every measured render's,
// so it adds to their MSE instead of cancelling. Random samples: their error is pure variance,
// which the half-buffer estimate measures without bias (renderer.h), so the floor reported is the
// true one (the estimate is conservative for stratified and blue-noise samples).
struct ReferencePlan {
  uint32_t spp = 0;
  uint32_t seed = 0;
};

ReferencePlan referencePlan(const ConvergenceOptions& co) {
  return {kReferenceFactor * co.maxSpp, co.render.seed ^ 0x5EEDF00Du};
}

// Whether the oracle can afford the reference (kOracleBudget).
bool oracleAffords(const Scene& scene, const ConvergenceOptions& co, const ReferencePlan& plan) {
  const GpuGeometry g = flattenGeometry(scene);
  const double primitives = double(g.triangles.size() + g.spheres.size() + g.cones.size());
  const double cost = double(co.render.width) * co.render.height * plan.spp * primitives;
  return cost <= kOracleBudget;
}

// The oracle's reference; `description` says what it is. An Error where the oracle cannot render
// the scene (the caller falls back to the GPU).
Result<LinearImage> renderOracleReference(const Scene& scene, const ConvergenceOptions& co,
                                          const ReferencePlan& plan, std::string& description) {
  std::fprintf(stderr, "curtain: reference: oracle, %u spp (seed %u)...\n", plan.spp, plan.seed);
  const auto start = std::chrono::steady_clock::now();
  const FeatureSet f = analyzeScene(scene, co.render.maxDepth);
  const SampleTables tables =
      makeSampleTables(sampling::SamplerKind::Random, plan.seed, neededDimensions(f));
  oracle::TraceOptions to;
  to.maxDepth = co.render.maxDepth;
  to.minContribution = co.render.minContribution;
  Result<oracle::OracleImage> img =
      oracle::renderImage(scene, co.render.width, co.render.height, plan.spp, tables,
                          co.render.pixelFilter, to, std::max(1u, std::thread::hardware_concurrency()));
  if (!img.ok()) return img.error();
  LinearImage reference{img->width, img->height, {}};
  for (const glm::dvec3& p : img->pixels) reference.pixels.push_back(glm::vec3(p));
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  description = "the CPU oracle (host/oracle, double precision), " + std::to_string(plan.spp) +
                " spp, random, seed " + std::to_string(plan.seed) + ", " +
                std::to_string(int(s + 0.5)) + " s";
  return reference;
}

// A GPU reference with random samples; records its description and its own estimated relMSE.
Result<LinearImage> renderGpuReferenceImage(vk::Context& ctx, const Scene& scene,
                                            const ConvergenceOptions& co, const ReferencePlan& plan,
                                            ConvergenceReport& report) {
  std::fprintf(stderr, "curtain: reference: GPU, %u spp (seed %u)...\n", plan.spp, plan.seed);
  RenderOptions ro = co.render;
  ro.seed = plan.seed;
  ro.sampler = sampling::SamplerKind::Random;
  Result<GpuReference> r = renderGpuReference(ctx, scene, ro, plan.spp);
  if (!r.ok()) return r.error();
  report.referenceRelMse = r->estimate.relMse;
  char buf[64];
  std::snprintf(buf, sizeof(buf), "%.0f s", r->seconds);
  report.reference = "an independent GPU render, " + std::to_string(plan.spp) +
                     " spp, random, seed " + std::to_string(plan.seed) + ", " + buf;
  return std::move(r->image);
}

// The reference: --reference's EXR, else the oracle's render where it affords it, else the GPU's;
// a rendered one is saved as out/reference.exr. Every reference is saved as images/reference.png.
Result<LinearImage> obtainReference(vk::Context& ctx, const CliOptions& o, const Scene& scene,
                                    const ConvergenceOptions& co, const fs::path& out,
                                    ConvergenceReport& report) {
  LinearImage reference;
  if (o.reference) {
    Result<LinearImage> r = readExr(*o.reference);
    if (!r.ok()) return r.error();
    reference = std::move(r.value());
    report.reference = "the file " + *o.reference;
  } else {
    const ReferencePlan plan = referencePlan(co);
    bool done = false;
    if (oracleAffords(scene, co, plan)) {
      Result<LinearImage> r = renderOracleReference(scene, co, plan, report.reference);
      if (r.ok()) {
        reference = std::move(r.value());
        done = true;
      } else {
        std::fprintf(stderr, "curtain: the oracle cannot render this scene (%s); the GPU makes the reference\n",
                     r.error().message.c_str());
      }
    }
    if (!done) {
      Result<LinearImage> r = renderGpuReferenceImage(ctx, scene, co, plan, report);
      if (!r.ok()) return r.error();
      reference = std::move(r.value());
    }
    CURTAIN_TRY(writeExr(out / "reference.exr", reference));
    report.reference += " (saved as reference.exr)";
  }
  std::fprintf(stderr, "curtain: reference is %s\n", report.reference.c_str());
  CURTAIN_TRY(writePng(out / "images/reference.png", reference.width, reference.height,
                       encodeSrgb8(reference)));
  return reference;
}

// measureConvergence, saving each measured image as images/<sampler>_<spp>.png (listed in `pngs`)
// and printing a progress line per measurement.
Result<std::vector<ConvergencePoint>> measureAndSaveImages(vk::Context& ctx, const Scene& scene,
                                                           const ConvergenceOptions& co,
                                                           const LinearImage& reference,
                                                           const fs::path& out,
                                                           std::vector<fs::path>& pngs) {
  auto progress = [&](const ConvergencePoint& p, const LinearImage& image) {
    const std::string sampler(sampling::samplerKindName(p.sampler));
    const fs::path png = out / "images" / (sampler + "_" + std::to_string(p.spp) + ".png");
    if (Status st = writePng(png, image.width, image.height, encodeSrgb8(image)); !st.ok()) {
      std::fprintf(stderr, "curtain: warning: %s\n", st.error().message.c_str());
    }
    pngs.push_back(png);
    std::fprintf(stderr, "curtain: %-10s %6u spp  %8.3f s  relMSE %.4g  (estimated %.4g)\n",
                 sampler.c_str(), p.spp, p.wallSeconds, p.error.relMse, p.estimate.relMse);
  };
  return measureConvergence(ctx, scene, co, reference, progress);
}

// FLIP scores into `points`, where some Python has flip-evaluator (optional: the other metrics
// need nothing); the report's note says which.
void addFlipScores(std::vector<ConvergencePoint>& points, const std::vector<fs::path>& pngs,
                   const fs::path& out, ConvergenceReport& report) {
  const std::string python = findFlipPython();
  if (python.empty()) {
    report.flipNote = "not computed: no Python with the flip-evaluator package (set CURTAIN_PYTHON, "
                      "or run tools/crosscheck/setup_venv.sh BUILD/crosscheck-venv)";
    return;
  }
  const FlipScores flip = evaluateFlip(python, out, out / "images/reference.png", pngs);
  report.flipNote = flip.note;
  if (flip.means && flip.means->size() == points.size()) {
    for (size_t i = 0; i < points.size(); ++i) points[i].flip = (*flip.means)[i];
  }
}

// One line per sampler on stdout: slopes, last relMSE, and the time to the report's target.
void printSummary(const std::vector<ConvergencePoint>& points, double target) {
  for (const SamplerSummary& s : summarizeConvergence(points, target)) {
    std::printf("%-10s slope vs spp %6.2f  vs time %6.2f  relMSE %.4g at %u spp  ",
                std::string(sampling::samplerKindName(s.sampler)).c_str(), s.vsSpp.slope, s.vsTime.slope,
                s.last.error.relMse, s.last.spp);
    if (s.toTarget) {
      std::printf("relMSE %g after %.3g s (%.0f spp%s)\n", target, s.toTarget->seconds,
                  s.toTarget->spp, s.toTarget->reached ? "" : ", extrapolated");
    } else {
      std::printf("relMSE %g not reached\n", target);
    }
  }
}

}  // namespace

int runConverge(const CliOptions& o) {
  Result<Scene> loaded = loadCommandScene(o);
  if (!loaded.ok()) return fail(loaded.error());
  const Scene& scene = loaded.value();
  Result<ConvergenceOptions> options = convergenceOptionsFor(o, scene);
  if (!options.ok()) return fail(options.error());
  const ConvergenceOptions& co = options.value();
  const fs::path out = *o.outDir;
  if (Status st = makeOutputFolders(out); !st.ok()) return fail(st.error());

  auto ctx = vk::Context::create(deviceOptions(o));
  if (!ctx.ok()) return fail(ctx.error());
  std::fprintf(stderr, "curtain: device %s\n", ctx.value()->deviceName().c_str());

  ConvergenceReport report;
  report.scene = scene.source;
  report.device = ctx.value()->deviceName();
  report.width = co.render.width;
  report.height = co.render.height;
  Result<LinearImage> reference = obtainReference(*ctx.value(), o, scene, co, out, report);
  if (!reference.ok()) return fail(reference.error());

  std::vector<fs::path> pngs;
  Result<std::vector<ConvergencePoint>> measured =
      measureAndSaveImages(*ctx.value(), scene, co, reference.value(), out, pngs);
  if (!measured.ok()) return fail(measured.error());
  std::vector<ConvergencePoint>& points = measured.value();
  addFlipScores(points, pngs, out, report);

  const std::string title = "relMSE of " + fs::path(scene.source).filename().string() + ", " +
                            std::to_string(co.render.width) + "x" + std::to_string(co.render.height) +
                            ", on " + report.device;
  if (Status st = writeConvergenceReports(out, points, report, title); !st.ok()) return fail(st.error());
  if (Status st = convertSvgToPng(out / "convergence.svg", out / "convergence.png"); !st.ok()) {
    std::fprintf(stderr, "curtain: warning: %s\n", st.error().message.c_str());
  }
  printSummary(points, report.target);
  std::printf("wrote %s/{convergence.csv,convergence.svg,summary.md}\n", out.string().c_str());
  return validationStatus(ctx.value()->validationMessageCount());
}

}  // namespace curtain
