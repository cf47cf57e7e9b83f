// BVH traversal with an explicit fixed-size stack (no recursion), in closest-hit and any-hit
// forms, over the 4-wide tree collapsed from the binary SAH build (core/bvh_wide.h). The host
// guarantees the deepest path's stack entries fit BVH_STACK_SIZE.
//
// Both use the "while-while" loop of Aila & Laine 2009 ("Understanding the Efficiency of Ray
// Traversal on GPUs"): an inner loop descends through interior nodes until the ray holds a leaf
// (or nothing is left), then the leaf's primitives are intersected. On lavapipe each invocation is
// a SIMD lane, and a single loop with a leaf-or-interior branch runs both sides, masked, whenever
// the lanes disagree; with the nested loops the lanes at interior nodes keep descending together.
// The measurements behind this and the node layout are in bench/results.md.
//
// Nodes (WideBvhNode, shared/gpu_types.h): a wide node is 7 RGBA32UI texels, one coordinate of its four child boxes per texel and
// then the four child words, so one descent step tests four boxes with vec4 arithmetic and the ray
// carries and stacks child words, never reading a node twice. The wide tree has about a third as
// many levels as the binary one, which on lavapipe means fewer loop rounds that the slowest lane
// decides.
#ifndef CURTAIN_LIB_BVH_GLSL
#define CURTAIN_LIB_BVH_GLSL
#include "lib/scene_buffers.glsl"
#include "lib/ray_box.glsl"
#include "lib/primitives.glsl"

// A child word (core/bvh_wide.h): an interior child's wide node index (count 0), or a leaf's
// primCount <= BVH_MAX_LEAF_SIZE < 16 in the top 4 bits over its first primitive reference.
uint packedCount(uint packed) { return packed >> BVH_PACKED_COUNT_SHIFT; }
uint packedFirst(uint packed) { return packed & BVH_PACKED_FIRST_MASK; }

// The entry distances into the four child boxes of wide node n within (0, tMax] (INFINITY:
// missed or an empty slot), and the children's words. The six box texels hold one coordinate of
// all four boxes each, so the four slab tests run as vec4 operations.
void wideChildren(SlabRay slab, uint n, float tMax, out vec4 d, out uvec4 word) {
  int base = int(WIDE_NODE_TEXELS * n);  // the members of WideBvhNode in order
  vec4 minX = uintBitsToFloat(texelFetch(nodeTexels, base));
  vec4 minY = uintBitsToFloat(texelFetch(nodeTexels, base + 1));
  vec4 minZ = uintBitsToFloat(texelFetch(nodeTexels, base + 2));
  vec4 maxX = uintBitsToFloat(texelFetch(nodeTexels, base + 3));
  vec4 maxY = uintBitsToFloat(texelFetch(nodeTexels, base + 4));
  vec4 maxZ = uintBitsToFloat(texelFetch(nodeTexels, base + 5));
  word = texelFetch(nodeTexels, base + 6);
  // slabInterval (lib/ray_box.glsl) on four boxes at once, term for term (precise as there).
  precise vec4 t0x = (minX - slab.orgMin.x) * slab.invDir.x, t1x = (maxX - slab.orgMax.x) * slab.invDir.x;
  precise vec4 t0y = (minY - slab.orgMin.y) * slab.invDir.y, t1y = (maxY - slab.orgMax.y) * slab.invDir.y;
  precise vec4 t0z = (minZ - slab.orgMin.z) * slab.invDir.z, t1z = (maxZ - slab.orgMax.z) * slab.invDir.z;
  vec4 tNear = maxOrdered(maxOrdered(minOrdered(t0x, t1x), minOrdered(t0y, t1y)),
                          maxOrdered(minOrdered(t0z, t1z), vec4(1.17549435e-38)));
  vec4 tFar = minOrdered(minOrdered(maxOrdered(t0x, t1x), maxOrdered(t0y, t1y)),
                         minOrdered(maxOrdered(t0z, t1z), vec4(tMax))) * 1.00000024;
  uvec4 hitBox = uvec4(lessThanEqual(tNear, tFar)) & uvec4(notEqual(word, uvec4(BVH_WIDE_EMPTY)));
  d = mix(vec4(INFINITY), tNear, bvec4(hitBox));
}

