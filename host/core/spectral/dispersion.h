// Index of refraction as a function of wavelength on the host, in double (docs/spectral.md): the
// models of shaders/shared/dispersion.h, the named glasses and KHR_materials_dispersion's Abbe
// number. The independent twin of shaders/lib/dispersion.glsl.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "../../../shaders/shared/dispersion.h"

namespace curtain::spectral {

// Fraunhofer lines (nm): d (helium), F and C (hydrogen), as the Abbe number V_d uses them.
inline constexpr double kLambdaDNm = 587.56;
inline constexpr double kLambdaFNm = 486.13;
inline constexpr double kLambdaCNm = 656.27;

// IOR at lambda (nm); `ior` for DISPERSION_NONE.
double dispersiveIor(const gpu::MaterialDispersion& d, double ior, double lambdaNm);

// A material that disperses (model != DISPERSION_NONE).
inline bool isDispersive(const gpu::MaterialDispersion& d) {
  return d.model != gpu::DISPERSION_NONE;
}

// Sellmeier coefficients of a named glass, from its published data:
//   "BK7"           Schott N-BK7 data sheet (n_d 1.5168)
//   "SF11"          Schott N-SF11 / SF11 data sheet (n_d 1.78472)
//   "fused-silica"  Malitson 1965, JOSA 55(10) 1205 (n_d 1.4585)
//   "diamond"       Peter 1923, Z. Physik 15, 358, two-term form (n_d 2.4175)
// nullopt for any other name.
std::optional<gpu::MaterialDispersion> namedGlass(const std::string& name);
std::vector<std::string> namedGlassNames();

// KHR_materials_dispersion: with V_d = 20 / dispersion and n_d = ior,
// n(l) = n_d + (n_d - 1) / V_d (523655 / l^2 - 1.5168), l in nm (the extension's linear-in-1/l^2
// form through the F and C lines), as a Cauchy record (l in um). abbe > 0.
gpu::MaterialDispersion abbeDispersion(double ior, double abbe);

}  // namespace curtain::spectral
