// Hero-wavelength spectral transport on the host, in double (docs/spectral.md): wavelength
// sampling, the RGB -> spectrum lift (Mallett & Yuksel 2019 basis) and the spectrum -> linear
// sRGB conversion. The independent twin of shaders/lib/spectrum.glsl; both read the generated
// data of shaders/shared/spectral_tables.h, linear between its 5 nm nodes. The CPU oracle and the
// tests use these.
#pragma once

#include <glm/glm.hpp>

namespace curtain::spectral {

inline constexpr double kLambdaMinNm = 360.0;
inline constexpr double kLambdaMaxNm = 830.0;

// p(l) = a / ((t1 - t0) cosh^2(a (l - 538))), a = 0.0072 / nm, on [360, 830] nm (the visible
// pdf of pbrt-v4's SampleVisibleWavelengths, normalised exactly); 0 outside. 1/nm.
double wavelengthPdf(double lambdaNm);
// Its inverse CDF, u in [0, 1] -> nm.
double sampleWavelength(double u);
// Hero (x) and the companions at u + 1/3 and u + 2/3 (mod 1) (Wilkie et al. 2014).
glm::dvec3 heroWavelengths(double u);

// Tables at a wavelength (linear between nodes; clamped outside the range).
glm::dvec3 basisAt(double lambdaNm);   // S_r, S_g, S_b
double illuminantAt(double lambdaNm);  // D65 normalised: integral of ybar * it = 1
glm::dvec3 cmfAt(double lambdaNm);     // CIE 1931 xbar, ybar, zbar

// Reflectance r S_r + g S_g + b S_b at a wavelength.
double liftReflectance(const glm::dvec3& rgb, double lambdaNm);
// Emitted radiance: the reflectance lift times the normalised illuminant.
double liftEmission(const glm::dvec3& rgb, double lambdaNm);
// IEC 61966-2-1 XYZ -> linear sRGB (rows scaled so that the illuminant gives (1, 1, 1)).
glm::dvec3 xyzToRgb(const glm::dvec3& xyz);
// One sample's radiance at its three wavelengths to linear sRGB:
// rgb = M (1/3) sum_i L_i cmf(l_i) / p(l_i).
glm::dvec3 spectralSampleToRgb(const glm::dvec3& radiance, const glm::dvec3& lambdasNm);

// The colour of a lifted reflectance under the illuminant, integrated exactly (Simpson per
// 5 nm interval: the integrand is a product of three linear pieces), for the round-trip check.
glm::dvec3 reflectanceRoundTrip(const glm::dvec3& rgb);

}  // namespace curtain::spectral
