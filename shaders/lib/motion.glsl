// Primitives at the ray's time (motion blur, docs/distribution.md "Motion"): key 0 read from the
// scene buffers plus the lerp of the displacements of the keys around the ray's time.
#ifndef CURTAIN_LIB_MOTION_GLSL
#define CURTAIN_LIB_MOTION_GLSL
#include "lib/features.glsl"
#include "lib/scene_buffers.glsl"

// The scene time a ray is traced at, passed with it through the traversal and the surface: the
// kernel draws one per camera sample, and every ray of that sample's tree keeps it.
struct RayTime {
  float time;
  bool moving;   // the motion buffers exist (the full variant compiles motion code for every scene)
  vec2 shutter;  // [open, close], the interval the motion keys span
};

// A time for scenes where nothing moves (the motion code is skipped).
RayTime stillTime() { return RayTime(0.0, false, vec2(0.0, 1.0)); }

// Segment and fraction of a primitive with `segments` keyframe segments at rt.time
// (shared/gpu_types.h, "Keyframed motion blur"): the ray lies between keys s and s + 1.
void motionSegment(RayTime rt, uint segments, out uint s, out float f) {
  float span = rt.shutter.y - rt.shutter.x;
  float u = span > 0.0 ? clamp((rt.time - rt.shutter.x) / span, 0.0, 1.0) * float(segments) : 0.0;
  s = min(uint(u), segments - 1u);
  f = u - float(s);
}

// A primitive's geometry at rt.time (docs/distribution.md, "Motion"): key 0 plus the lerp of
// the displacements of keys s and s + 1 (key 0's displacement is zero).
Triangle triangleAtTime(uint index, RayTime rt) {
  Triangle tri = triangleAt(index);
  uint segments = tri.flags >> TRIANGLE_MOTION_SHIFT;
  if (HAS_MOTION_BLUR && rt.moving && segments > 0u) {
    uint s;
    float f;
    motionSegment(rt, segments, s, f);
    TriangleMotion b = triangleMotion[tri.motionFirstKey + s];
    TriangleMotion a = TriangleMotion(vec3(0.0), vec3(0.0), vec3(0.0));
    if (s > 0u) a = triangleMotion[tri.motionFirstKey + s - 1u];
    tri.v0 += mix(a.d0, b.d0, f);
    tri.v1 += mix(a.d1, b.d1, f);
    tri.v2 += mix(a.d2, b.d2, f);
  }
  return tri;
}

Sphere sphereAtTime(uint index, RayTime rt) {
  Sphere sp = sphereAt(index);
  uint segments = sp.motion >> SPHERE_MOTION_SHIFT;
  if (HAS_MOTION_BLUR && rt.moving && segments > 0u) {
    uint s;
    float f;
    motionSegment(rt, segments, s, f);
    uint first = sp.motion & SPHERE_MOTION_FIRST_MASK;
    SphereMotion b = sphereMotion[first + s];
    SphereMotion a = SphereMotion(vec3(0.0), sp.radius);
    if (s > 0u) a = sphereMotion[first + s - 1u];
    sp.center += mix(a.offset, b.offset, f);
    sp.radius = mix(a.radius, b.radius, f);
  }
  return sp;
}
#endif
