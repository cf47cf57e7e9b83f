// Ray origins off the surface they leave, by the error bound of the point (pbrt-v4's
// OffsetRayOrigin: Pharr, Jakob & Humphreys, "Physically Based Rendering" 4th ed., sec. 6.8.6).
// The caller bounds, per axis, how far p may lie from the true surface as a re-intersection test
// sees it (pError: the rounding of the hit point plus that test's own, lib/shading.glsl); moving p
// along the unit geometric normal n by dot(|n|, pError) puts that whole error box on n's side, and
// stepping each moved component one float further out keeps the rounding of the addition from
// pulling it back. n points to the side the new ray leaves to. No absolute floor: the offset
// scales with the scene, so a scene 1e-4 across gets offsets 1e-4 times those of a scene 1 across.
#ifndef CURTAIN_LIB_OFFSET_GLSL
#define CURTAIN_LIB_OFFSET_GLSL

// Higham's gamma(n) = n u / (1 - n u), u = 2^-24: the relative error bound of n float operations.
float roundingGamma(float n) {
  const float u = 5.9604645e-8;
  return (n * u) / (1.0 - n * u);
}

// The next float above v. From zero: the smallest normal float, not the smallest denormal, which
// a device that flushes denormals would read back as zero.
float nextFloatUp(float v) {
  if (isinf(v) && v > 0.0) return v;
  if (v == 0.0) return uintBitsToFloat(0x00800000u);
  int bits = floatBitsToInt(v);
  return intBitsToFloat(v > 0.0 ? bits + 1 : bits - 1);
}

float nextFloatDown(float v) { return -nextFloatUp(-v); }

// `precise`: the bound assumes each product and sum rounds once; a fused multiply-add (which real
// GPU compilers form freely, lavapipe does not) would change what is bounded.
vec3 offsetRayOrigin(vec3 p, vec3 pError, vec3 n) {
  precise float d = dot(abs(n), pError);
  precise vec3 offset = d * n;
  precise vec3 po = p + offset;
  return vec3(offset.x > 0.0 ? nextFloatUp(po.x) : (offset.x < 0.0 ? nextFloatDown(po.x) : po.x),
              offset.y > 0.0 ? nextFloatUp(po.y) : (offset.y < 0.0 ? nextFloatDown(po.y) : po.y),
              offset.z > 0.0 ? nextFloatUp(po.z) : (offset.z < 0.0 ? nextFloatDown(po.z) : po.z));
}
#endif
