// Index of refraction as a function of wavelength (docs/spectral.md; shared/dispersion.h).
// Host twin (double, independent): host/core/spectral/dispersion.h.
#ifndef CURTAIN_LIB_DISPERSION_GLSL
#define CURTAIN_LIB_DISPERSION_GLSL
#include "shared/dispersion.h"
#include "lib/optics.glsl"
#include "lib/spectrum.glsl"

// Material k's record in the spectral buffer (after the tables, two vec4s each:
// (model bits, b), (c, reserved)); DISPERSION_NONE past the end (or in an RGB render's
// placeholder buffer).
MaterialDispersion materialDispersion(uint material) {
  uint at = SPECTRAL_TABLE_VEC4S + 2u * material;
  if (uint(spectralData.length()) < at + 2u) {
    return MaterialDispersion(DISPERSION_NONE, vec3(0.0), vec3(0.0), 0u);
  }
  vec4 a = spectralData[at], b = spectralData[at + 1u];
  return MaterialDispersion(floatBitsToUint(a.x), a.yzw, b.xyz, 0u);
}

// IOR at lambda (nm); `ior` (the material's constant) for DISPERSION_NONE.
float dispersiveIor(MaterialDispersion d, float ior, float lambdaNm) {
  float l = lambdaNm * 1e-3;  // um
  float l2 = l * l;
  if (d.model == DISPERSION_SELLMEIER) {
    float n2 = 1.0 + d.b.x * l2 / (l2 - d.c.x) + d.b.y * l2 / (l2 - d.c.y) +
               d.b.z * l2 / (l2 - d.c.z);
    return sqrt(max(n2, 1.0));
  }
  if (d.model == DISPERSION_CAUCHY) return max(d.b.x + d.b.y / l2 + d.b.z / (l2 * l2), 1.0);
  return ior;
}

vec3 dispersiveIor3(MaterialDispersion d, float ior, vec3 lambdas) {
  return vec3(dispersiveIor(d, ior, lambdas.x), dispersiveIor(d, ior, lambdas.y),
              dispersiveIor(d, ior, lambdas.z));
}

// The reflected and transmitted weights of a dispersive Whitted material per wavelength: with
// MATERIAL_FRESNEL_DIELECTRIC R_i = kr F(cosI, eta_i) and T_i = kt (1 - F(cosI, eta_i)); classic
// constant weights otherwise, where a wavelength in total internal reflection sends its kt to the
// reflection. Conductors keep the weights they were given.
void dispersiveWeights(Material m, float cosI, vec3 etas, inout vec3 wR, inout vec3 wT) {
  if ((m.flags & MATERIAL_FRESNEL_DIELECTRIC) != 0u) {
    vec3 f = vec3(fresnelDielectric(cosI, etas.x), fresnelDielectric(cosI, etas.y),
                  fresnelDielectric(cosI, etas.z));
    wR = m.reflection * f;
    wT = m.transmission * (vec3(1.0) - f);
  } else if ((m.flags & MATERIAL_SCHLICK_CONDUCTOR) == 0u) {
    wR = m.reflection;
    wT = m.transmission;
    for (int i = 0; i < 3; ++i) {
      if (!(cos2Transmitted(cosI, etas[i]) > 0.0)) {
        wR[i] += wT[i];
        wT[i] = 0.0;
      }
    }
  }
}
#endif
