// Cones (open truncated cones, the NFF `c` primitive): the ray test and the surface at a hit.
#ifndef CURTAIN_LIB_CONE_GLSL
#define CURTAIN_LIB_CONE_GLSL
#include "lib/hit.glsl"

// Ray against the open truncated cone between disks (base, r0) and (apex, r1): points w from the
// base with |w - (w.a)a| = r0 + k (w.a), k = (r1 - r0) / H, 0 <= w.a <= H.
//
// Precision (issues 6 and 7). Set up as |f| ^ 2 - (f.a) ^ 2 - r(f) ^ 2 at the ray origin, the
// constant term of the quadratic cancels from |f| ^ 2 down to (distance to the surface) x radius,
// losing eps |f| ^ 2: on thin cones seen from far away that moves the roots by more than the radius
// (rings-s7 had 19% spurious reflected rays). So (1) an origin farther than 2R from the axis
// midpoint (R: the bounding-sphere radius) is first moved along the ray to its closest approach to
// that midpoint, t0, and the roots t' of the re-based quadratic give t = t0 + t'; the re-based
// origin is within ~R of the cone for every ray that can hit it, and carries only the eps |f|
// rounding of the move, the unavoidable error of a float origin. Origins near the cone (among
// them every secondary ray leaving its surface) are not moved, so a root near t = 0 keeps its
// small absolute error. (2) The coefficients are formed from the parts of f and dir perpendicular
// to the axis, with both differences of squares factored ((|x| - y)(|x| + y)), so that neither the
// constant term nor the leading one (zero for rays parallel to a surface line) cancels.
// The roots are taken in the stable form (q = -(B + sign(B) sqrt(B^2 - AC))).
bool intersectCone(vec3 org, vec3 dir, Cone cone, float tMax, out float t) {
  t = 0.0;
  vec3 axis = cone.apex - cone.base;
  float height = length(axis);
  if (!(height > 0.0)) return false;
  vec3 a = axis / height;
  float k = (cone.apexRadius - cone.baseRadius) / height;
  vec3 f = org - cone.base;
  vec3 fMid = f - (0.5 * height) * a;
  float rMax = max(abs(cone.baseRadius), abs(cone.apexRadius));
  float boundR2 = 0.25 * height * height + rMax * rMax;
  float t0 = 0.0;
  if (dot(fMid, fMid) > 4.0 * boundR2) {
    t0 = -dot(fMid, dir);
    f += t0 * dir;
  }
  float fa = dot(f, a), da = dot(dir, a);
  vec3 fp = f - fa * a, dp = dir - da * a;
  float rf = cone.baseRadius + k * fa, kd = abs(k * da);
  float lf = length(fp), ld = length(dp);
  float qa = (ld - kd) * (ld + kd);
  float qb = dot(fp, dp) - rf * (k * da);
  float qc = (lf - rf) * (lf + rf);
  float roots[2];
  if (abs(qa) < 1e-12) {
    if (qb == 0.0) return false;
    roots[0] = -qc / (2.0 * qb);
    roots[1] = roots[0];
  } else {
    float disc = qb * qb - qa * qc;
    if (disc < 0.0) return false;
    float q = -(qb + (qb >= 0.0 ? 1.0 : -1.0) * sqrt(disc));
    float r0 = q / qa, r1 = q == 0.0 ? r0 : qc / q;
    roots[0] = min(r0, r1);
    roots[1] = max(r0, r1);
  }
  for (int i = 0; i < 2; ++i) {
    float ti = t0 + roots[i];
    if (!(ti > 0.0 && ti < tMax)) continue;
    float h = fa + roots[i] * da;
    if (h >= 0.0 && h <= height && cone.baseRadius + k * h >= 0.0) { t = ti; return true; }
  }
  return false;
}

// Outward unit normal of the cone surface at p: radial direction tilted by the slope.
vec3 coneNormal(Cone cone, vec3 p) {
  vec3 axis = cone.apex - cone.base;
  float height = length(axis);
  vec3 a = axis / height;
  float k = (cone.apexRadius - cone.baseRadius) / height;
  vec3 w = p - cone.base;
  float h = dot(w, a);
  vec3 radial = w - h * a;
  float rl = length(radial);
  vec3 r = rl > 0.0 ? radial / rl : vec3(0.0);
  return normalize(r - k * a);
}

// The surface where the ray org + t dir meets cone c: the root's point, whose error the solver
// does not bound (rootPointError).
SurfaceHit coneSurface(Cone c, vec3 org, vec3 dir, float t) {
  SurfaceHit s = noSurface();
  s.position = org + t * dir;
  s.geometricNormal = coneNormal(c, s.position);
  s.shadingNormal = s.geometricNormal;
  s.positionError = rootPointError(org, dir, t);
  s.material = c.material;
  return s;
}
#endif
