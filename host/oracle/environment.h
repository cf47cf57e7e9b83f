// The oracle's environment light in double precision: radiance by direction, sampling
// and its density, written from the contract in shaders/shared/environment.h (direction
// convention, rotation, bilinear look-up, the floored luminance * sin(theta) distribution), not
// from the shader, and built from the map's texels directly (never from the GPU's float CDFs).
#pragma once

#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "../core/environment/environment_map.h"

namespace curtain::oracle {

struct EnvironmentSample {
  glm::dvec3 direction{0.0};  // unit, world space, pointing away from the scene
  double pdf = 0.0;           // solid-angle density of `direction`; 0: no sample (at a pole)
  glm::dvec3 radiance{0.0};   // radiance arriving from `direction`
  glm::dvec2 uv{0.0};         // ENV_MAP: the map's (u, v) the sample was placed at
  glm::uvec2 texel{0u};       // ENV_MAP: the texel the CDF inversion chose
};

// The map's (u, v) of world direction d (any length > 0) under the rotation; u in [0, 1),
// v in [0, 1]; at a pole u = 0.
glm::dvec2 environmentUv(const glm::dvec3& d, double rotationRadians);
// The unit world direction of map coordinates (u, v) under the rotation (inverse of the above).
glm::dvec3 environmentDirection(const glm::dvec2& uv, double rotationRadians);

class Environment {
 public:
  // ENV_NONE: radiance 0, samples of pdf 0.
  Environment() = default;
  // ENV_CONSTANT: `radiance` everywhere, sampled uniformly over the sphere.
  static Environment constant(const glm::dvec3& radiance);
  // ENV_MAP: scale * the map's bilinear look-up, turned by rotationRadians about +Y.
  static Environment fromMap(const EnvironmentMap& map, const glm::dvec3& scale,
                             double rotationRadians);

  uint32_t kind() const { return kind_; }
  // Radiance arriving from world direction d (any length > 0).
  glm::dvec3 radiance(const glm::dvec3& d) const;
  // A direction for u in [0, 1]^2 (u = 1 allowed) by inverting the marginal then the conditional
  // CDF; ENV_CONSTANT: cos(theta) = 1 - 2 u.y, phi = 2 pi u.x in the map's (u, v) convention.
  EnvironmentSample sample(const glm::dvec2& u) const;
  // Solid-angle density with which sample() produces world direction d; 0 where
  // sin(theta) < ENV_MIN_SIN_THETA (at a pole), as shared/environment.h says.
  double pdf(const glm::dvec3& d) const;
  // Probability of texel (x, y) (ENV_MAP), pMarginal(y) * pConditional(x | y).
  double texelProbability(uint32_t x, uint32_t y) const;

 private:
  glm::dvec3 texel(int64_t x, int64_t y) const;

  uint32_t kind_ = 0;
  glm::dvec3 radiance_{0.0};  // constant radiance or scale on the map
  double rotation_ = 0.0;
  uint32_t width_ = 0, height_ = 0;
  std::vector<glm::dvec3> texels_;
  std::vector<double> marginalCdf_;     // H + 1 entries
  std::vector<double> conditionalCdf_;  // H rows of W + 1 entries
};

}  // namespace curtain::oracle
