// Single scattering in the trace kernel (docs/media.md): the scene's Medium[] table
// (shared/media.h), the global medium's transmittance for shadow rays, and the light scattered
// once toward the eye along a ray segment, with one distance sample per segment and light
// (equiangular for point and spot lights, exponential otherwise) and one shadow ray each.
// Multiple scattering is not modelled. Needs lib/frame.glsl, lib/shading.glsl (lights, shadow
// rays, spawnOrigin) and lib/media.glsl. In a spectral render the records and the lights are
// seen at the sample's wavelengths (mediumLambdas, docs/media.md "Spectral transport").
#ifndef CURTAIN_LIB_MEDIA_TRANSPORT_GLSL
#define CURTAIN_LIB_MEDIA_TRANSPORT_GLSL
#include "lib/media.glsl"
#include "lib/sampling.glsl"
#include "lib/spectrum.glsl"

layout(scalar, binding = BINDING_MEDIA) readonly buffer MediumBuffer { Medium media[]; };

// Whether this render has media: the full variant also runs scenes without, whose media buffer
// is the 16-byte placeholder (0 records).
bool mediaRun() { return HAS_MEDIA && media.length() > 0; }

// The spectral kernel's wavelengths (nm) for the current camera sample, one per channel; 0 in an
// RGB render, which then reads the records unchanged.
vec3 mediumLambdas = vec3(0.0);
bool mediumSpectral() { return HAS_SPECTRAL && mediumLambdas.x > 0.0; }

// Record mi at the current sample's wavelengths: absorption and non-Rayleigh scattering lifted as
// reflectances are (lib/spectrum.glsl), Rayleigh scattering by its lambda^-4 law from the green
// channel's coefficient, read as the value at RAYLEIGH_LAMBDA_G = 550 nm (shared/media.h).
Medium mediumRecord(uint mi) {
  Medium m = media[mi];
  if (mediumSpectral()) {
    m.sigmaA = liftReflectance3(m.sigmaA, mediumLambdas);
    if (m.phase == PHASE_RAYLEIGH) {
      float ref = m.sigmaS.y;
      m.sigmaS = vec3(rayleighSigmaS(ref, RAYLEIGH_LAMBDA_G, mediumLambdas.x),
                      rayleighSigmaS(ref, RAYLEIGH_LAMBDA_G, mediumLambdas.y),
                      rayleighSigmaS(ref, RAYLEIGH_LAMBDA_G, mediumLambdas.z));
    } else {
      m.sigmaS = liftReflectance3(m.sigmaS, mediumLambdas);
    }
  }
  return m;
}

// The global medium's transmittance along a shadow ray o + t l, 0 <= t <= dist.
vec3 globalShadowTransmittance(vec3 o, vec3 l, float dist) {
  return mediumTransmittance(mediumRecord(MEDIUM_GLOBAL), o, l, dist);
}

// A value in [0, 1) for distance and light-point samples: a hash of the pixel, the sample, the
// ray-tree node and k, independent of the sample tables (whose dimensions belong to the surface
// effects, shared/gpu_types.h): plain random sampling.
float mediumRandom(uvec2 pixel, uint sampleIndex, uint node, uint k) {
  uint key = pcgHash(frame.seed ^ 0x6D656469u) + node * 0x9E3779B9u + k * 0x85EBCA6Bu;
  return hashToUnitFloat(pcgHash(pixel.x + pcgHash(pixel.y + pcgHash(sampleIndex ^ pcgHash(key)))));
}

