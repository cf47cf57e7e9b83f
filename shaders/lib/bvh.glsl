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
//
// Memory traffic (issue 7): a node is read as its two texels (lib/scene_buffers.glsl), both
// children's texels are read together, and the ray carries and stacks a child's packed
// (leftOrFirst, primCount) instead of its index, so that descending and popping read no node a
// second time: 4 texel fetches per interior step instead of 6 loads.
#ifndef CURTAIN_LIB_BVH_GLSL
#define CURTAIN_LIB_BVH_GLSL
#include "lib/scene_buffers.glsl"
#include "lib/intersect.glsl"
#include "lib/primitives.glsl"

// A node's (leftOrFirst, primCount) in one word: primCount <= BVH_MAX_LEAF_SIZE < 16 in the top 4
// bits, leftOrFirst below (the host refuses trees whose indices need more: host/core/bvh.cpp).
// A packed value with count 0 is an interior node whose children are nodes first, first + 1.
uint packedNode(uvec4 lo, uvec4 hi) { return lo.w | (hi.w << BVH_PACKED_COUNT_SHIFT); }
uint packedCount(uint packed) { return packed >> BVH_PACKED_COUNT_SHIFT; }
uint packedFirst(uint packed) { return packed & BVH_PACKED_FIRST_MASK; }

// The entry distance into the box of the node whose texels are lo, hi (INFINITY: missed).
float nodeEntry(SlabRay slab, uvec4 lo, uvec4 hi, float tMax) {
  return slabEntry(slab, uintBitsToFloat(lo.xyz), uintBitsToFloat(hi.xyz), tMax);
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
  uvec4 rootLo = nodeTexelLo(0u), rootHi = nodeTexelHi(0u);
  if (nodeEntry(slab, rootLo, rootHi, hit.t) == INFINITY) return hit;
  uint stackNode[BVH_STACK_SIZE];  // packed nodes
  float stackDist[BVH_STACK_SIZE];
  uint sp = 0u;
  uint packed = packedNode(rootLo, rootHi);
  while (true) {
    while (packedCount(packed) == 0u) {
      uvec4 aLo = nodeTexelLo(packed), aHi = nodeTexelHi(packed);
      uvec4 bLo = nodeTexelLo(packed + 1u), bHi = nodeTexelHi(packed + 1u);
      float dA = nodeEntry(slab, aLo, aHi, hit.t);
      float dB = nodeEntry(slab, bLo, bHi, hit.t);
      uint pA = packedNode(aLo, aHi), pB = packedNode(bLo, bHi);
      // Nearer entry first; on a tie the left child.
      bool swap = dB < dA;
      float dNear = swap ? dB : dA, dFar = swap ? dA : dB;
      // Neither child: leave the descent, the pop below serves both cases.
      if (dNear == INFINITY) break;
      if (dFar != INFINITY) {
        stackNode[sp] = swap ? pA : pB;
        stackDist[sp] = dFar;
        ++sp;
      }
      packed = swap ? pB : pA;
    }
    uint first = packedFirst(packed), count = packedCount(packed);
    for (uint i = 0u; i < count; ++i) intersectPrimitive(org, dir, shear, primRefAt(first + i), hit.t, hit);
    bool found;
    BVH_POP_CLOSER(hit.t, packed, found)
    if (!found) break;
  }
  return hit;
}

// True when anything lies on the ray within (0, tMax): stops at the first hit. Children are
// visited left first (nearer-first measured 0.91x for any hit: bench/results.md).
bool anyHit(vec3 org, vec3 dir, float tMax) {
  SlabRay slab = slabRay(org, dir);
  TriangleShear shear = triangleShear(dir);
  uvec4 rootLo = nodeTexelLo(0u), rootHi = nodeTexelHi(0u);
  if (nodeEntry(slab, rootLo, rootHi, tMax) == INFINITY) return false;
  uint stackNode[BVH_STACK_SIZE];  // packed nodes
  uint sp = 0u;
  uint packed = packedNode(rootLo, rootHi);
  Hit scratch;
  while (true) {
    while (packedCount(packed) == 0u) {
      uvec4 aLo = nodeTexelLo(packed), aHi = nodeTexelHi(packed);
      uvec4 bLo = nodeTexelLo(packed + 1u), bHi = nodeTexelHi(packed + 1u);
      bool hitA = nodeEntry(slab, aLo, aHi, tMax) != INFINITY;
      bool hitB = nodeEntry(slab, bLo, bHi, tMax) != INFINITY;
      if (hitA || hitB) {
        if (hitA && hitB) stackNode[sp++] = packedNode(bLo, bHi);
        packed = hitA ? packedNode(aLo, aHi) : packedNode(bLo, bHi);
      } else {
        if (sp == 0u) return false;
        packed = stackNode[--sp];
      }
    }
    uint first = packedFirst(packed), count = packedCount(packed);
    for (uint i = 0u; i < count; ++i) {
      if (intersectPrimitive(org, dir, shear, primRefAt(first + i), tMax, scratch)) return true;
    }
    if (sp == 0u) break;
    packed = stackNode[--sp];
  }
  return false;
}

