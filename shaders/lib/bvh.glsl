// BVH traversal with explicit fixed-size stacks (no recursion), in closest-hit and any-hit forms,
// over the 4-wide tree collapsed from the binary SAH build (core/bvh_wide.h): the loops are
// lib/bvh_walk.glsl's, the nodes lib/bvh_nodes.glsl's. The host guarantees the deepest path's
// stack entries fit BVH_STACK_SIZE, in each level of a two-level tree (docs/instancing.md).
//
// Nodes (WideBvhNode, shared/gpu_types.h): a wide node is 7 RGBA32UI texels, one coordinate of its
// four child boxes per texel and then the four child words, so one descent step tests four boxes
// with vec4 arithmetic and the ray carries and stacks child words, never reading a node twice. The
// wide tree has about a third as many levels as the binary one, which on lavapipe means fewer loop
// rounds that the slowest lane decides.
#ifndef CURTAIN_LIB_BVH_GLSL
#define CURTAIN_LIB_BVH_GLSL
#include "lib/bvh_nodes.glsl"
#include "lib/primitives.glsl"

// The world level: every primitive kind, instances descending into their meshes' trees.
#define WALK_CLOSEST closestHitInWorld
#define WALK_ANY anyHitInWorld
#define WALK_TEST_CLOSEST(ref) intersectPrimitive(org, dir, shear, ref, hit.t, rt, hit)
#define WALK_TEST_ANY(ref) occludesPrimitive(org, dir, shear, ref, tMax, rt)
#include "lib/bvh_walk.glsl"

Hit closestHit(vec3 org, vec3 dir, float tMax, RayTime rt) {
  return closestHitInWorld(org, dir, 0u, Hit(tMax, INVALID_INDEX, 0.0, 0.0, INVALID_INDEX), rt);
}

bool anyHit(vec3 org, vec3 dir, float tMax, RayTime rt) {
  return anyHitInWorld(org, dir, 0u, tMax, rt);
}
#endif
