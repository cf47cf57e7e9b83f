// Participating media in the CPU oracle (docs/media.md), double precision and independent of
// shaders/lib/media.glsl: phase functions, the ball of a global medium, transmittance, the two
// distance samplers (as references for the shader unit tests), and single scattering along a
// segment integrated by deterministic quadrature (no random numbers: a noise-free reference).
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <vector>

#include <glm/glm.hpp>

#include "../../shaders/shared/media.h"
#include "../core/scene.h"
#include "ray.h"

namespace curtain::oracle {

double phaseFunction(uint32_t phase, double g, double cosTheta);  // per sr, shared/media.h

// [t0, t1] = the part of o + t d (d unit), 0 <= t <= tEnd, inside the medium (its ball, or all
// of it when radius is 0); nullopt when empty. Double precision roots of |o + t d - c| = r.
std::optional<glm::dvec2> mediumSpan(const gpu::Medium& m, const Ray& ray, double tEnd);
// exp(-sigmaT * length inside) per channel (1 where sigmaT is 0, even for infinite lengths).
glm::dvec3 mediumTransmittance(const gpu::Medium& m, const Ray& ray, double tEnd);

// Kulla & Fajardo 2012's equiangular sampler, as a reference: t(u) and pdf(t) for a light at p
// and the segment [ta, tb] (tb may be infinite).
struct EquiangularReference {
  double delta, dist, thetaA, thetaB;
  EquiangularReference(const Ray& ray, const glm::dvec3& p, double ta, double tb);
  double sample(double u) const;
  double pdf(double t) const;
};
// Exponential distance sampling truncated to [ta, tb]: t(u) and pdf(t) (uniform when sigma = 0).
double exponentialSampleReference(double sigma, double ta, double tb, double u);
double exponentialPdfReference(double sigma, double ta, double tb, double t);

// The scene's media (Scene::media) and single scattering along ray segments.
class OracleMedia {
 public:
  explicit OracleMedia(const Scene& scene);
  bool active() const { return !media_.empty(); }
  // medium: gpu::MEDIUM_GLOBAL or 1 + material (shared/media.h).
  const gpu::Medium& at(uint32_t medium) const { return media_[medium]; }
  // The medium a refracted ray travels in after crossing a surface of `material`.
  uint32_t afterCrossing(uint32_t current, uint32_t material, bool entering, bool thin) const;

  // What the in-scattering needs of the scene's geometry at scene time: whether a ray is
  // blocked before tMax (ignoring the primitive `exclude`, gpu::INVALID_INDEX for none), and
  // the closest hit before tMax as (t, material, primRef).
  struct Hit3 {
    double t;
    uint32_t material;
    uint32_t primRef;
  };
  struct Visibility {
    std::function<bool(const Ray&, double tMax, uint32_t exclude)> occluded;
    std::function<std::optional<Hit3>(const Ray&, double tMax)> closest;
  };
  // `wavelengths` (nm, one per channel; 0: RGB) of a spectral render: the records are seen at
  // them (docs/media.md "Spectral transport") and the lights lifted as radiances.
  // Transmittance of the medium `medium` over the segment (1 when there is none).
  glm::dvec3 transmittance(uint32_t medium, const Ray& ray, double tEnd,
                           const glm::dvec3& wavelengths = glm::dvec3(0.0)) const;
  // The global medium's transmittance of a shadow ray (1 without one).
  glm::dvec3 shadowTransmittance(const Ray& ray, double distance,
                                 const glm::dvec3& wavelengths = glm::dvec3(0.0)) const;
  // Light scattered once toward -ray.direction along the segment 0 < t < tEnd of ray in
  // `medium`, from every punctual and area light (docs/media.md), with `extraSigma` (the
  // interior's Material::absorption) added to the extinction. Quadrature: `nodes` midpoints in
  // the equiangular angle (point and spot lights) or in the exponential CDF (the rest).
  glm::dvec3 inscatter(uint32_t medium, const Ray& ray, double tEnd,
                       const glm::dvec3& extraSigma, const std::vector<Light>& lights,
                       const Visibility& vis, uint32_t nodes = 256,
                       const glm::dvec3& wavelengths = glm::dvec3(0.0)) const;

 private:
  // Light from light `k` (one point of it for area lights: u) reaching x toward the ray, times
  // the media's transmittance and visibility; 0 when blocked.
  glm::dvec3 lightAt(uint32_t medium, const glm::dvec3& x, const Light& light, glm::dvec2 u,
                     const glm::dvec3& extraSigma, const Visibility& vis,
                     const glm::dvec3& wavelengths, glm::dvec3& toLight) const;
  std::vector<gpu::Medium> media_;  // as the GPU's table (shared/media.h); empty without media
  std::vector<glm::dvec3> interiorAbsorption_;  // per material: Material::absorption
};

}  // namespace curtain::oracle
