// Small scenes built in code whose exact radiance is known in closed form (design.md §4, "analytic
// scenes where the exact answer is known"). The oracle's tests use them, and the GPU image tests
// can render the very same scenes.
#pragma once

#include <cstdint>
#include <string>

#include <glm/glm.hpp>

#include "../core/scene.h"

namespace curtain::oracle {

// Appends a material and returns its index.
uint32_t addMaterial(Scene& scene, const Material& material, const std::string& name);

// Appends a parallelogram corner + [0,1] edgeU + [0,1] edgeV as a two-triangle mesh with one
// identity instance; its geometric normal is normalize(cross(edgeU, edgeV)). Returns the mesh index.
uint32_t addQuad(Scene& scene, glm::vec3 corner, glm::vec3 edgeU, glm::vec3 edgeV,
                 uint32_t material);

// The plane y = 0 (normal +Y, 2000 units wide) with one diffuse material of colour `albedo`
// (normalised or classic) and nothing else: no lights, black background and ambient. The camera
// looks straight down at the origin from height 5.
Scene diffusePlaneScene(glm::vec3 albedo, bool normalized);

// Two emissive mirrors facing each other: z = 0 (normal +Z) and z = gap (normal -Z), each with
// emission `emission`, mirror weight `reflection` and no other term. A ray bouncing along Z between
// them sees emission * sum_k reflection^k.
Scene facingMirrorsScene(glm::vec3 emission, glm::vec3 reflection, float gap);

// A slab of glass between z = 0 (normal +Z) and z = -thickness (normal -Z), outward normals,
// 2000 units wide, with transmission 1, no reflection, index `ior`, Beer-Lambert coefficient
// `absorption` and material flags `flags` (0: classic constant weights; or
// MATERIAL_FRESNEL_DIELECTRIC with reflection 1). Background `background`, no lights.
Scene absorbingSlabScene(glm::vec3 absorption, float thickness, float ior, glm::vec3 background,
                         uint32_t flags);

}  // namespace curtain::oracle
