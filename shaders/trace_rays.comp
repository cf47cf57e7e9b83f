#version 460
#extension GL_GOOGLE_include_directive : require
// Ray batches through the renderer's own BVH traversal (lib/bvh.glsl) in closest-hit (TRACE_MODE
// 0) or any-hit (TRACE_MODE 1) form: host/render/ray_batch_tracer.h runs it for the GPU tests
// (against the CPU oracle and Embree) and tools/bench_trace (against Embree).
#include "lib/common.glsl"
#include "lib/bvh.glsl"

layout(local_size_x = LINEAR_GROUP_SIZE) in;
// Closest hit (0) or any hit (1), a specialisation constant and not a push constant: on lavapipe
// an `if` is a lane mask, not a branch, so a kernel holding both forms runs one (masked, empty)
// round of the other form's loops for every ray. One pipeline per form (bench/results.md has the
// measurement).
layout(constant_id = 2) const uint TRACE_MODE = 0u;
layout(push_constant) uniform TraceRaysBlock { TraceRaysPush params; };
// TestRay as two RGBA32UI texels, (origin, tMin) and (direction, tMax): on lavapipe a texel fetch
// is branch-free, a storage-buffer load a loop over the SIMD lanes (lib/scene_buffers.glsl).
layout(binding = BINDING_TEST_RAYS) uniform usamplerBuffer rayTexels;
layout(scalar, binding = BINDING_TEST_HITS) writeonly buffer HitBuffer { TestHit hits[]; };

void main() {
  uint i = gl_GlobalInvocationID.x;
  if (i >= params.rayCount) return;
  vec4 a = uintBitsToFloat(texelFetch(rayTexels, int(2u * i)));
  vec4 b = uintBitsToFloat(texelFetch(rayTexels, int(2u * i + 1u)));
  TestRay r = TestRay(a.xyz, a.w, b.xyz, b.w);
  if (TRACE_MODE == 0u) {
    Hit h = closestHit(r.origin, r.direction, r.tMax, stillTime());
    hits[i] = TestHit(h.t, h.primRef, h.b1, h.b2);
  } else {
    bool occluded = anyHit(r.origin, r.direction, r.tMax, stillTime());
    hits[i] = TestHit(0.0, occluded ? 1u : 0u, 0.0, 0.0);
  }
}
