#include "spectral_buffer.h"

#include <bit>

#include "../../../shaders/shared/spectral_tables.h"
#include "scene_dispersion.h"

namespace curtain {

std::vector<glm::vec4> makeSpectralGpuData(const std::vector<gpu::MaterialDispersion>& dispersion,
                                           size_t materialCount) {
  static_assert(gpu::SPECTRAL_TABLE_VEC4S == 2 * gpu::SPECTRAL_NODES);
  std::vector<glm::vec4> out;
  out.reserve(gpu::SPECTRAL_TABLE_VEC4S + 2 * materialCount);
  for (uint32_t i = 0; i < gpu::SPECTRAL_NODES; ++i) {
    out.emplace_back(gpu::SPECTRAL_CMF[3 * i], gpu::SPECTRAL_CMF[3 * i + 1],
                     gpu::SPECTRAL_CMF[3 * i + 2], gpu::SPECTRAL_ILLUMINANT[i]);
    out.emplace_back(gpu::SPECTRAL_BASIS[3 * i], gpu::SPECTRAL_BASIS[3 * i + 1],
                     gpu::SPECTRAL_BASIS[3 * i + 2], 0.0f);
  }
  for (size_t m = 0; m < materialCount; ++m) {
    const gpu::MaterialDispersion d =
        m < dispersion.size() ? dispersion[m] : gpu::MaterialDispersion{};
    out.emplace_back(std::bit_cast<float>(d.model), d.b.x, d.b.y, d.b.z);
    out.emplace_back(d.c.x, d.c.y, d.c.z, 0.0f);
  }
  return out;
}

std::vector<glm::vec4> makeSpectralGpuData(const Scene& scene) {
  if (!usesDispersion(scene)) return {};
  return makeSpectralGpuData(scene.dispersion, scene.materials.size());
}

}  // namespace curtain
