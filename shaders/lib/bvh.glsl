// BVH traversal with an explicit fixed-size stack (no recursion), in closest-hit and any-hit
// forms. The host guarantees the tree depth fits BVH_STACK_SIZE (host/core/bvh.cpp).
//
// Both use the "while-while" loop of Aila & Laine 2009 ("Understanding the Efficiency of Ray
// Traversal on GPUs"): an inner loop descends through interior nodes until the ray holds a leaf
// (or nothing is left), then the leaf's primitives are intersected. On lavapipe each invocation is
// a SIMD lane, and a single loop with a leaf-or-interior branch runs both sides, masked, whenever
// the lanes disagree; with the nested loops the lanes at interior nodes keep descending together
// and, most likely, the primitive tests run with more lanes active. Measured against the single
// loop on lavapipe: 1.11-1.21x (geometric mean over 16 rows, five rounds; bench/results.md).
#ifndef CURTAIN_LIB_BVH_GLSL
#define CURTAIN_LIB_BVH_GLSL
#include "lib/scene_buffers.glsl"
#include "lib/intersect.glsl"
#include "lib/primitives.glsl"

// The two children of an interior node (first, first + 1), nearer entry first: their indices and
// entry distances within (0, t] (INFINITY: missed).
void orderedChildren(SlabRay slab, uint first, float t, out uint near, out uint far, out float dNear,
                     out float dFar) {
  near = first;
  far = first + 1u;
  dNear = slabEntry(slab, nodes[near].boundsMin, nodes[near].boundsMax, t);
  dFar = slabEntry(slab, nodes[far].boundsMin, nodes[far].boundsMax, t);
  if (dFar < dNear) {
    uint tn = near; near = far; far = tn;
    float td = dNear; dNear = dFar; dFar = td;
  }
}

// Pops the next subtree that can still hold a hit closer than T into NODE (FOUND false when none
// is left), from the closest-hit stacks stackNode/stackDist and their depth sp. A macro, not a
// function: GLSL passes arrays by copy.
#define BVH_POP_CLOSER(T, NODE, FOUND) \
  FOUND = false; \
  while (sp > 0u && !FOUND) { \
    --sp; \
    if (stackDist[sp] <= (T)) { \
      NODE = stackNode[sp]; \
      FOUND = true; \
    } \
  }

Hit closestHit(vec3 org, vec3 dir, float tMax) {
  Hit hit = Hit(tMax, INVALID_INDEX, 0.0, 0.0);
  SlabRay slab = slabRay(org, dir);
  TriangleShear shear = triangleShear(dir);
  if (slabEntry(slab, nodes[0].boundsMin, nodes[0].boundsMax, hit.t) == INFINITY) return hit;
  uint stackNode[BVH_STACK_SIZE];
  float stackDist[BVH_STACK_SIZE];
  uint sp = 0u;
  uint nodeIndex = 0u;
  // The current node's leaf range (count 0: an interior node, first its left child).
  uint first = nodes[0].leftOrFirst, count = nodes[0].primCount;
  while (true) {
    while (count == 0u) {
      uint near, far;
      float dNear, dFar;
      orderedChildren(slab, first, hit.t, near, far, dNear, dFar);
      if (dNear != INFINITY) {
        if (dFar != INFINITY) {
          stackNode[sp] = far;
          stackDist[sp] = dFar;
          ++sp;
        }
        nodeIndex = near;
      } else {
        // Neither child: pop the next subtree that can still hold a closer hit.
        bool found;
        BVH_POP_CLOSER(hit.t, nodeIndex, found)
        if (!found) return hit;
      }
      first = nodes[nodeIndex].leftOrFirst;
      count = nodes[nodeIndex].primCount;
    }
    for (uint i = 0u; i < count; ++i) intersectPrimitive(org, dir, shear, primRefs[first + i], hit.t, hit);
    bool found;
    BVH_POP_CLOSER(hit.t, nodeIndex, found)
    if (!found) break;
    first = nodes[nodeIndex].leftOrFirst;
    count = nodes[nodeIndex].primCount;
  }
  return hit;
}

