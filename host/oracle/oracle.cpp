#include "oracle.h"

#include <cmath>
#include <limits>
#include <numbers>
#include <optional>

#include "../core/gpu_geometry.h"
#include "../core/spectral/dispersion.h"
#include "alpha_mask.h"
#include "area_lights.h"
#include "gltf_brdf.h"
#include "intersect.h"
#include "lighting.h"
#include "optics.h"
#include "primitive_kinds.h"
#include "scattering.h"
#include "spectral_oracle.h"
#include "surface.h"
#include "surface_textures.h"
#include "warps.h"

namespace curtain::oracle {

namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

double maxComponent(const glm::dvec3& v) { return std::max(v.x, std::max(v.y, v.z)); }

// docs/whitted.md, "Robust offsets".
double spawnEpsilon(const glm::dvec3& p) { return 1e-9 * (1.0 + glm::length(p)); }

Environment environmentOf(const EnvironmentDesc& e) {
  if (e.kind == gpu::ENV_MAP && e.map) {
    return Environment::fromMap(*e.map, glm::dvec3(e.radiance), e.rotationRadians);
  }
  if (e.kind == gpu::ENV_CONSTANT) return Environment::constant(glm::dvec3(e.radiance));
  return Environment{};
}

bool isGltf(const Material& m) { return (m.flags & gpu::MATERIAL_GLTF) != 0; }

// A MATERIAL_GLTF material's parameters (shaders/shared/gpu_types.h).
GltfMaterialPoint gltfPointOf(const Material& m) {
  GltfMaterialPoint g;
  g.baseColor = glm::dvec3(m.diffuse);
  g.metallic = m.metallic;
  g.roughness = m.roughness;
  g.ior = m.ior;
  g.specularWeight = m.specularWeight;
  g.specularColor = glm::dvec3(m.specular);
  g.transmission = m.transmission.x;
  return g;
}

// f cos of the whole local term for light from l (whitted.md step 4, or the glTF BRDF).
glm::dvec3 localReflection(const Material& m, const glm::dvec3& n, const glm::dvec3& l,
                           const glm::dvec3& v, double cosN) {
  if (isGltf(m)) return gltfBrdf(gltfPointOf(m), n, v, l).total() * cosN;
  return phongTerms(m, n, l, v, cosN);
}

// The diffuse part alone: kd cos (classic), albedo cos / pi (normalised), the glTF base lobe.
glm::dvec3 diffusePart(const Material& m, const glm::dvec3& n, const glm::dvec3& l,
                       const glm::dvec3& v, double cosN) {
  if (isGltf(m)) return gltfBrdf(gltfPointOf(m), n, v, l).diffuse * cosN;
  const double scale = (m.flags & gpu::MATERIAL_NORMALIZED) ? cosN / std::numbers::pi : cosN;
  return glm::dvec3(m.diffuse) * scale;
}

}  // namespace

Stats& Stats::operator+=(const Stats& o) {
  cameraRays += o.cameraRays;
  reflectedRays += o.reflectedRays;
  refractedRays += o.refractedRays;
  shadowRays += o.shadowRays;
  cameraHits += o.cameraHits;
  return *this;
}

Status checkOracleSupport(const Scene& scene) {
  if (!scene.textures.empty()) {
    Result<TextureGpuData> t = makeTextureGpuData(scene);
    if (!t.ok()) return t.error();
  }
  for (size_t i = 0; i < scene.lights.size(); ++i) {
    if (!isPunctualLight(scene.lights[i]) && !isAreaLight(scene.lights[i])) {
      return makeError(scene.source, "light " + std::to_string(i) + ": type " +
                                         std::to_string(scene.lights[i].type) +
                                         " is not a point, spot, directional or area light");
    }
  }
  return {};
}

