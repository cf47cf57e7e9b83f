// The ray test on triangle `index` of the triangle buffer, at the ray's time and with its alpha
// mask applied: what both BVH levels (lib/bvh.glsl, lib/instance.glsl) run on a triangle reference.
#ifndef CURTAIN_LIB_TRIANGLE_HIT_GLSL
#define CURTAIN_LIB_TRIANGLE_HIT_GLSL
#include "lib/features.glsl"
#include "lib/hit.glsl"
#include "lib/motion.glsl"
#include "lib/scene_buffers.glsl"
#include "lib/triangle.glsl"
#ifdef CURTAIN_TRAVERSAL_ALPHA
#include "lib/alpha_mask.glsl"
#endif

// On a hit closer than tMax sets hit (a world primitive's: instance INVALID_INDEX) and returns true.
bool intersectTriangleAt(vec3 org, TriangleShear shear, uint index, float tMax, RayTime rt,
                         inout Hit hit) {
  Triangle tri = triangleAtTime(index, rt);
  float t, b1, b2;
  bool found = intersectTriangle(org, shear, tri.v0, tri.v1, tri.v2, tMax, t, b1, b2);
#ifdef CURTAIN_TRAVERSAL_ALPHA
  if (found && HAS_ALPHA_MASK) found = !alphaMasked(tri.material, index, b1, b2);
#endif
  if (found) hit = Hit(t, (PRIM_TRIANGLE << PRIM_KIND_SHIFT) | index, b1, b2, INVALID_INDEX);
  return found;
}

bool occludesTriangleAt(vec3 org, TriangleShear shear, uint index, float tMax, RayTime rt) {
  Hit unused;
  return intersectTriangleAt(org, shear, index, tMax, rt, unused);
}
#endif
