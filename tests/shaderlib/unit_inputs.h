// Random and adversarial input helpers shared by the shader unit tests.
#pragma once

#include <cmath>
#include <random>

#include <glm/glm.hpp>

namespace curtain::test {

class InputRng {
 public:
  explicit InputRng(uint64_t seed) : rng_(seed) {}
  double uniform(double lo = 0.0, double hi = 1.0) {
    return std::uniform_real_distribution<double>(lo, hi)(rng_);
  }
  // Log-uniform magnitude in [lo, hi] (both > 0).
  double logUniform(double lo, double hi) {
    return std::exp(uniform(std::log(lo), std::log(hi)));
  }
  uint32_t index(uint32_t n) { return std::uniform_int_distribution<uint32_t>(0, n - 1)(rng_); }
  uint32_t bits() { return uint32_t(rng_()); }
  bool chance(double p) { return uniform() < p; }
  glm::dvec3 inBox(double h) { return {uniform(-h, h), uniform(-h, h), uniform(-h, h)}; }
  glm::dvec3 unitVector() {
    double z = uniform(-1.0, 1.0), phi = uniform(0.0, 2.0 * M_PI);
    double r = std::sqrt(std::max(0.0, 1.0 - z * z));
    return {r * std::cos(phi), r * std::sin(phi), z};
  }
  // A unit vector perpendicular to n (unit).
  glm::dvec3 perpendicular(const glm::dvec3& n) {
    glm::dvec3 t;
    do {
      t = glm::cross(n, unitVector());
    } while (glm::length(t) < 1e-3);
    return glm::normalize(t);
  }
  std::mt19937_64& engine() { return rng_; }

 private:
  std::mt19937_64 rng_;
};

inline glm::vec3 toFloat(const glm::dvec3& v) { return glm::vec3(v); }
inline glm::dvec3 toDouble(const glm::vec3& v) { return glm::dvec3(v); }
// Float normalisation, as a renderer would hand a direction to the shader.
inline glm::vec3 unitFloat(const glm::dvec3& v) { return glm::normalize(glm::vec3(v)); }

}  // namespace curtain::test
