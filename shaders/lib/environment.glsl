// Light from outside the scene: radiance by direction, sampling and its density for a
// constant sky or a latitude-longitude map. Convention, rotation, distribution and buffer contents:
// shared/environment.h. Both buffers must be bound whatever env.kind is (placeholders for
// ENV_NONE and ENV_CONSTANT: core/environment/environment_map.h).
//
// Directions need not be exactly unit (every formula is scale-invariant) but must not be 0.
// Inputs are sanitised so that u = 1, the poles (d.x = d.z = 0) and the u wrap give finite results
// and in-range buffer indices.
#ifndef CURTAIN_LIB_ENVIRONMENT_GLSL
#define CURTAIN_LIB_ENVIRONMENT_GLSL
#include "lib/common.glsl"
#include "shared/environment.h"

layout(scalar, binding = BINDING_ENVIRONMENT_TEXELS) readonly buffer EnvironmentTexelBuffer { vec3 environmentTexels[]; };
layout(scalar, binding = BINDING_ENVIRONMENT_CDF) readonly buffer EnvironmentCdfBuffer { float environmentCdf[]; };

const float ENV_INV_TWO_PI = 0.15915494309189533577;
const float ENV_INV_PI = 0.31830988618379067154;

// The map's (u, v) of world direction d, u in [0, 1) after the rotation (u = 0 at a pole), v in
// [0, 1]; sinTheta = |d.xz| / |d|.
vec2 environmentUv(Environment env, vec3 d, out float sinTheta) {
  float r = length(d.xz);
  sinTheta = r / length(d);
  float u = 0.0;
  if (max(abs(d.x), abs(d.z)) > 0.0) {  // atan(0, 0) is undefined in GLSL
    u = atan(d.x, -d.z) * ENV_INV_TWO_PI + env.rotationRadians * ENV_INV_TWO_PI;
    u -= floor(u);
    if (!(u < 1.0)) u = 0.0;  // -tiny + 1 rounds to 1; also catches NaN
  }
  float v = atan(r, d.y) * ENV_INV_PI;  // theta in [0, pi], accurate at both poles
  if (!(v >= 0.0)) v = 0.0;
  return vec2(u, min(v, 1.0));
}

vec3 environmentTexel(Environment env, int x, int y) {
  return environmentTexels[uint(y) * env.width + uint(x)];
}

vec3 environmentRadiance(Environment env, vec3 dir) {
  if (env.kind == ENV_CONSTANT) return env.radiance;
  if (env.kind != ENV_MAP) return vec3(0.0);
  float sinTheta;
  vec2 uv = environmentUv(env, dir, sinTheta);
  int W = int(env.width), H = int(env.height);
  // Bilinear between texel centres (x + 0.5) / W, (y + 0.5) / H; u wraps, v clamps.
  float fx = uv.x * float(W) - 0.5, fy = uv.y * float(H) - 0.5;
  float x0f = floor(fx), y0f = floor(fy);
  float tx = fx - x0f, ty = fy - y0f;
  int x0 = int(x0f), y0 = int(y0f);
  int x1 = x0 + 1, y1 = y0 + 1;
  if (x0 < 0) x0 = W - 1;
  if (x1 >= W) x1 = 0;
  x0 = clamp(x0, 0, W - 1);
  x1 = clamp(x1, 0, W - 1);
  y0 = clamp(y0, 0, H - 1);
  y1 = clamp(y1, 0, H - 1);
  vec3 top = mix(environmentTexel(env, x0, y0), environmentTexel(env, x1, y0), tx);
  vec3 bottom = mix(environmentTexel(env, x0, y1), environmentTexel(env, x1, y1), tx);
  return env.radiance * mix(top, bottom, ty);
}

