// The dispatch over primitive kinds: from a primitive reference ((kind << PRIM_KIND_SHIFT) |
// index) to its kind's ray test and surface, each in its own file (lib/triangle.glsl, sphere.glsl,
// cone.glsl, heightfield.glsl). Absent kinds are compiled out (lib/features.glsl). Adding a kind:
// docs/architecture.md.
#ifndef CURTAIN_LIB_PRIMITIVES_GLSL
#define CURTAIN_LIB_PRIMITIVES_GLSL
#include "lib/cone.glsl"
#include "lib/features.glsl"
#include "lib/heightfield.glsl"
#include "lib/hit.glsl"
#include "lib/instance.glsl"
#include "lib/motion.glsl"
#include "lib/scene_buffers.glsl"
#include "lib/sphere.glsl"
#include "lib/triangle.glsl"
#include "lib/triangle_hit.glsl"

// Tests one reference to a world primitive (any kind but an instance); on a hit closer than tMax
// updates hit and returns true.
bool intersectWorldPrimitive(vec3 org, vec3 dir, TriangleShear shear, uint ref, float tMax,
                             RayTime rt, inout Hit hit) {
  uint kind = ref >> PRIM_KIND_SHIFT;
  uint index = ref & PRIM_INDEX_MASK;
  if (HAS_TRIANGLES && kind == PRIM_TRIANGLE) return intersectTriangleAt(org, shear, index, tMax, rt, hit);
  float t, b1 = 0.0, b2 = 0.0;
  bool found = false;
  if (HAS_SPHERES && kind == PRIM_SPHERE) {
    Sphere s = sphereAtTime(index, rt);
    found = intersectSphere(org, dir, s.center, s.radius, tMax, t);
  } else if (HAS_CONES && kind == PRIM_CONE) {
    found = intersectCone(org, dir, coneAt(index), tMax, t);
  } else if (HAS_HEIGHTFIELDS && kind == PRIM_HEIGHTFIELD) {
    ivec2 cell;
    found = intersectHeightfield(org, dir, index, tMax, t, cell);
    b1 = float(cell.x);
    b2 = float(cell.y);
  }
  if (found) hit = Hit(t, ref, b1, b2, INVALID_INDEX);
  return found;
}

// Tests one primitive reference, descending into an instance's mesh; on a hit closer than tMax
// updates hit and returns true. Each traversal form calls only its own mesh-level walk: the
// driver inlines every function, so a walk reachable from another site is compiled again there.
bool intersectPrimitive(vec3 org, vec3 dir, TriangleShear shear, uint ref, float tMax, RayTime rt,
                        inout Hit hit) {
  if (HAS_INSTANCES && (ref >> PRIM_KIND_SHIFT) == PRIM_INSTANCE) {
    return intersectInstance(org, dir, ref & PRIM_INDEX_MASK, tMax, rt, hit);
  }
  return intersectWorldPrimitive(org, dir, shear, ref, tMax, rt, hit);
}

// Whether primitive reference ref lies on the ray within (0, tMax) (shadow rays).
bool occludesPrimitive(vec3 org, vec3 dir, TriangleShear shear, uint ref, float tMax, RayTime rt) {
  if (HAS_INSTANCES && (ref >> PRIM_KIND_SHIFT) == PRIM_INSTANCE) {
    return occludedByInstance(org, dir, ref & PRIM_INDEX_MASK, tMax, rt);
  }
  Hit unused;
  return intersectWorldPrimitive(org, dir, shear, ref, tMax, rt, unused);
}

// The surface at a hit of the ray org + t dir. The point is recomputed from the primitive rather
// than taken as org + t dir (pbrt-v4, sec. 6.8) where the kind can: its error is then that of a
// few operations on the primitive's own data, whatever t's error.
SurfaceHit surfaceAt(vec3 org, vec3 dir, Hit hit, RayTime rt) {
  if (HAS_INSTANCES && hit.instance != INVALID_INDEX) return instanceSurface(hit);
  SurfaceHit s = noSurface();
  uint kind = hit.primRef >> PRIM_KIND_SHIFT;
  uint index = hit.primRef & PRIM_INDEX_MASK;
  if (HAS_TRIANGLES && kind == PRIM_TRIANGLE) {
    Triangle tri = triangleAtTime(index, rt);
    s = triangleSurface(tri, hit.b1, hit.b2);
    if (HAS_SHADING_NORMALS && (tri.flags & TRIANGLE_HAS_NORMALS) != 0u) {
      s.shadingNormal =
          triangleShadingNormal(triangleNormalsAt(index), hit.b1, hit.b2, s.shadingNormal);
      if (HAS_MOTION_BLUR && rt.moving && (tri.flags >> TRIANGLE_MOTION_SHIFT) != 0u) {
        s.shadingNormal = carriedNormal(triangleAt(index), tri, s.shadingNormal);
      }
    }
  } else if (HAS_SPHERES && kind == PRIM_SPHERE) {
    s = sphereSurface(sphereAtTime(index, rt), index, org, dir, hit.t);
  } else if (HAS_HEIGHTFIELDS && kind == PRIM_HEIGHTFIELD) {
    s = heightfieldSurfaceHit(index, org, dir, hit.t, ivec2(hit.b1, hit.b2));
  } else if (HAS_CONES) {
    s = coneSurface(coneAt(index), org, dir, hit.t);
  }
  return s;
}
#endif