Oracle::Oracle(const Scene& scene)
    : world_(flattenScene(scene)),
      materials_(scene.materials),
      lights_(scene.lights),
      background_(scene.background),
      ambient_(scene.ambient),
      dispersion_(scene.dispersion),
      environment_(environmentOf(scene.environment)),
      skyHiddenFromCamera_(scene.environment.hiddenFromCamera),
      media_(scene) {
  if (usesSurfaceAttributes(scene)) {
    Result<TextureGpuData> t = makeTextureGpuData(scene);
    if (!t.ok()) checkFailed(__FILE__, __LINE__, t.error().message);  // checkOracleSupport refuses
    textures_ = std::move(t.value());
  }
  CURTAIN_CHECK_LE(world_.triangles.size(), size_t(gpu::PRIM_INDEX_MASK));
}

Hit Oracle::closestHit(const Ray& ray, double tMin, double tMax, double time) const {
  return closestHitExcluding(ray, Exclusion{gpu::INVALID_INDEX, tMin}, tMax, time);
}

bool Oracle::occluded(const Ray& ray, double tMax, double time) const {
  return occludedExcluding(ray, Exclusion{gpu::INVALID_INDEX, 0.0}, tMax, time);
}

bool Oracle::cutAway(const OracleKind& kind, uint32_t index, glm::dvec2 bary) const {
  return kind.kind == gpu::PRIM_TRIANGLE && !textures_.materials.empty() &&
         alphaMasked(textures_, world_.triangles[index], bary);
}

Hit Oracle::closestHitExcluding(const Ray& ray, const Exclusion& ex, double tMax,
                                double time) const {
  // Find the closest primitive first, then build the hit record once.
  double tBest = tMax;
  uint32_t best = gpu::INVALID_INDEX;
  glm::dvec2 bestBary(0.0);
  for (const OracleKind& kind : oracleKinds()) {
    const size_t n = kind.count(world_);
    for (uint32_t i = 0; i < n; ++i) {
      const uint32_t ref = makePrimRef(kind.kind, i);
      if (kind.skipsExcluded && ref == ex.primRef) continue;
      glm::dvec2 bary(0.0);
      if (auto t = kind.intersect(world_, i, ray, ex.tMin, tBest, time, &bary)) {
        if (cutAway(kind, i, bary)) continue;
        tBest = *t;
        best = ref;
        bestBary = bary;
      }
    }
  }
  if (best == gpu::INVALID_INDEX) return Hit{};
  return makeHit(world_, ray, tBest, best, bestBary, time);
}

bool Oracle::occludedExcluding(const Ray& ray, const Exclusion& ex, double tMax,
                               double time) const {
  for (const OracleKind& kind : oracleKinds()) {
    const size_t n = kind.count(world_);
    for (uint32_t i = 0; i < n; ++i) {
      if (kind.skipsExcluded && makePrimRef(kind.kind, i) == ex.primRef) continue;
      glm::dvec2 bary(0.0);
      if (kind.intersect(world_, i, ray, ex.tMin, tMax, time, &bary) && !cutAway(kind, i, bary)) {
        return true;
      }
    }
  }
  return false;
}

glm::dvec3 Oracle::radiance(const Ray& ray, const TraceOptions& options, Stats* stats) const {
  return radiance(ray, options, SampleContext{}, stats);
}

glm::dvec3 Oracle::radiance(const Ray& ray, const TraceOptions& options,
                            const SampleContext& sample, Stats* stats) const {
  Stats local;
  local.cameraRays = 1;
  glm::dvec3 l =
      trace(ray, 1, glm::dvec3(1.0), glm::dvec3(0.0), Exclusion{}, options, sample, local);
  if (stats) *stats += local;
  return l;
}

