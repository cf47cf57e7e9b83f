// Warps of [0,1)^2 sample values (docs/distribution.md, "Warps").
#ifndef CURTAIN_LIB_WARPS_GLSL
#define CURTAIN_LIB_WARPS_GLSL
#include "lib/common.glsl"

// Shirley & Chiu 1997, "A Low Distortion Map Between Disk and Square".
vec2 concentricDisk(vec2 u) {
  float a = 2.0 * u.x - 1.0, b = 2.0 * u.y - 1.0;
  if (a == 0.0 && b == 0.0) return vec2(0.0);
  float r, phi;
  if (abs(a) > abs(b)) {
    r = a;
    phi = (PI / 4.0) * (b / a);
  } else {
    r = b;
    phi = PI / 2.0 - (PI / 4.0) * (a / b);
  }
  return r * vec2(cos(phi), sin(phi));
}

// Duff et al. 2017, "Building an Orthonormal Basis, Revisited" (JCGT 6(1)).
void orthonormalBasis(vec3 n, out vec3 t, out vec3 b) {
  float s = n.z >= 0.0 ? 1.0 : -1.0;
  float a = -1.0 / (s + n.z);
  float c = n.x * n.y * a;
  t = vec3(1.0 + s * n.x * n.x * a, s * c, -s * n.x);
  b = vec3(c, s + n.y * n.y * a, -n.y);
}

// A cosine-weighted direction about the unit normal n (Malley's method: the concentric disk
// lifted to the hemisphere); its solid-angle density is dot(n, dir) / pi.
vec3 sampleCosineHemisphere(vec3 n, vec2 u) {
  vec2 d = concentricDisk(u);
  float z = sqrt(max(0.0, 1.0 - dot(d, d)));
  vec3 t, b;
  orthonormalBasis(n, t, b);
  return d.x * t + d.y * b + z * n;
}

// A tent of radius one pixel around the pixel centre, per coordinate.
float tentWarp(float u) { return 0.5 + (u < 0.5 ? sqrt(2.0 * u) - 1.0 : 1.0 - sqrt(2.0 - 2.0 * u)); }

// A direction from the normalised Phong lobe cos^g around axis r.
vec3 samplePhongLobe(vec3 r, float g, vec2 u) {
  float cosA = pow(u.x, 1.0 / (g + 1.0));
  float sinA = sqrt(max(0.0, 1.0 - cosA * cosA));
  float phi = 2.0 * PI * u.y;
  vec3 t, b;
  orthonormalBasis(r, t, b);
  return sinA * cos(phi) * t + sinA * sin(phi) * b + cosA * r;
}
#endif
