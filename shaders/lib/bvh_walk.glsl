// The traversal loops, a template: included once per tree level with these names defined (no
// include guard), it defines
//   Hit WALK_CLOSEST(vec3 org, vec3 dir, uint root, Hit hit, RayTime rt): the closest hit in the
//     tree under child word `root`, closer than hit.t (hit is returned when there is none);
//   bool WALK_ANY(vec3 org, vec3 dir, uint root, float tMax, RayTime rt): whether anything in it
//     lies on the ray within (0, tMax), stopping at the first hit.
// Their leaves test each primitive reference ref with WALK_TEST_CLOSEST(ref), which may update
// `hit` (in scope: org, dir, shear, hit, rt), and WALK_TEST_ANY(ref), true when ref occludes (in
// scope: org, dir, shear, tMax, rt). The world level (lib/bvh.glsl) tests every primitive kind,
// instances included; an instanced mesh's level (lib/instance.glsl) its triangles only: GLSL has
// no recursion, so each level is its own function. The names are undefined at the end.
//
// Both use the "while-while" loop of Aila & Laine 2009 ("Understanding the Efficiency of Ray
// Traversal on GPUs"): an inner loop descends through interior nodes until the ray holds a leaf
// (or nothing is left), then the leaf's primitives are intersected. On lavapipe each invocation is
// a SIMD lane, and a single loop with a leaf-or-interior branch runs both sides, masked, whenever
// the lanes disagree; with the nested loops the lanes at interior nodes keep descending together.
// The measurements behind this and the node layout are in bench/results.md.

Hit WALK_CLOSEST(vec3 org, vec3 dir, uint root, Hit hit, RayTime rt) {
  SlabRay slab = slabRay(org, dir);
  TriangleShear shear = triangleShear(dir);
  uint stackNode[BVH_STACK_SIZE];  // child words
  float stackDist[BVH_STACK_SIZE];
  uint sp = 0u;
  uint packed = root;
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
    for (uint i = 0u; i < count; ++i) WALK_TEST_CLOSEST(primRefAt(first + i));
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
bool WALK_ANY(vec3 org, vec3 dir, uint root, float tMax, RayTime rt) {
  SlabRay slab = slabRay(org, dir);
  TriangleShear shear = triangleShear(dir);
  uint stackNode[BVH_STACK_SIZE];  // child words
  uint sp = 0u;
  uint packed = root;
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
      if (WALK_TEST_ANY(primRefAt(first + i))) return true;
    }
    if (sp == 0u) break;
    packed = stackNode[--sp];
  }
  return false;
}

#undef WALK_CLOSEST
#undef WALK_ANY
#undef WALK_TEST_CLOSEST
#undef WALK_TEST_ANY
