// glTF 2.0 metallic-roughness materials and their KHR_materials_* extensions, mapped onto the
// MATERIAL_GLTF model of shaders/shared/gpu_types.h (the glTF BRDF, shaders/lib/gltf_brdf.glsl).
// The mapping is documented at convertGltfMaterial.
#pragma once

#include <tiny_gltf.h>

#include "../scene.h"

namespace curtain {

// The material extensions convertGltfMaterial reads.
bool isSupportedGltfMaterialExtension(const std::string& name);

// One glTF material as a gpu::Material (textures ignored: their factors are used alone).
Material convertGltfMaterial(const tinygltf::Material& material);

// KHR_materials_dispersion (docs/spectral.md): a Cauchy record with V_d = 20 / dispersion and
// n_d the material's KHR_materials_ior (spectral::abbeDispersion), when dispersion > 0 and the
// material refracts (transmission with a KHR_materials_volume of non-zero thickness); else
// DISPERSION_NONE.
gpu::MaterialDispersion gltfMaterialDispersion(const tinygltf::Material& material);

// The material of a primitive that names none (glTF 2.0 spec §3.9.6 "Default Material": base
// colour 1, metallic 1, roughness 1, no emission).
Material defaultGltfMaterial();

// Phong exponent standing in for a glTF roughness r: with alpha = r^2 (the glTF BRDF's
// microfacet width), the Phong exponent of the same width, p = 2 / alpha^2 - 2 (the
// Phong-Beckmann correspondence of Walter et al. 2007, "Microfacet Models for Refraction", §5.2).
// alpha is clamped to 1e-3 and p to [1, 10000] so that r = 0 stays a finite, very sharp highlight.
float phongExponentFromRoughness(float roughness);

// Extensions a file may require that are rendered approximately rather than refused (a
// distribution ray tracer without spectral thin films: KHR_materials_iridescence), and the
// one-line description of the approximation the importer warns with.
bool isApproximatedGltfMaterialExtension(const std::string& name);
std::string gltfExtensionApproximation(const std::string& name);

}  // namespace curtain
