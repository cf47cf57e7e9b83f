// Surface data at a hit, and Whitted's local lighting with shadow rays (docs/whitted.md, steps
// 2 to 4). Needs the scene buffers, materials and lights declared by the including kernel.
#ifndef CURTAIN_LIB_SHADING_GLSL
#define CURTAIN_LIB_SHADING_GLSL
#include "lib/bvh.glsl"
#include "lib/offset.glsl"
#include "lib/features.glsl"
#include "lib/warps.glsl"

struct SurfaceHit {
  vec3 position;
  vec3 geometricNormal;  // unit, as stored (not faced)
  vec3 shadingNormal;    // unit, as stored (not faced)
  uint material;
};

// Recomputes the hit point from the primitive rather than from org + t * dir: its error is then
// relative to the point's own magnitude, which the origin offset is scaled for.
SurfaceHit surfaceAt(vec3 org, vec3 dir, Hit hit) {
  SurfaceHit s = SurfaceHit(vec3(0.0), vec3(0.0, 0.0, 1.0), vec3(0.0, 0.0, 1.0), 0u);
  uint kind = hit.primRef >> PRIM_KIND_SHIFT;
  uint index = hit.primRef & PRIM_INDEX_MASK;
  if (HAS_TRIANGLES && kind == PRIM_TRIANGLE) {
    Triangle tri = triangleAtTime(index);
    float b0 = 1.0 - hit.b1 - hit.b2;
    s.position = b0 * tri.v0 + hit.b1 * tri.v1 + hit.b2 * tri.v2;
    s.geometricNormal = normalize(cross(tri.v1 - tri.v0, tri.v2 - tri.v0));
    s.shadingNormal = s.geometricNormal;
    if (HAS_SHADING_NORMALS && (tri.flags & TRIANGLE_HAS_NORMALS) != 0u) {
      TriangleNormals n = triangleNormals[index];
      vec3 ns = b0 * n.n0 + hit.b1 * n.n1 + hit.b2 * n.n2;
      if (dot(ns, ns) > 0.0) s.shadingNormal = normalize(ns);
    }
    s.material = tri.material;
  } else if (HAS_SPHERES && kind == PRIM_SPHERE) {
    Sphere sp = sphereAtTime(index);
    vec3 n = normalize(org + hit.t * dir - sp.center);
    s.position = sp.center + sp.radius * n;
    s.geometricNormal = n;
    s.shadingNormal = n;
    s.material = sp.material;
  } else if (HAS_HEIGHTFIELDS && kind == PRIM_HEIGHTFIELD) {
    heightfieldSurface(index, org, dir, hit.t, ivec2(hit.b1, hit.b2), s.position,
                       s.geometricNormal, s.material);
    s.shadingNormal = s.geometricNormal;
  } else if (HAS_CONES) {
    Cone c = cones[index];
    s.position = org + hit.t * dir;
    s.geometricNormal = coneNormal(c, s.position);
    s.shadingNormal = s.geometricNormal;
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
#endif
