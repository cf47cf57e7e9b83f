// Homogeneous participating media (docs/media.md): the GPU record of one medium and its phase
// functions. Host side core/media/media.h, GLSL side lib/media.glsl, oracle oracle/media.h. Sizes
// pinned in host/core/media/media_layout_checks.cpp.
//
// Coefficients are per unit length of the scene (the scene's own unit: metres for glTF and
// scenes/atmosphere.json), per RGB channel. Extinction sigmaT = sigmaA + sigmaS. The phase
// function p(cos theta) is a density over the sphere of scattered directions (integral 1 over
// 4 pi sr); theta is the angle between the light's direction of travel before and after
// scattering (cos theta = 1: forward).
//
// The BINDING_MEDIA buffer, Medium[1 + materialCount] when the scene has media (a 16-byte
// placeholder, 0 records, when not: the full variant tests its length at run time):
//   media[MEDIUM_GLOBAL]      the scene's global medium: around everything outside closed
//                             objects, confined to a ball when radius > 0 (fog, an atmosphere)
//   media[1 + k]              the interior of material k's closed objects: sigmaS, phase and g;
//                             sigmaA is 0 there, since the interior's absorption is the
//                             material's own Material.absorption (KHR_materials_volume's
//                             Beer-Lambert term, which the kernel already applies)
// A record whose sigmaS and sigmaA are both 0 is no medium.
#ifndef CURTAIN_SHARED_MEDIA_H
#define CURTAIN_SHARED_MEDIA_H
#include "bridge.h"
CURTAIN_BEGIN_SHARED

CURTAIN_CONST(uint, PHASE_ISOTROPIC, 0u);  // 1 / (4 pi)
CURTAIN_CONST(uint, PHASE_RAYLEIGH, 1u);   // 3 / (16 pi) (1 + cos^2)
CURTAIN_CONST(uint, PHASE_HENYEY_GREENSTEIN, 2u);  // (1 - g^2) / (4 pi (1 + g^2 - 2 g cos)^1.5)
// Cornette & Shanks 1992 (Appl. Opt. 31(16)), the Mie approximation for haze:
// 3 / (8 pi) (1 - g^2) (1 + cos^2) / ((2 + g^2) (1 + g^2 - 2 g cos)^1.5).
CURTAIN_CONST(uint, PHASE_CORNETTE_SHANKS, 3u);
CURTAIN_CONST(uint, PHASE_COUNT, 4u);

CURTAIN_CONST(uint, MEDIUM_GLOBAL, 0u);  // media[0]; material k's interior is media[1 + k]

// Rayleigh's wavelength law for spectral transport: sigmaS(lambda) = sigmaSRef (lambdaRef /
// lambda)^4 (lib/media.glsl rayleighSigmaS, core/media/media.h rayleighSigmaS). The RGB kernel
// takes per-channel coefficients; these are the wavelengths (nm) at which the scenes' RGB
// coefficients are quoted (Bruneton & Neyret 2008's 680, 550, 440 nm).
CURTAIN_CONST(float, RAYLEIGH_LAMBDA_R, 680.0f);
CURTAIN_CONST(float, RAYLEIGH_LAMBDA_G, 550.0f);
CURTAIN_CONST(float, RAYLEIGH_LAMBDA_B, 440.0f);

// 48 bytes.
struct Medium {
  vec3 sigmaA;   // absorption per unit length (RGB), >= 0
  uint phase;    // PHASE_*
  vec3 sigmaS;   // scattering per unit length (RGB), >= 0
  float g;       // PHASE_HENYEY_GREENSTEIN, PHASE_CORNETTE_SHANKS: asymmetry in (-1, 1); else 0
  vec3 center;   // the ball that confines a global medium (GPU: camera-relative, like geometry)
  float radius;  // its radius; 0: unbounded (the medium fills all space outside objects)
};

CURTAIN_END_SHARED
#endif
