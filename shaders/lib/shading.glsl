// Surface data at a hit, and Whitted's local lighting with shadow rays (docs/whitted.md, steps
// 2 to 4). Needs the scene buffers, materials and lights declared by the including kernel.
#ifndef CURTAIN_LIB_SHADING_GLSL
#define CURTAIN_LIB_SHADING_GLSL
#include "lib/bvh.glsl"
#include "lib/offset.glsl"
#include "lib/features.glsl"
#include "lib/warps.glsl"
#include "lib/gltf_brdf.glsl"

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

// Error bound of a point placed at org + t dir by a solver that does not bound its root (cones;
// the x and z of a height-field point): 256 ulps of the magnitudes involved, at least the fixed
// 256-ulp offset these kinds were tested with before (their tests keep passing with it).
vec3 rootPointError(vec3 org, vec3 dir, float t) {
  return roundingGamma(256.0) * (abs(org) + abs(t * dir));
}

// The error box a ray leaving s along dir must clear (lib/offset.glsl): the point's, and the
// re-test's for dir's dominant axis (chosen as lib/intersect.glsl's triangle test chooses it).
vec3 spawnError(SurfaceHit s, vec3 dir) {
  vec3 a = abs(dir);
  float r = a.x > a.y ? (a.x > a.z ? s.retestError.x : s.retestError.z)
                      : (a.y > a.z ? s.retestError.y : s.retestError.z);
  return s.positionError + vec3(r);
}

// The origin of a ray leaving s along dir to the side of the faced geometric normal nf. A sphere's
// offset then grows (x4 a step) until the sphere test itself (lib/intersect.glsl: c = |f|^2 - r^2,
// evaluated as there) puts the origin on that side, or on the surface (c = 0: both roots <= 0 for
// a ray leaving outward; for one leaving inward the far root is its exit): the a-priori bound,
// ~6 eps r of point error plus ~2.5 eps r of the test's own (c good to ~5 eps r^2), is 0.7 on a
// ground sphere of radius 1e6, whose float points mostly lie exactly on it; an origin that high
// visibly moves the shadow of a ball resting on it. At radius 1e4 the test does need ~3 eps r.
vec3 spawnOrigin(SurfaceHit s, vec3 dir, vec3 nf) {
  vec3 err = spawnError(s, dir);
  vec3 o = offsetRayOrigin(s.position, err, nf);
  if (HAS_SPHERES && s.sphere != INVALID_INDEX) {
    Sphere sp = sphereAtTime(s.sphere);
    bool outward = dot(nf, s.geometricNormal) > 0.0;
    for (int i = 0; i < 24; ++i) {
      vec3 f = o - sp.center;
      float c = dot(f, f) - sp.radius * sp.radius;
      if (outward ? c >= 0.0 : c <= 0.0) break;
      err *= 4.0;
      o = offsetRayOrigin(s.position, err, nf);
    }
  }
  return o;
}

