// Ray batches through an Embree scene on the caller's threads: one ray at a time
// (rtcIntersect1 / rtcOccluded1) or in 8- and 16-wide packets (rtcIntersect8/16, rtcOccluded8/16),
// with the same TestRay/TestHit records as Curtain's RayBatchTracer so results compare directly.
#pragma once

#include <vector>

#include <glm/glm.hpp>

#include "embree_scene.h"

namespace curtain::embree {

enum class Query { ClosestHit, AnyHit };

struct BatchOptions {
  unsigned threads = 2;   // std::threads pulling chunks of rays from a shared counter
  unsigned packet = 1;    // 1, 8 or 16 rays per Embree call
  bool coherent = false;  // RTC_INTERSECT_CONTEXT_FLAG_COHERENT (camera rays in row order)
};

// Traces every ray; returns the wall time in seconds of the tracing alone (threads started and
// joined inside). Closest hit: t, primRef (INVALID_INDEX on a miss), u, v as Curtain's barycentrics
// of v1 and v2. Any hit: primRef 1 when occluded, else 0. `normals`, when given, receives Embree's
// geometric normal (unnormalised) of each closest hit.
double traceBatch(const Scene& scene, const std::vector<gpu::TestRay>& rays, Query query,
                  const BatchOptions& options, std::vector<gpu::TestHit>& hits,
                  std::vector<glm::vec3>* normals = nullptr);

}  // namespace curtain::embree