// True when anything lies on the ray within (0, tMax): stops at the first hit.
bool anyHit(vec3 org, vec3 dir, float tMax) {
  SlabRay slab = slabRay(org, dir);
  TriangleShear shear = triangleShear(dir);
  if (slabEntry(slab, nodes[0].boundsMin, nodes[0].boundsMax, tMax) == INFINITY) return false;
  uint stackNode[BVH_STACK_SIZE];
  uint sp = 0u;
  uint nodeIndex = 0u;
  uint first = nodes[0].leftOrFirst, count = nodes[0].primCount;
  Hit scratch;
  while (true) {
    while (count == 0u) {
      uint left = first, right = left + 1u;
      bool hitLeft = slabEntry(slab, nodes[left].boundsMin, nodes[left].boundsMax, tMax) != INFINITY;
      bool hitRight = slabEntry(slab, nodes[right].boundsMin, nodes[right].boundsMax, tMax) != INFINITY;
      if (hitLeft || hitRight) {
        if (hitLeft && hitRight) stackNode[sp++] = right;
        nodeIndex = hitLeft ? left : right;
      } else {
        if (sp == 0u) return false;
        nodeIndex = stackNode[--sp];
      }
      first = nodes[nodeIndex].leftOrFirst;
      count = nodes[nodeIndex].primCount;
    }
    for (uint i = 0u; i < count; ++i) {
      if (intersectPrimitive(org, dir, shear, primRefs[first + i], tMax, scratch)) return true;
    }
    if (sp == 0u) break;
    nodeIndex = stackNode[--sp];
    first = nodes[nodeIndex].leftOrFirst;
    count = nodes[nodeIndex].primCount;
  }
  return false;
}

#ifdef BVH_TRAVERSAL_VARIANTS
// The previous single-loop form (one iteration per node, leaf or interior), kept as
// trace_rays.comp's TRAVERSAL_VARIANT 1 so tools/bench_trace --variants 2 can A/B future changes
// against both forms in one process.
Hit closestHitSingleLoop(vec3 org, vec3 dir, float tMax) {
  Hit hit = Hit(tMax, INVALID_INDEX, 0.0, 0.0);
  SlabRay slab = slabRay(org, dir);
  TriangleShear shear = triangleShear(dir);
  if (slabEntry(slab, nodes[0].boundsMin, nodes[0].boundsMax, hit.t) == INFINITY) return hit;
  uint stackNode[BVH_STACK_SIZE];
  float stackDist[BVH_STACK_SIZE];
  uint sp = 0u;
  uint nodeIndex = 0u;
  while (true) {
    BvhNode node = nodes[nodeIndex];
    if (node.primCount > 0u) {
      for (uint i = 0u; i < node.primCount; ++i) {
        intersectPrimitive(org, dir, shear, primRefs[node.leftOrFirst + i], hit.t, hit);
      }
    } else {
      uint near, far;
      float dNear, dFar;
      orderedChildren(slab, node.leftOrFirst, hit.t, near, far, dNear, dFar);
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
    bool found;
    BVH_POP_CLOSER(hit.t, nodeIndex, found)
    if (!found) break;
  }
  return hit;
}

bool anyHitSingleLoop(vec3 org, vec3 dir, float tMax) {
  SlabRay slab = slabRay(org, dir);
  TriangleShear shear = triangleShear(dir);
  if (slabEntry(slab, nodes[0].boundsMin, nodes[0].boundsMax, tMax) == INFINITY) return false;
  uint stackNode[BVH_STACK_SIZE];
  uint sp = 0u;
  uint nodeIndex = 0u;
  Hit scratch;
  while (true) {
    BvhNode node = nodes[nodeIndex];
    if (node.primCount > 0u) {
      for (uint i = 0u; i < node.primCount; ++i) {
        if (intersectPrimitive(org, dir, shear, primRefs[node.leftOrFirst + i], tMax, scratch)) return true;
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
#endif  // BVH_TRAVERSAL_VARIANTS
#endif
