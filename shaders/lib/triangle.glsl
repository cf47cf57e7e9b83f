// Triangles: the watertight ray test and the surface at a hit, from the triangle's vertices
// (buffers and motion are read by lib/primitives.glsl, the dispatch over primitive kinds).
#ifndef CURTAIN_LIB_TRIANGLE_GLSL
#define CURTAIN_LIB_TRIANGLE_GLSL
#include "lib/hit.glsl"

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
  // `precise` throughout: watertightness rests on both triangles of an edge evaluating the same
  // edge function with the same roundings; a fused multiply-add in one of them (real GPU compilers
  // fuse freely, lavapipe does not) breaks that.
  int kx = s.kx, ky = s.ky, kz = s.kz;
  float sx = s.sx, sy = s.sy, sz = s.sz;
  precise vec3 a = v0 - org, b = v1 - org, c = v2 - org;
  precise float ax = a[kx] - sx * a[kz], ay = a[ky] - sy * a[kz];
  precise float bx = b[kx] - sx * b[kz], by = b[ky] - sy * b[kz];
  precise float cx = c[kx] - sx * c[kz], cy = c[ky] - sy * c[kz];
  precise float u = cx * by - cy * bx;
  precise float v = ax * cy - ay * cx;
  precise float w = bx * ay - by * ax;
  t = 0.0; b1 = 0.0; b2 = 0.0;
  if ((u < 0.0 || v < 0.0 || w < 0.0) && (u > 0.0 || v > 0.0 || w > 0.0)) return false;
  precise float det = u + v + w;
  if (det == 0.0) return false;  // degenerate, or the ray lies in the triangle's plane
  precise float tScaled = u * sz * a[kz] + v * sz * b[kz] + w * sz * c[kz];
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

// A moving triangle's shading normal (stored at key 0) carried to the ray's time by the rotation
// that takes the triangle's key-0 frame (unit edge v1 - v0, unit geometric normal, their cross
// product) to its frame now (docs/distribution.md, "Motion"): exact for rigid motion, and for a
// changing scale the normal keeps its components in the triangle's own frame.
vec3 carriedNormal(Triangle key0, Triangle now, vec3 n) {
  vec3 e0 = normalize(key0.v1 - key0.v0);
  vec3 g0 = normalize(cross(key0.v1 - key0.v0, key0.v2 - key0.v0));
  vec3 e1 = normalize(now.v1 - now.v0);
  vec3 g1 = normalize(cross(now.v1 - now.v0, now.v2 - now.v0));
  vec3 c = e1 * dot(n, e0) + g1 * dot(n, g0) + cross(g1, e1) * dot(n, cross(g0, e0));
  return normalize(c);
}

// The surface at barycentrics (b1, b2) of tri (at the ray's time): the point recomputed from the
// vertices, its error bounds and the geometric normal; the shading normal is the geometric one
// until triangleShadingNormal replaces it.
SurfaceHit triangleSurface(Triangle tri, float b1, float b2) {
  SurfaceHit s = noSurface();
  float b0 = 1.0 - b1 - b2;
  s.position = b0 * tri.v0 + b1 * tri.v1 + b2 * tri.v2;
  vec3 c = cross(tri.v1 - tri.v0, tri.v2 - tri.v0);
  s.geometricNormal = normalize(c);
  // The point: gamma(7) sum |b_i v_i| (pbrt-v4), and gamma(2) |v0| for b0 = 1 - b1 - b2, whose
  // error is absolute, not relative to b0. The re-test: Woop's t is a sum of edge functions
  // times the vertices' sheared coordinates along the ray's dominant axis kz, so its error
  // grows with the triangle's spread along kz, not with |p| (zero for a plane normal to kz). As
  // a distance off the plane it stayed under 28 eps S max(1, L^2 / 4A) over 8M random quads and
  // their coplanar neighbours, grazing rays included, with and without fused multiply-adds
  // (S: the spread along kz; L: the largest coordinate distance from p to a vertex; A: the
  // area, slivers lose more). Without it a ray leaving a 2000-wide mirror along it would find
  // the mirror again; bounding it by the spread, not the size, keeps rays that cross a wide
  // thin slab near its normal from starting past its far face.
  s.positionError = roundingGamma(7.0) * (abs(b0 * tri.v0) + abs(b1 * tri.v1) + abs(b2 * tri.v2)) +
                    roundingGamma(2.0) * abs(tri.v0);
  vec3 reach =
      max(max(abs(tri.v0 - s.position), abs(tri.v1 - s.position)), abs(tri.v2 - s.position));
  float l = max(reach.x, max(reach.y, reach.z));
  vec3 spread = max(max(tri.v0, tri.v1), tri.v2) - min(min(tri.v0, tri.v1), tri.v2);
  s.retestError = roundingGamma(32.0) * spread * max(1.0, 0.5 * l * (l / length(c)));
  s.shadingNormal = s.geometricNormal;
  s.material = tri.material;
  return s;
}

// The interpolated vertex normal at (b1, b2), or `fallback` where opposite normals cancel.
vec3 triangleShadingNormal(TriangleNormals n, float b1, float b2, vec3 fallback) {
  float b0 = 1.0 - b1 - b2;
  vec3 ns = b0 * n.n0 + b1 * n.n1 + b2 * n.n2;
  return dot(ns, ns) > 0.0 ? normalize(ns) : fallback;
}
#endif
