// The warps of docs/distribution.md ("Warps", "Camera rays", "Glossy reflection") in double
// precision: the oracle's own versions, written from the contract (not from the shaders), so that
// GPU-against-oracle image tests check the GLSL warps too.
#pragma once

#include <glm/glm.hpp>

namespace curtain::oracle {

// Shirley & Chiu 1997, "A Low Distortion Map Between Disk and Square": [0,1)^2 onto the unit disk,
// area-preserving up to a constant (so uniform samples stay uniform).
glm::dvec2 concentricDisk(glm::dvec2 u);

// Duff et al. 2017, "Building an Orthonormal Basis, Revisited" (JCGT 6(1)): unit t, b with
// (t, b, n) right-handed and orthonormal for unit n, continuous except across n.z = 0 sign flips.
void orthonormalBasis(const glm::dvec3& n, glm::dvec3& t, glm::dvec3& b);

// The tent pixel filter's warp of one sub-pixel coordinate: the inverse CDF of a tent of radius one
// pixel around the pixel centre, u -> 0.5 + (u < 0.5 ? sqrt(2u) - 1 : 1 - sqrt(2 - 2u)).
double tentWarp(double u);

// Malley's method: a point of the concentric disk projected up onto the hemisphere about the unit
// normal n, in the frame orthonormalBasis(n) gives; density cos(theta) / pi over solid angle.
glm::dvec3 sampleCosineHemisphere(const glm::dvec3& n, glm::dvec2 u);

// A unit direction from the normalised Phong lobe cos^g around unit axis r: cos(a) = u^(1/(g+1))
// is the inverse CDF of the density (g + 1) / (2 pi) cos^g(a) over the solid angle
// (Lafortune & Willems 1994, "Using the modified Phong reflectance model for physically based
// rendering"), phi = 2 pi v.
glm::dvec3 samplePhongLobe(const glm::dvec3& r, double g, glm::dvec2 u);

// The glTF-roughness mapping of docs/distribution.md: alpha = max(roughness^2, 1e-4),
// g = max(2 / alpha^2 - 2, 0): the Phong exponent Walter et al. 2007 ("Microfacet Models for
// Refraction through Rough Surfaces", §5.2) pair with a Beckmann width alpha.
double phongLobeExponent(double roughness);

}  // namespace curtain::oracle
