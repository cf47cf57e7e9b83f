#include "media.h"

#include <cmath>
#include <numbers>

#include "../core/spectral/spectrum.h"
#include "area_lights.h"
#include "lighting.h"
#include "spectral_oracle.h"

namespace curtain::oracle {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kInf = std::numeric_limits<double>::infinity();

glm::dvec3 sigmaT(const gpu::Medium& m) { return glm::dvec3(m.sigmaA) + glm::dvec3(m.sigmaS); }

// exp(-sigma len) per channel, 1 where sigma is 0 (also for an infinite len).
glm::dvec3 attenuation(const glm::dvec3& sigma, double len) {
  glm::dvec3 out;
  for (int c = 0; c < 3; ++c) out[c] = sigma[c] == 0.0 ? 1.0 : std::exp(-sigma[c] * len);
  return out;
}

bool hasMedium(const gpu::Medium& m) { return glm::any(glm::greaterThan(sigmaT(m), glm::dvec3(0.0))); }

// The record at the wavelengths l (nm; 0: RGB, unchanged), docs/media.md "Spectral transport":
// absorption and non-Rayleigh scattering lifted as reflectances (host/core/spectral), Rayleigh
// scattering by sigma (550 nm / lambda)^4 from the green channel's value, computed in double.
gpu::Medium atWavelengths(const gpu::Medium& m, const glm::dvec3& l) {
  if (!isSpectral(l)) return m;
  gpu::Medium s = m;
  for (int c = 0; c < 3; ++c) {
    s.sigmaA[c] = float(spectral::liftReflectance(glm::dvec3(m.sigmaA), l[c]));
    if (m.phase == gpu::PHASE_RAYLEIGH) {
      const double r = double(gpu::RAYLEIGH_LAMBDA_G) / l[c];
      s.sigmaS[c] = float(double(m.sigmaS.g) * (r * r) * (r * r));
    } else {
      s.sigmaS[c] = float(spectral::liftReflectance(glm::dvec3(m.sigmaS), l[c]));
    }
  }
  return s;
}

}  // namespace

double phaseFunction(uint32_t phase, double g, double c) {
  c = std::clamp(c, -1.0, 1.0);
  switch (phase) {
    case gpu::PHASE_RAYLEIGH: return 3.0 / (16.0 * kPi) * (1.0 + c * c);
    case gpu::PHASE_HENYEY_GREENSTEIN: {
      const double den = 1.0 + g * g - 2.0 * g * c;
      return (1.0 - g * g) / (4.0 * kPi * den * std::sqrt(den));
    }
    case gpu::PHASE_CORNETTE_SHANKS: {
      const double den = 1.0 + g * g - 2.0 * g * c;
      return 3.0 / (8.0 * kPi) * (1.0 - g * g) * (1.0 + c * c) /
             ((2.0 + g * g) * den * std::sqrt(den));
    }
    default: return 1.0 / (4.0 * kPi);
  }
}

std::optional<glm::dvec2> mediumSpan(const gpu::Medium& m, const Ray& ray, double tEnd) {
  if (!(m.radius > 0.0f)) {
    if (!(tEnd > 0.0)) return std::nullopt;
    return glm::dvec2(0.0, tEnd);
  }
  // |f + t d|^2 = r^2 with f = o - c: t = -f.d -+ sqrt(r^2 - |f - (f.d) d|^2).
  const glm::dvec3 f = ray.origin - glm::dvec3(m.center);
  const double b = glm::dot(f, ray.direction);
  const double r = m.radius;
  const double perp2 = glm::dot(f - b * ray.direction, f - b * ray.direction);
  const double disc = r * r - perp2;
  if (disc < 0.0) return std::nullopt;
  const double s = std::sqrt(disc);
  const double lo = std::max(-b - s, 0.0), hi = std::min(-b + s, tEnd);
  if (!(hi > lo)) return std::nullopt;
  return glm::dvec2(lo, hi);
}