#ifdef BVH_TRAVERSAL_VARIANTS
// The two children of an interior node (first, first + 1), nearer entry first: their indices and
// entry distances within (0, t] (INFINITY: missed).
void orderedChildren(SlabRay slab, uint first, float t, out uint near, out uint far, out float dNear,
                     out float dFar) {
  near = first;
  far = first + 1u;
  BvhNode a = nodeAt(near), b = nodeAt(far);
  dNear = slabEntry(slab, a.boundsMin, a.boundsMax, t);
  dFar = slabEntry(slab, b.boundsMin, b.boundsMax, t);
  if (dFar < dNear) {
    uint tn = near; near = far; far = tn;
    float td = dNear; dNear = dFar; dFar = td;
  }
}

// The previous form (node indices on the stack, each node's leftOrFirst and primCount read again
// when it is entered), kept as trace_rays.comp's TRAVERSAL_VARIANT 1 so tools/bench_trace
// --variants 2 can A/B future changes against it in one process.
Hit closestHitNodeIndices(vec3 org, vec3 dir, float tMax) {
  Hit hit = Hit(tMax, INVALID_INDEX, 0.0, 0.0);
  SlabRay slab = slabRay(org, dir);
  TriangleShear shear = triangleShear(dir);
  BvhNode root = nodeAt(0u);
  if (slabEntry(slab, root.boundsMin, root.boundsMax, hit.t) == INFINITY) return hit;
  uint stackNode[BVH_STACK_SIZE];
  float stackDist[BVH_STACK_SIZE];
  uint sp = 0u;
  uint nodeIndex = 0u;
  uint first = root.leftOrFirst, count = root.primCount;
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
        bool found;
        BVH_POP_CLOSER(hit.t, nodeIndex, found)
        if (!found) return hit;
      }
      BvhNode node = nodeAt(nodeIndex);
      first = node.leftOrFirst;
      count = node.primCount;
    }
    for (uint i = 0u; i < count; ++i) intersectPrimitive(org, dir, shear, primRefAt(first + i), hit.t, hit);
    bool found;
    BVH_POP_CLOSER(hit.t, nodeIndex, found)
    if (!found) break;
    BvhNode node = nodeAt(nodeIndex);
    first = node.leftOrFirst;
    count = node.primCount;
  }
  return hit;
}

bool anyHitNodeIndices(vec3 org, vec3 dir, float tMax) {
  SlabRay slab = slabRay(org, dir);
  TriangleShear shear = triangleShear(dir);
  BvhNode root = nodeAt(0u);
  if (slabEntry(slab, root.boundsMin, root.boundsMax, tMax) == INFINITY) return false;
  uint stackNode[BVH_STACK_SIZE];
  uint sp = 0u;
  uint nodeIndex = 0u;
  uint first = root.leftOrFirst, count = root.primCount;
  Hit scratch;
  while (true) {
    while (count == 0u) {
      BvhNode left = nodeAt(first), right = nodeAt(first + 1u);
      bool hitLeft = slabEntry(slab, left.boundsMin, left.boundsMax, tMax) != INFINITY;
      bool hitRight = slabEntry(slab, right.boundsMin, right.boundsMax, tMax) != INFINITY;
      if (hitLeft || hitRight) {
        if (hitLeft && hitRight) stackNode[sp++] = first + 1u;
        nodeIndex = hitLeft ? first : first + 1u;
      } else {
        if (sp == 0u) return false;
        nodeIndex = stackNode[--sp];
      }
      BvhNode node = nodeAt(nodeIndex);
      first = node.leftOrFirst;
      count = node.primCount;
    }
    for (uint i = 0u; i < count; ++i) {
      if (intersectPrimitive(org, dir, shear, primRefAt(first + i), tMax, scratch)) return true;
    }
    if (sp == 0u) break;
    nodeIndex = stackNode[--sp];
    BvhNode node = nodeAt(nodeIndex);
    first = node.leftOrFirst;
    count = node.primCount;
  }
  return false;
}
#endif  // BVH_TRAVERSAL_VARIANTS
#endif
