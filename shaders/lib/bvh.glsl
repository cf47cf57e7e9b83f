// BVH traversal with an explicit fixed-size stack (no recursion), in closest-hit and any-hit
// forms. The host guarantees the tree depth fits BVH_STACK_SIZE (host/core/bvh.cpp).
#ifndef CURTAIN_LIB_BVH_GLSL
#define CURTAIN_LIB_BVH_GLSL
#include "lib/scene_buffers.glsl"
#include "lib/intersect.glsl"
#include "lib/primitives.glsl"


Hit closestHit(vec3 org, vec3 dir, float tMax) {
  Hit hit = Hit(tMax, INVALID_INDEX, 0.0, 0.0);
  SlabRay slab = slabRay(org, dir);
  if (slabEntry(slab, nodes[0].boundsMin, nodes[0].boundsMax, hit.t) == INFINITY) return hit;
  uint stackNode[BVH_STACK_SIZE];
  float stackDist[BVH_STACK_SIZE];
  uint sp = 0u;
  uint nodeIndex = 0u;
  while (true) {
    BvhNode node = nodes[nodeIndex];
    if (node.primCount > 0u) {
      for (uint i = 0u; i < node.primCount; ++i) {
        intersectPrimitive(org, dir, primRefs[node.leftOrFirst + i], hit.t, hit);
      }
    } else {
      uint near = node.leftOrFirst, far = near + 1u;
      float dNear = slabEntry(slab, nodes[near].boundsMin, nodes[near].boundsMax, hit.t);
      float dFar = slabEntry(slab, nodes[far].boundsMin, nodes[far].boundsMax, hit.t);
      if (dFar < dNear) {
        uint tn = near; near = far; far = tn;
        float td = dNear; dNear = dFar; dFar = td;
      }
      if (dNear != INFINITY) {
        if (dFar != INFINITY) {
          stackNode[sp] = far;
          stackDist[sp] = dFar;
          ++sp;
        }
        nodeIndex = near;
        continue;
      }
    }
    // Pop the next subtree that can still hold a closer hit.
    bool found = false;
    while (sp > 0u && !found) {
      --sp;
      if (stackDist[sp] <= hit.t) {
        nodeIndex = stackNode[sp];
        found = true;
      }
    }
    if (!found) break;
  }
  return hit;
}

// True when anything lies on the ray within (0, tMax): stops at the first hit.
bool anyHit(vec3 org, vec3 dir, float tMax) {
  SlabRay slab = slabRay(org, dir);
  if (slabEntry(slab, nodes[0].boundsMin, nodes[0].boundsMax, tMax) == INFINITY) return false;
  uint stackNode[BVH_STACK_SIZE];
  uint sp = 0u;
  uint nodeIndex = 0u;
  Hit scratch;
  while (true) {
    BvhNode node = nodes[nodeIndex];
    if (node.primCount > 0u) {
      for (uint i = 0u; i < node.primCount; ++i) {
        if (intersectPrimitive(org, dir, primRefs[node.leftOrFirst + i], tMax, scratch)) return true;
      }
    } else {
      uint left = node.leftOrFirst, right = left + 1u;
      bool hitLeft = slabEntry(slab, nodes[left].boundsMin, nodes[left].boundsMax, tMax) != INFINITY;
      bool hitRight = slabEntry(slab, nodes[right].boundsMin, nodes[right].boundsMax, tMax) != INFINITY;
      if (hitLeft || hitRight) {
        if (hitLeft && hitRight) stackNode[sp++] = right;
        nodeIndex = hitLeft ? left : right;
        continue;
      }
    }
    if (sp == 0u) break;
    nodeIndex = stackNode[--sp];
  }
  return false;
}
#endif
