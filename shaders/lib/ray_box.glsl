// Ray against axis-aligned boxes (the BVH's and the height fields' slab tests).
#ifndef CURTAIN_LIB_RAY_BOX_GLSL
#define CURTAIN_LIB_RAY_BOX_GLSL
#include "lib/common.glsl"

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
// max plane for +1e30, the min plane for -1e30) that 0 would end the slab at t = 0 and cull every
// box entered later (rays running along a mesh's max-side boundary planes would leak). So that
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

// `precise`: the 2-ulp padding of tFar bounds one rounding of each difference and product.
bool slabInterval(SlabRay r, vec3 bmin, vec3 bmax, float tMax, out float tNear, out float tFar) {
  precise vec3 t0 = (bmin - r.orgMin) * r.invDir;
  precise vec3 t1 = (bmax - r.orgMax) * r.invDir;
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
