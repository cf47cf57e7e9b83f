#include "optics.h"

#include <algorithm>
#include <cmath>

namespace curtain::oracle {

double fresnelDielectric(double cosI, double eta) {
  cosI = std::clamp(cosI, 0.0, 1.0);
  double sinT2 = eta * eta * (1.0 - cosI * cosI);
  if (sinT2 >= 1.0) return 1.0;
  double cosT = std::sqrt(1.0 - sinT2);
  // Amplitude ratios divided through by n2 (Fresnel equations with eta = n1/n2).
  double rs = (eta * cosI - cosT) / (eta * cosI + cosT);
  double rp = (cosI - eta * cosT) / (cosI + eta * cosT);
  return 0.5 * (rs * rs + rp * rp);
}

glm::dvec3 reflect(const glm::dvec3& d, const glm::dvec3& n) { return d - 2.0 * glm::dot(n, d) * n; }

std::optional<glm::dvec3> refract(const glm::dvec3& d, const glm::dvec3& n, double eta) {
  double cosI = glm::dot(n, d);  // <= 0 on the incident side
  double k = 1.0 - eta * eta * (1.0 - cosI * cosI);
  if (k <= 0.0) return std::nullopt;  // at the critical angle too: fresnelDielectric gives 1 there
  return eta * d - (eta * cosI + std::sqrt(k)) * n;
}

}  // namespace curtain::oracle
