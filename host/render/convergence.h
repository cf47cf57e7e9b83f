// Error against run time (`curtain converge`): one progressive render per sampler, measured
// against a reference after every power of two of samples per pixel, and the fits and summaries
// of those measurements. The files made from them (CSV, SVG, Markdown) are report/'s.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "core/image_io.h"
#include "core/scene.h"
#include "renderer.h"

namespace curtain {

// The relMSE denominator's offset: (x - r)^2 / (r^2 + 0.01) keeps near-black pixels from
// dominating (the convention of the denoising literature, e.g. Rousselle et al. 2011).
constexpr double kRelMseEpsilon = 0.01;

// Errors of `image` against `reference`, over every pixel and RGB channel.
struct ImageErrors {
  double rmse = 0.0;     // sqrt(mean (x - r)^2)
  double relMse = 0.0;   // mean (x - r)^2 / (r^2 + 0.01)
  double meanAbs = 0.0;  // mean |x - r|
};
// Errors: the sizes differ, or a pixel of either image is not finite.
Result<ImageErrors> measureImageErrors(const LinearImage& image, const LinearImage& reference);

struct ConvergencePoint {
  sampling::SamplerKind sampler = sampling::SamplerKind::Stratified;
  uint32_t spp = 0;
  double wallSeconds = 0.0;   // tracing time so far: the dispatches' wall time, measuring excluded
  double gpuSeconds = 0.0;    // timestamp time so far; 0 where the device has no timestamps
  double setupSeconds = 0.0;  // this sampler's renderer creation (BVH, tables, upload), not counted above
  ImageErrors error;          // against the reference
  ErrorEstimate estimate;     // the renderer's own, from its half-buffers (0 at 1 spp)
  std::optional<double> flip; // mean LDR-FLIP against the reference, where it was evaluated
};

struct ConvergenceOptions {
  RenderOptions render;  // size, depth, seed, filter; `sampler` is set per run
  std::vector<sampling::SamplerKind> samplers = {sampling::SamplerKind::Random,
                                                 sampling::SamplerKind::Stratified,
                                                 sampling::SamplerKind::BlueNoise};
  uint32_t maxSpp = 256;  // measured at 1, 2, 4, ..., maxSpp (rounded down to a power of two)
  // Dispatches stay at most this long (estimated from the previous one), as in headless.cpp, so
  // that the timing includes the same per-dispatch overhead a normal render has.
  double targetDispatchSeconds = 0.25;
};

// Called after each measurement with the image just measured (to save it, or to print progress).
using ConvergenceCallback = std::function<void(const ConvergencePoint&, const LinearImage&)>;

// One progressive render per sampler, measured after each power of two. Every prefix of a sample
// table is well distributed (docs/distribution.md), so the image at N spp is exactly a render of
// N spp: measuring progressively costs no extra samples. Errors: renderer creation, or a
// reference whose size differs from options.render's.
Result<std::vector<ConvergencePoint>> measureConvergence(vk::Context& ctx, const Scene& scene,
                                                         const ConvergenceOptions& options,
                                                         const LinearImage& reference,
                                                         const ConvergenceCallback& callback = {});

// A GPU reference: `spp` samples with `options` (the caller picks a seed other than the
// measured renders', so that the reference's error is independent of theirs). The estimate is
// its own error, the floor under every measured relMSE.
struct GpuReference {
  LinearImage image;
  ErrorEstimate estimate;
  double seconds = 0.0;
};
Result<GpuReference> renderGpuReference(vk::Context& ctx, const Scene& scene,
                                        const RenderOptions& options, uint32_t spp);

// Least squares of log10(y) = intercept + slope * log10(x) over the points with x, y > 0.
struct LogLogFit {
  double slope = 0.0;
  double intercept = 0.0;
  size_t points = 0;  // fewer than 2: no fit (slope 0)
};
LogLogFit fitLogLog(const std::vector<double>& x, const std::vector<double>& y);

// When the error first falls to `target`: interpolated in log-log between the two measurements
// that bracket it; extrapolated along the last two measurements when none reaches it (marked);
// absent when the error does not decrease at the end.
struct TimeToError {
  double seconds = 0.0;
  double spp = 0.0;
  bool reached = false;  // false: extrapolated
};
std::optional<TimeToError> timeToRelMse(const std::vector<ConvergencePoint>& sampler, double target,
                                        bool gpuTime = false);

// Per sampler: slopes of relMSE against spp and against time, and the time to `target`.
struct SamplerSummary {
  sampling::SamplerKind sampler = sampling::SamplerKind::Stratified;
  LogLogFit vsSpp, vsTime;
  std::optional<TimeToError> toTarget, toTargetGpu;
  ConvergencePoint last;
};
std::vector<SamplerSummary> summarizeConvergence(const std::vector<ConvergencePoint>& points,
                                                 double target);
// The points of one sampler, in spp order.
std::vector<ConvergencePoint> pointsOf(const std::vector<ConvergencePoint>& points,
                                       sampling::SamplerKind sampler);

}  // namespace curtain