// Recomputes the hit point from the primitive rather than from org + t * dir (pbrt-v4, sec. 6.8):
// its error is then that of a few operations on the primitive's own data, whatever t's error.
SurfaceHit surfaceAt(vec3 org, vec3 dir, Hit hit) {
  SurfaceHit s = SurfaceHit(vec3(0.0), vec3(0.0, 0.0, 1.0), vec3(0.0, 0.0, 1.0), 0u, vec3(0.0),
                            vec3(0.0), INVALID_INDEX);
  uint kind = hit.primRef >> PRIM_KIND_SHIFT;
  uint index = hit.primRef & PRIM_INDEX_MASK;
  if (HAS_TRIANGLES && kind == PRIM_TRIANGLE) {
    Triangle tri = triangleAtTime(index);
    float b0 = 1.0 - hit.b1 - hit.b2;
    s.position = b0 * tri.v0 + hit.b1 * tri.v1 + hit.b2 * tri.v2;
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
    s.positionError =
        roundingGamma(7.0) * (abs(b0 * tri.v0) + abs(hit.b1 * tri.v1) + abs(hit.b2 * tri.v2)) +
        roundingGamma(2.0) * abs(tri.v0);
    vec3 reach =
        max(max(abs(tri.v0 - s.position), abs(tri.v1 - s.position)), abs(tri.v2 - s.position));
    float l = max(reach.x, max(reach.y, reach.z));
    vec3 spread = max(max(tri.v0, tri.v1), tri.v2) - min(min(tri.v0, tri.v1), tri.v2);
    s.retestError = roundingGamma(32.0) * spread * max(1.0, 0.5 * l * (l / length(c)));
    s.shadingNormal = s.geometricNormal;
    if (HAS_SHADING_NORMALS && (tri.flags & TRIANGLE_HAS_NORMALS) != 0u) {
      TriangleNormals n = triangleNormals[index];
      vec3 ns = b0 * n.n0 + hit.b1 * n.n1 + hit.b2 * n.n2;
      if (dot(ns, ns) > 0.0) s.shadingNormal = normalize(ns);
      if (HAS_MOTION_BLUR && g_hasMotion && (tri.flags >> TRIANGLE_MOTION_SHIFT) != 0u) {
        s.shadingNormal = carriedNormal(triangleAt(index), tri, s.shadingNormal);
      }
    }
    s.material = tri.material;
  } else if (HAS_SPHERES && kind == PRIM_SPHERE) {
    Sphere sp = sphereAtTime(index);
    vec3 n = normalize(org + hit.t * dir - sp.center);
    vec3 rn = sp.radius * n;
    s.position = sp.center + rn;
    // Only a starting point for spawnOrigin, which grows the offset until the sphere test sees
    // the origin on the side it leaves to: the rounding of the sum, and 2^-34 r (eps r / 1024).
    s.positionError = roundingGamma(1.0) * abs(s.position) + vec3(sp.radius * 5.820766e-11);
    s.sphere = index;
    s.geometricNormal = n;
    s.shadingNormal = n;
    s.material = sp.material;
  } else if (HAS_HEIGHTFIELDS && kind == PRIM_HEIGHTFIELD) {
    heightfieldSurface(index, org, dir, hit.t, ivec2(hit.b1, hit.b2), s.position,
                       s.geometricNormal, s.material);
    s.shadingNormal = s.geometricNormal;
    s.positionError = rootPointError(org, dir, hit.t);
  } else if (HAS_CONES) {
    Cone c = coneAt(index);
    s.position = org + hit.t * dir;
    s.geometricNormal = coneNormal(c, s.position);
    s.shadingNormal = s.geometricNormal;
    s.positionError = rootPointError(org, dir, hit.t);
    s.material = c.material;
  }
  return s;
}

// Direction to the light, the irradiance-like factor E and the shadow-ray length for one light.
bool lightSample(Light light, vec3 p, out vec3 toLight, out vec3 e, out float dist) {
  if (HAS_DIRECTIONAL_LIGHTS && light.type == LIGHT_DIRECTIONAL) {
    toLight = -light.direction;
    e = light.intensity;
    dist = INFINITY;
    return true;
  }
  vec3 d = light.position - p;
  float d2 = dot(d, d);
  if (!(d2 > 0.0)) return false;  // a light exactly on the surface point lights nothing
  dist = sqrt(d2);
  toLight = d / dist;
  e = (light.flags & LIGHT_INVERSE_SQUARE) != 0u ? light.intensity / d2 : light.intensity;
  if (HAS_SPOT_LIGHTS && light.type == LIGHT_SPOT) {
    float cosTheta = dot(-toLight, light.direction);
    float s = clamp((cosTheta - light.spotCosOuter) /
                        max(light.spotCosInner - light.spotCosOuter, 1e-6), 0.0, 1.0);
    e *= s * s;
  }
  return true;
}

