#include "feature_set.h"

#include "gpu_geometry.h"
#include "instancing.h"
#include "spectral/scene_dispersion.h"

#include <algorithm>
#include <cstdio>

namespace curtain {

namespace {
float maxOf(glm::vec3 v) { return std::max({v.r, v.g, v.b}); }
}  // namespace

const char* featureName(uint32_t f) {
  switch (f) {
    case gpu::FEATURE_TRIANGLES: return "triangles";
    case gpu::FEATURE_SHADING_NORMALS: return "shading-normals";
    case gpu::FEATURE_SPHERES: return "spheres";
    case gpu::FEATURE_CONES: return "cones";
    case gpu::FEATURE_REFLECTION: return "reflection";
    case gpu::FEATURE_REFRACTION: return "refraction";
    case gpu::FEATURE_ABSORPTION: return "absorption";
    case gpu::FEATURE_FRESNEL: return "fresnel";
    case gpu::FEATURE_SCHLICK: return "schlick";
    case gpu::FEATURE_THIN_WALLED: return "thin-walled";
    case gpu::FEATURE_EMISSION: return "emission";
    case gpu::FEATURE_NORMALIZED_BRDF: return "normalized-brdf";
    case gpu::FEATURE_CLASSIC_BRDF: return "classic-brdf";
    case gpu::FEATURE_POINT_LIGHTS: return "point-lights";
    case gpu::FEATURE_SPOT_LIGHTS: return "spot-lights";
    case gpu::FEATURE_DIRECTIONAL_LIGHTS: return "directional-lights";
    case gpu::FEATURE_AREA_LIGHTS: return "area-lights";
    case gpu::FEATURE_GLOSSY: return "glossy";
    case gpu::FEATURE_DEPTH_OF_FIELD: return "depth-of-field";
    case gpu::FEATURE_MOTION_BLUR: return "motion-blur";
    case gpu::FEATURE_AMBIENT: return "ambient";
    case gpu::FEATURE_HEIGHTFIELDS: return "heightfields";
    case gpu::FEATURE_CAMERA_FISHEYE: return "fisheye-camera";
    case gpu::FEATURE_CAMERA_PANORAMA: return "panorama-camera";
    case gpu::FEATURE_CAMERA_DOME: return "dome-camera";
    case gpu::FEATURE_ENVIRONMENT: return "environment";
    case gpu::FEATURE_GLTF_BRDF: return "gltf-brdf";
    case gpu::FEATURE_TEXTURES: return "textures";
    case gpu::FEATURE_ALPHA_MASK: return "alpha-mask";
    case gpu::FEATURE_INSTANCES: return "instances";
    case gpu::FEATURE_SPECTRAL: return "spectral";
    case gpu::FEATURE_MEDIA: return "media";
    default: return "unknown";
  }
}

std::vector<std::string> FeatureSet::used() const {
  std::vector<std::string> out;
  for (uint32_t i = 0; i < gpu::FEATURE_COUNT; ++i) if (has(1u << i)) out.push_back(featureName(1u << i));
  return out;
}

std::vector<std::string> FeatureSet::absent() const {
  std::vector<std::string> out;
  for (uint32_t i = 0; i < gpu::FEATURE_COUNT; ++i) if (!has(1u << i)) out.push_back(featureName(1u << i));
  return out;
}

std::string FeatureSet::variantName() const {
  if (mask == gpu::FEATURE_ALL) return "full (all features)";
  char buf[32];
  std::snprintf(buf, sizeof(buf), "specialised 0x%07x", mask);
  return buf;
}

FeatureSet analyzeScene(const Scene& scene, uint32_t requestedMaxDepth) {
  FeatureSet f;
  uint32_t& m = f.mask;
  for (const MeshInstance& inst : scene.instances) {
    const Mesh& mesh = scene.meshes[inst.mesh];
    if (!mesh.indices.empty()) m |= gpu::FEATURE_TRIANGLES;
    if (!mesh.indices.empty() && !mesh.normals.empty()) m |= gpu::FEATURE_SHADING_NORMALS;
  }
  if (!scene.spheres.empty()) m |= gpu::FEATURE_SPHERES;
  if (!scene.cones.empty()) m |= gpu::FEATURE_CONES;
  if (!scene.heightfields.empty()) m |= gpu::FEATURE_HEIGHTFIELDS;
  for (const Material& mat : scene.materials) {
    const bool transmits = maxOf(mat.transmission) > 0.0f;
    const bool dielectric = (mat.flags & gpu::MATERIAL_FRESNEL_DIELECTRIC) != 0;
    const bool schlick = (mat.flags & gpu::MATERIAL_SCHLICK_CONDUCTOR) != 0;
    // Schlick's term reflects at grazing angles even with F0 = 0.
    if (maxOf(mat.reflection) > 0.0f || schlick) m |= gpu::FEATURE_REFLECTION;
    // A transmitting material also reflects, even with kr = 0: without refraction the classic
    // weights still send the light that cannot leave (TIR) back as reflection.
    if (transmits) m |= gpu::FEATURE_REFRACTION | gpu::FEATURE_REFLECTION;
    if (transmits && maxOf(mat.absorption) > 0.0f) m |= gpu::FEATURE_ABSORPTION;
    if (dielectric) m |= gpu::FEATURE_FRESNEL;
    if (schlick) m |= gpu::FEATURE_SCHLICK;
    if (transmits && (mat.flags & gpu::MATERIAL_THIN_WALLED)) m |= gpu::FEATURE_THIN_WALLED;
    if (maxOf(mat.emission) > 0.0f) m |= gpu::FEATURE_EMISSION;
    m |= (mat.flags & gpu::MATERIAL_NORMALIZED) ? gpu::FEATURE_NORMALIZED_BRDF : gpu::FEATURE_CLASSIC_BRDF;
    // Any rough material: the kernel samples the lobe whenever roughness > 0 and it reflects.
    if (mat.roughness > 0.0f) m |= gpu::FEATURE_GLOSSY;
    // Every glTF material reflects (Fresnel at least), with its own BRDF.
    if (mat.flags & gpu::MATERIAL_GLTF) m |= gpu::FEATURE_GLTF_BRDF | gpu::FEATURE_REFLECTION;
  }
  for (const Light& l : scene.lights) {
    if (l.type == gpu::LIGHT_POINT) m |= gpu::FEATURE_POINT_LIGHTS;
    if (l.type == gpu::LIGHT_SPOT) m |= gpu::FEATURE_SPOT_LIGHTS;
    if (l.type == gpu::LIGHT_DIRECTIONAL) m |= gpu::FEATURE_DIRECTIONAL_LIGHTS;
    if (l.type == gpu::LIGHT_RECTANGLE || l.type == gpu::LIGHT_DISK || l.type == gpu::LIGHT_SPHERE ||
        l.type == gpu::LIGHT_TRIANGLE) {
      m |= gpu::FEATURE_AREA_LIGHTS;
    }
  }
  if (maxOf(scene.ambient) > 0.0f) m |= gpu::FEATURE_AMBIENT;
  if (scene.camera.lensRadius > 0.0f) m |= gpu::FEATURE_DEPTH_OF_FIELD;
  if (hasMotion(scene)) m |= gpu::FEATURE_MOTION_BLUR;
  if (scene.environment.kind != gpu::ENV_NONE) m |= gpu::FEATURE_ENVIRONMENT;
  if (usesSurfaceAttributes(scene)) m |= gpu::FEATURE_TEXTURES;
  if (usesAlphaMask(scene)) m |= gpu::FEATURE_ALPHA_MASK;
  if (usesInstancing(scene)) m |= gpu::FEATURE_INSTANCES;
  if (usesDispersion(scene)) m |= gpu::FEATURE_SPECTRAL;  // docs/spectral.md
  if (usesMedia(scene.media)) m |= gpu::FEATURE_MEDIA;
  if (scene.camera.projection == gpu::CAMERA_FISHEYE) m |= gpu::FEATURE_CAMERA_FISHEYE;
  if (scene.camera.projection == gpu::CAMERA_EQUIRECTANGULAR) m |= gpu::FEATURE_CAMERA_PANORAMA;
  if (scene.camera.projection == gpu::CAMERA_DOME) m |= gpu::FEATURE_CAMERA_DOME;
  const bool secondary = f.has(gpu::FEATURE_REFLECTION) || f.has(gpu::FEATURE_REFRACTION);
  f.maxUsefulDepth = secondary ? std::max(1u, requestedMaxDepth) : 1u;
  return f;
}

FeatureSet uberFeatureSet(uint32_t requestedMaxDepth) {
  FeatureSet f;
  f.mask = gpu::FEATURE_ALL;
  f.maxUsefulDepth = std::max(1u, requestedMaxDepth);
  return f;
}

}  // namespace curtain