glm::dvec3 Oracle::directLight(const glm::dvec3& p, const glm::dvec3& n, const glm::dvec3& nFace,
                               const glm::dvec3& view, const Material& m, const Exclusion& ex,
                               uint32_t bounce, const SampleContext& sample, Stats& stats) const {
  glm::dvec3 sum(0.0);
  for (uint32_t k = 0; k < lights_.size(); ++k) {
    const Light& light = lights_[k];
    LightSample ls;
    if (isAreaLight(light)) {
      // One point per light and sample, from the light table of this bounce and light index k
      // (docs/distribution.md, "Area lights").
      CURTAIN_CHECK(sample.tables != nullptr);
      const glm::dvec2 u(samplePoint(*sample.tables, lightDimension(bounce), bounce, k, sample.x,
                                     sample.y, sample.sample));
      const AreaLightPoint y = sampleAreaLight(light, u);
      const glm::dvec3 toLight = y.position - p;
      const double d = glm::length(toLight);
      if (!(d > 0.0)) continue;
      ls.direction = toLight / d;
      const double cosL = glm::dot(y.normal, -ls.direction);
      if (cosL <= 0.0) continue;  // the sampled point faces away: no shadow ray
      // Stop short of the emitter so that an emissive triangle does not block its own light.
      ls.distance = d * (1.0 - 1e-4);
      ls.irradiance = glm::dvec3(light.intensity) * (y.area * cosL / (d * d));
    } else {
      ls = sampleLight(light, p);
    }
    if (isSpectral(sample.wavelengths)) {
      ls.irradiance = spectralRadiance(ls.irradiance, sample.wavelengths);
    }
    double cosN = glm::dot(n, ls.direction);
    if (cosN <= 0.0) continue;
    ++stats.shadowRays;
    // A light below the facet's own plane (possible with interpolated shading normals) is blocked
    // by the facet itself: the GPU's shadow ray, offset along Nf, crosses that facet at once.
    if (glm::dot(nFace, ls.direction) <= 0.0) continue;
    if (occludedExcluding(Ray{p, ls.direction}, ex, ls.distance, sample.time)) continue;
    sum += ls.irradiance *
           media_.shadowTransmittance(Ray{p, ls.direction}, ls.distance, sample.wavelengths) *
           localReflection(m, n, ls.direction, view, cosN);
  }
  if (environment_.kind() != gpu::ENV_NONE) {
    // docs/environment.md: one direction per hit from the light table of this bounce, light index
    // lightCount; cosine about n for a constant sky, the map's own distribution otherwise; the
    // diffuse term only (the reflection ray sees the environment for the rest).
    CURTAIN_CHECK(sample.tables != nullptr);
    const glm::dvec2 u(samplePoint(*sample.tables, lightDimension(bounce), bounce,
                                   uint32_t(lights_.size()), sample.x, sample.y, sample.sample));
    glm::dvec3 l;
    double pdf;
    if (environment_.kind() == gpu::ENV_CONSTANT) {
      l = glm::normalize(sampleCosineHemisphere(n, u));
      pdf = std::max(glm::dot(n, l), 0.0) / std::numbers::pi;
    } else {
      const EnvironmentSample es = environment_.sample(u);
      l = es.direction;
      pdf = es.pdf;
    }
    const double cosN = glm::dot(n, l);
    if (pdf > 0.0 && cosN > 0.0) {
      ++stats.shadowRays;
      if (glm::dot(nFace, l) > 0.0 && !occludedExcluding(Ray{p, l}, ex, kInfinity, sample.time)) {
        glm::dvec3 sky = environment_.radiance(l);
        if (isSpectral(sample.wavelengths)) sky = spectralRadiance(sky, sample.wavelengths);
        sum += sky * media_.shadowTransmittance(Ray{p, l}, kInfinity, sample.wavelengths) *
               diffusePart(m, n, l, view, cosN) / pdf;
      }
    }
  }
  return sum;
}

