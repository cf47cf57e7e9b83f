// Ray-primitive intersections. Every function returns true on a hit with 0 < t < tMax.
#ifndef CURTAIN_LIB_INTERSECT_GLSL
#define CURTAIN_LIB_INTERSECT_GLSL
#include "lib/common.glsl"

// Watertight ray-triangle test (Woop, Benthin & Wald 2013, JCGT 2(1)). A shared edge is decided
// by the same edge function from both triangles, so rays through edges and vertices never slip
// through a closed mesh. b1, b2 are the barycentric weights of v1 and v2.
// The per-ray part of the test (Woop et al.'s precomputation): the axis permutation that makes
// kz the dominant direction axis, and the shear constants. A traversal makes it once per ray.
struct TriangleShear {
  int kx, ky, kz;
  float sx, sy, sz;
};

TriangleShear triangleShear(vec3 dir) {
  vec3 ad = abs(dir);
  int kz = ad.x > ad.y ? (ad.x > ad.z ? 0 : 2) : (ad.y > ad.z ? 1 : 2);
  int kx = kz == 2 ? 0 : kz + 1;
  int ky = kx == 2 ? 0 : kx + 1;
  if (dir[kz] < 0.0) { int tmp = kx; kx = ky; ky = tmp; }
  return TriangleShear(kx, ky, kz, dir[kx] / dir[kz], dir[ky] / dir[kz], 1.0 / dir[kz]);
}

bool intersectTriangle(vec3 org, TriangleShear s, vec3 v0, vec3 v1, vec3 v2, float tMax,
                       out float t, out float b1, out float b2) {
  int kx = s.kx, ky = s.ky, kz = s.kz;
  float sx = s.sx, sy = s.sy, sz = s.sz;
  vec3 a = v0 - org, b = v1 - org, c = v2 - org;
  float ax = a[kx] - sx * a[kz], ay = a[ky] - sy * a[kz];
  float bx = b[kx] - sx * b[kz], by = b[ky] - sy * b[kz];
  float cx = c[kx] - sx * c[kz], cy = c[ky] - sy * c[kz];
  float u = cx * by - cy * bx;
  float v = ax * cy - ay * cx;
  float w = bx * ay - by * ax;
  t = 0.0; b1 = 0.0; b2 = 0.0;
  if ((u < 0.0 || v < 0.0 || w < 0.0) && (u > 0.0 || v > 0.0 || w > 0.0)) return false;
  float det = u + v + w;
  if (det == 0.0) return false;  // degenerate, or the ray lies in the triangle's plane
  float tScaled = u * sz * a[kz] + v * sz * b[kz] + w * sz * c[kz];
  if (det < 0.0 ? (tScaled >= 0.0 || tScaled <= tMax * det)
                : (tScaled <= 0.0 || tScaled >= tMax * det)) return false;
  float inv = 1.0 / det;
  t = tScaled * inv;
  b1 = v * inv;
  b2 = w * inv;
  return true;
}

bool intersectTriangle(vec3 org, vec3 dir, vec3 v0, vec3 v1, vec3 v2, float tMax,
                       out float t, out float b1, out float b2) {
  return intersectTriangle(org, triangleShear(dir), v0, v1, v2, tMax, t, b1, b2);
}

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

// 1 / d without infinities: components with |d| <= 1e-30 become +-1e30 (+1e30 for +-0), so that an
// origin on a slab plane gives 0 * 1e30 = 0 rather than 0 * inf = NaN.
vec3 safeInverse(vec3 d) {
  const float tiny = 1e-30;
  return vec3(1.0 / (abs(d.x) > tiny ? d.x : (d.x < 0.0 ? -tiny : tiny)),
              1.0 / (abs(d.y) > tiny ? d.y : (d.y < 0.0 ? -tiny : tiny)),
              1.0 / (abs(d.z) > tiny ? d.z : (d.z < 0.0 ? -tiny : tiny)));
}

