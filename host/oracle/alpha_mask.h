// glTF alphaMode MASK in the oracle's ray tests, written from docs/textures.md ("Alpha") and glTF
// 2.0 §3.9.4, not from the GLSL: a triangle hit whose coverage is below alphaCutoff is no hit.
#pragma once

#include <glm/glm.hpp>

#include "../core/texture/texture_gpu.h"
#include "world.h"

namespace curtain::oracle {

// Coverage at barycentrics bary = (b1, b2) of tri: baseColorFactor.a x COLOR_0.a x
// baseColorTexture.a, the texture at level 0 with its magnification filter.
double triangleCoverage(const TextureGpuData& textures, const WorldTriangle& tri, glm::dvec2 bary);

// Whether that hit is cut away (false for every material that is not MASK, and when the scene has
// no material records).
bool alphaMasked(const TextureGpuData& textures, const WorldTriangle& tri, glm::dvec2 bary);

}  // namespace curtain::oracle
