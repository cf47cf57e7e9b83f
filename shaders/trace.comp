#version 460
#extension GL_GOOGLE_include_directive : require
// The trace kernel: one invocation per pixel, up to samplesPerDispatch samples each. The ray tree is
// flattened into an explicit stack of pending rays (docs/whitted.md); every node adds
// throughput * (local lighting) to the pixel, so the order of expansion does not matter.
// Distribution effects (docs/distribution.md) draw their sample values from host-made tables.
#include "lib/common.glsl"
// The traversal tests glTF alpha masks (lib/alpha_mask.glsl): this kernel binds the textures.
#define CURTAIN_TRAVERSAL_ALPHA
#include "lib/frame.glsl"
#include "lib/shading.glsl"
#include "lib/optics.glsl"
#include "lib/sample_values.glsl"
#include "lib/camera.glsl"
#include "lib/environment.glsl"
#include "lib/surface_textures.glsl"
#include "lib/media_transport.glsl"
#include "lib/spectrum.glsl"
#include "lib/dispersion.glsl"

layout(local_size_x = TRACE_GROUP_X, local_size_y = TRACE_GROUP_Y) in;

// Pending-ray capacity: maxDepth + 1 suffices (each pop pushes at most two, one of which is
// popped next), so the host sets it per render and the driver sizes the private array.
layout(constant_id = 0) const uint RAY_STACK_CAPACITY = DEFAULT_MAX_DEPTH + 1u;

layout(scalar, binding = BINDING_ACCUM) buffer AccumBuffer { vec4 accum[]; };
layout(scalar, binding = BINDING_ACCUM_ODD) buffer AccumOddBuffer { vec4 accumOdd[]; };
layout(scalar, binding = BINDING_ACCUM_COMPENSATION) buffer AccumCompensationBuffer {
  vec3 accumCompensation[];
};
layout(scalar, binding = BINDING_COUNTERS) buffer CounterBuffer { uint counters[]; };

struct PendingRay {
  vec3 origin;
  vec3 dir;
  vec3 weight;  // product of the reflection/refraction weights: decides the contribution cut-off
  vec3 scale;   // weight times the Beer-Lambert transmittance of the segments before this ray
  vec3 sigma;   // absorption of the medium this ray travels in
  uint depth;   // 1 for camera rays
  float path;   // distance travelled from the camera to this ray's origin (ray cones)
};

uint countRays[COUNTER_COUNT];

// Spectral transport (docs/spectral.md; tables and dispersion in BINDING_DISPERSION, declared by
// lib/spectrum.glsl). The full variant also runs RGB scenes: the wavelength table, made only for
// spectral scenes, decides at run time. `lambdas`: the sample's hero wavelength (x) and its two
// companions, in nm.
bool spectralRun = false;
vec3 lambdas = vec3(0.0);

