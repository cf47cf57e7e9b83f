// The BINDING_DISPERSION buffer of the spectral kernel (shared/dispersion.h): the spectral tables
// as SPECTRAL_TABLE_VEC4S vec4s, then two vec4s per material, (model bits, b) and (c, 0).
#pragma once

#include <glm/glm.hpp>
#include <vector>

#include "../scene.h"

namespace curtain {

// The tables followed by `dispersion` (materialCount records; past its end DISPERSION_NONE).
std::vector<glm::vec4> makeSpectralGpuData(const std::vector<gpu::MaterialDispersion>& dispersion,
                                           size_t materialCount);
// The scene's buffer; empty (the renderer binds its placeholder) when no material disperses.
std::vector<glm::vec4> makeSpectralGpuData(const Scene& scene);

}  // namespace curtain
