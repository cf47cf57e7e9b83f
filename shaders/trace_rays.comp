#version 460
#extension GL_GOOGLE_include_directive : require
// Ray batches through the renderer's own BVH traversal (lib/bvh.glsl)
// in closest-hit (mode 0) or any-hit (mode 1) form: host/render/ray_batch_tracer.h runs it for the
// GPU tests (against the CPU oracle and Embree) and tools/bench_trace (against Embree).
#include "lib/common.glsl"
#define BVH_TRAVERSAL_VARIANTS 1
#include "lib/bvh.glsl"

layout(local_size_x = LINEAR_GROUP_SIZE) in;
// Which traversal form (A/B measurement in tools/bench_trace --variants): 0 is lib/bvh.glsl's,
// 1 its previous form (node indices on the stack, read as whole nodes).
layout(constant_id = 2) const uint TRAVERSAL_VARIANT = 0u;
layout(push_constant) uniform Params { uint rayCount; uint mode; } params;
layout(scalar, binding = BINDING_TEST_RAYS) readonly buffer RayBuffer { TestRay rays[]; };
layout(scalar, binding = BINDING_TEST_HITS) writeonly buffer HitBuffer { TestHit hits[]; };

void main() {
  uint i = gl_GlobalInvocationID.x;
  if (i >= params.rayCount) return;
  TestRay r = rays[i];
  if (params.mode == 0u) {
    Hit h = TRAVERSAL_VARIANT == 1u ? closestHitNodeIndices(r.origin, r.direction, r.tMax)
                                    : closestHit(r.origin, r.direction, r.tMax);
    hits[i] = TestHit(h.t, h.primRef, h.b1, h.b2);
  } else {
    bool occluded = TRAVERSAL_VARIANT == 1u ? anyHitNodeIndices(r.origin, r.direction, r.tMax)
                                            : anyHit(r.origin, r.direction, r.tMax);
    hits[i] = TestHit(0.0, occluded ? 1u : 0u, 0.0, 0.0);
  }
}
