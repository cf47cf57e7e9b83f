// The CPU reference renderer: recursive Whitted ray tracing exactly as docs/whitted.md states it,
// with the distribution effects of docs/distribution.md (area lights, glossy lobes, motion), in
// double precision, brute force (every ray tests every primitive: no BVH to get wrong). It
// shares the Scene model and the GPU struct layouts with the renderer but never its shader code,
// so that agreement between the two means something (design.md §3, "shared data, not functions").
#pragma once

#include <cstdint>

#include <glm/glm.hpp>

#include "../core/error.h"
#include "../core/sample_points.h"
#include "../core/scene.h"
#include "../core/texture/texture_gpu.h"
#include "environment.h"
#include "media.h"
#include "ray.h"
#include "primitive_kinds.h"
#include "world.h"

namespace curtain::oracle {

struct TraceOptions {
  uint32_t maxDepth = gpu::DEFAULT_MAX_DEPTH;  // ray-tree depth limit (1 = camera rays only)
  double minContribution = gpu::DEFAULT_MIN_CONTRIBUTION;  // drop secondary rays weighing less
  // Spectral scenes (docs/spectral.md, "One wavelength"): 0 samples the wavelengths; otherwise
  // every sample is at this one, in nm, and a pixel is its spectral radiance in all three channels.
  double fixedWavelengthNm = 0.0;
};

// Rays traced, by kind, as the GPU counts them (gpu::COUNTER_*): one camera ray per radiance()
// call, one reflected/refracted ray per secondary ray traced, one shadow ray per light that faces
// the shading normal (docs/whitted.md step 4), and the camera rays that hit something.
struct Stats {
  uint64_t cameraRays = 0;
  uint64_t reflectedRays = 0;
  uint64_t refractedRays = 0;
  uint64_t shadowRays = 0;
  uint64_t cameraHits = 0;
  Stats& operator+=(const Stats& o);
  uint64_t totalRays() const { return cameraRays + reflectedRays + refractedRays + shadowRays; }
};

// Where the sample values of one camera sample come from (docs/distribution.md, "Sample tables and
// sample values"), and the scene time every ray of its tree uses.
struct SampleContext {
  const SampleTables* tables = nullptr;  // null: no area light or glossy lobe may be sampled
  uint32_t x = 0, y = 0;                 // the pixel
  uint32_t sample = 0;                   // the sample index s
  double time = 0.0;                     // scene time: moving primitives at their keyed pose then
  double pixelSpread = 0.0;              // ray-cone spread, radians per pixel (textures only)
  glm::dvec3 wavelengths{0.0};           // spectral scenes: one wavelength (nm) per channel
};

// Whether the oracle can render this scene: every light type of gpu_types.h (point, spot,
// directional, rectangle, disk, sphere, triangle). An Error names the first light it cannot handle.
Status checkOracleSupport(const Scene& scene);

class Oracle {
 public:
  // Copies what it needs (flattened geometry, materials, lights, background, ambient), so the Scene
  // need not outlive it. Unsupported light types abort in radiance(): use checkOracleSupport first.
  explicit Oracle(const Scene& scene);

  // The closest hit with tMin < t < tMax over every primitive placed at scene time `time` (hit.hit
  // false on a miss).
  Hit closestHit(const Ray& ray, double tMin, double tMax, double time = 0.0) const;
  // Whether anything at all is hit with 0 < t < tMax.
  bool occluded(const Ray& ray, double tMax, double time = 0.0) const;

  // Radiance arriving along a camera-like ray (depth 1, throughput 1, outside every volume) at
  // scene time 0 with no sample tables: a Whitted scene (area lights and glossy reflections abort).
  // Thread-safe; counts rays into *stats when given.
  glm::dvec3 radiance(const Ray& ray, const TraceOptions& options, Stats* stats = nullptr) const;
  // The same for camera sample `sample`: its tables, pixel, sample index and time.
  glm::dvec3 radiance(const Ray& ray, const TraceOptions& options, const SampleContext& sample,
                      Stats* stats = nullptr) const;

  const World& world() const { return world_; }

 private:
  // A ray spawned from a surface ignores hits closer than epsilon (docs/whitted.md, "Robust
  // offsets": 1e-9 (1 + |p|)) and, when it leaves a triangle, that triangle entirely: a ray that
  // starts on a plane cannot meet it again at t > 0 (only rounding can make it seem to).
  struct Exclusion {
    uint32_t primRef = gpu::INVALID_INDEX;
    double tMin = 0.0;
  };
  // Whether a hit at bary on primitive `index` of `kind` is no hit: a triangle whose glTF alpha
  // mask cuts it away there (alpha_mask.h).
  bool cutAway(const OracleKind& kind, uint32_t index, glm::dvec2 bary) const;
  Hit closestHitExcluding(const Ray& ray, const Exclusion& ex, double tMax, double time) const;
  bool occludedExcluding(const Ray& ray, const Exclusion& ex, double tMax, double time) const;
  // `path`: the distance from the camera to ray's origin along the ray tree (ray cones).
  glm::dvec3 trace(const Ray& ray, uint32_t depth, const glm::dvec3& throughput,
                   const glm::dvec3& sigma, const Exclusion& ex, const TraceOptions& options,
                   const SampleContext& sample, Stats& stats, double path = 0.0,
                   uint32_t medium = gpu::MEDIUM_GLOBAL) const;  // medium: shared/media.h
  // Step 4 of whitted.md for every light; area lights with one sample each at `bounce`.
  glm::dvec3 directLight(const glm::dvec3& p, const glm::dvec3& n, const glm::dvec3& nFace,
                         const glm::dvec3& view, const Material& m, const Exclusion& ex,
                         uint32_t bounce, const SampleContext& sample, Stats& stats) const;

  World world_;
  std::vector<Material> materials_;
  std::vector<Light> lights_;
  glm::dvec3 background_;
  glm::dvec3 ambient_;
  std::vector<gpu::MaterialDispersion> dispersion_;  // Scene::dispersion (docs/spectral.md)
  Environment environment_;  // ENV_NONE: misses see background_
  bool skyHiddenFromCamera_;  // camera rays that miss see background_ (EnvironmentDesc)
  TextureGpuData textures_;  // the scene's texels and material slots (empty without textures)
  OracleMedia media_;        // participating media (docs/media.md); inactive without
};

}  // namespace curtain::oracle
