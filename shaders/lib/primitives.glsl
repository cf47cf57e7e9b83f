// Dispatch from a primitive reference to its intersection routine; absent kinds are compiled out
// (lib/features.glsl).
#ifndef CURTAIN_LIB_PRIMITIVES_GLSL
#define CURTAIN_LIB_PRIMITIVES_GLSL
#include "lib/scene_buffers.glsl"
#include "lib/intersect.glsl"
#include "lib/features.glsl"
#include "lib/heightfield.glsl"

// The scene time of the ray being traced (motion blur): set per camera sample by the kernel, read
// here so that the traversal's interface (lib/bvh.glsl) does not change.
float g_rayTime = 0.0;
// Whether the motion buffers exist: the full variant compiles the motion code in for every scene.
bool g_hasMotion = false;

// A primitive's geometry at g_rayTime (docs/distribution.md, "Motion").
Triangle triangleAtTime(uint index) {
  Triangle tri = triangles[index];
  if (HAS_MOTION_BLUR && g_hasMotion) {
    TriangleMotion m = triangleMotion[index];
    tri.v0 += g_rayTime * m.d0;
    tri.v1 += g_rayTime * m.d1;
    tri.v2 += g_rayTime * m.d2;
  }
  return tri;
}

Sphere sphereAtTime(uint index) {
  Sphere s = spheres[index];
  if (HAS_MOTION_BLUR && g_hasMotion) s.center += g_rayTime * sphereMotion[index].velocity;
  return s;
}

struct Hit {
  float t;
  uint primRef;  // INVALID_INDEX on a miss
  float b1;      // barycentrics of v1 and v2 (triangles)
  float b2;
};

// Tests one primitive reference; on a hit closer than tMax updates hit and returns true.
bool intersectPrimitive(vec3 org, vec3 dir, uint ref, float tMax, inout Hit hit) {
  uint kind = ref >> PRIM_KIND_SHIFT;
  uint index = ref & PRIM_INDEX_MASK;
  float t, b1 = 0.0, b2 = 0.0;
  bool found = false;
  if (HAS_TRIANGLES && kind == PRIM_TRIANGLE) {
    Triangle tri = triangleAtTime(index);
    found = intersectTriangle(org, dir, tri.v0, tri.v1, tri.v2, tMax, t, b1, b2);
  } else if (HAS_SPHERES && kind == PRIM_SPHERE) {
    Sphere s = sphereAtTime(index);
    found = intersectSphere(org, dir, s.center, s.radius, tMax, t);
  } else if (HAS_CONES && kind == PRIM_CONE) {
    found = intersectCone(org, dir, cones[index], tMax, t);
  } else if (HAS_HEIGHTFIELDS && kind == PRIM_HEIGHTFIELD) {
    ivec2 cell;  // carried in the barycentric slots (exact as floats below 2^24)
    found = intersectHeightfield(org, dir, index, tMax, t, cell);
    b1 = float(cell.x);
    b2 = float(cell.y);
  }
  if (found) hit = Hit(t, ref, b1, b2);
  return found;
}

#endif
