#include "ray_batches.h"

#include <bit>
#include <cmath>
#include <random>

#include "embree_trace.h"
#include "oracle/camera.h"

namespace curtain::embree {

const char* rayKindName(RayKind kind) {
  switch (kind) {
    case RayKind::Primary: return "primary";
    case RayKind::Shadow: return "shadow";
    case RayKind::Secondary: return "secondary";
    case RayKind::Random: return "random";
  }
  return "?";
}

bool parseRayKind(const std::string& name, RayKind& kind) {
  for (RayKind k : {RayKind::Primary, RayKind::Shadow, RayKind::Secondary, RayKind::Random}) {
    if (name == rayKindName(k)) {
      kind = k;
      return true;
    }
  }
  return false;
}

glm::vec3 offsetOriginByFixedUlps(glm::vec3 p, glm::vec3 n) {
  constexpr float originThreshold = 1.0f / 32.0f, floatScale = 1.0f / 65536.0f, intScale = 256.0f;
  glm::vec3 out;
  for (int i = 0; i < 3; ++i) {
    const int32_t ofi = int32_t(intScale * n[i]);
    const int32_t bits = std::bit_cast<int32_t>(p[i]) + (p[i] < 0.0f ? -ofi : ofi);
    out[i] = std::abs(p[i]) < originThreshold ? p[i] + floatScale * n[i] : std::bit_cast<float>(bits);
  }
  return out;
}

namespace {

Result<std::vector<gpu::TestRay>> cameraRays(const curtain::Scene& scene, const RayBatchOptions& o) {
  Result<oracle::PinholeCamera> cam = oracle::makePinholeCamera(scene.camera, o.width, o.height);
  if (!cam.ok()) return cam.error();
  std::vector<gpu::TestRay> rays;
  rays.reserve(size_t(o.width) * o.height);
  auto add = [&](uint32_t x, uint32_t y) {
    oracle::Ray r = oracle::cameraRay(cam.value(), x, y, glm::dvec2(0.5));
    rays.push_back({glm::vec3(r.origin), 0.0f, glm::vec3(r.direction), INFINITY});
  };
  if (o.cameraOrder == CameraOrder::Rows) {
    for (uint32_t y = 0; y < o.height; ++y) {
      for (uint32_t x = 0; x < o.width; ++x) add(x, y);
    }
    return rays;
  }
  for (uint32_t ty = 0; ty < o.height; ty += 8) {
    for (uint32_t tx = 0; tx < o.width; tx += 8) {
      for (uint32_t m = 0; m < 64; ++m) {  // x from m's even bits, y from its odd bits
        const uint32_t x = tx + ((m & 1) | ((m >> 1) & 2) | ((m >> 2) & 4));
        const uint32_t y = ty + (((m >> 1) & 1) | ((m >> 2) & 2) | ((m >> 3) & 4));
        if (x < o.width && y < o.height) add(x, y);
      }
    }
  }
  return rays;
}

std::vector<gpu::TestRay> randomRays(const curtain::Scene& scene, const RayBatchOptions& o) {
  const size_t count = o.randomCount ? o.randomCount : size_t(o.width) * o.height;
  Bounds3 b = sceneBounds(scene);
  std::mt19937 rng(o.seed);
  std::uniform_real_distribution<float> u01(0.0f, 1.0f);
  std::vector<gpu::TestRay> rays(count);
  for (gpu::TestRay& r : rays) {
    glm::vec3 org = b.min + glm::vec3(u01(rng), u01(rng), u01(rng)) * b.extent();
    const float z = 2.0f * u01(rng) - 1.0f, phi = 6.2831853f * u01(rng);
    const float s = std::sqrt(std::max(0.0f, 1.0f - z * z));
    r = {org, 0.0f, glm::vec3(s * std::cos(phi), s * std::sin(phi), z), INFINITY};
  }
  return rays;
}

}  // namespace

Result<std::vector<gpu::TestRay>> makeRayBatch(const curtain::Scene& scene, const Scene& embreeScene,
                                               RayKind kind, const RayBatchOptions& options) {
  if (kind == RayKind::Random) return randomRays(scene, options);
  Result<std::vector<gpu::TestRay>> primary = cameraRays(scene, options);
  if (!primary.ok() || kind == RayKind::Primary) return primary;

  std::vector<gpu::TestHit> hits;
  std::vector<glm::vec3> normals;
  traceBatch(embreeScene, primary.value(), Query::ClosestHit, BatchOptions{}, hits, &normals);
  std::vector<gpu::TestRay> rays;
  std::vector<std::vector<gpu::TestRay>> perLight(scene.lights.size());
  for (size_t i = 0; i < hits.size(); ++i) {
    if (hits[i].primRef == gpu::INVALID_INDEX) continue;
    const gpu::TestRay& cam = primary.value()[i];
    const glm::vec3 p = cam.origin + hits[i].t * cam.direction;
    glm::vec3 n = normals[i];
    const float len = glm::length(n);
    if (!(len > 0.0f)) continue;
    n /= len;
    if (glm::dot(n, cam.direction) > 0.0f) n = -n;  // the side the camera sees
    if (kind == RayKind::Secondary) {
      const glm::vec3 d = glm::normalize(cam.direction - 2.0f * glm::dot(cam.direction, n) * n);
      rays.push_back({offsetOriginByFixedUlps(p, n), 0.0f, d, INFINITY});
      continue;
    }
    // Shadow rays only toward lights the surface faces (as the SPD statistics count them).
    const glm::vec3 o = offsetOriginByFixedUlps(p, n);
    for (size_t l = 0; l < scene.lights.size(); ++l) {
      const Light& light = scene.lights[l];
      std::vector<gpu::TestRay>& out =
          options.shadowOrder == ShadowOrder::ByLight ? perLight[l] : rays;
      if (light.type == gpu::LIGHT_DIRECTIONAL) {
        const glm::vec3 d = -glm::normalize(light.direction);
        if (glm::dot(d, n) > 0.0f) out.push_back({o, 0.0f, d, INFINITY});
        continue;
      }
      const glm::vec3 toLight = light.position - o;
      const float dist = glm::length(toLight);
      if (!(dist > 0.0f) || glm::dot(toLight, n) <= 0.0f) continue;
      out.push_back({o, 0.0f, toLight / dist, dist});
    }
  }
  for (const std::vector<gpu::TestRay>& v : perLight) rays.insert(rays.end(), v.begin(), v.end());
  return rays;
}

}  // namespace curtain::embree