// The largest k in [0, n - 1] with cdf[base + k] <= u, for a CDF of n + 1 entries from 0 to 1
// (k = n - 1 for u = 1). Binary search, ceil(log2 n) steps.
uint environmentCdfSearch(uint base, uint n, float u) {
  uint lo = 0u, hi = n;
  while (hi - lo > 1u) {
    uint mid = (lo + hi) >> 1u;
    if (environmentCdf[base + mid] <= u) {
      lo = mid;
    } else {
      hi = mid;
    }
  }
  return lo;
}

// How far u lies through step k of the CDF at base, in [0, 1].
float environmentCdfFraction(uint base, uint k, float u) {
  float c0 = environmentCdf[base + k], c1 = environmentCdf[base + k + 1u];
  return c1 > c0 ? clamp((u - c0) / (c1 - c0), 0.0, 1.0) : 0.5;
}

// pdf_uv / (2 pi^2 sin(theta)) of texel (x, y), 0 near a pole (shared/environment.h).
float environmentTexelPdf(Environment env, uint x, uint y, float sinTheta) {
  if (!(sinTheta >= ENV_MIN_SIN_THETA)) return 0.0;
  uint row = env.height + 1u + y * (env.width + 1u);
  float pMarginal = environmentCdf[y + 1u] - environmentCdf[y];
  float pConditional = environmentCdf[row + x + 1u] - environmentCdf[row + x];
  return (pMarginal * float(env.height)) * (pConditional * float(env.width)) /
         (2.0 * PI * PI * sinTheta);
}

float environmentPdf(Environment env, vec3 dir) {
  if (env.kind == ENV_CONSTANT) return 1.0 / (4.0 * PI);
  if (env.kind != ENV_MAP) return 0.0;
  float sinTheta;
  vec2 uv = environmentUv(env, dir, sinTheta);
  uint x = min(uint(uv.x * float(env.width)), env.width - 1u);
  uint y = min(uint(uv.y * float(env.height)), env.height - 1u);
  return environmentTexelPdf(env, x, y, sinTheta);
}

// A unit world direction for u in [0, 1]^2 and its solid-angle pdf (0: drop the sample).
// ENV_MAP inverts the marginal CDF with u.y, then row y's conditional with u.x; ENV_CONSTANT takes
// cos(theta) = 1 - 2 u.y, phi = 2 pi u.x in the map's (u, v) convention (no rotation).
vec3 sampleEnvironment(Environment env, vec2 u, out float pdf) {
  u = clamp(u, vec2(0.0), vec2(1.0));
  if (env.kind == ENV_CONSTANT) {
    float cosTheta = 1.0 - 2.0 * u.y;
    float sinTheta = 2.0 * sqrt(max(0.0, u.y * (1.0 - u.y)));
    float phi = 2.0 * PI * u.x;
    pdf = 1.0 / (4.0 * PI);
    return vec3(sinTheta * sin(phi), cosTheta, -sinTheta * cos(phi));
  }
  if (env.kind != ENV_MAP) {
    pdf = 0.0;
    return vec3(0.0, 1.0, 0.0);
  }
  uint y = environmentCdfSearch(0u, env.height, u.y);
  float fy = environmentCdfFraction(0u, y, u.y);
  uint row = env.height + 1u + y * (env.width + 1u);
  uint x = environmentCdfSearch(row, env.width, u.x);
  float fx = environmentCdfFraction(row, x, u.x);
  float v = min((float(y) + fy) / float(env.height), 1.0);
  float mapU = (float(x) + fx) / float(env.width);
  // sin(pi v) from the nearer pole, so that it is exactly 0 there and accurate near it.
  float sinTheta = sin(PI * min(v, 1.0 - v));
  float cosTheta = v <= 0.5 ? cos(PI * v) : -cos(PI * (1.0 - v));
  float phi = 2.0 * PI * mapU - env.rotationRadians;
  pdf = environmentTexelPdf(env, x, y, sinTheta);
  return vec3(sinTheta * sin(phi), cosTheta, -sinTheta * cos(phi));
}
#endif
