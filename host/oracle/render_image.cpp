#include "render_image.h"

#include <algorithm>
#include <atomic>
#include <string>
#include <thread>

#include "../core/feature_set.h"
#include "../core/sample_tables.h"
#include "../../shaders/shared/spectral_tables.h"
#include "../core/spectral/spectrum.h"
#include "camera.h"
#include "surface_textures.h"
#include "warps.h"

namespace curtain::oracle {

namespace {

// The foundation's pixel positions, when given, replace the pixel dimension of the tables.
struct PixelOverride {
  const std::vector<glm::vec2>* table = nullptr;
  uint32_t seed = 0;
};

Status checkTables(const Scene& scene, const SampleTables& tables, const TraceOptions& options) {
  if (tables.tableSize == 0) return makeError("oracle", "the sample tables are empty");
  // The oracle samples a subset of what the kernel does: a light table per bounce below
  // min(maxDepth, 4), a gloss table per bounce that can spawn a reflection, lens and time.
  for (uint32_t dim : neededDimensions(analyzeScene(scene, options.maxDepth))) {
    if (!tables.has(dim)) {
      return makeError("oracle", "the sample tables lack dimension " + std::to_string(dim) +
                                     ", which this scene needs");
    }
  }
  return {};
}

Result<OracleImage> render(const Scene& scene, uint32_t width, uint32_t height,
                           uint32_t samplesPerPixel, const SampleTables& tables,
                           const PixelOverride& pixels, uint32_t pixelFilter,
                           const TraceOptions& options, unsigned threads) {
  Result<CameraModel> camera = makeCameraModel(scene.camera, width, height);
  if (!camera) return camera.error();
  CURTAIN_TRY(checkOracleSupport(scene));
  if (samplesPerPixel == 0) return makeError("oracle", "samples per pixel must be positive");
  if (pixelFilter != gpu::FILTER_BOX && pixelFilter != gpu::FILTER_TENT) {
    return makeError("oracle", "pixel filter " + std::to_string(pixelFilter) + " is unknown");
  }
  CURTAIN_TRY(checkTables(scene, tables, options));

  const CameraModel& cam = camera.value();
  const bool motion = hasMotion(scene);
  const bool spectralScene = analyzeScene(scene, options.maxDepth).has(gpu::FEATURE_SPECTRAL);
  const bool fixedWavelength = options.fixedWavelengthNm != 0.0;
  if (fixedWavelength && (!spectralScene || !(options.fixedWavelengthNm >= gpu::SPECTRAL_LAMBDA_MIN &&
                                              options.fixedWavelengthNm <= gpu::SPECTRAL_LAMBDA_MAX))) {
    return makeError("oracle", "a fixed wavelength needs a spectral scene and a visible wavelength");
  }
  const double pixelSpread = pixelSpreadAngle(scene.camera, height);
  const Oracle oracle(scene);
  OracleImage image;
  image.width = width;
  image.height = height;
  image.pixels.assign(size_t(width) * height, glm::dvec3(0.0));

  auto cameraSample = [&](uint32_t x, uint32_t y, uint32_t s, Stats& stats) {
    glm::dvec2 sub = pixels.table
                         ? glm::dvec2(pixelSamplePosition(*pixels.table, x, y, s, pixels.seed))
                         : glm::dvec2(samplePoint(tables, gpu::SAMPLE_DIM_PIXEL, 0, 0, x, y, s));
    if (pixelFilter == gpu::FILTER_TENT) sub = glm::dvec2(tentWarp(sub.x), tentWarp(sub.y));
    const glm::dvec2 lens = cam.usesLens()
                                ? glm::dvec2(samplePoint(tables, gpu::SAMPLE_DIM_LENS, 0, 0, x, y, s))
                                : glm::dvec2(0.5);
    SampleContext context{&tables, x, y, s, cam.shutterOpen, pixelSpread};
    if (motion) {
      const double u = samplePoint(tables, gpu::SAMPLE_DIM_TIME, 0, 0, x, y, s).x;
      context.time = cam.shutterOpen + (cam.shutterClose - cam.shutterOpen) * u;
    }
    if (spectralScene) {  // docs/spectral.md: the kernel's wavelengths, the oracle's own lift
      context.wavelengths = fixedWavelength
                                ? glm::dvec3(options.fixedWavelengthNm)
                                : spectral::heroWavelengths(samplePoint(
                                      tables, gpu::SAMPLE_DIM_WAVELENGTH, 0, 0, x, y, s).x);
    }
    std::optional<Ray> ray = cameraRay(cam, x, y, sub, lens);
    const glm::dvec3 l = ray ? oracle.radiance(*ray, options, context, &stats) : glm::dvec3(0.0);
    if (!spectralScene) return l;
    if (fixedWavelength) return glm::dvec3((l.x + l.y + l.z) / 3.0);
    return spectral::spectralSampleToRgb(l, context.wavelengths);
  };

  // Rows are handed out one at a time (rows cost very different amounts); every pixel is computed
  // the same way whichever thread takes it, so the image is deterministic.
  std::atomic<uint32_t> nextRow{0};
  unsigned count = std::max(1u, std::min(threads, height));
  std::vector<Stats> stats(count);
  auto work = [&](unsigned worker) {
    for (uint32_t y = nextRow++; y < height; y = nextRow++) {
      for (uint32_t x = 0; x < width; ++x) {
        glm::dvec3 sum(0.0);
        for (uint32_t s = 0; s < samplesPerPixel; ++s) sum += cameraSample(x, y, s, stats[worker]);
        image.pixels[size_t(y) * width + x] = sum / double(samplesPerPixel);
      }
    }
  };
  std::vector<std::thread> pool;
  for (unsigned i = 1; i < count; ++i) pool.emplace_back(work, i);
  work(0);
  for (std::thread& t : pool) t.join();
  for (const Stats& s : stats) image.stats += s;
  return image;
}

}  // namespace

Result<OracleImage> renderImage(const Scene& scene, uint32_t width, uint32_t height,
                                uint32_t samplesPerPixel, const SampleTables& tables,
                                uint32_t pixelFilter, const TraceOptions& options,
                                unsigned threads) {
  return render(scene, width, height, samplesPerPixel, tables, PixelOverride{}, pixelFilter,
                options, threads);
}

Result<OracleImage> renderImage(const Scene& scene, uint32_t width, uint32_t height,
                                uint32_t samplesPerPixel, const std::vector<glm::vec2>& pixelTable,
                                uint32_t seed, const TraceOptions& options, unsigned threads) {
  if (pixelTable.empty()) return makeError("oracle", "the pixel sample table is empty");
  const SampleTables tables =
      makeSampleTables(sampling::SamplerKind::Stratified, seed,
                       neededDimensions(analyzeScene(scene, options.maxDepth)));
  return render(scene, width, height, samplesPerPixel, tables, PixelOverride{&pixelTable, seed},
                gpu::FILTER_BOX, options, threads);
}

}  // namespace curtain::oracle
