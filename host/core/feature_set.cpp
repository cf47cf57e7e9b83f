#include "feature_set.h"

#include <algorithm>
#include <utility>

namespace curtain {

namespace {
std::vector<std::pair<const char*, bool>> flags(const FeatureSet& f) {
  return {{"triangles", f.triangles},        {"shading-normals", f.shadingNormals},
          {"spheres", f.spheres},            {"cones", f.cones},
          {"reflection", f.reflection},      {"refraction", f.refraction},
          {"absorption", f.absorption},      {"fresnel", f.fresnel},
          {"thin-walled", f.thinWalled},     {"emission", f.emission},
          {"normalized-brdf", f.normalizedBrdf}, {"classic-brdf", f.classicBrdf},
          {"point-lights", f.pointLights},   {"spot-lights", f.spotLights},
          {"directional-lights", f.directionalLights}, {"area-lights", f.areaLights},
          {"depth-of-field", f.depthOfField}, {"motion-blur", f.motionBlur}};
}
}  // namespace

std::vector<std::string> FeatureSet::used() const {
  std::vector<std::string> out;
  for (auto& [name, on] : flags(*this)) if (on) out.push_back(name);
  return out;
}

std::vector<std::string> FeatureSet::absent() const {
  std::vector<std::string> out;
  for (auto& [name, on] : flags(*this)) if (!on) out.push_back(name);
  return out;
}

FeatureSet analyzeScene(const Scene& scene, uint32_t requestedMaxDepth) {
  FeatureSet f;
  for (const MeshInstance& inst : scene.instances) {
    const Mesh& m = scene.meshes[inst.mesh];
    if (!m.indices.empty()) f.triangles = true;
    if (!m.normals.empty()) f.shadingNormals = true;
  }
  f.spheres = !scene.spheres.empty();
  f.cones = !scene.cones.empty();
  for (const Material& m : scene.materials) {
    const float r = std::max({m.reflection.r, m.reflection.g, m.reflection.b});
    const float t = std::max({m.transmission.r, m.transmission.g, m.transmission.b});
    const bool schlick = (m.flags & gpu::MATERIAL_SCHLICK_CONDUCTOR) != 0;
    // Schlick's term reflects at grazing angles even with F0 = 0.
    f.reflection |= r > 0.0f || schlick || (t > 0.0f && (m.flags & gpu::MATERIAL_FRESNEL_DIELECTRIC));
    f.refraction |= t > 0.0f;
    f.absorption |= t > 0.0f && std::max({m.absorption.r, m.absorption.g, m.absorption.b}) > 0.0f;
    f.fresnel |= (m.flags & (gpu::MATERIAL_FRESNEL_DIELECTRIC | gpu::MATERIAL_SCHLICK_CONDUCTOR)) != 0;
    f.thinWalled |= t > 0.0f && (m.flags & gpu::MATERIAL_THIN_WALLED);
    f.emission |= std::max({m.emission.r, m.emission.g, m.emission.b}) > 0.0f;
    f.normalizedBrdf |= (m.flags & gpu::MATERIAL_NORMALIZED) != 0;
    f.classicBrdf |= (m.flags & gpu::MATERIAL_NORMALIZED) == 0;
  }
  for (const Light& l : scene.lights) {
    f.pointLights |= l.type == gpu::LIGHT_POINT;
    f.spotLights |= l.type == gpu::LIGHT_SPOT;
    f.directionalLights |= l.type == gpu::LIGHT_DIRECTIONAL;
    f.areaLights |= l.type == gpu::LIGHT_RECTANGLE || l.type == gpu::LIGHT_DISK ||
                    l.type == gpu::LIGHT_SPHERE;
  }
  f.depthOfField = scene.camera.lensRadius > 0.0f;
  f.motionBlur = scene.camera.shutterClose > scene.camera.shutterOpen;
  f.projection = scene.camera.projection;
  f.maxUsefulDepth = (f.reflection || f.refraction) ? std::max(1u, requestedMaxDepth) : 1u;
  return f;
}

}  // namespace curtain
