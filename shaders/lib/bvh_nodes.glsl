// The 4-wide BVH's nodes as the traversal reads them (core/bvh_wide.h, shared/gpu_types.h
// WideBvhNode): child words, the four child boxes' entry distances, and the stack steps that
// lib/bvh_walk.glsl's loops share.
#ifndef CURTAIN_LIB_BVH_NODES_GLSL
#define CURTAIN_LIB_BVH_NODES_GLSL
#include "lib/scene_buffers.glsl"
#include "lib/ray_box.glsl"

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
#endif
