// Spheres: the ray test and the surface at a hit (the sphere at the ray's time is read by
// lib/primitives.glsl, the dispatch over primitive kinds).
#ifndef CURTAIN_LIB_SPHERE_GLSL
#define CURTAIN_LIB_SPHERE_GLSL
#include "lib/hit.glsl"

// Ray-sphere with the cancellation-free discriminant and root selection of Haines et al.,
// "Precision Improvements for Ray/Sphere Intersection" (Ray Tracing Gems ch. 7). dir is unit.
bool intersectSphere(vec3 org, vec3 dir, vec3 center, float radius, float tMax, out float t) {
  t = 0.0;
  vec3 f = org - center;
  float bPrime = -dot(f, dir);
  vec3 l = f + bPrime * dir;  // f minus its projection on dir, without squaring |f|
  float disc = radius * radius - dot(l, l);
  if (disc < 0.0) return false;
  float c = dot(f, f) - radius * radius;
  float q = bPrime + (bPrime >= 0.0 ? 1.0 : -1.0) * sqrt(disc);
  float t0 = q == 0.0 ? 0.0 : c / q;
  float t1 = q;
  float tNear = min(t0, t1), tFar = max(t0, t1);
  if (tNear > 0.0 && tNear < tMax) { t = tNear; return true; }
  if (tFar > 0.0 && tFar < tMax) { t = tFar; return true; }
  return false;
}

// The surface where the ray org + t dir meets sphere `index` (sp at the ray's time): the point
// projected onto the sphere from its centre.
SurfaceHit sphereSurface(Sphere sp, uint index, vec3 org, vec3 dir, float t) {
  SurfaceHit s = noSurface();
  vec3 n = normalize(org + t * dir - sp.center);
  vec3 rn = sp.radius * n;
  s.position = sp.center + rn;
  // Only a starting point for spawnOrigin, which grows the offset until the sphere test sees
  // the origin on the side it leaves to: the rounding of the sum, and 2^-34 r (eps r / 1024).
  s.positionError = roundingGamma(1.0) * abs(s.position) + vec3(sp.radius * 5.820766e-11);
  s.sphere = index;
  s.geometricNormal = n;
  s.shadingNormal = n;
  s.material = sp.material;
  return s;
}
#endif