// Compare-exchange of child slots I < J by entry distance (a sorting network's step).
#define BVH_WIDE_ORDER(I, J) \
  { \
    bool s = d[J] < d[I]; \
    float dI = s ? d[J] : d[I], dJ = s ? d[I] : d[J]; \
    uint wI = s ? word[J] : word[I], wJ = s ? word[I] : word[J]; \
    d[I] = dI; d[J] = dJ; word[I] = wI; word[J] = wJ; \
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

Hit closestHit(vec3 org, vec3 dir, float tMax, RayTime rt) {
  Hit hit = Hit(tMax, INVALID_INDEX, 0.0, 0.0);
  SlabRay slab = slabRay(org, dir);
  TriangleShear shear = triangleShear(dir);
  uint stackNode[BVH_STACK_SIZE];  // child words
  float stackDist[BVH_STACK_SIZE];
  uint sp = 0u;
  uint packed = 0u;  // the root
  while (true) {
    while (packedCount(packed) == 0u) {
      vec4 d;
      uvec4 word;
      wideChildren(slab, packed, hit.t, d, word);
      // Nearest first (misses, at INFINITY, last); equal distances in the order the network gives.
      BVH_WIDE_ORDER(0, 1) BVH_WIDE_ORDER(2, 3) BVH_WIDE_ORDER(0, 2) BVH_WIDE_ORDER(1, 3)
      BVH_WIDE_ORDER(1, 2)
      // No child hit: leave the descent, the pop below serves both cases.
      if (d.x == INFINITY) break;
      if (d.w != INFINITY) { stackNode[sp] = word.w; stackDist[sp] = d.w; ++sp; }
      if (d.z != INFINITY) { stackNode[sp] = word.z; stackDist[sp] = d.z; ++sp; }
      if (d.y != INFINITY) { stackNode[sp] = word.y; stackDist[sp] = d.y; ++sp; }
      packed = word.x;
    }
    uint first = packedFirst(packed), count = packedCount(packed);
    for (uint i = 0u; i < count; ++i) intersectPrimitive(org, dir, shear, primRefAt(first + i), hit.t, rt, hit);
    bool found;
    BVH_POP_CLOSER(hit.t, packed, found)
    if (!found) break;
  }
  return hit;
}

// True when anything lies on the ray within (0, tMax): stops at the first hit. Children are
// visited in slot order, which the host sets by each subtree's chance of stopping a ray per unit of
// its cost (Ize & Hansen 2011's RTSAH order, core/bvh.h occlusionPriority); bench/results.md
// compares it with left-to-right and nearer-first orders.
bool anyHit(vec3 org, vec3 dir, float tMax, RayTime rt) {
  SlabRay slab = slabRay(org, dir);
  TriangleShear shear = triangleShear(dir);
  uint stackNode[BVH_STACK_SIZE];  // child words
  uint sp = 0u;
  uint packed = 0u;  // the root
  Hit scratch;
  while (true) {
    while (packedCount(packed) == 0u) {
      vec4 d;
      uvec4 word;
      wideChildren(slab, packed, tMax, d, word);
      // The lowest slot hit is entered, the others are pushed, higher slots first. Slot 0 is
      // never pushed (when hit it is the lowest), so three push sites: on lavapipe each is a
      // store loop over the lanes that runs every round, whoever pushes.
      bvec4 hitSlot = notEqual(d, vec4(INFINITY));
      uint next = hitSlot.x ? word.x : hitSlot.y ? word.y : hitSlot.z ? word.z : hitSlot.w ? word.w
                                                                                      : BVH_WIDE_EMPTY;
      if (hitSlot.w && any(hitSlot.xyz)) stackNode[sp++] = word.w;
      if (hitSlot.z && any(hitSlot.xy)) stackNode[sp++] = word.z;
      if (hitSlot.y && hitSlot.x) stackNode[sp++] = word.y;
      if (next == BVH_WIDE_EMPTY) {
        if (sp == 0u) return false;
        next = stackNode[--sp];
      }
      packed = next;
    }
    uint first = packedFirst(packed), count = packedCount(packed);
    for (uint i = 0u; i < count; ++i) {
      if (intersectPrimitive(org, dir, shear, primRefAt(first + i), tMax, rt, scratch)) return true;
    }
    if (sp == 0u) break;
    packed = stackNode[--sp];
  }
  return false;
}
#endif
