#include "gltf_material.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "../spectral/dispersion.h"

namespace curtain {
namespace {

// A number of an extension object, or `fallback` when absent or not a number.
float extNumber(const tinygltf::Value& ext, const char* key, float fallback) {
  if (!ext.IsObject() || !ext.Has(key)) return fallback;
  const tinygltf::Value& v = ext.Get(key);
  return v.IsNumber() ? static_cast<float>(v.GetNumberAsDouble()) : fallback;
}

glm::vec3 extVec3(const tinygltf::Value& ext, const char* key, glm::vec3 fallback) {
  if (!ext.IsObject() || !ext.Has(key)) return fallback;
  const tinygltf::Value& v = ext.Get(key);
  if (!v.IsArray() || v.ArrayLen() < 3) return fallback;
  glm::vec3 out;
  for (int i = 0; i < 3; ++i) {
    const tinygltf::Value& c = v.Get(i);
    if (!c.IsNumber()) return fallback;
    out[i] = static_cast<float>(c.GetNumberAsDouble());
  }
  return out;
}

// The extension's object, or a null Value when the material does not use it.
const tinygltf::Value& extension(const tinygltf::Material& m, const char* name) {
  static const tinygltf::Value none;
  auto it = m.extensions.find(name);
  return it == m.extensions.end() ? none : it->second;
}

bool hasExtension(const tinygltf::Material& m, const char* name) {
  return m.extensions.find(name) != m.extensions.end();
}

glm::vec3 vec3Of(const std::vector<double>& v, glm::vec3 fallback) {
  if (v.size() < 3) return fallback;
  return glm::vec3(static_cast<float>(v[0]), static_cast<float>(v[1]), static_cast<float>(v[2]));
}

// The inputs of the mapping, gathered from the core material and its extensions.
struct GltfFactors {
  glm::vec3 baseColor{1.0f};
  float metallic = 1.0f;
  float roughness = 1.0f;
  glm::vec3 emission{0.0f};
  float transmission = 0.0f;
  float ior = 1.5f;
  bool hasVolume = false;
  float thickness = 0.0f;
  float attenuationDistance = std::numeric_limits<float>::infinity();
  glm::vec3 attenuationColor{1.0f};
  float specular = 1.0f;
  glm::vec3 specularColor{1.0f};
};

// The mapping itself (see convertGltfMaterial).
Material mapFactors(const GltfFactors& f) {
  Material m{};
  const float t = std::clamp(f.transmission, 0.0f, 1.0f);
  m.flags = gpu::MATERIAL_NORMALIZED | gpu::MATERIAL_GLTF;
  m.diffuse = f.baseColor;
  m.metallic = std::clamp(f.metallic, 0.0f, 1.0f);
  m.roughness = std::clamp(f.roughness, 0.0f, 1.0f);
  m.ior = f.ior;
  m.specular = f.specularColor;
  m.specularWeight = std::clamp(f.specular, 0.0f, 1.0f);
  m.transmission = glm::vec3(t);
  m.emission = f.emission;
  // Read by the classic model only; kept meaningful for `curtain info`.
  m.phongExponent = phongExponentFromRoughness(f.roughness);
  if (t > 0.0f) {
    if (!f.hasVolume || f.thickness == 0.0f) {
      // KHR_materials_volume: "thicknessFactor 0 means the material is thin-walled".
      m.flags |= gpu::MATERIAL_THIN_WALLED;
    } else if (std::isfinite(f.attenuationDistance) && f.attenuationDistance > 0.0f) {
      // KHR_materials_volume: attenuationColor is the colour white light becomes after
      // attenuationDistance, so sigma = -ln(colour) / distance (Beer-Lambert). The colour is
      // clamped away from 0 so that sigma stays finite.
      for (int i = 0; i < 3; ++i) {
        const float colour = std::clamp(f.attenuationColor[i], 1e-6f, 1.0f);
        m.absorption[i] = -std::log(colour) / f.attenuationDistance;
      }
    }
  }
  return m;
}

}  // namespace

bool isSupportedGltfMaterialExtension(const std::string& name) {
  static const std::array<const char*, 6> supported = {
      "KHR_materials_transmission", "KHR_materials_ior", "KHR_materials_volume",
      "KHR_materials_specular", "KHR_materials_emissive_strength", "KHR_materials_dispersion"};
  return std::find(supported.begin(), supported.end(), name) != supported.end();
}

gpu::MaterialDispersion gltfMaterialDispersion(const tinygltf::Material& material) {
  const Material m = convertGltfMaterial(material);
  const float dispersion =
      extNumber(extension(material, "KHR_materials_dispersion"), "dispersion", 0.0f);
  const bool refracts = m.transmission.x > 0.0f && (m.flags & gpu::MATERIAL_THIN_WALLED) == 0u;
  if (!(dispersion > 0.0f) || !refracts) return gpu::MaterialDispersion{};
  return spectral::abbeDispersion(m.ior, 20.0 / dispersion);
}

bool isApproximatedGltfMaterialExtension(const std::string& name) {
  return name == "KHR_materials_iridescence";
}

std::string gltfExtensionApproximation(const std::string& name) {
  if (name == "KHR_materials_iridescence") {
    return "thin-film interference is not modelled; the base material is rendered without it";
  }
  return "not modelled";
}

float phongExponentFromRoughness(float roughness) {
  const float alpha = std::max(roughness * roughness, 1e-3f);
  return std::clamp(2.0f / (alpha * alpha) - 2.0f, 1.0f, 10000.0f);
}

// glTF metallic-roughness onto gpu::Material's MATERIAL_GLTF model (gpu_types.h), with base
// colour c, metallic m, roughness r, transmission t (KHR_materials_transmission), ior
// (KHR_materials_ior, 1.5 by default), specular s and specular colour sc (KHR_materials_specular):
//   flags        MATERIAL_NORMALIZED | MATERIAL_GLTF
//   diffuse      c;  metallic m;  roughness r;  ior;  specular sc;  specularWeight s
//   transmission (t, t, t)
//   t > 0        without KHR_materials_volume or with thicknessFactor 0: MATERIAL_THIN_WALLED;
//                else refracting, absorption = -ln(attenuationColor) / attenuationDistance
//                (0 when the distance is infinite, the extension's default)
//   emission     emissiveFactor * emissiveStrength (KHR_materials_emissive_strength)
// The factors are clamped to their ranges ([0, 1]; ior >= 1).
Material convertGltfMaterial(const tinygltf::Material& material) {
  GltfFactors f;
  const tinygltf::PbrMetallicRoughness& pbr = material.pbrMetallicRoughness;
  f.baseColor = vec3Of(pbr.baseColorFactor, glm::vec3(1.0f));
  f.metallic = static_cast<float>(pbr.metallicFactor);
  f.roughness = static_cast<float>(pbr.roughnessFactor);
  const float strength =
      extNumber(extension(material, "KHR_materials_emissive_strength"), "emissiveStrength", 1.0f);
  f.emission = vec3Of(material.emissiveFactor, glm::vec3(0.0f)) * strength;
  f.transmission =
      extNumber(extension(material, "KHR_materials_transmission"), "transmissionFactor", 0.0f);
  // KHR_materials_ior's minimum is 1; anything below (the schema also admits 0) has no meaning
  // for Snell's law here, so it is read as 1 rather than rejected.
  f.ior = std::max(extNumber(extension(material, "KHR_materials_ior"), "ior", 1.5f), 1.0f);
  const tinygltf::Value& volume = extension(material, "KHR_materials_volume");
  f.hasVolume = hasExtension(material, "KHR_materials_volume");
  f.thickness = extNumber(volume, "thicknessFactor", 0.0f);
  f.attenuationDistance =
      extNumber(volume, "attenuationDistance", std::numeric_limits<float>::infinity());
  f.attenuationColor = extVec3(volume, "attenuationColor", glm::vec3(1.0f));
  const tinygltf::Value& specular = extension(material, "KHR_materials_specular");
  f.specular = extNumber(specular, "specularFactor", 1.0f);
  f.specularColor = extVec3(specular, "specularColorFactor", glm::vec3(1.0f));
  return mapFactors(f);
}

Material defaultGltfMaterial() { return mapFactors(GltfFactors{}); }

}  // namespace curtain
