// Wavelength-dependent index of refraction of a material (docs/spectral.md), one record per
// material in a buffer parallel to the materials (BINDING_DISPERSION), made only when a scene has
// a dispersive material. Wavelengths in micrometres. 32 bytes.
#ifndef CURTAIN_SHARED_DISPERSION_H
#define CURTAIN_SHARED_DISPERSION_H
#include "bridge.h"
CURTAIN_BEGIN_SHARED
CURTAIN_CONST(uint, DISPERSION_NONE, 0u);       // the material's constant ior
// n^2 = 1 + sum_i B_i l^2 / (l^2 - C_i), l in um, C_i in um^2 (Sellmeier 1871).
CURTAIN_CONST(uint, DISPERSION_SELLMEIER, 1u);
// n = A + B / l^2 + C / l^4, l in um (B in um^2, C in um^4), clamped below at 1 (Cauchy 1836;
// KHR_materials_dispersion's Abbe-number form is the case C = 0).
CURTAIN_CONST(uint, DISPERSION_CAUCHY, 2u);
struct MaterialDispersion {
  uint model;    // DISPERSION_*
  vec3 b;        // Sellmeier B_1..B_3; Cauchy (A, B, C)
  vec3 c;        // Sellmeier C_1..C_3 (um^2); unused by Cauchy
  uint reserved;
};
// The BINDING_DISPERSION buffer: the spectral tables as 2 vec4s per node (shared/spectral_tables.h:
// (xbar, ybar, zbar, illuminant), (S_r, S_g, S_b, 0)), then each material's MaterialDispersion.
CURTAIN_CONST(uint, SPECTRAL_TABLE_VEC4S, 190u);  // 2 * SPECTRAL_NODES
CURTAIN_END_SHARED
#endif
