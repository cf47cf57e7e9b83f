// The progressive renderer: owns the scene on the GPU, the trace and resolve kernels and the
// accumulation buffers. A frame is: trace N samples per pixel into the accumulators (one
// dispatch), then resolve on demand. Front ends (headless, window) drive it.
#pragma once

#include <memory>
#include <vector>

#include "../../shaders/shared/bindings.h"
#include "core/bvh.h"
#include "core/bvh_cache.h"
#include "core/feature_set.h"
#include "core/sample_points.h"
#include "core/image_io.h"
#include "core/partial_image.h"
#include "core/scene.h"
#include "gpu_scene.h"
#include "vk/kernel.h"

namespace curtain {

struct RenderOptions {
  uint32_t width = 640;
  uint32_t height = 480;
  uint32_t maxDepth = gpu::DEFAULT_MAX_DEPTH;
  float minContribution = gpu::DEFAULT_MIN_CONTRIBUTION;
  uint32_t seed = 1;
  sampling::SamplerKind sampler = sampling::SamplerKind::Stratified;
  uint32_t pixelFilter = gpu::FILTER_BOX;
  // The display image (PNG, window): 2^exposureEv times the radiance, then gpu::TONEMAP_*.
  float exposureEv = 0.0f;
  uint32_t tonemap = gpu::TONEMAP_CLAMP;
  // The SPD's ray statistics convention: one ray through each pixel corner, so a width x height
  // image covers a (width-1) x (height-1) film (513 x 513 rays for 512 x 512).
  bool cornerRays = false;
  // The trace kernel variant: specialised to the scene's FeatureSet (default), or the full one.
  bool fullVariant = false;
  // Every instance flattened to world triangles, no two-level BVH (docs/instancing.md).
  bool flattenInstances = false;
  // --bvh-cache (core/bvh_cache.h): the folder ("" for none) and the entry's key, the scene's
  // content hash (core/scene_hash.h).
  std::string bvhCacheDir;
  uint64_t bvhCacheKey = 0;
  // Spectral scenes only (docs/spectral.md, "One wavelength"): render at this wavelength, in nm
  // within [gpu::SPECTRAL_LAMBDA_MIN, MAX], the image the grey spectral radiance there (0: the
  // wavelengths are sampled and the image is a colour).
  float fixedWavelengthNm = 0.0f;
  // Tests only: force this exact feature mask (0: none forced).
  uint32_t forcedFeatureMask = 0;
  // Tests only: one known fault in the trace kernel, gpu::TEST_FAULT_* (shared/config.h; 0: none).
  uint32_t testFault = 0;
};

struct RayCounts {
  uint64_t camera = 0, reflected = 0, refracted = 0, shadow = 0, cameraHits = 0, stackOverflow = 0;
  // Pixel dispatches cut short by the driver's loop limit and traced again (gpu::COUNTER_FINISHED).
  uint64_t truncated = 0;
  // Pixel samples kept although cut short: one sample alone needed more loop iterations than the
  // driver allows an invocation (lavapipe: 65535). Those samples lack light. 0 on real GPUs.
  uint64_t cutSamples = 0;
  uint64_t total() const { return camera + reflected + refracted + shadow; }
};

// Error estimated from the two interleaved half-buffers, with no reference image. "Odd" is one
// sample of each pair (2k, 2k+1), picked by a hash of k (trace.comp), "even" the other: with plain
// index parity the halves of a PMJ02 table converge to different limits and the estimate stops
// falling (measured: relMSE 0.019 at 16 and at 1024 spp on soft_shadows). For independent
// samples of variance s^2, nE even and nO odd of N: the half-means have variances s^2/nE and
// s^2/nO, so E[(even - odd)^2] = s^2 (1/nE + 1/nO) = s^2 N / (nE nO), while
// the full mean's MSE is s^2 / N; hence MSE = (nE nO / N^2) E[(even - odd)^2], which is
// E[((even - odd) / 2)^2] when nE = nO. Unbiased for the random sampler. For stratified and blue
// noise samples the full set is better distributed than either half (the halves' errors are
// negatively correlated), so it overestimates: by 2^a - 1 if each half were as good as a set of its
// size (MSE ~ N^-a), but a hashed half is about as good as N/2 random points, so the estimate is
// near the random sampler's error and the factor grows with N (tests/convergence measures it).
struct ErrorEstimate {
  double rmse = 0.0;    // sqrt(mean over pixels and channels of (nE nO / N^2) (even - odd)^2)
  double relMse = 0.0;  // mean of (nE nO / N^2) (even - odd)^2 / (mean^2 + 0.01)
};

// The estimate above from the two accumulators' raw sums (the renderer's, or merged partials').
ErrorEstimate estimateErrorFromSums(const AccumulationSums& sums);

class Renderer {
 public:
  static Result<std::unique_ptr<Renderer>> create(vk::Context& ctx, const Scene& scene,
                                                  const RenderOptions& options);
  ~Renderer();

