// Surface data at a hit, and Whitted's local lighting with shadow rays (docs/whitted.md, steps
// 2 to 4). Needs the scene buffers, materials and lights declared by the including kernel.
#ifndef CURTAIN_LIB_SHADING_GLSL
#define CURTAIN_LIB_SHADING_GLSL
#include "lib/bvh.glsl"
#include "lib/offset.glsl"
#include "lib/features.glsl"
#include "lib/warps.glsl"
#include "lib/gltf_brdf.glsl"

// The error box a ray leaving s along dir must clear (lib/offset.glsl): the point's, and the
// re-test's for dir's dominant axis (chosen as lib/triangle.glsl's test chooses it).
vec3 spawnError(SurfaceHit s, vec3 dir) {
  vec3 a = abs(dir);
  float r = a.x > a.y ? (a.x > a.z ? s.retestError.x : s.retestError.z)
                      : (a.y > a.z ? s.retestError.y : s.retestError.z);
  return s.positionError + vec3(r);
}

// The origin of a ray leaving s along dir (at time rt) to the side of the faced geometric normal
// nf. A sphere's offset then grows (x4 a step) until the sphere test itself (lib/sphere.glsl: c = |f|^2 - r^2,
// evaluated as there) puts the origin on that side, or on the surface (c = 0: both roots <= 0 for
// a ray leaving outward; for one leaving inward the far root is its exit): the a-priori bound,
// ~6 eps r of point error plus ~2.5 eps r of the test's own (c good to ~5 eps r^2), is 0.7 on a
// ground sphere of radius 1e6, whose float points mostly lie exactly on it; an origin that high
// visibly moves the shadow of a ball resting on it. At radius 1e4 the test does need ~3 eps r.
vec3 spawnOrigin(SurfaceHit s, vec3 dir, vec3 nf, RayTime rt) {
  vec3 err = spawnError(s, dir);
  vec3 o = offsetRayOrigin(s.position, err, nf);
  if (HAS_SPHERES && s.sphere != INVALID_INDEX) {
    Sphere sp = sphereAtTime(s.sphere, rt);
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
  if (TEST_FAULT == TEST_FAULT_AREA_LIGHT_PDF) e /= 1.05;  // tests only (shared/config.h)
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
