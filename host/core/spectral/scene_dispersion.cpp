#include "scene_dispersion.h"

#include "dispersion.h"

namespace curtain {

static_assert(sizeof(gpu::MaterialDispersion) == 32);
static_assert(offsetof(gpu::MaterialDispersion, b) == 4);
static_assert(offsetof(gpu::MaterialDispersion, c) == 16);

bool usesDispersion(const Scene& scene) {
  for (const gpu::MaterialDispersion& d : scene.dispersion) {
    if (spectral::isDispersive(d)) return true;
  }
  return false;
}

}  // namespace curtain
