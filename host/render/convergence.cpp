#include "convergence.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <sstream>

namespace curtain {

namespace {

using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

std::string samplerName(sampling::SamplerKind k) { return std::string(sampling::samplerKindName(k)); }

// Adds samples up to `total`, each dispatch sized from the last one's time per sample (within a
// factor of two per step, like renderProgressive), and returns the dispatches' wall time.
double addSamplesUpTo(Renderer& r, uint32_t total, uint32_t& perDispatch, double targetSeconds) {
  double wall = 0.0;
  while (r.samplesDone() < total) {
    const uint32_t n = std::min(perDispatch, total - r.samplesDone());
    r.addSamples(n);
    wall += r.lastDispatchSeconds();
    const double perSample = r.lastDispatchSeconds() / n;
    if (perSample > 0.0) {
      perDispatch = uint32_t(std::clamp(targetSeconds / perSample, 1.0, 2.0 * perDispatch));
    }
  }
  return wall;
}

}  // namespace

Result<ImageErrors> measureImageErrors(const LinearImage& image, const LinearImage& reference) {
  if (image.width != reference.width || image.height != reference.height ||
      image.pixels.size() != reference.pixels.size()) {
    return Error{"image is " + std::to_string(image.width) + "x" + std::to_string(image.height) +
                 ", reference is " + std::to_string(reference.width) + "x" +
                 std::to_string(reference.height)};
  }
  double se = 0.0, rel = 0.0, abs = 0.0;
  for (size_t i = 0; i < image.pixels.size(); ++i) {
    for (int c = 0; c < 3; ++c) {
      const double x = image.pixels[i][c], r = reference.pixels[i][c];
      if (!std::isfinite(x) || !std::isfinite(r)) {
        return Error{"pixel (" + std::to_string(i % image.width) + ", " +
                     std::to_string(i / image.width) + ") is not finite"};
      }
      const double d = x - r;
      se += d * d;
      rel += d * d / (r * r + kRelMseEpsilon);
      abs += std::abs(d);
    }
  }
  const double n = std::max<double>(1.0, 3.0 * double(image.pixels.size()));
  return ImageErrors{std::sqrt(se / n), rel / n, abs / n};
}

Result<std::vector<ConvergencePoint>> measureConvergence(vk::Context& ctx, const Scene& scene,
                                                         const ConvergenceOptions& options,
                                                         const LinearImage& reference,
                                                         const ConvergenceCallback& callback) {
  if (reference.width != options.render.width || reference.height != options.render.height) {
    return Error{"the reference is " + std::to_string(reference.width) + "x" +
                 std::to_string(reference.height) + ", the renders " +
                 std::to_string(options.render.width) + "x" + std::to_string(options.render.height)};
  }
  uint32_t maxSpp = 1;
  while (maxSpp <= options.maxSpp / 2) maxSpp *= 2;
  std::vector<ConvergencePoint> points;
  for (sampling::SamplerKind kind : options.samplers) {
    RenderOptions ro = options.render;
    ro.sampler = kind;
    const auto start = Clock::now();
    Result<std::unique_ptr<Renderer>> created = Renderer::create(ctx, scene, ro);
    if (!created.ok()) return created.error();
    Renderer& r = *created.value();
    const double setup = secondsSince(start);
    double wall = 0.0;
    uint32_t perDispatch = 1;
    for (uint32_t spp = 1; spp <= maxSpp; spp *= 2) {
      wall += addSamplesUpTo(r, spp, perDispatch, options.targetDispatchSeconds);
      LinearImage image = r.linearImage();
      Result<ImageErrors> e = measureImageErrors(image, reference);
      if (!e.ok()) return makeError(samplerName(kind) + " at " + std::to_string(spp) + " spp", e.error().message);
      ConvergencePoint p;
      p.sampler = kind;
      p.spp = spp;
      p.wallSeconds = wall;
      p.gpuSeconds = r.gpuSeconds();
      p.setupSeconds = setup;
      p.error = e.value();
      p.estimate = r.estimateError();
      if (callback) callback(p, image);
      points.push_back(p);
    }
  }
  return points;
}

Result<GpuReference> renderGpuReference(vk::Context& ctx, const Scene& scene,
                                        const RenderOptions& options, uint32_t spp) {
  const auto start = Clock::now();
  Result<std::unique_ptr<Renderer>> created = Renderer::create(ctx, scene, options);
  if (!created.ok()) return created.error();
  Renderer& r = *created.value();
  uint32_t perDispatch = 1;
  addSamplesUpTo(r, spp, perDispatch, 0.25);
  GpuReference ref;
  ref.image = r.linearImage();
  ref.estimate = r.estimateError();
  ref.seconds = secondsSince(start);
  return ref;
}

LogLogFit fitLogLog(const std::vector<double>& x, const std::vector<double>& y) {
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  size_t n = 0;
  for (size_t i = 0; i < std::min(x.size(), y.size()); ++i) {
    if (!(x[i] > 0.0) || !(y[i] > 0.0)) continue;
    const double lx = std::log10(x[i]), ly = std::log10(y[i]);
    sx += lx, sy += ly, sxx += lx * lx, sxy += lx * ly;
    ++n;
  }
  LogLogFit f;
  f.points = n;
  const double det = double(n) * sxx - sx * sx;
  if (n < 2 || std::abs(det) < 1e-300) return f;
  f.slope = (double(n) * sxy - sx * sy) / det;
  f.intercept = (sy - f.slope * sx) / double(n);
  return f;
}

std::vector<ConvergencePoint> pointsOf(const std::vector<ConvergencePoint>& points,
                                       sampling::SamplerKind sampler) {
  std::vector<ConvergencePoint> out;
  for (const ConvergencePoint& p : points) {
    if (p.sampler == sampler) out.push_back(p);
  }
  std::sort(out.begin(), out.end(), [](const auto& a, const auto& b) { return a.spp < b.spp; });
  return out;
}

std::optional<TimeToError> timeToRelMse(const std::vector<ConvergencePoint>& pts, double target,
                                        bool gpuTime) {
  auto t = [&](const ConvergencePoint& p) { return gpuTime ? p.gpuSeconds : p.wallSeconds; };
  // Power laws are straight in log-log, so that is where interpolation is exact for them.
  auto along = [&](const ConvergencePoint& a, const ConvergencePoint& b) -> std::optional<TimeToError> {
    const double ea = std::log(a.error.relMse), eb = std::log(b.error.relMse);
    if (!(t(a) > 0.0) || !(t(b) > 0.0) || !(a.error.relMse > 0.0) || !(b.error.relMse > 0.0) ||
        !(eb < ea)) {
      return std::nullopt;
    }
    const double f = (std::log(target) - ea) / (eb - ea);
    TimeToError r;
    r.seconds = std::exp(std::log(t(a)) + f * (std::log(t(b)) - std::log(t(a))));
    r.spp = std::exp(std::log(double(a.spp)) + f * (std::log(double(b.spp)) - std::log(double(a.spp))));
    return r;
  };
  for (size_t i = 0; i < pts.size(); ++i) {
    if (pts[i].error.relMse > target) continue;
    if (i == 0) return TimeToError{t(pts[0]), double(pts[0].spp), true};
    std::optional<TimeToError> r = along(pts[i - 1], pts[i]);
    if (!r) return TimeToError{t(pts[i]), double(pts[i].spp), true};
    r->reached = true;
    return r;
  }
  if (pts.size() < 2) return std::nullopt;
  return along(pts[pts.size() - 2], pts.back());  // reached = false: extrapolated
}

std::vector<SamplerSummary> summarizeConvergence(const std::vector<ConvergencePoint>& points,
                                                 double target) {
  std::vector<sampling::SamplerKind> order;
  for (const ConvergencePoint& p : points) {
    if (std::find(order.begin(), order.end(), p.sampler) == order.end()) order.push_back(p.sampler);
  }
  std::vector<SamplerSummary> out;
  for (sampling::SamplerKind k : order) {
    std::vector<ConvergencePoint> pts = pointsOf(points, k);
    std::vector<double> spp, time, err;
    for (const ConvergencePoint& p : pts) {
      spp.push_back(p.spp);
      time.push_back(p.wallSeconds);
      err.push_back(p.error.relMse);
    }
    SamplerSummary s;
    s.sampler = k;
    s.vsSpp = fitLogLog(spp, err);
    s.vsTime = fitLogLog(time, err);
    s.toTarget = timeToRelMse(pts, target, false);
    if (!pts.empty() && pts.back().gpuSeconds > 0.0) s.toTargetGpu = timeToRelMse(pts, target, true);
    s.last = pts.back();
    out.push_back(s);
  }
  return out;
}

}  // namespace curtain
