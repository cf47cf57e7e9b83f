#include "scene.h"

#include <algorithm>
#include <cmath>

#include "heightfield/heightfield_grid.h"
#include "motion.h"

namespace curtain {

Material makeDiffuseMaterial(glm::vec3 diffuse, bool normalized) {
  Material m{};
  m.diffuse = diffuse;
  m.phongExponent = 1.0f;
  m.ior = 1.0f;
  m.flags = normalized ? gpu::MATERIAL_NORMALIZED : 0u;
  return m;
}

Light makePointLight(glm::vec3 position, glm::vec3 intensity, bool inverseSquare) {
  Light l{};
  l.type = gpu::LIGHT_POINT;
  l.position = position;
  l.intensity = intensity;
  l.flags = inverseSquare ? gpu::LIGHT_INVERSE_SQUARE : 0u;
  return l;
}

Light makeDirectionalLight(glm::vec3 direction, glm::vec3 irradiance) {
  Light l{};
  l.type = gpu::LIGHT_DIRECTIONAL;
  l.direction = glm::normalize(direction);
  l.intensity = irradiance;
  return l;
}

Light makeSpotLight(glm::vec3 position, glm::vec3 direction, glm::vec3 intensity,
                    float innerConeRadians, float outerConeRadians) {
  Light l = makePointLight(position, intensity, true);
  l.type = gpu::LIGHT_SPOT;
  l.direction = glm::normalize(direction);
  l.spotCosInner = std::cos(innerConeRadians);
  l.spotCosOuter = std::cos(outerConeRadians);
  return l;
}

Bounds3 sceneBounds(const Scene& scene) {
  Bounds3 b;
  // Every motion key: between keys points move linearly, so the keys' union bounds the sweep.
  for (const MeshInstance& inst : scene.instances) {
    for (const glm::dmat4& key : instanceMotionKeys(scene.camera, inst)) {
      for (const glm::vec3& p : scene.meshes[inst.mesh].positions) {
        b.extend(glm::vec3(key * glm::dvec4(p, 1.0)));
      }
    }
  }
  for (const SphereDesc& s : scene.spheres) {
    for (const SphereMotionKey& k : sphereMotionKeys(scene.camera, s)) {
      b.extend(glm::vec3(k.center - glm::dvec3(k.radius)));
      b.extend(glm::vec3(k.center + glm::dvec3(k.radius)));
    }
  }
  for (const ConeDesc& c : scene.cones) {
    float r = std::max(c.baseRadius, c.apexRadius);
    b.extend(glm::min(c.base, c.apex) - glm::vec3(r));
    b.extend(glm::max(c.base, c.apex) + glm::vec3(r));
  }
  for (const HeightfieldDesc& h : scene.heightfields) b.extend(heightfieldBounds(h));
  if (b.empty()) {
    b.extend(glm::vec3(-1.0f));
    b.extend(glm::vec3(1.0f));
  }
  return b;
}

void frameSceneBounds(Scene& scene) {
  Bounds3 b = sceneBounds(scene);
  glm::vec3 c = b.center();
  float radius = std::max(0.5f * glm::length(b.extent()), 1e-6f);
  Camera& cam = scene.camera;
  cam.target = c;
  cam.up = glm::vec3(0.0f, 1.0f, 0.0f);
  cam.verticalFovRadians = 0.8f;
  // Distance at which the bounding sphere fits the vertical field of view, looking down -Z; a
  // flat scene (extent on x or y under 1e-3 of its largest) is seen face on instead: from +X, or
  // from above with -Z up, so that a ground plane or a card is not framed edge on.
  float distance = radius / std::sin(0.5f * cam.verticalFovRadians);
  const glm::vec3 e = b.extent();
  const float largest = std::max(e.x, std::max(e.y, e.z));
  glm::vec3 from(0.0f, 0.0f, 1.0f);
  if (e.y < 1e-3f * largest && e.z >= 1e-3f * largest) {
    from = glm::vec3(0.0f, 1.0f, 0.0f);
    cam.up = glm::vec3(0.0f, 0.0f, -1.0f);
  } else if (e.x < 1e-3f * largest && e.z >= 1e-3f * largest) {
    from = glm::vec3(1.0f, 0.0f, 0.0f);
  }
  cam.position = c + distance * from;
  cam.focusDistance = distance;
  scene.hasCamera = true;
}

bool hasMotion(const Scene& scene) {
  if (!(scene.camera.shutterClose > scene.camera.shutterOpen)) return false;
  for (const SphereDesc& s : scene.spheres) {
    if (s.velocity != glm::vec3(0.0f) || !s.motionKeys.empty()) return true;
  }
  for (const MeshInstance& i : scene.instances) {
    if (i.velocity != glm::vec3(0.0f) || !i.motionKeys.empty()) return true;
  }
  return false;
}

size_t triangleCount(const Scene& scene) {
  size_t n = 0;
  for (const MeshInstance& inst : scene.instances) n += scene.meshes[inst.mesh].indices.size() / 3;
  return n;
}

bool hasNoLight(const Scene& scene) {
  if (!scene.lights.empty() || scene.environment.kind != gpu::ENV_NONE) return false;
  for (const Material& m : scene.materials) {
    if (m.emission.r > 0.0f || m.emission.g > 0.0f || m.emission.b > 0.0f) return false;
  }
  return true;
}

bool applyDefaultEnvironment(Scene& scene) {
  if (scene.environment.kind != gpu::ENV_NONE) return false;
  if (!scene.settings.skyByDefault && !hasNoLight(scene)) return false;
  scene.environment = EnvironmentDesc{};
  scene.environment.kind = gpu::ENV_CONSTANT;
  scene.environment.radiance = glm::vec3(1.0f);
  scene.environment.hiddenFromCamera = true;
  return true;
}

}  // namespace curtain
