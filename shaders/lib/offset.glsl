// Scale-aware ray origin offset (Wächter & Binder, "A Fast and Robust Method for Avoiding
// Self-Intersection", Ray Tracing Gems ch. 6): move p along the geometric normal n by a fixed
// number of ulps of p's coordinates, or by a small absolute amount near the origin.
#ifndef CURTAIN_LIB_OFFSET_GLSL
#define CURTAIN_LIB_OFFSET_GLSL
vec3 offsetRayOrigin(vec3 p, vec3 n) {
  const float originThreshold = 1.0 / 32.0;
  const float floatScale = 1.0 / 65536.0;
  const float intScale = 256.0;
  ivec3 ofi = ivec3(intScale * n);
  vec3 pi = vec3(intBitsToFloat(floatBitsToInt(p.x) + (p.x < 0.0 ? -ofi.x : ofi.x)),
                 intBitsToFloat(floatBitsToInt(p.y) + (p.y < 0.0 ? -ofi.y : ofi.y)),
                 intBitsToFloat(floatBitsToInt(p.z) + (p.z < 0.0 ? -ofi.z : ofi.z)));
  return vec3(abs(p.x) < originThreshold ? p.x + floatScale * n.x : pi.x,
              abs(p.y) < originThreshold ? p.y + floatScale * n.y : pi.y,
              abs(p.z) < originThreshold ? p.z + floatScale * n.z : pi.z);
}
#endif
