#include "headless.h"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>

namespace curtain {

RenderSummary renderProgressive(Renderer& r, const HeadlessOptions& o) {
  using Clock = std::chrono::steady_clock;
  const auto start = Clock::now();
  const bool tty = isatty(STDERR_FILENO);
  auto lastPrint = start;
  RenderSummary s;
  uint32_t perDispatch = 1;
  auto seconds = [&]() { return std::chrono::duration<double>(Clock::now() - start).count(); };
  while (r.samplesDone() < o.samplesPerPixel) {
    uint32_t n = std::min(perDispatch, o.samplesPerPixel - r.samplesDone());
    r.addSamples(n);
    ++s.dispatches;
    // Size the next dispatch from this one's time per sample, within a factor of two per step.
    double perSample = r.lastDispatchSeconds() / n;
    if (perSample > 0.0) {
      double ideal = o.targetDispatchSeconds / perSample;
      perDispatch = uint32_t(std::clamp(ideal, 1.0, std::max(2.0 * perDispatch, 1.0)));
    }
    if (o.targetError > 0.0 && r.samplesDone() >= 4 && r.estimateError().relMse < o.targetError) break;
    const double t = seconds();
    const double sincePrint = std::chrono::duration<double>(Clock::now() - lastPrint).count();
    if (o.progress && sincePrint > (tty ? 0.5 : 5.0) && r.samplesDone() < o.samplesPerPixel) {
      double eta = t / r.samplesDone() * (o.samplesPerPixel - r.samplesDone());
      std::fprintf(stderr, "%s[curtain] %u/%u spp  %.1f s  %.1f Mrays/s  ETA %.1f s%s",
                   tty ? "\r" : "", r.samplesDone(), o.samplesPerPixel, t,
                   r.rayCounts().total() / t * 1e-6, eta, tty ? "   " : "\n");
      std::fflush(stderr);
      lastPrint = Clock::now();
    }
  }
  if (o.progress && tty && lastPrint != start) std::fprintf(stderr, "\n");
  s.wallSeconds = seconds();
  s.gpuSeconds = r.gpuSeconds();
  s.timestamps = r.hasTimestamps();
  s.samplesPerPixel = r.samplesDone();
  s.rays = r.rayCounts();
  s.error = r.estimateError();
  return s;
}

std::string summaryText(const RenderSummary& s) {
  char buf[512];
  std::snprintf(buf, sizeof(buf),
                "rendered %u spp in %.3f s (%u dispatches%s)\n"
                "rays: %llu camera (%llu hit), %llu reflected, %llu refracted, %llu shadow; "
                "%.2f Mrays/s\n"
                "estimated error (half-buffers): RMSE %.3g, relMSE %.3g\n",
                s.samplesPerPixel, s.wallSeconds, s.dispatches,
                s.timestamps ? (", GPU " + std::to_string(s.gpuSeconds) + " s").c_str() : "",
                (unsigned long long)s.rays.camera, (unsigned long long)s.rays.cameraHits,
                (unsigned long long)s.rays.reflected, (unsigned long long)s.rays.refracted,
                (unsigned long long)s.rays.shadow, s.mraysPerSecond(), s.error.rmse, s.error.relMse);
  std::string out = buf;
  const StartupCost& c = s.startup;
  std::snprintf(buf, sizeof(buf),
                "start-up: %.3f s (device %.3f, scene load %.3f, BVH %.3f, sample tables %.3f, "
                "upload and kernels %.3f)\n",
                c.total(), c.deviceSeconds, c.sceneLoadSeconds, c.bvhSeconds, c.tableSeconds,
                c.gpuSetupSeconds);
  out += buf;
  if (s.rays.stackOverflow > 0) {
    out += "WARNING: " + std::to_string(s.rays.stackOverflow) +
           " secondary rays were dropped because the ray stack was full\n";
  }
  if (s.rays.truncated > 0) {
    out += "note: " + std::to_string(s.rays.truncated) +
           " pixel dispatches were cut short by the driver's loop limit and traced again\n";
  }
  return out;
}

nlohmann::json summaryJson(const RenderSummary& s) {
  return {{"wall_seconds", s.wallSeconds},
          {"gpu_seconds", s.timestamps ? nlohmann::json(s.gpuSeconds) : nlohmann::json(nullptr)},
          {"timing", s.timestamps ? "timestamp queries" : "wall clock"},
          {"samples_per_pixel", s.samplesPerPixel},
          {"dispatches", s.dispatches},
          {"rays",
           {{"camera", s.rays.camera},
            {"camera_hits", s.rays.cameraHits},
            {"reflected", s.rays.reflected},
            {"refracted", s.rays.refracted},
            {"shadow", s.rays.shadow},
            {"total", s.rays.total()},
            {"dropped_stack_full", s.rays.stackOverflow}}},
          {"loop_limit", {{"pixel_dispatches_retraced", s.rays.truncated},
                          {"pixel_samples_cut", s.rays.cutSamples}}},
          {"mrays_per_second", s.mraysPerSecond()},
          {"estimated_error", {{"rmse", s.error.rmse}, {"relmse", s.error.relMse}}},
          {"startup_seconds",
           {{"device", s.startup.deviceSeconds},
            {"scene_load", s.startup.sceneLoadSeconds},
            {"bvh", s.startup.bvhSeconds},
            {"sample_tables", s.startup.tableSeconds},
            {"upload_and_kernels", s.startup.gpuSetupSeconds},
            {"total", s.startup.total()}}}};
}

}  // namespace curtain
