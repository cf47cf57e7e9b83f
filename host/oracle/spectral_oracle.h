// The oracle's spectral mode (docs/spectral.md), in double: a camera sample's three wavelengths,
// one per channel, and the lifts of the scene's RGB quantities to them (host/core/spectral/, the
// double twin of the kernel's GLSL, not shader code). Dispersion is traced differently from the
// kernel: at a dispersive refraction the oracle follows every wavelength along its own direction
// (three rays), where the kernel follows the hero alone and weighs it by 3.
#pragma once

#include <glm/glm.hpp>

#include "../core/scene.h"

namespace curtain::oracle {

// Wavelengths (nm) of 0 mean an RGB render.
inline bool isSpectral(const glm::dvec3& wavelengths) { return wavelengths.x > 0.0; }

// Reflectance-like colours (kd, ks, kr, kt, absorption) lifted per channel's wavelength,
// emission as a radiance (the lift times the normalised illuminant).
Material spectralMaterial(const Material& m, const glm::dvec3& wavelengths);
glm::dvec3 spectralRadiance(const glm::dvec3& rgb, const glm::dvec3& wavelengths);

}  // namespace curtain::oracle
