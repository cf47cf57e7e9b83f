#include "renderer.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "../../shaders/shared/push_constants.h"
#include "../../shaders/shared/spectral_tables.h"
#include "camera_params.h"
#include "core/camera_basis.h"
#include "core/import/scene_validation.h"
#include "core/instancing.h"
#include "core/sample_tables.h"
#include "embedded_shaders.h"
#include "storage_limits.h"
#include "vk/check.h"

namespace curtain {

namespace {

// What the GPU reads of the scene's environment (shared/environment.h).
EnvironmentGpuData environmentGpuData(const EnvironmentDesc& e) {
  if (e.kind == gpu::ENV_MAP && e.map) {
    return makeEnvironmentGpuData(*e.map, e.radiance, e.rotationRadians);
  }
  if (e.kind == gpu::ENV_CONSTANT) return makeConstantEnvironmentGpuData(e.radiance);
  return makeNoEnvironmentGpuData();
}

// Largest image: 16384^2 pixels (Vulkan's common maxImageDimension2D) and 2^28 pixels in all,
// which keeps the accumulators (2 x 16 + 12 bytes per pixel) under 11 GiB.
constexpr uint32_t kMaxImageDimension = 16384;
constexpr uint64_t kMaxPixels = 1ull << 28;
}  // namespace

Status checkImageSize(uint32_t width, uint32_t height) {
  if (width == 0 || height == 0) {
    return Error{"image size " + std::to_string(width) + "x" + std::to_string(height) +
                 ": width and height must be at least 1"};
  }
  if (width > kMaxImageDimension || height > kMaxImageDimension ||
      uint64_t(width) * height > kMaxPixels) {
    return Error{"image size " + std::to_string(width) + "x" + std::to_string(height) +
                 ": too large (at most " + std::to_string(kMaxImageDimension) +
                 " per side and " + std::to_string(kMaxPixels) + " pixels)"};
  }
  return {};
}

Status checkFixedWavelength(const Scene& scene, const RenderOptions& options) {
  const float nm = options.fixedWavelengthNm;
  if (nm == 0.0f) return {};
  if (!(nm >= gpu::SPECTRAL_LAMBDA_MIN && nm <= gpu::SPECTRAL_LAMBDA_MAX)) {
    return Error{"wavelength " + std::to_string(nm) + " nm: must lie in [" +
                 std::to_string(int(gpu::SPECTRAL_LAMBDA_MIN)) + ", " +
                 std::to_string(int(gpu::SPECTRAL_LAMBDA_MAX)) + "] nm"};
  }
  if (!analyzeScene(scene, options.maxDepth).has(gpu::FEATURE_SPECTRAL)) {
    return makeError(scene.source,
                     "a fixed wavelength needs spectral transport (a dispersive material or a "
                     "wavelength-dependent medium, docs/spectral.md); this scene runs RGB");
  }
  return {};
}

Result<std::unique_ptr<Renderer>> Renderer::create(vk::Context& ctx, const Scene& scene,
                                                   const RenderOptions& options) {
  CURTAIN_TRY(checkImageSize(options.width, options.height));
  CURTAIN_TRY(validateCameraBasis(scene.camera, scene.source));
  if (options.maxDepth < 1 || options.maxDepth > gpu::MAX_RAY_DEPTH_LIMIT) {
    return Error{"max depth " + std::to_string(options.maxDepth) + ": must be between 1 and " +
                 std::to_string(gpu::MAX_RAY_DEPTH_LIMIT)};
  }
  CURTAIN_TRY(checkFixedWavelength(scene, options));
  std::unique_ptr<Renderer> r(new Renderer(ctx, scene, options));
  CURTAIN_TRY(r->init());
  return r;
}

Status Renderer::init() {
  CURTAIN_TRY(buildAndUploadScene());
  chooseVariant();
  // A scene that nothing reflects or refracts needs camera rays only, whatever was asked.
  const uint32_t maxDepth = std::min(options_.maxDepth, features_.maxUsefulDepth);
  CURTAIN_TRY(createBuffers(maxDepth));
  createKernels(maxDepth);
  createTimestampQueries();
  initFrameParams(maxDepth);
  setCamera(scene_.camera);
  return {};
}

Status Renderer::buildAndUploadScene() {
  // The importers checked the two-level size; flattening every instance may need far more.
  if (options_.flattenInstances) {
    CURTAIN_TRY(checkFlattenedSize(scene_, hostMemoryLimitBytes(), /*instancing=*/false));
  }
  GpuGeometry geometry = flattenGeometry(scene_, !options_.flattenInstances);
  Result<Bvh> bvh =
      loadOrBuildBvh(geometry, {}, options_.bvhCacheDir, options_.bvhCacheKey, &bvhCache_);
  if (!bvh.ok()) return makeError(scene_.source, bvh.error().message);
  bvh_ = std::move(bvh.value());
  Result<std::vector<Bvh>> meshBvhs = buildInstancedMeshBvhs(geometry);
  if (!meshBvhs.ok()) return makeError(scene_.source, meshBvhs.error().message);
  meshBvhs_ = std::move(meshBvhs.value());
  // Camera-relative coordinates around the first camera position (gpu_scene.h).
  Result<GpuScene> uploaded = uploadScene(ctx_, scene_, geometry, bvh_,
                                          glm::dvec3(scene_.camera.position), meshBvhs_);
  if (!uploaded.ok()) return uploaded.error();
  gpu_ = std::move(uploaded.value());
  return {};
}

void Renderer::chooseVariant() {
  features_ = options_.fullVariant ? uberFeatureSet(options_.maxDepth)
                                   : analyzeScene(scene_, options_.maxDepth);
  if (options_.flattenInstances && !options_.fullVariant) features_.mask &= ~gpu::FEATURE_INSTANCES;
  if (options_.forcedFeatureMask != 0) features_.mask = options_.forcedFeatureMask;
}

Status Renderer::createBuffers(uint32_t maxDepth) {
  const size_t pixels = size_t(options_.width) * options_.height;
  auto make = [&](vk::Buffer& b, VkDeviceSize bytes, VkBufferUsageFlags usage, vk::MemoryKind kind,
                  const char* what) -> Status {
    Result<vk::Buffer> r = vk::Buffer::create(ctx_, bytes, usage, kind, what);
    if (!r.ok()) return r.error();
    b = std::move(r.value());
    return {};
  };
  const VkBufferUsageFlags storage = VK_BUFFER_USAGE_STORAGE_BUFFER_BIT;
  CURTAIN_TRY(make(frameBuffer_, sizeof(gpu::FrameParams), VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT,
                   vk::MemoryKind::HostVisible, "frame parameters"));
  // Sample tables for the dimensions this scene needs only (docs/distribution.md).
  tables_ = makeSampleTables(options_.sampler, options_.seed,
                             neededDimensions(options_.fullVariant ? analyzeScene(scene_, maxDepth) : features_));
  CURTAIN_TRY(make(sampleTableBuffer_, tables_.values.size() * sizeof(glm::vec2), storage,
                   vk::MemoryKind::DeviceLocal, "sample tables"));
  if (!tables_.blueNoiseMask.empty()) {
    CURTAIN_TRY(make(blueNoiseMask_, tables_.blueNoiseMask.size() * sizeof(float), storage,
                     vk::MemoryKind::DeviceLocal, "blue-noise mask"));
    blueNoiseMask_.uploadVector(tables_.blueNoiseMask);
  }
  CURTAIN_TRY(make(accum_, pixels * sizeof(glm::vec4), storage, vk::MemoryKind::DeviceLocal,
                   "accumulation buffer"));
  CURTAIN_TRY(make(accumOdd_, pixels * sizeof(glm::vec4), storage, vk::MemoryKind::DeviceLocal,
                   "odd-sample accumulation buffer"));
  CURTAIN_TRY(make(accumCompensation_, pixels * sizeof(glm::vec3), storage,
                   vk::MemoryKind::DeviceLocal, "accumulation compensation buffer"));
  CURTAIN_TRY(make(counters_, gpu::COUNTER_COUNT * sizeof(uint32_t), storage,
                   vk::MemoryKind::HostVisible, "ray counters"));
  CURTAIN_TRY(make(output_, pixels * sizeof(uint32_t), storage, vk::MemoryKind::HostVisible,
                   "display image"));
  sampleTableBuffer_.uploadVector(tables_.values);
  CURTAIN_TRY(checkEnvironmentFits(scene_, ctx_.properties().limits.maxStorageBufferRange));
  const EnvironmentGpuData environment = environmentGpuData(scene_.environment);
  CURTAIN_TRY(make(environmentTexels_, environment.texels.size() * sizeof(glm::vec3), storage,
                   vk::MemoryKind::DeviceLocal, "environment map"));
  environmentTexels_.uploadVector(environment.texels);
  CURTAIN_TRY(make(environmentCdf_, environment.cdf.size() * sizeof(float), storage,
                   vk::MemoryKind::DeviceLocal, "environment sampling distribution"));
  environmentCdf_.uploadVector(environment.cdf);
  frame_.environment = environment.params;
  frame_.environment.hiddenFromCamera = scene_.environment.hiddenFromCamera ? 1u : 0u;
  return {};
}

void Renderer::createKernels(uint32_t maxDepth) {
  // Specialisation constants: 0, the pending-ray stack capacity (maxDepth + 1); 1, the feature
  // mask that selects the variant; 2, not used by trace.comp; 3, the test-only fault
  // (shared/config.h). Bindings and push constants come from the kernels' SPIR-V.
  trace_ = std::make_unique<vk::Kernel>(
      ctx_, "trace", curtain_shaders_find("trace"),
      std::vector<uint32_t>{maxDepth + 1, features_.mask, 0u, options_.testFault});
  resolve_ = std::make_unique<vk::Kernel>(ctx_, "resolve", curtain_shaders_find("resolve"));
  trace_->bind(gpu::BINDING_FRAME, frameBuffer_);
  bindSceneTexels(*trace_, gpu_);
  bindSceneTextures(*trace_, gpu_);
  trace_->bind(gpu::BINDING_MATERIALS, gpu_.bound(gpu_.materials));
  trace_->bind(gpu::BINDING_DISPERSION, gpu_.bound(gpu_.dispersion));
  trace_->bind(gpu::BINDING_LIGHTS, gpu_.bound(gpu_.lights));
  trace_->bind(gpu::BINDING_MEDIA, gpu_.bound(gpu_.media));
  trace_->bind(gpu::BINDING_SAMPLE_TABLES, sampleTableBuffer_);
  trace_->bind(gpu::BINDING_BLUE_NOISE_MASK, gpu_.bound(blueNoiseMask_));
  trace_->bind(gpu::BINDING_SPHERE_MOTION, gpu_.bound(gpu_.sphereMotion));
  trace_->bind(gpu::BINDING_HEIGHTFIELDS, gpu_.bound(gpu_.heightfields));
  trace_->bind(gpu::BINDING_HEIGHTFIELD_HEIGHTS, gpu_.bound(gpu_.heightfieldHeights));
  trace_->bind(gpu::BINDING_HEIGHTFIELD_MINMAX, gpu_.bound(gpu_.heightfieldMinMax));
  trace_->bind(gpu::BINDING_TRIANGLE_MOTION, gpu_.bound(gpu_.triangleMotion));
  trace_->bind(gpu::BINDING_ACCUM, accum_);
  trace_->bind(gpu::BINDING_ACCUM_ODD, accumOdd_);
  trace_->bind(gpu::BINDING_ACCUM_COMPENSATION, accumCompensation_);
  trace_->bind(gpu::BINDING_COUNTERS, counters_);
  trace_->bind(gpu::BINDING_ENVIRONMENT_TEXELS, environmentTexels_);
  trace_->bind(gpu::BINDING_ENVIRONMENT_CDF, environmentCdf_);
  resolve_->bind(gpu::BINDING_ACCUM, accum_);
  resolve_->bind(gpu::BINDING_OUTPUT, output_);
}

void Renderer::createTimestampQueries() {
  if (ctx_.timestampPeriodNs() <= 0.0) return;
  VkQueryPoolCreateInfo qci{VK_STRUCTURE_TYPE_QUERY_POOL_CREATE_INFO};
  qci.queryType = VK_QUERY_TYPE_TIMESTAMP;
  qci.queryCount = 2;
  VK_CHECK(vkCreateQueryPool(ctx_.device(), &qci, nullptr, &queries_));
}

void Renderer::initFrameParams(uint32_t maxDepth) {
  frame_.imageSize = glm::uvec2(options_.width, options_.height);
  frame_.background = scene_.background;
  frame_.ambient = scene_.ambient;
  frame_.maxDepth = maxDepth;
  frame_.minContribution = options_.minContribution;
  frame_.lightCount = uint32_t(scene_.lights.size());
  frame_.seed = options_.seed;
  frame_.samplerKind = options_.sampler == sampling::SamplerKind::Random       ? gpu::SAMPLER_RANDOM
                       : options_.sampler == sampling::SamplerKind::BlueNoise ? gpu::SAMPLER_BLUE_NOISE
                                                                              : gpu::SAMPLER_STRATIFIED;
  frame_.pixelFilter = options_.pixelFilter;
  frame_.cornerRays = options_.cornerRays ? 1u : 0u;
  frame_.tableSize = tables_.tableSize;
  frame_.fixedWavelength = options_.fixedWavelengthNm;
  frame_.hasMotion = gpu_.sphereMotion.valid() || gpu_.triangleMotion.valid() ? 1u : 0u;
  for (uint32_t d = 0; d < gpu::SAMPLE_DIM_COUNT; ++d) frame_.tableOffsets[d] = tables_.offsets[d];
}

Renderer::~Renderer() {
  if (queries_) vkDestroyQueryPool(ctx_.device(), queries_, nullptr);
}

void Renderer::reset() {
  accum_.fillZero();
  accumOdd_.fillZero();
  accumCompensation_.fillZero();
  samplesDone_ = 0;
}

void Renderer::setFirstSample(uint32_t first) {
  firstSample_ = first;
  reset();
}

AccumulationSums Renderer::accumulationSums() {
  const size_t pixels = size_t(options_.width) * options_.height;
  return AccumulationSums{options_.width, options_.height, accum_.downloadVector<glm::vec4>(pixels),
                          accumOdd_.downloadVector<glm::vec4>(pixels),
                          accumCompensation_.downloadVector<glm::vec3>(pixels)};
}

void Renderer::setCamera(const Camera& camera) {
  scene_.camera = camera;
  frame_.camera = options_.cornerRays
                      ? makeCameraParams(camera, options_.width - 1, options_.height - 1, gpu_.worldOrigin)
                      : makeCameraParams(camera, options_.width, options_.height, gpu_.worldOrigin);
  frame_.pixelSpreadAngle = pixelSpreadAngle(camera, options_.height);
  reset();
}

void Renderer::addSamples(uint32_t samples) {
  CURTAIN_CHECK(samples > 0);
  // Every pixel to firstSample_ + samplesDone_ + samples, in dispatches of at most
  // samplesPerDispatchCap_ samples per pixel. A dispatch that lavapipe's loop limiter cuts short
  // somewhere (fewer invocations finished than there are pixels, gpu::COUNTER_FINISHED) halves
  // the cap, and its cut pixels catch up in the next ones. `lag`: the most samples any pixel may
  // still lack; a dispatch in which every pixel finished takes `budget` off it.
  const uint32_t end = firstSample_ + samplesDone_ + samples;
  const uint64_t pixels = uint64_t(options_.width) * options_.height;
  uint32_t lag = samples;
  double seconds = 0.0;
  while (lag > 0) {
    const uint32_t budget = std::min(lag, samplesPerDispatchCap_);
    const DispatchOutcome d = dispatchTrace(end, budget);
    seconds += d.seconds;
    const uint64_t cut = pixels - d.finished;
    if (cut == 0 || frame_.keepCutSamples != 0) {
      // Every pixel took `budget` samples (with keepCutSamples, `cut` of them cut short).
      lag -= budget;
      rays_.cutSamples += cut;
    } else if (budget > 1) {
      rays_.truncated += cut;
      samplesPerDispatchCap_ = std::max(1u, budget / 2);
    } else {
      // One sample alone is longer than the driver allows in `cut` pixels: from now on they keep
      // what their cut loops reached, counted in cutSamples (the summary warns).
      rays_.truncated += cut;
      frame_.keepCutSamples = 1;
    }
  }
  lastDispatchSeconds_ = seconds;
  samplesDone_ += samples;
}

Renderer::DispatchOutcome Renderer::dispatchTrace(uint32_t sampleEnd, uint32_t budget) {
  frame_.firstSample = firstSample_;
  frame_.sampleEnd = sampleEnd;
  frame_.samplesPerDispatch = budget;
  frameBuffer_.upload(&frame_, sizeof(frame_));
  static_assert(gpu::TRACE_GROUP_X == 8 && gpu::TRACE_GROUP_Y == 8,
                "trace.comp orders a group's pixels as an 8x8 Morton tile");
  const uint32_t gx = (options_.width + gpu::TRACE_GROUP_X - 1) / gpu::TRACE_GROUP_X;
  const uint32_t gy = (options_.height + gpu::TRACE_GROUP_Y - 1) / gpu::TRACE_GROUP_Y;
  auto start = std::chrono::steady_clock::now();
  ctx_.submitAndWait([&](VkCommandBuffer cmd) {
    vkCmdFillBuffer(cmd, counters_.handle(), 0, VK_WHOLE_SIZE, 0);
    vk::computeBarrier(cmd);
    if (queries_) {
      vkCmdResetQueryPool(cmd, queries_, 0, 2);
      vkCmdWriteTimestamp(cmd, VK_PIPELINE_STAGE_TOP_OF_PIPE_BIT, queries_, 0);
    }
    trace_->dispatch(cmd, gx, gy);
    if (queries_) vkCmdWriteTimestamp(cmd, VK_PIPELINE_STAGE_BOTTOM_OF_PIPE_BIT, queries_, 1);
    vk::computeBarrier(cmd);
  });
  DispatchOutcome outcome;
  outcome.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (queries_) {
    uint64_t ts[2] = {0, 0};
    VK_CHECK(vkGetQueryPoolResults(ctx_.device(), queries_, 0, 2, sizeof(ts), ts, sizeof(uint64_t),
                                   VK_QUERY_RESULT_64_BIT | VK_QUERY_RESULT_WAIT_BIT));
    gpuSeconds_ += double(ts[1] - ts[0]) * ctx_.timestampPeriodNs() * 1e-9;
  }
  std::vector<uint32_t> c = counters_.downloadVector<uint32_t>(gpu::COUNTER_COUNT);
  rays_.camera += c[gpu::COUNTER_CAMERA];
  rays_.reflected += c[gpu::COUNTER_REFLECTED];
  rays_.refracted += c[gpu::COUNTER_REFRACTED];
  rays_.shadow += c[gpu::COUNTER_SHADOW];
  rays_.cameraHits += c[gpu::COUNTER_CAMERA_HITS];
  rays_.stackOverflow += c[gpu::COUNTER_STACK_OVERFLOW];
  outcome.finished = c[gpu::COUNTER_FINISHED];
  return outcome;
}

LinearImage Renderer::linearImage() {
  const size_t pixels = size_t(options_.width) * options_.height;
  std::vector<glm::vec4> a = accum_.downloadVector<glm::vec4>(pixels);
  LinearImage img{options_.width, options_.height, std::vector<glm::vec3>(pixels)};
  for (size_t i = 0; i < pixels; ++i) {
    img.pixels[i] = a[i].w > 0.0f ? glm::vec3(a[i]) / a[i].w : glm::vec3(0.0f);
  }
  return img;
}

void Renderer::recordResolve(VkCommandBuffer cmd, bool swapRedBlue) {
  const uint32_t pixels = options_.width * options_.height;
  const gpu::ResolvePush params{pixels, swapRedBlue ? 1u : 0u, std::exp2(options_.exposureEv),
                                options_.tonemap};
  resolve_->dispatch(cmd, (pixels + gpu::LINEAR_GROUP_SIZE - 1) / gpu::LINEAR_GROUP_SIZE, 1, 1,
                     params);
  vk::computeBarrier(cmd);
}

Status Renderer::resize(uint32_t width, uint32_t height) {
  CURTAIN_TRY(checkImageSize(width, height));
  if (width == options_.width && height == options_.height) return {};
  const size_t pixels = size_t(width) * height;
  const VkBufferUsageFlags storage = VK_BUFFER_USAGE_STORAGE_BUFFER_BIT;
  vkDeviceWaitIdle(ctx_.device());  // the old buffers may still be in a submitted frame
  Result<vk::Buffer> accum = vk::Buffer::create(ctx_, pixels * sizeof(glm::vec4), storage,
                                                vk::MemoryKind::DeviceLocal, "accumulation buffer");
  if (!accum.ok()) return accum.error();
  Result<vk::Buffer> odd = vk::Buffer::create(ctx_, pixels * sizeof(glm::vec4), storage,
                                              vk::MemoryKind::DeviceLocal, "odd-sample accumulation buffer");
  if (!odd.ok()) return odd.error();
  Result<vk::Buffer> compensation =
      vk::Buffer::create(ctx_, pixels * sizeof(glm::vec3), storage, vk::MemoryKind::DeviceLocal,
                         "accumulation compensation buffer");
  if (!compensation.ok()) return compensation.error();
  Result<vk::Buffer> out = vk::Buffer::create(ctx_, pixels * sizeof(uint32_t), storage,
                                              vk::MemoryKind::HostVisible, "display image");
  if (!out.ok()) return out.error();
  accum_ = std::move(accum.value());
  accumOdd_ = std::move(odd.value());
  accumCompensation_ = std::move(compensation.value());
  output_ = std::move(out.value());
  trace_->bind(gpu::BINDING_ACCUM, accum_);
  trace_->bind(gpu::BINDING_ACCUM_ODD, accumOdd_);
  trace_->bind(gpu::BINDING_ACCUM_COMPENSATION, accumCompensation_);
  resolve_->bind(gpu::BINDING_ACCUM, accum_);
  resolve_->bind(gpu::BINDING_OUTPUT, output_);
  options_.width = width;
  options_.height = height;
  frame_.imageSize = glm::uvec2(width, height);
  setCamera(scene_.camera);  // the aspect ratio changed; also restarts accumulation
  return {};
}

std::vector<uint8_t> Renderer::srgbImage() {
  const uint32_t pixels = options_.width * options_.height;
  ctx_.submitAndWait([&](VkCommandBuffer cmd) { recordResolve(cmd, false); });
  std::vector<uint8_t> out(size_t(pixels) * 4);
  output_.download(out.data(), out.size());
  return out;
}

ErrorEstimate Renderer::estimateError() { return estimateErrorFromSums(accumulationSums()); }

ErrorEstimate estimateErrorFromSums(const AccumulationSums& sums) {
  const std::vector<glm::vec4>& all = sums.all;
  const std::vector<glm::vec4>& odd = sums.odd;
  double se = 0.0, rel = 0.0;
  size_t n = 0;
  for (size_t i = 0; i < all.size(); ++i) {
    double nOdd = odd[i].w, nEven = all[i].w - odd[i].w;
    if (nOdd <= 0.0 || nEven <= 0.0) continue;
    for (int c = 0; c < 3; ++c) {
      double meanOdd = odd[i][c] / nOdd;
      double meanEven = (all[i][c] - odd[i][c]) / nEven;
      double mean = all[i][c] / all[i].w;
      // The full mean's MSE from the halves' difference (renderer.h): 1/4 when they are equal.
      double e2 = nEven * nOdd / (double(all[i].w) * all[i].w) * (meanEven - meanOdd) * (meanEven - meanOdd);
      se += e2;
      rel += e2 / (mean * mean + 0.01);
      ++n;
    }
  }
  if (n == 0) return {};
  return ErrorEstimate{std::sqrt(se / double(n)), rel / double(n)};
}

}  // namespace curtain