// Direct light at a hit from every light, with one shadow ray each (whitted.md step 4; area
// lights: one sample each, distribution.md).
vec3 directLight(Material m, SurfaceHit s, vec3 n, vec3 nf, vec3 v, uint bounce, RayTime rt,
                 uvec2 pixel, uint sampleIndex) {
  vec3 p = s.position;
  vec3 sum = vec3(0.0);
  for (uint i = 0u; i < frame.lightCount; ++i) {
    Light light = lights[i];
    if (HAS_SPECTRAL && spectralRun) light.intensity = liftEmission3(light.intensity, lambdas);
    vec3 l, e, target;
    float dist, reach = 1.0;
    if (HAS_AREA_LIGHTS && light.type >= LIGHT_RECTANGLE) {
      vec2 u = samplePoint(lightDimension(bounce), bounce, i, pixel, sampleIndex);
      if (!areaLightSample(light, p, u, target, l, e, dist)) continue;
      reach = 1.0 - 1e-4;  // stop short of the emitter so that it does not block itself
    } else if (!lightSample(light, p, l, e, dist)) {
      continue;
    } else {
      target = light.position;
    }
    if (dot(n, l) <= 0.0) continue;
    countRays[COUNTER_SHADOW]++;
    // Below the facet's own plane (shading normals): the facet itself blocks the light.
    if (dot(nf, l) <= 0.0) continue;
    // Its own origin: the triangle re-test term depends on the ray's dominant axis.
    vec3 shadowOrigin = spawnOrigin(s, l, nf, rt);
    // The shadow ray runs from the offset origin to the light's point, not parallel to p -> y:
    // near an emitter the offset can be comparable to 1e-4 |y - p| and a parallel ray would end
    // beyond the emitter's plane, inside the light's own geometry (pbrt's SpawnRayTo). Shading
    // keeps using p's direction l and E (docs/distribution.md, "Area lights").
    vec3 sl = l;
    float sd = dist;
    if (!isinf(dist)) {
      vec3 d = target - shadowOrigin;
      float len = length(d);
      if (len > 0.0 && dot(d, l) > 0.0) {
        sl = d / len;
        sd = len;
      }
    }
    const bool unshadowed =  // tests only (shared/config.h)
        TEST_FAULT == TEST_FAULT_POINT_LIGHT_UNSHADOWED && light.type == LIGHT_POINT;
    if (!unshadowed && anyHit(shadowOrigin, sl, sd * reach, rt)) continue;
    if (mediaRun()) e *= globalShadowTransmittance(shadowOrigin, sl, sd * reach);  // media.md
    sum += e * reflectedLight(m, n, v, l);
  }
  if (HAS_ENVIRONMENT && frame.environment.kind != ENV_NONE) {
    // One shadow ray toward the environment (docs/environment.md): a constant sky is sampled by
    // cosine about the shading normal, a map by its own distribution. It lights the diffuse term
    // only: the reflection ray, which sees the environment when it leaves, carries the rest.
    vec2 u = samplePoint(lightDimension(bounce), bounce, frame.lightCount, pixel, sampleIndex);
    vec3 l;
    float pdf;
    if (frame.environment.kind == ENV_CONSTANT) {
      l = normalize(sampleCosineHemisphere(n, u));
      pdf = max(dot(n, l), 0.0) / PI;
    } else {
      l = sampleEnvironment(frame.environment, u, pdf);
    }
    if (pdf > 0.0 && dot(n, l) > 0.0) {
      countRays[COUNTER_SHADOW]++;
      if (dot(nf, l) > 0.0 && !anyHit(spawnOrigin(s, l, nf, rt), l, INFINITY, rt)) {
        vec3 sky = environmentRadiance(frame.environment, l);
        if (HAS_SPECTRAL && spectralRun) sky = liftEmission3(sky, lambdas);
        if (mediaRun()) sky *= globalShadowTransmittance(s.position, l, INFINITY);
        sum += sky * (diffuseTerm(m, n, v, l) / pdf);
      }
    }
  }
  return sum;
}

