// Reflection, refraction and the dielectric Fresnel term, in double (docs/whitted.md step 5).
#pragma once

#include <optional>

#include <glm/glm.hpp>

namespace curtain::oracle {

// Exact unpolarised Fresnel reflectance of a smooth dielectric boundary (Born & Wolf §1.5.2; pbrt-v4
// FrDielectric): the mean of the s and p amplitude ratios squared. cosI = cos of the angle of
// incidence (in [0, 1]), eta = n1 / n2 (incident over transmitted index). 1 on total internal
// reflection (eta^2 (1 - cosI^2) >= 1).
double fresnelDielectric(double cosI, double eta);

// Mirror direction of d about the normal n (unit n): d - 2 dot(n, d) n.
glm::dvec3 reflect(const glm::dvec3& d, const glm::dvec3& n);

// Snell's law for a unit incident direction d and a unit normal n on the incident side
// (dot(d, n) <= 0), eta = n1 / n2: the unit transmitted direction, or nothing on total internal
// reflection, which includes the critical angle itself (eta^2 (1 - cos^2) == 1: the transmitted
// ray would be tangent and, by fresnelDielectric, carry no power).
std::optional<glm::dvec3> refract(const glm::dvec3& d, const glm::dvec3& n, double eta);

}  // namespace curtain::oracle