  // Clears the accumulation (camera change, resize).
  void reset();
  void setCamera(const Camera& camera);
  // Traces `samples` more samples per pixel and waits for them: sample indices
  // firstSample() + samplesDone() onwards, in one dispatch unless the driver's loop limit cuts
  // one short (then in more, each pixel's samples still in index order). Where a single sample
  // is too long for the driver, that pixel keeps what its cut loops reached, counted in
  // rayCounts().cutSamples: the image is then too dark there, and the summary says so.
  void addSamples(uint32_t samples);
  // A partial render (core/partial_image.h): the accumulation restarts from zero at sample index
  // `first` of the sequence (0: a whole render). Kept across reset().
  void setFirstSample(uint32_t first);
  uint32_t firstSample() const { return firstSample_; }
  // The raw float sums of both accumulators, read back (for partials).
  AccumulationSums accumulationSums();

  uint32_t samplesDone() const { return samplesDone_; }
  const RayCounts& rayCounts() const { return rays_; }
  double gpuSeconds() const { return gpuSeconds_; }  // summed timestamp time, 0 if unavailable
  double lastDispatchSeconds() const { return lastDispatchSeconds_; }
  bool hasTimestamps() const { return ctx_.timestampPeriodNs() > 0.0; }

  LinearImage linearImage();         // accumulated mean radiance
  std::vector<uint8_t> srgbImage();  // resolve kernel: 8-bit sRGB RGBA
  // Records the resolve kernel into `cmd`, writing displayBuffer() (one packed uint per pixel,
  // bytes R G B A, or B G R A with swapRedBlue for BGRA swapchains), then a barrier that makes it
  // visible to transfers. The window copies that buffer into its swapchain image.
  void recordResolve(VkCommandBuffer cmd, bool swapRedBlue);
  const vk::Buffer& displayBuffer() const { return output_; }
  // New image size (window resize): re-creates the per-pixel buffers and restarts accumulation.
  Status resize(uint32_t width, uint32_t height);
  ErrorEstimate estimateError();

  const Bvh& bvh() const { return bvh_; }
  const BvhCacheOutcome& bvhCacheOutcome() const { return bvhCache_; }
  const std::vector<Bvh>& meshBvhs() const { return meshBvhs_; }
  const FeatureSet& features() const { return features_; }
  const SampleTables& sampleTables() const { return tables_; }
  const Scene& scene() const { return scene_; }
  uint32_t effectiveMaxDepth() const { return frame_.maxDepth; }
  const GpuScene& gpuScene() const { return gpu_; }
  const RenderOptions& options() const { return options_; }
  vk::Context& context() { return ctx_; }

 private:
  Renderer(vk::Context& ctx, const Scene& scene, const RenderOptions& options)
      : ctx_(ctx), scene_(scene), options_(options) {}
  // init() runs the steps below in order. buildAndUploadScene: flatten, BVH, GPU upload.
  // chooseVariant: features_ (specialised, full, or forced). createBuffers: frame, sample tables,
  // accumulators, counters, output and environment buffers (frame_.environment too).
  // createKernels: the trace and resolve kernels and their bindings. initFrameParams: the rest of
  // frame_ (the camera is set last, by setCamera).
  Status init();
  Status buildAndUploadScene();
  void chooseVariant();
  Status createBuffers(uint32_t maxDepth);
  void createKernels(uint32_t maxDepth);
  void createTimestampQueries();
  void initFrameParams(uint32_t maxDepth);

  vk::Context& ctx_;
  Scene scene_;
  RenderOptions options_;
  Bvh bvh_;                  // the top level when there are instances
  std::vector<Bvh> meshBvhs_;  // the instanced meshes' trees (core/instancing.h)
  FeatureSet features_;
  SampleTables tables_;
  GpuScene gpu_;
  gpu::FrameParams frame_{};
  vk::Buffer frameBuffer_, sampleTableBuffer_, blueNoiseMask_, accum_, accumOdd_, counters_, output_;
  vk::Buffer accumCompensation_;  // Kahan's compensation of accum_'s rgb (trace.comp)
  vk::Buffer environmentTexels_, environmentCdf_;  // placeholders when the scene has no map
  std::unique_ptr<vk::Kernel> trace_, resolve_;
  VkQueryPool queries_ = VK_NULL_HANDLE;
  uint32_t samplesDone_ = 0;
  uint32_t firstSample_ = 0;
  // The most samples per pixel a dispatch may take: halved each time the loop limit cuts one.
  uint32_t samplesPerDispatchCap_ = 0xFFFFFFFFu;
  struct DispatchOutcome {
    double seconds = 0.0;
    uint32_t finished = 0;  // invocations that stored their samples (gpu::COUNTER_FINISHED)
  };
  // One trace dispatch bringing every pixel toward sample index sampleEnd, at most `budget` each.
  DispatchOutcome dispatchTrace(uint32_t sampleEnd, uint32_t budget);
  BvhCacheOutcome bvhCache_;
  RayCounts rays_;
  double gpuSeconds_ = 0.0;
  double lastDispatchSeconds_ = 0.0;
};

// Image size limits checked before any allocation (a clear error instead of an out-of-memory).
Status checkImageSize(uint32_t width, uint32_t height);
// RenderOptions::fixedWavelengthNm: 0, or a visible wavelength on a scene with spectral transport.
Status checkFixedWavelength(const Scene& scene, const RenderOptions& options);

}  // namespace curtain