// A ray prepared once for any number of slab tests: the inverse direction and the origin as seen
// by the min planes and by the max planes. They are the same point except on a parallel axis
// (|d| <= 1e-30, invDir = +-1e30), where the ray stays in the plane x = o. There 1e30 (b - o) = 0
// for a box plane through the origin, and on the plane that the clamped direction leaves by (the
// max plane for +1e30, the min plane for -1e30) that 0 ended the slab at t = 0 and culled every box
// entered later (issue 8: rays running along a mesh's max-side boundary planes leaked). So that
// plane sees the origin moved one float step beyond it, at least 2^-33 so that 1e30 x the step
// exceeds 1e20 (longer than any scene): the slab of a box whose extent contains the origin then
// runs to t >= 1e20, whichever plane the origin lies on, flat boxes included. The entering plane
// sees the true origin, and a box beyond the origin by just the step gets the far end 0, which
// slabInterval's open start culls; so the decisions are exact (for |o| >= 2^-10, where the step is
// one float). Non-parallel axes are untouched, and a box test costs what it did.
struct SlabRay {
  vec3 invDir;
  vec3 orgMin;  // the origin against the boxes' min planes
  vec3 orgMax;  // and against their max planes
};

// The next float below x (x finite): one step down in magnitude for x > 0, up for x < 0.
float floatBelow(float x) {
  if (x == 0.0) return -1.4e-45;
  uint bits = floatBitsToUint(x);
  return uintBitsToFloat(x > 0.0 ? bits - 1u : bits + 1u);
}

SlabRay slabRay(vec3 org, vec3 dir) {
  SlabRay r = SlabRay(safeInverse(dir), org, org);
  const float minStep = 1.16415322e-10;  // 2^-33
  for (int i = 0; i < 3; ++i) {
    if (abs(dir[i]) > 1e-30) continue;
    if (r.invDir[i] > 0.0) {
      r.orgMax[i] = min(floatBelow(org[i]), org[i] - minStep);
    } else {
      r.orgMin[i] = max(-floatBelow(-org[i]), org[i] + minStep);
    }
  }
  return r;
}

// Slab test against an AABB: the part [tNear, tFar] of the ray within (0, tMax] that lies in the
// box, false on a miss. The far distance is padded by 2 ulp so that rounding never culls a box the
// ray grazes (Ize 2013, "Robust BVH Ray Traversal"); invDir has no infinities, so nothing here is
// NaN. The start is open, as for every primitive test (0 < t): tNear is at least the smallest
// normal float, so a box the ray meets only at t = 0 (an origin on the plane it leaves by) is
// culled; it can hold no hit.
// Minimum and maximum as a compare and a select. GLSL's min and max must return the number when
// one operand is NaN, which lavapipe compiles into three instructions each (min, unordered
// compare, blend); nothing in the slab test is NaN (invDir is finite), so these give the same
// values in two.
float minOrdered(float a, float b) { return a < b ? a : b; }
float maxOrdered(float a, float b) { return a > b ? a : b; }
vec3 minOrdered(vec3 a, vec3 b) { return mix(b, a, lessThan(a, b)); }
vec3 maxOrdered(vec3 a, vec3 b) { return mix(b, a, greaterThan(a, b)); }
vec4 minOrdered(vec4 a, vec4 b) { return mix(b, a, lessThan(a, b)); }
vec4 maxOrdered(vec4 a, vec4 b) { return mix(b, a, greaterThan(a, b)); }

bool slabInterval(SlabRay r, vec3 bmin, vec3 bmax, float tMax, out float tNear, out float tFar) {
  vec3 t0 = (bmin - r.orgMin) * r.invDir;
  vec3 t1 = (bmax - r.orgMax) * r.invDir;
  vec3 tn = minOrdered(t0, t1), tf = maxOrdered(t0, t1);
  tNear = maxOrdered(maxOrdered(tn.x, tn.y), maxOrdered(tn.z, 1.17549435e-38));
  tFar = minOrdered(minOrdered(tf.x, tf.y), minOrdered(tf.z, tMax)) * 1.00000024;
  return tNear <= tFar;
}

// The entry distance into the box, INFINITY on a miss (the BVH traversal's test).
float slabEntry(SlabRay r, vec3 bmin, vec3 bmax, float tMax) {
  float tNear, tFar;
  return slabInterval(r, bmin, bmax, tMax, tNear, tFar) ? tNear : INFINITY;
}
#endif
