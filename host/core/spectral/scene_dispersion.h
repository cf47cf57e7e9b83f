// Whether a Scene needs spectral transport (docs/spectral.md).
#pragma once

#include "../scene.h"

namespace curtain {

// Some material of the scene has a dispersive IOR (Scene::dispersion).
bool usesDispersion(const Scene& scene);

}  // namespace curtain