glm::dvec3 Oracle::trace(const Ray& ray, uint32_t depth, const glm::dvec3& throughput,
                         const glm::dvec3& sigma, const Exclusion& ex, const TraceOptions& options,
                         const SampleContext& sample, Stats& stats, double path,
                         uint32_t medium) const {
  Hit hit = closestHitExcluding(ray, ex, kInfinity, sample.time);
  // Single scattering and transmittance of the medium along this segment (docs/media.md).
  glm::dvec3 scattered(0.0), mediumT(1.0);
  if (media_.active()) {
    const double tEnd = hit.hit ? hit.t : kInfinity;
    OracleMedia::Visibility vis;
    vis.occluded = [&](const Ray& r, double tMax, uint32_t exclude) {
      return occludedExcluding(r, Exclusion{exclude, spawnEpsilon(r.origin)}, tMax, sample.time);
    };
    vis.closest = [&](const Ray& r, double tMax) -> std::optional<OracleMedia::Hit3> {
      Hit h = closestHitExcluding(r, Exclusion{gpu::INVALID_INDEX, 0.0}, tMax, sample.time);
      if (!h.hit) return std::nullopt;
      return OracleMedia::Hit3{h.t, h.material, h.primRef};
    };
    scattered = media_.inscatter(medium, ray, tEnd, sigma, lights_, vis, 256, sample.wavelengths);
    mediumT = media_.transmittance(medium, ray, tEnd, sample.wavelengths);
  }
  if (!hit.hit) {  // a miss is not attenuated (but by a medium)
    const bool seen = environment_.kind() != gpu::ENV_NONE && !(depth == 1 && skyHiddenFromCamera_);
    glm::dvec3 sky = seen ? environment_.radiance(ray.direction) : background_;
    if (isSpectral(sample.wavelengths)) sky = spectralRadiance(sky, sample.wavelengths);
    return scattered + mediumT * sky;
  }
  if (depth == 1) ++stats.cameraHits;

  Material m = materials_[hit.material];
  if (!textures_.materials.empty() && primKind(hit.primRef) == gpu::PRIM_TRIANGLE) {
    // docs/textures.md: the cone keeps the camera's per-pixel spread through every bounce.
    const WorldTriangle& tri = world_.triangles[primIndex(hit.primRef)];
    const double coneWidth = sample.pixelSpread * (path + hit.t);
    const gpu::MaterialTextures& slots = textures_.materials[hit.material];
    m = texturedMaterial(m, slots, textures_, tri, sample.time, hit.u, hit.v, coneWidth,
                         ray.direction);
    hit.shadingNormal = normalMapped(slots, textures_, tri, sample.time, hit.u, hit.v, coneWidth,
                                     ray.direction, hit.shadingNormal);
  }
  if (isSpectral(sample.wavelengths)) m = spectralMaterial(m, sample.wavelengths);
  glm::dvec3 p = ray.origin + hit.t * ray.direction;
  SurfaceFrame frame = orientSurface(ray.direction, hit);
  Exclusion spawn{hit.primRef, spawnEpsilon(p)};

  const glm::dvec3 ambient =
      isSpectral(sample.wavelengths) ? spectralRadiance(ambient_, sample.wavelengths) : ambient_;
  glm::dvec3 l = glm::dvec3(m.emission) + ambient * glm::dvec3(m.diffuse);
  const uint32_t bounce = depth - 1;  // 0 at the camera ray's hit
  l += directLight(p, frame.n, frame.nFace, -ray.direction, m, spawn, bounce, sample, stats);

  if (depth < options.maxDepth) {
    SecondaryWeights w = secondaryWeights(m, ray.direction, frame);
    // Dispersion (docs/spectral.md): each wavelength with its own IOR, Fresnel and total internal
    // reflection; its refracted ray is traced on its own below (the kernel follows the hero only).
    std::optional<glm::dvec3> dispersedDirection[3];
    glm::dvec3 dispersedWeight(0.0);
    const bool disperses = isSpectral(sample.wavelengths) && hit.material < dispersion_.size() &&
                           spectral::isDispersive(dispersion_[hit.material]) && !isGltf(m) &&
                           (m.flags & gpu::MATERIAL_THIN_WALLED) == 0u;
    if (disperses) {
      for (int i = 0; i < 3; ++i) {
        Material mi = m;
        mi.ior = float(
            spectral::dispersiveIor(dispersion_[hit.material], m.ior, sample.wavelengths[i]));
        const SecondaryWeights wi = secondaryWeights(mi, ray.direction, frame);
        w.reflection[i] = wi.reflection[i];
        dispersedDirection[i] = wi.refractedDirection;
        if (wi.refractedDirection) dispersedWeight[i] = wi.transmission[i];
      }
      w.refractedDirection.reset();
    }
    // Traced only when it can matter: max(throughput * w) >= minContribution, and never with zero
    // weight (with minContribution = 0 that would grow a full binary tree of useless rays).
    auto worthTracing = [&](const glm::dvec3& weight) {
      double c = maxComponent(throughput * weight);
      return c > 0.0 && c >= options.minContribution;
    };
    // A secondary direction on the wrong side of the geometric surface (possible with shading
    // normals) is not traced: it would only re-enter the facet it leaves (docs/whitted.md).
    glm::dvec3 reflected = glm::normalize(reflect(ray.direction, frame.n));
    if (isGltf(m)) {
      // The glTF BRDF's specular lobe from its visible normals (the gloss table of this bounce;
      // a mirror when smooth), and the transmitted share of the base tinted by the base colour
      // along Snell's direction (docs/whitted.md's refraction, KHR_materials_transmission).
      const GltfMaterialPoint g = gltfPointOf(m);
      glm::dvec2 u(0.5);
      if (!gltfIsSmooth(g)) {
        CURTAIN_CHECK(sample.tables != nullptr);
        u = glm::dvec2(samplePoint(*sample.tables, glossDimension(bounce), bounce, 0, sample.x,
                                   sample.y, sample.sample));
      }
      const GltfSpecularSample spec = gltfSampleSpecular(g, frame.n, -ray.direction, u);
      reflected = spec.direction;
      w.reflection = spec.weight;
      const double cosI = std::max(0.0, glm::dot(-ray.direction, frame.n));
      w.transmission = w.refractedDirection
                           ? glm::dvec3(m.diffuse) * (gltfBaseShare(g, cosI) * g.transmission)
                           : glm::dvec3(0.0);
    } else if (m.roughness > 0.0f && worthTracing(w.reflection)) {
      // Glossy: one direction from the Phong lobe around the mirror direction, with the gloss
      // table of this bounce; the lobe is sampled exactly, so the weight stays the mirror's
      // (docs/distribution.md, "Glossy reflection").
      CURTAIN_CHECK(sample.tables != nullptr);
      const glm::dvec2 u(samplePoint(*sample.tables, glossDimension(bounce), bounce, 0, sample.x,
                                     sample.y, sample.sample));
      reflected = samplePhongLobe(reflected, phongLobeExponent(m.roughness), u);
    }
    if (glm::dot(reflected, frame.nFace) > 0.0 && worthTracing(w.reflection)) {
      ++stats.reflectedRays;
      Ray r{p, reflected};
      l += w.reflection * trace(r, depth + 1, throughput * w.reflection, sigma, spawn, options,
                                sample, stats, path + hit.t, medium);
    }
    if (w.refractedDirection && glm::dot(*w.refractedDirection, frame.nFace) < 0.0 &&
        worthTracing(w.transmission)) {
      ++stats.refractedRays;
      Ray r{p, glm::normalize(*w.refractedDirection)};
      glm::dvec3 inside = w.thinWalled     ? sigma
                          : frame.entering ? glm::dvec3(m.absorption)
                                           : glm::dvec3(0.0);
      const uint32_t after =
          media_.afterCrossing(medium, hit.material, frame.entering, w.thinWalled);
      l += w.transmission * trace(r, depth + 1, throughput * w.transmission, inside, spawn, options,
                                  sample, stats, path + hit.t, after);
    }
    for (int i = 0; disperses && i < 3; ++i) {
      glm::dvec3 wi(0.0);
      wi[i] = dispersedWeight[i];
      if (!dispersedDirection[i] || glm::dot(*dispersedDirection[i], frame.nFace) >= 0.0 ||
          !worthTracing(wi)) {
        continue;
      }
      ++stats.refractedRays;
      Ray r{p, glm::normalize(*dispersedDirection[i])};
      const glm::dvec3 inside = frame.entering ? glm::dvec3(m.absorption) : glm::dvec3(0.0);
      const uint32_t after = media_.afterCrossing(medium, hit.material, frame.entering, false);
      l += wi * trace(r, depth + 1, throughput * wi, inside, spawn, options, sample, stats,
                      path + hit.t, after);
    }
  }
  // Beer-Lambert over the segment just travelled (unit directions: t is a distance).
  return scattered + mediumT * l * glm::exp(-sigma * hit.t);
}

}  // namespace curtain::oracle
