#include "render_image.h"

#include <algorithm>
#include <atomic>
#include <thread>

#include "../core/sample_tables.h"
#include "camera.h"

namespace curtain::oracle {

Result<OracleImage> renderImage(const Scene& scene, uint32_t width, uint32_t height,
                                uint32_t samplesPerPixel, const std::vector<glm::vec2>& pixelTable,
                                uint32_t seed, const TraceOptions& options, unsigned threads) {
  Result<PinholeCamera> camera = makePinholeCamera(scene.camera, width, height);
  if (!camera) return camera.error();
  CURTAIN_TRY(checkOracleSupport(scene));
  if (samplesPerPixel == 0) return makeError("oracle", "samples per pixel must be positive");
  if (pixelTable.empty()) return makeError("oracle", "the pixel sample table is empty");

  const Oracle oracle(scene);
  OracleImage image;
  image.width = width;
  image.height = height;
  image.pixels.assign(size_t(width) * height, glm::dvec3(0.0));

  // Rows are handed out one at a time (rows cost very different amounts); every pixel is computed
  // the same way whichever thread takes it, so the image is deterministic.
  std::atomic<uint32_t> nextRow{0};
  unsigned count = std::max(1u, std::min(threads, height));
  std::vector<Stats> stats(count);
  auto work = [&](unsigned worker) {
    for (uint32_t y = nextRow++; y < height; y = nextRow++) {
      for (uint32_t x = 0; x < width; ++x) {
        glm::dvec3 sum(0.0);
        for (uint32_t s = 0; s < samplesPerPixel; ++s) {
          glm::dvec2 sub(pixelSamplePosition(pixelTable, x, y, s, seed));
          sum += oracle.radiance(cameraRay(camera.value(), x, y, sub), options, &stats[worker]);
        }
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

}  // namespace curtain::oracle
