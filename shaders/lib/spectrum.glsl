// Hero-wavelength spectral transport (docs/spectral.md; Wilkie et al. 2014, "Hero Wavelength
// Spectral Sampling"): a camera sample carries three wavelengths, one per channel of the kernel's
// vec3 colour algebra, so every shading routine runs unchanged on spectral samples. This file:
// wavelength sampling, the RGB -> spectrum lift and the spectrum -> linear sRGB conversion.
// Host twin (double, independent): host/core/spectral/spectrum.h.
#ifndef CURTAIN_LIB_SPECTRUM_GLSL
#define CURTAIN_LIB_SPECTRUM_GLSL
#include "shared/spectral_tables.h"

// Visible-wavelength pdf p(l) proportional to 1 / cosh^2(a (l - l0)) on [360, 830] nm
// (the form of pbrt-v4's SampleVisibleWavelengths), normalised and inverted exactly here:
// CDF(l) = (tanh(a (l - l0)) - t0) / (t1 - t0), t0, t1 = tanh at the two ends.
const float WAVELENGTH_PDF_A = 0.0072;   // 1/nm
const float WAVELENGTH_PDF_L0 = 538.0;   // nm
float wavelengthTanhAt(float lambda) {
  return tanh(WAVELENGTH_PDF_A * (lambda - WAVELENGTH_PDF_L0));
}

// Density in 1/nm; 0 outside [SPECTRAL_LAMBDA_MIN, SPECTRAL_LAMBDA_MAX].
float wavelengthPdf(float lambda) {
  if (lambda < SPECTRAL_LAMBDA_MIN || lambda > SPECTRAL_LAMBDA_MAX) return 0.0;
  float t0 = wavelengthTanhAt(SPECTRAL_LAMBDA_MIN), t1 = wavelengthTanhAt(SPECTRAL_LAMBDA_MAX);
  float c = cosh(WAVELENGTH_PDF_A * (lambda - WAVELENGTH_PDF_L0));
  return WAVELENGTH_PDF_A / ((t1 - t0) * c * c);
}

// The inverse CDF: u in [0, 1) to a wavelength in nm.
float sampleWavelength(float u) {
  float t0 = wavelengthTanhAt(SPECTRAL_LAMBDA_MIN), t1 = wavelengthTanhAt(SPECTRAL_LAMBDA_MAX);
  float t = clamp(mix(t0, t1, u), -1.0 + 1e-7, 1.0 - 1e-7);
  // atanh(t) = 0.5 log((1 + t) / (1 - t))
  float l = WAVELENGTH_PDF_L0 + 0.5 * log((1.0 + t) / (1.0 - t)) / WAVELENGTH_PDF_A;
  return clamp(l, SPECTRAL_LAMBDA_MIN, SPECTRAL_LAMBDA_MAX);
}

// The hero (channel x) and its two companions, u rotated by 1/3 and 2/3 (Wilkie et al. 2014).
vec3 sampleHeroWavelengths(float u) {
  return vec3(sampleWavelength(u), sampleWavelength(fract(u + 1.0 / 3.0)),
              sampleWavelength(fract(u + 2.0 / 3.0)));
}

// The tables live in the BINDING_DISPERSION buffer, not in constant arrays (lavapipe builds a
// constant array in every invocation's memory): SPECTRAL_TABLE_VEC4S vec4s, per node
// (xbar, ybar, zbar, illuminant) then (S_r, S_g, S_b, 0), then the materials' dispersion records
// (lib/dispersion.glsl). Host: host/core/spectral/spectral_buffer.h.
layout(scalar, binding = BINDING_DISPERSION) readonly buffer SpectralBuffer {
  vec4 spectralData[];
};

// Node index and fraction of a wavelength in the 5 nm tables (linear between nodes).
void spectralNode(float lambda, out uint i, out float f) {
  float x = clamp((lambda - SPECTRAL_LAMBDA_MIN) / SPECTRAL_LAMBDA_STEP, 0.0,
                  float(SPECTRAL_NODES - 1u));
  i = min(uint(x), SPECTRAL_NODES - 2u);
  f = x - float(i);
}

// Reflectance r S_r + g S_g + b S_b at one wavelength (Mallett & Yuksel 2019): in [0, 1] for
// rgb in [0, 1]^3, and its colour under the illuminant is rgb exactly.
float liftReflectance(vec3 rgb, float lambda) {
  uint i;
  float f;
  spectralNode(lambda, i, f);
  return dot(rgb, mix(spectralData[2u * i + 1u].xyz, spectralData[2u * i + 3u].xyz, f));
}

float spectralIlluminant(float lambda) {
  uint i;
  float f;
  spectralNode(lambda, i, f);
  return mix(spectralData[2u * i].w, spectralData[2u * i + 2u].w, f);
}

vec3 spectralCmf(float lambda) {
  uint i;
  float f;
  spectralNode(lambda, i, f);
  return mix(spectralData[2u * i].xyz, spectralData[2u * i + 2u].xyz, f);
}

// A reflectance-like quantity (albedo, weight, absorption coefficient) at the three wavelengths.
vec3 liftReflectance3(vec3 rgb, vec3 lambdas) {
  return vec3(liftReflectance(rgb, lambdas.x), liftReflectance(rgb, lambdas.y),
              liftReflectance(rgb, lambdas.z));
}

// An emitted radiance (emission, light intensity, background) at the three wavelengths: the
// reflectance lift times the normalised illuminant, so rgb (1, 1, 1) converts back to (1, 1, 1).
vec3 liftEmission3(vec3 rgb, vec3 lambdas) {
  return liftReflectance3(rgb, lambdas) *
         vec3(spectralIlluminant(lambdas.x), spectralIlluminant(lambdas.y),
              spectralIlluminant(lambdas.z));
}

vec3 spectralXyzToRgb(vec3 xyz) {
  // Row-major table, constant indices only (folded by the compiler).
  const float m[9] = SPECTRAL_XYZ_TO_RGB;
  return vec3(m[0] * xyz.x + m[1] * xyz.y + m[2] * xyz.z, m[3] * xyz.x + m[4] * xyz.y + m[5] * xyz.z,
              m[6] * xyz.x + m[7] * xyz.y + m[8] * xyz.z);
}

// One camera sample's radiance at its three wavelengths to linear sRGB: the Monte Carlo estimate
// XYZ = (1/3) sum_i L_i cmf(l_i) / p(l_i), then the matrix.
vec3 spectralToRgb(vec3 radiance, vec3 lambdas) {
  vec3 xyz = vec3(0.0);
  for (int i = 0; i < 3; ++i) {
    float p = wavelengthPdf(lambdas[i]);
    if (p > 0.0) xyz += spectralCmf(lambdas[i]) * (radiance[i] / (3.0 * p));
  }
  return spectralXyzToRgb(xyz);
}

// A material's colours at the three wavelengths: reflectances lifted as reflectances, emission
// as a radiance. Scalars (ior, roughness, metallic, flags) are left as they are.
Material spectralMaterial(Material m, vec3 lambdas) {
  m.diffuse = liftReflectance3(m.diffuse, lambdas);
  m.specular = liftReflectance3(m.specular, lambdas);
  m.reflection = liftReflectance3(m.reflection, lambdas);
  m.transmission = liftReflectance3(m.transmission, lambdas);
  m.absorption = liftReflectance3(m.absorption, lambdas);
  m.emission = liftEmission3(m.emission, lambdas);
  return m;
}
#endif