vec3 traceRayTree(vec3 origin, vec3 dir, RayTime rt, uvec2 pixel, uint sampleIndex) {
  PendingRay stack[RAY_STACK_CAPACITY];
  uint sp = 0u;
  // Parallel to the stack: the medium each ray travels in (shared/media.h), and a count of the
  // segments so far, which keys their medium samples (docs/media.md).
  uint mediumAt[RAY_STACK_CAPACITY];
  mediumAt[0] = MEDIUM_GLOBAL;
  uint mediumSegment = 0u;
  stack[sp++] = PendingRay(origin, dir, vec3(1.0), vec3(1.0), vec3(0.0), 1u, 0.0);
  vec3 radiance = vec3(0.0);
  // Parallel to the stack: the ray's companion wavelengths have dropped out (docs/spectral.md).
  bool heroOnlyAt[RAY_STACK_CAPACITY];
  if (HAS_SPECTRAL) heroOnlyAt[0] = false;
  vec3 ambient = frame.ambient;
  if (HAS_SPECTRAL && spectralRun) ambient = liftEmission3(ambient, lambdas);
  while (sp > 0u) {
    PendingRay ray = stack[--sp];
    bool rayHeroOnly = HAS_SPECTRAL && heroOnlyAt[sp];
    Hit hit = closestHit(ray.origin, ray.dir, INFINITY, rt);
    if (ray.depth == 1u && hit.primRef != INVALID_INDEX) countRays[COUNTER_CAMERA_HITS]++;
    uint rayMedium = HAS_MEDIA ? mediumAt[sp] : MEDIUM_GLOBAL;
    if (mediaRun()) {
      // Single scattering along this segment and its transmittance (docs/media.md).
      float tEnd = hit.primRef == INVALID_INDEX ? INFINITY : hit.t;
      uint shadows = 0u;
      vec3 extra = HAS_ABSORPTION ? ray.sigma : vec3(0.0);
      radiance += ray.scale * mediumInscatter(rayMedium, ray.origin, ray.dir, tEnd, extra, rt,
                                              pixel, sampleIndex, mediumSegment++, shadows);
      countRays[COUNTER_SHADOW] += shadows;
      ray.scale *= mediumTransmittance(mediumRecord(rayMedium), ray.origin, ray.dir, tEnd);
    }
    if (hit.primRef == INVALID_INDEX) {
      // The full variant also runs scenes without an environment: the kind decides at run time.
      bool env = HAS_ENVIRONMENT && frame.environment.kind != ENV_NONE &&
                 !(ray.depth == 1u && frame.environment.hiddenFromCamera != 0u);
      vec3 sky = env ? environmentRadiance(frame.environment, ray.dir) : frame.background;
      if (HAS_SPECTRAL && spectralRun) sky = liftEmission3(sky, lambdas);
      radiance += ray.scale * sky;
      continue;
    }
    vec3 scale = HAS_ABSORPTION ? ray.scale * exp(-ray.sigma * hit.t) : ray.scale;
    SurfaceHit s = surfaceAt(ray.origin, ray.dir, hit, rt);
    Material m = materials[s.material];
    // The full variant also runs scenes without textures, whose slot buffer is the 16-byte
    // placeholder: its length (0 records) decides at run time.
    if (HAS_TEXTURES && (hit.primRef >> PRIM_KIND_SHIFT) == PRIM_TRIANGLE &&
        uint(materialTextures.length()) > s.material) {
      // The cone keeps the camera's per-pixel spread through every bounce (docs/textures.md).
      uint triangle = hit.primRef & PRIM_INDEX_MASK;
      float coneWidth = frame.pixelSpreadAngle * (ray.path + hit.t);
      m = texturedMaterial(m, s.material, triangle, hit.b1, hit.b2, coneWidth, ray.dir,
                           s.geometricNormal);
      s.shadingNormal = normalMapped(s.material, triangle, hit.b1, hit.b2, coneWidth, ray.dir,
                                     s.geometricNormal, s.shadingNormal);
    }
    // Spectral: the material's colours at the sample's three wavelengths (after its textures).
    if (HAS_SPECTRAL && spectralRun) m = spectralMaterial(m, lambdas);
    bool entering = dot(ray.dir, s.geometricNormal) < 0.0;
    vec3 n = entering ? s.shadingNormal : -s.shadingNormal;
    vec3 nf = entering ? s.geometricNormal : -s.geometricNormal;
    vec3 v = -ray.dir;
    uint bounce = ray.depth - 1u;

    vec3 local = vec3(0.0);
    if (HAS_EMISSION) local += m.emission;
    if (HAS_AMBIENT) local += ambient * m.diffuse;
    local += directLight(m, s, n, nf, v, bounce, rt, pixel, sampleIndex);
    radiance += scale * local;

    if (!(HAS_REFLECTION || HAS_REFRACTION) || ray.depth >= frame.maxDepth) continue;
    float cosI = max(0.0, dot(v, n));
    bool thin = HAS_THIN_WALLED && (m.flags & MATERIAL_THIN_WALLED) != 0u;
    float eta = (entering || thin) ? 1.0 / m.ior : m.ior;
    // A dispersive interface: one eta per wavelength; the refracted ray follows the hero's.
    bool dispersive = false;
    vec3 etas = vec3(eta);
    if (HAS_SPECTRAL && spectralRun && HAS_REFRACTION && !thin) {
      MaterialDispersion md = materialDispersion(s.material);
      if (md.model != DISPERSION_NONE) {
        vec3 iors = dispersiveIor3(md, m.ior, lambdas);
        etas = entering ? 1.0 / iors : iors;
        eta = etas.x;
        dispersive = true;
      }
    }
    vec3 wR, wT;
    vec3 refracted = ray.dir;
    bool canRefract = HAS_REFRACTION && (thin || refractDir(ray.dir, n, eta, refracted));
    vec3 reflected = reflectDir(ray.dir, n);
    if (isGltfMaterial(m)) {
      // The specular lobe by its visible normals (a mirror when smooth), and the transmitted
      // share of the base, tinted by the base colour (KHR_materials_transmission), along the
      // smooth refraction.
      GltfSurface g = gltfSurfaceOf(m);
      vec2 u = HAS_GLOSSY && !gltfIsSmooth(g)
                   ? samplePoint(glossDimension(bounce), bounce, 0u, pixel, sampleIndex)
                   : vec2(0.5);
      GltfSpecularSample spec = gltfSampleSpecular(g, n, v, u);
      reflected = spec.direction;
      wR = spec.weight;
      wT = m.diffuse * gltfTransmissionShare(g, cosI);
    } else if (HAS_FRESNEL && (m.flags & MATERIAL_FRESNEL_DIELECTRIC) != 0u) {
      float f = fresnelDielectric(cosI, eta);
      wR = m.reflection * f;
      wT = m.transmission * (1.0 - f);
    } else if (HAS_SCHLICK && (m.flags & MATERIAL_SCHLICK_CONDUCTOR) != 0u) {
      wR = fresnelSchlick(m.reflection, cosI);
      wT = vec3(0.0);
    } else {
      wR = m.reflection;
      wT = m.transmission;
      if (!canRefract && HAS_REFRACTION) { wR += wT; wT = vec3(0.0); }
    }
    if (HAS_SPECTRAL && dispersive) {
      // Fresnel and total internal reflection per wavelength; the companions drop out of the
      // refracted ray and the hero carries their share (x3, once per path; Wilkie et al. 2014).
      if (!isGltfMaterial(m)) dispersiveWeights(m, cosI, etas, wR, wT);
      wT = vec3(wT.x * (rayHeroOnly ? 1.0 : 3.0), 0.0, 0.0);
    }
    if (!canRefract) wT = vec3(0.0);
    if (HAS_GLOSSY && m.roughness > 0.0 && !isGltfMaterial(m)) {
      // Glossy reflection: one direction from the normalised Phong lobe around the mirror one.
      float alpha = max(m.roughness * m.roughness, 1e-4);
      float g = max(2.0 / (alpha * alpha) - 2.0, 0.0);
      reflected = normalize(samplePhongLobe(reflected, g,
                                            samplePoint(glossDimension(bounce), bounce, 0u, pixel, sampleIndex)));
    }
    // A direction on the wrong side of the geometric surface (shading normals) is not traced.
    if (!HAS_REFLECTION || dot(reflected, nf) <= 0.0) wR = vec3(0.0);
    if (dot(refracted, nf) >= 0.0) wT = vec3(0.0);

    // Push the refracted ray first so the reflected one is expanded next (depth-first).
    if (HAS_SPECTRAL && sp < RAY_STACK_CAPACITY) heroOnlyAt[sp] = rayHeroOnly || dispersive;
    if (HAS_MEDIA && sp < RAY_STACK_CAPACITY) {
      mediumAt[sp] = thin ? rayMedium : (entering ? 1u + s.material : MEDIUM_GLOBAL);
    }
    vec3 weightT = ray.weight * wT;
    if (maxComponent(weightT) >= frame.minContribution && maxComponent(weightT) > 0.0) {
      if (sp < RAY_STACK_CAPACITY) {
        vec3 sigmaT = (!HAS_ABSORPTION || thin) ? ray.sigma : (entering ? m.absorption : vec3(0.0));
        stack[sp++] = PendingRay(spawnOrigin(s, refracted, -nf, rt), refracted, weightT, scale * wT,
                                 sigmaT, ray.depth + 1u, ray.path + hit.t);
        countRays[COUNTER_REFRACTED]++;
      } else {
        countRays[COUNTER_STACK_OVERFLOW]++;
      }
    }
    if (HAS_SPECTRAL && sp < RAY_STACK_CAPACITY) heroOnlyAt[sp] = rayHeroOnly;
    if (HAS_MEDIA && sp < RAY_STACK_CAPACITY) mediumAt[sp] = rayMedium;
    vec3 weightR = ray.weight * wR;
    if (maxComponent(weightR) >= frame.minContribution && maxComponent(weightR) > 0.0) {
      if (sp < RAY_STACK_CAPACITY) {
        stack[sp++] = PendingRay(spawnOrigin(s, reflected, nf, rt), reflected, weightR, scale * wR,
                                 ray.sigma, ray.depth + 1u, ray.path + hit.t);
        countRays[COUNTER_REFLECTED]++;
      } else {
        countRays[COUNTER_STACK_OVERFLOW]++;
      }
    }
  }
  return radiance;
}