// One sample of an area light seen from p (docs/distribution.md, "Area lights"): the sampled
// point y, the unit direction and distance to it, and E = L A cosL / d^2. False when the sampled
// point faces away.
bool areaLightSample(Light light, vec3 p, vec2 u, out vec3 y, out vec3 toLight, out vec3 e,
                     out float dist) {
  vec3 n;
  float area;
  toLight = vec3(0.0);
  e = vec3(0.0);
  dist = 0.0;
  if (light.type == LIGHT_RECTANGLE) {
    vec3 c = cross(light.edgeU, light.edgeV);
    area = length(c);
    n = c / area;
    y = light.position + (u.x - 0.5) * light.edgeU + (u.y - 0.5) * light.edgeV;
  } else if (light.type == LIGHT_TRIANGLE) {
    vec3 c = cross(light.edgeU, light.edgeV);
    float l = length(c);
    area = 0.5 * l;
    n = c / l;
    float su = sqrt(u.x);
    y = light.position + su * (1.0 - u.y) * light.edgeU + su * u.y * light.edgeV;
  } else if (light.type == LIGHT_DISK) {
    vec2 d = light.radius * concentricDisk(u);
    vec3 t, b;
    orthonormalBasis(light.direction, t, b);
    y = light.position + d.x * t + d.y * b;
    area = PI * light.radius * light.radius;
    n = light.direction;
  } else {
    float z = 1.0 - 2.0 * u.x;
    float r = sqrt(max(0.0, 1.0 - z * z));
    float phi = 2.0 * PI * u.y;
    n = vec3(r * cos(phi), r * sin(phi), z);
    y = light.position + light.radius * n;
    area = 4.0 * PI * light.radius * light.radius;
  }
  vec3 d = y - p;
  float d2 = dot(d, d);
  if (!(d2 > 0.0)) return false;
  float len = sqrt(d2);
  toLight = d / len;
  float cosL = -dot(n, toLight);
  if (cosL <= 0.0) return false;
  e = light.intensity * (area * cosL / d2);
  dist = len;
  return true;
}

bool isGltfMaterial(Material m) { return HAS_GLTF_BRDF && (m.flags & MATERIAL_GLTF) != 0u; }

// A MATERIAL_GLTF material's parameters as lib/gltf_brdf.glsl takes them (gpu_types.h).
GltfSurface gltfSurfaceOf(Material m) {
  return GltfSurface(m.diffuse, m.metallic, m.roughness, m.ior, m.specularWeight, m.specular,
                     m.transmission.x);
}

// The diffuse term alone, D * diffuse (classic: kd cos; normalised: albedo cos / pi; glTF: the
// base part's reflected lobe).
vec3 diffuseTerm(Material m, vec3 n, vec3 v, vec3 l) {
  if (isGltfMaterial(m)) return gltfDiffuseCos(gltfSurfaceOf(m), n, v, l);
  float nl = dot(n, l);
  bool normalized = HAS_NORMALIZED_BRDF && (!HAS_CLASSIC_BRDF || (m.flags & MATERIAL_NORMALIZED) != 0u);
  return normalized ? m.diffuse * (nl / PI) : m.diffuse * nl;
}

// Phong terms D * diffuse + S * specular for one light direction (classic or normalised).
vec3 phong(Material m, vec3 n, vec3 v, vec3 l) {
  float nl = dot(n, l);
  vec3 r = 2.0 * nl * n - l;
  float s = pow(max(0.0, dot(r, v)), m.phongExponent);
  // With only one of the two conventions present, the test is compiled out.
  bool normalized = HAS_NORMALIZED_BRDF && (!HAS_CLASSIC_BRDF || (m.flags & MATERIAL_NORMALIZED) != 0u);
  if (normalized) {
    return m.diffuse * (nl / PI) + m.specular * ((m.phongExponent + 2.0) / (2.0 * PI) * s * nl);
  }
  return m.diffuse * nl + m.specular * s;
}
// f cos for light arriving along l at a surface seen from v, in the material's own model.
vec3 reflectedLight(Material m, vec3 n, vec3 v, vec3 l) {
  return isGltfMaterial(m) ? gltfBrdfCos(gltfSurfaceOf(m), n, v, l) : phong(m, n, v, l);
}

#endif