glm::dvec3 mediumTransmittance(const gpu::Medium& m, const Ray& ray, double tEnd) {
  const std::optional<glm::dvec2> span = mediumSpan(m, ray, tEnd);
  if (!span) return glm::dvec3(1.0);
  return attenuation(sigmaT(m), span->y - span->x);
}

EquiangularReference::EquiangularReference(const Ray& ray, const glm::dvec3& p, double ta,
                                           double tb) {
  delta = glm::dot(p - ray.origin, ray.direction);
  dist = glm::length(p - (ray.origin + delta * ray.direction));
  thetaA = std::atan2(ta - delta, dist);
  thetaB = std::isinf(tb) ? kPi / 2.0 : std::atan2(tb - delta, dist);
}
double EquiangularReference::sample(double u) const {
  return delta + dist * std::tan(thetaA + u * (thetaB - thetaA));
}
double EquiangularReference::pdf(double t) const {
  const double x = t - delta;
  return dist / ((thetaB - thetaA) * (dist * dist + x * x));
}

double exponentialSampleReference(double sigma, double ta, double tb, double u) {
  const double len = tb - ta;
  if (sigma == 0.0) return ta + u * len;
  const double mass = std::isinf(len) ? 1.0 : -std::expm1(-sigma * len);
  return ta - std::log1p(-u * mass) / sigma;
}
double exponentialPdfReference(double sigma, double ta, double tb, double t) {
  const double len = tb - ta;
  if (sigma == 0.0) return 1.0 / len;
  const double mass = std::isinf(len) ? 1.0 : -std::expm1(-sigma * len);
  return sigma * std::exp(-sigma * (t - ta)) / mass;
}

OracleMedia::OracleMedia(const Scene& scene) {
  if (!usesMedia(scene.media)) return;
  media_ = makeMediaGpuData(scene.media, scene.materials.size(), glm::dvec3(0.0));
  for (const Material& m : scene.materials) interiorAbsorption_.push_back(glm::dvec3(m.absorption));
}

uint32_t OracleMedia::afterCrossing(uint32_t current, uint32_t material, bool entering,
                                    bool thin) const {
  if (thin) return current;
  return entering ? 1 + material : gpu::MEDIUM_GLOBAL;
}

glm::dvec3 OracleMedia::transmittance(uint32_t medium, const Ray& ray, double tEnd,
                                      const glm::dvec3& wavelengths) const {
  if (!active()) return glm::dvec3(1.0);
  return mediumTransmittance(atWavelengths(media_[medium], wavelengths), ray, tEnd);
}

glm::dvec3 OracleMedia::shadowTransmittance(const Ray& ray, double distance,
                                            const glm::dvec3& wavelengths) const {
  return transmittance(gpu::MEDIUM_GLOBAL, ray, distance, wavelengths);
}

glm::dvec3 OracleMedia::lightAt(uint32_t medium, const glm::dvec3& x, const Light& light,
                                glm::dvec2 u, const glm::dvec3& extraSigma, const Visibility& vis,
                                const glm::dvec3& wavelengths, glm::dvec3& toLight) const {
  LightSample ls;
  if (isAreaLight(light)) {
    const AreaLightPoint y = sampleAreaLight(light, u);
    const glm::dvec3 v = y.position - x;
    const double d = glm::length(v);
    if (!(d > 0.0)) return glm::dvec3(0.0);
    ls.direction = v / d;
    const double cosL = glm::dot(y.normal, -ls.direction);
    if (cosL <= 0.0) return glm::dvec3(0.0);
    ls.distance = d * (1.0 - 1e-4);  // as the surface shadow rays: short of the emitter
    ls.irradiance = glm::dvec3(light.intensity) * (y.area * cosL / (d * d));
  } else {
    ls = sampleLight(light, x);
  }
  if (isSpectral(wavelengths)) ls.irradiance = spectralRadiance(ls.irradiance, wavelengths);
  toLight = ls.direction;
  const Ray shadow{x, ls.direction};
  if (medium == gpu::MEDIUM_GLOBAL) {
    if (vis.occluded(shadow, ls.distance, gpu::INVALID_INDEX)) return glm::dvec3(0.0);
    return ls.irradiance * shadowTransmittance(shadow, ls.distance, wavelengths);
  }
  // Inside a closed object: its own boundary is clear for shadow rays (docs/media.md); any
  // other surface blocks.
  const glm::dvec3 inside = sigmaT(atWavelengths(media_[medium], wavelengths)) + extraSigma;
  const std::optional<Hit3> exit = vis.closest(shadow, ls.distance);
  if (!exit) return ls.irradiance * attenuation(inside, ls.distance);
  if (exit->material + 1 != medium) return glm::dvec3(0.0);
  const Ray out{x + exit->t * ls.direction, ls.direction};
  const double rest = ls.distance - exit->t;
  if (vis.occluded(out, rest, exit->primRef)) return glm::dvec3(0.0);
  return ls.irradiance * attenuation(inside, exit->t) * shadowTransmittance(out, rest, wavelengths);
}