// Light from `light` (one point u of an area light) reaching x in medium mi, times the
// visibility and the media's transmittance: e, from direction l. From inside a closed object
// (mi = 1 + material) the object's own boundary is clear for shadow rays (index-matched: no
// refraction, no Fresnel), so a scattering point inside glass sees a light outside; any other
// surface blocks.
bool mediumLightAt(uint mi, vec3 x, Light light, vec2 u, vec3 extraSigma, RayTime rt,
                   out vec3 l, out vec3 e) {
  vec3 target;
  float dist, reach = 1.0;
  if (HAS_AREA_LIGHTS && light.type >= LIGHT_RECTANGLE) {
    if (!areaLightSample(light, x, u, target, l, e, dist)) return false;
    reach = 1.0 - 1e-4;  // short of the emitter, as the surfaces' shadow rays
  } else if (!lightSample(light, x, l, e, dist)) {
    return false;
  }
  float sd = dist * reach;
  if (mi == MEDIUM_GLOBAL) {
    if (anyHit(x, l, sd, rt)) return false;
    e *= globalShadowTransmittance(x, l, sd);
    return true;
  }
  vec3 inside = mediumSigmaT(mediumRecord(mi)) + extraSigma;
  Hit h = closestHit(x, l, sd, rt);
  if (h.primRef == INVALID_INDEX) {
    e *= transmittanceOver(inside, sd);
    return true;
  }
  SurfaceHit s = surfaceAt(x, l, h, rt);
  if (s.material + 1u != mi) return false;
  vec3 nf = dot(l, s.geometricNormal) > 0.0 ? s.geometricNormal : -s.geometricNormal;
  vec3 y = spawnOrigin(s, l, nf, rt);
  float rest = isinf(sd) ? INFINITY : max(sd - h.t, 0.0);
  if (anyHit(y, l, rest, rt)) return false;
  e *= transmittanceOver(inside, h.t) * globalShadowTransmittance(y, l, rest);
  return true;
}

// Exponential distance sampling for media whose channels differ (air: blue's extinction is 5.7
// times red's): u picks one channel's extinction uniformly and samples t by it; the pdf is the
// mixture of the three (one-sample balance heuristic, as pbrt-v4's chromatic media choose a
// wavelength), so the channel whose integrand decays slowest is not left to a rare tail.
float channelMixtureSample(vec3 sigma, float ta, float tb, float u, out float pdf) {
  float c = min(floor(u * 3.0), 2.0);
  float single;
  float t = exponentialSample(sigma[int(c)], ta, tb, u * 3.0 - c, single);
  pdf = (exponentialPdf(sigma.x, ta, tb, t) + exponentialPdf(sigma.y, ta, tb, t) +
         exponentialPdf(sigma.z, ta, tb, t)) * (1.0 / 3.0);
  return t;
}

// Radiance scattered once toward -d along o + t d, 0 < t < tEnd, in medium mi, from every
// light; extraSigma (the interior's Material.absorption, shared/media.h) adds to the
// extinction. One distance sample per light; shadowRays counts the shadow rays traced.
vec3 mediumInscatter(uint mi, vec3 o, vec3 d, float tEnd, vec3 extraSigma, RayTime rt,
                     uvec2 pixel, uint sampleIndex, uint node, inout uint shadowRays) {
  Medium m = mediumRecord(mi);
  if (!(maxComponent(m.sigmaS) > 0.0)) return vec3(0.0);
  float ta, tb;
  if (!mediumInterval(m, o, d, tEnd, ta, tb)) return vec3(0.0);
  vec3 sigmaT = mediumSigmaT(m);
  vec3 all = sigmaT + extraSigma;
  vec3 sum = vec3(0.0);
  for (uint i = 0u; i < frame.lightCount; ++i) {
    Light light = lights[i];
    if (mediumSpectral()) light.intensity = liftEmission3(light.intensity, mediumLambdas);
    float u = mediumRandom(pixel, sampleIndex, node, 3u * i);
    float t, pdf;
    if (light.type == LIGHT_POINT || light.type == LIGHT_SPOT) {
      t = equiangularSample(equiangularSetup(o, d, light.position, ta, tb), u, pdf);
    } else {
      t = channelMixtureSample(all, ta, tb, u, pdf);
    }
    if (!(pdf > 0.0) || isinf(t)) continue;
    vec2 ua = vec2(mediumRandom(pixel, sampleIndex, node, 3u * i + 1u),
                   mediumRandom(pixel, sampleIndex, node, 3u * i + 2u));
    vec3 x = o + t * d;
    vec3 l, e;
    shadowRays++;
    if (!mediumLightAt(mi, x, light, ua, extraSigma, rt, l, e)) continue;
    vec3 view = transmittanceOver(sigmaT, t - ta) * transmittanceOver(extraSigma, t);
    sum += view * m.sigmaS * (mediumPhase(m, dot(l, d)) / pdf) * e;
  }
  return sum;
}
#endif
