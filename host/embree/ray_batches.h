// The benchmark's ray batches, made on the host once per scene: camera rays, shadow rays from the
// camera rays' hits to every light the surface faces (finite tMax), mirror reflections at those
// hits, and uniformly random rays inside the scene bounds. The hits that seed shadow and
// reflection rays come from Embree, so neither tracer under test chooses its own rays.
#pragma once

#include <string>
#include <vector>

#include "core/scene.h"
#include "embree_scene.h"

namespace curtain::embree {

enum class RayKind { Primary, Shadow, Secondary, Random };
const char* rayKindName(RayKind kind);  // "primary", "shadow", "secondary", "random"
bool parseRayKind(const std::string& name, RayKind& kind);

// The order of a batch's camera rays (and so of the shadow and reflection rays made from their
// hits). Tiled: 8x8 pixel tiles in row order, Morton order inside a tile, so that 8 consecutive
// rays (one lavapipe SIMD group) cover a 4x2 pixel block. Rows: scanline order.
enum class CameraOrder { Tiled, Rows };
// The order of shadow rays. ByLight: every ray to light 0, then to light 1, ...: the order in
// which the renderer's SIMD lanes trace them (each invocation loops over the lights, so a group
// traces one light at a time for neighbouring pixels). ByPixel: each hit's rays together, so that
// neighbouring lanes aim at different lights.
enum class ShadowOrder { ByLight, ByPixel };

struct RayBatchOptions {
  uint32_t width = 960, height = 540;  // camera rays: one through each pixel centre
  uint32_t randomCount = 0;            // random rays; 0: width * height
  uint32_t seed = 1;
  CameraOrder cameraOrder = CameraOrder::Tiled;
  ShadowOrder shadowOrder = ShadowOrder::ByLight;
};

// An Error when the scene's camera is not a pinhole (the only projection the batches support).
Result<std::vector<gpu::TestRay>> makeRayBatch(const curtain::Scene& scene, const Scene& embreeScene,
                                               RayKind kind, const RayBatchOptions& options);

// Wächter & Binder, "A Fast and Robust Method for Avoiding Self-Intersection" (Ray Tracing Gems
// ch. 6): p moved along unit n by a fixed number of float ulps, or by 2^-16 near zero. The batches'
// own rule, for their secondary and shadow origins only; the renderer and the oracle offset by the
// hit point's error bound instead (shaders/lib/offset.glsl, pbrt-v4's OffsetRayOrigin).
glm::vec3 offsetOriginByFixedUlps(glm::vec3 p, glm::vec3 n);

}  // namespace curtain::embree
