// What a ray test returns (Hit) and the surface the shading reads at it (SurfaceHit): shared by
// the traversal (lib/bvh.glsl), every primitive kind's file (lib/triangle.glsl, sphere.glsl,
// cone.glsl, heightfield.glsl) and the dispatch over them (lib/primitives.glsl).
#ifndef CURTAIN_LIB_HIT_GLSL
#define CURTAIN_LIB_HIT_GLSL
#include "lib/common.glsl"
#include "lib/offset.glsl"

struct Hit {
  float t;
  uint primRef;  // INVALID_INDEX on a miss
  // Triangles: the barycentric weights of v1 and v2. Height fields: the cell (x, z) hit, exact
  // as floats below 2^24. Other kinds: 0.
  float b1;
  float b2;
  // The instance whose mesh was hit (primRef then names the mesh's triangle, in object space;
  // lib/instance.glsl), or INVALID_INDEX for a world primitive.
  uint instance;
};

struct SurfaceHit {
  vec3 position;
  vec3 geometricNormal;  // unit, as stored (not faced)
  vec3 shadingNormal;    // unit, as stored (not faced)
  uint material;
  // How far position may lie from the surface as a test re-intersecting it sees it, which
  // lib/offset.glsl moves spawned origins past: per axis, the point's own rounding; and the
  // re-test's rounding as a distance, component k for a ray whose dominant axis is k (spawnError).
  vec3 positionError;
  vec3 retestError;
  uint sphere;  // the sphere's index on a sphere hit (spawnOrigin), else INVALID_INDEX
};

SurfaceHit noSurface() {
  return SurfaceHit(vec3(0.0), vec3(0.0, 0.0, 1.0), vec3(0.0, 0.0, 1.0), 0u, vec3(0.0), vec3(0.0),
                    INVALID_INDEX);
}

// Error bound of a point placed at org + t dir by a solver that does not bound its root (cones;
// the x and z of a height-field point): 256 ulps of the magnitudes of origin and travel.
vec3 rootPointError(vec3 org, vec3 dir, float t) {
  return roundingGamma(256.0) * (abs(org) + abs(t * dir));
}
#endif