glm::dvec3 OracleMedia::inscatter(uint32_t medium, const Ray& ray, double tEnd,
                                  const glm::dvec3& extraSigma, const std::vector<Light>& lights,
                                  const Visibility& vis, uint32_t nodes,
                                  const glm::dvec3& wavelengths) const {
  if (!active() || !hasMedium(media_[medium])) return glm::dvec3(0.0);
  const gpu::Medium m = atWavelengths(media_[medium], wavelengths);
  if (!glm::any(glm::greaterThan(m.sigmaS, glm::vec3(0.0f)))) return glm::dvec3(0.0);
  const std::optional<glm::dvec2> span = mediumSpan(m, ray, tEnd);
  if (!span) return glm::dvec3(0.0);
  const double ta = span->x, tb = span->y;
  const glm::dvec3 sT = sigmaT(m);
  // Transmittance from the ray's origin to t (the medium from ta; the interior's absorption
  // over the whole way, the segment being inside the object from its start).
  auto viewT = [&](double t) {
    return attenuation(sT, t - ta) * attenuation(extraSigma, t);
  };
  glm::dvec3 sum(0.0);
  for (const Light& light : lights) {
    const bool area = isAreaLight(light);
    const int grid = area ? 4 : 1;  // area lights: a 4 x 4 grid of points per node
    const bool pointLike = light.type == gpu::LIGHT_POINT || light.type == gpu::LIGHT_SPOT;
    const EquiangularReference eq(ray, glm::dvec3(light.position), ta, tb);
    const double sBar = (sT.x + sT.y + sT.z + extraSigma.x + extraSigma.y + extraSigma.z) / 3.0;
    for (uint32_t k = 0; k < nodes; ++k) {
      const double u = (k + 0.5) / nodes;
      double t, jacobian;  // node and dt/du
      if (pointLike && eq.dist > 0.0) {
        t = eq.sample(u);
        jacobian = 1.0 / eq.pdf(t);
      } else if (sBar * (std::isinf(tb) ? 1.0 : tb - ta) > 1e-12) {
        t = exponentialSampleReference(sBar, ta, tb, u);
        jacobian = 1.0 / exponentialPdfReference(sBar, ta, tb, t);
      } else {
        t = ta + u * (tb - ta);
        jacobian = tb - ta;
      }
      if (!(t < tb) || !(t > ta)) continue;
      const glm::dvec3 x = ray.origin + t * ray.direction;
      glm::dvec3 light3(0.0);
      for (int gy = 0; gy < grid; ++gy) {
        for (int gx = 0; gx < grid; ++gx) {
          glm::dvec3 l;
          const glm::dvec2 uv((gx + 0.5) / grid, (gy + 0.5) / grid);
          const glm::dvec3 e = lightAt(medium, x, light, uv, extraSigma, vis, wavelengths, l);
          light3 += e * phaseFunction(m.phase, m.g, glm::dot(l, ray.direction));
        }
      }
      light3 /= double(grid * grid);
      sum += viewT(t) * glm::dvec3(m.sigmaS) * light3 * (jacobian / nodes);
    }
  }
  return sum;
}

}  // namespace curtain::oracle
