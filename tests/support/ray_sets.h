// The one maker of the ray sets that the hit-agreement tests trace (issue 17): camera rays
// jittered inside each pixel of a pinhole camera, and rays from uniformly random origins in the
// scene's bounds (padded by 10% of its extent) in uniformly random directions. Header-only: the
// test groups that trace rays include it, the others never compile it.
#pragma once

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "core/scene.h"
#include "render/camera_params.h"

namespace curtain::test {

// A direction uniform on the unit sphere (z = cos theta uniform in [-1, 1]).
inline glm::vec3 uniformDirection(std::mt19937& rng) {
  std::uniform_real_distribution<float> u01(0.0f, 1.0f);
  const float z = 2.0f * u01(rng) - 1.0f, phi = 6.2831853f * u01(rng);
  const float r = std::sqrt(std::max(0.0f, 1.0f - z * z));
  return glm::vec3(r * std::cos(phi), r * std::sin(phi), z);
}

// width x height camera rays of the scene's camera (pinhole), one per pixel at a random position
// inside it, then `randomCount` random rays; tMax infinite. Deterministic for a seed.
inline std::vector<gpu::TestRay> cameraAndRandomRays(const Scene& scene, uint32_t width,
                                                     uint32_t height, uint32_t randomCount,
                                                     uint32_t seed) {
  std::vector<gpu::TestRay> rays;
  rays.reserve(size_t(width) * height + randomCount);
  const gpu::CameraParams cam = makeCameraParams(scene.camera, width, height);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u01(0.0f, 1.0f);
  for (uint32_t y = 0; y < height; ++y) {
    for (uint32_t x = 0; x < width; ++x) {
      const float ndcX = 2.0f * (x + u01(rng)) / width - 1.0f;
      const float ndcY = 1.0f - 2.0f * (y + u01(rng)) / height;
      const glm::vec3 d =
          glm::normalize(cam.forward + ndcX * cam.tanHalfFovY * cam.aspect * cam.right +
                         ndcY * cam.tanHalfFovY * cam.up);
      rays.push_back({cam.position, 0.0f, d, INFINITY});
    }
  }
  const Bounds3 b = sceneBounds(scene);
  const glm::vec3 lo = b.min - 0.1f * b.extent(), hi = b.max + 0.1f * b.extent();
  for (uint32_t i = 0; i < randomCount; ++i) {
    const glm::vec3 o(lo.x + (hi.x - lo.x) * u01(rng), lo.y + (hi.y - lo.y) * u01(rng),
                      lo.z + (hi.z - lo.z) * u01(rng));
    rays.push_back({o, 0.0f, uniformDirection(rng), INFINITY});
  }
  return rays;
}

}  // namespace curtain::test