void main() {
  // The workgroup's 8x8 pixels in Morton order (x from the invocation index's even bits, y from
  // its odd bits), so that 8 consecutive invocations (one lavapipe SIMD group) trace a 4x2 block
  // rather than a row of 8: the bench_trace batches' tiled order (host/embree/ray_batches.h).
  uint li = gl_LocalInvocationIndex;
  uvec2 inTile = uvec2((li & 1u) | ((li >> 1u) & 2u) | ((li >> 2u) & 4u),
                       ((li >> 1u) & 1u) | ((li >> 2u) & 2u) | ((li >> 3u) & 4u));
  uvec2 pixel = gl_WorkGroupID.xy * uvec2(TRACE_GROUP_X, TRACE_GROUP_Y) + inTile;
  if (pixel.x >= frame.imageSize.x || pixel.y >= frame.imageSize.y) return;
  for (uint i = 0u; i < COUNTER_COUNT; ++i) countRays[i] = 0u;
  spectralRun = HAS_SPECTRAL && frame.tableOffsets[SAMPLE_DIM_WAVELENGTH] != INVALID_INDEX;
  RayTime rt = RayTime(frame.camera.shutterOpen, frame.hasMotion != 0u,
                       vec2(frame.camera.shutterOpen, frame.camera.shutterClose));
  // The accumulation contract (docs/scale_out.md): each sample is added to the pixel's running
  // float sum in sample index order, the rgb sum compensated (Kahan; its compensation kept in its
  // own buffer between dispatches), so the sums do not depend on how the samples were split into
  // dispatches (N samples in one dispatch or in many give the same bits), and the rgb sum stays
  // within 2 u of the exact sum of the samples whatever their number (u = 2^-24).
  uint idx = pixel.y * frame.imageSize.x + pixel.x;
  vec4 sumAll = accum[idx], sumOdd = accumOdd[idx];
  precise vec3 compensation = accumCompensation[idx];
  // The pixel's own next sample (its count says how far it got) up to the dispatch's end.
  uint held = uint(sumAll.w);
  uint sampleBegin = frame.firstSample + held;
  uint sampleStop = max(sampleBegin, min(frame.sampleEnd, sampleBegin + frame.samplesPerDispatch));
  for (uint sampleIndex = sampleBegin;; ++sampleIndex) {
    if (sampleIndex >= sampleStop) {
      // Only the iteration after the last sample stores the sums: a loop that lavapipe's loop
      // limiter ends early never gets here, even when it cuts the last sample, and its pixel
      // keeps its sums as they were, to be traced again (COUNTER_FINISHED). The store and the
      // count stay inside the loop: after it, a compiler may take the loop's only exit as given.
      accum[idx] = sumAll;
      accumOdd[idx] = sumOdd;
      accumCompensation[idx] = compensation;
      atomicAdd(counters[COUNTER_FINISHED], 1u);
      break;
    }
    vec2 sub = samplePoint(SAMPLE_DIM_PIXEL, 0u, 0u, pixel, sampleIndex);
    if (frame.pixelFilter == FILTER_TENT) sub = vec2(tentWarp(sub.x), tentWarp(sub.y));
    vec2 lens = HAS_DEPTH_OF_FIELD ? samplePoint(SAMPLE_DIM_LENS, 0u, 0u, pixel, sampleIndex) : vec2(0.5);
    rt.time = frame.camera.shutterOpen;
    if (HAS_MOTION_BLUR && rt.moving) {
      rt.time = mix(frame.camera.shutterOpen, frame.camera.shutterClose,
                    samplePoint(SAMPLE_DIM_TIME, 0u, 0u, pixel, sampleIndex).x);
    }
    uvec2 film = frame.imageSize;
    if (frame.cornerRays != 0u) {
      // The SPD's convention: 513 x 513 rays through the corners of a 512 x 512 image.
      film -= uvec2(1u);
      sub = vec2(0.0);
    }
    if (HAS_SPECTRAL && spectralRun) {
      lambdas = frame.fixedWavelength > 0.0
                    ? vec3(frame.fixedWavelength)
                    : sampleHeroWavelengths(
                          samplePoint(SAMPLE_DIM_WAVELENGTH, 0u, 0u, pixel, sampleIndex).x);
      mediumLambdas = lambdas;  // the media's records at these wavelengths (docs/media.md)
    }
    vec3 origin, dir;
    vec3 l = vec3(0.0);
    if (cameraRay(frame.camera, pixel, film, sub, lens, origin, dir)) {
      countRays[COUNTER_CAMERA]++;
      l = traceRayTree(origin, dir, rt, pixel, sampleIndex);
    }
    // One wavelength: the three channels are three estimates of its radiance (a dispersive
    // refraction leaves the hero alone, x3), so their mean is the estimate.
    if (HAS_SPECTRAL && spectralRun) {
      l = frame.fixedWavelength > 0.0 ? vec3((l.x + l.y + l.z) / 3.0) : spectralToRgb(l, lambdas);
    }
    // Kahan's step; `precise` forbids the compiler from fusing or reordering it away.
    precise vec3 y = l - compensation;
    precise vec3 t = sumAll.xyz + y;
    compensation = (t - sumAll.xyz) - y;
    sumAll = vec4(t, sumAll.w + 1.0);
    // The "odd" half-buffer takes one sample of each pair (2k, 2k+1), which one chosen by a hash
    // of k. Not plain parity: in a (0,2)-sequence (PMJ02) each pair splits across the halves of
    // both axes in a pattern the index fixes, so the even and the odd samples converge to
    // different limits and their difference never shrinks (renderer.h, Renderer::estimateError).
    if (((sampleIndex ^ pcgHash(sampleIndex >> 1u)) & 1u) != 0u) sumOdd += vec4(l, 1.0);
  }
  // No loop below: a limiter that has run out ends loops at once. A finished pixel stored its
  // sums above; storing them again changes nothing.
  if (frame.keepCutSamples != 0u) {
    accum[idx] = sumAll;
    accumOdd[idx] = sumOdd;
    accumCompensation[idx] = compensation;
  }
  if (countRays[COUNTER_CAMERA] != 0u) atomicAdd(counters[COUNTER_CAMERA], countRays[COUNTER_CAMERA]);
  if (countRays[COUNTER_REFLECTED] != 0u) atomicAdd(counters[COUNTER_REFLECTED], countRays[COUNTER_REFLECTED]);
  if (countRays[COUNTER_REFRACTED] != 0u) atomicAdd(counters[COUNTER_REFRACTED], countRays[COUNTER_REFRACTED]);
  if (countRays[COUNTER_SHADOW] != 0u) atomicAdd(counters[COUNTER_SHADOW], countRays[COUNTER_SHADOW]);
  if (countRays[COUNTER_CAMERA_HITS] != 0u) {
    atomicAdd(counters[COUNTER_CAMERA_HITS], countRays[COUNTER_CAMERA_HITS]);
  }
  if (countRays[COUNTER_STACK_OVERFLOW] != 0u) {
    atomicAdd(counters[COUNTER_STACK_OVERFLOW], countRays[COUNTER_STACK_OVERFLOW]);
  }
}
