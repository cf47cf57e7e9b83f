// Emissive triangles as area lights (docs/distribution.md, "Area lights"): every triangle whose
// material emits becomes a LIGHT_TRIANGLE sampled by area, so that an emitting glTF mesh or the
// Cornell box's ceiling lamp lights the scene as well as being seen.
#pragma once

#include "scene.h"

namespace curtain {

// The most emissive triangles turned into lights; beyond it a warning names what was left out
// (each light costs one shadow ray per shading point).
inline constexpr size_t kMaxEmissiveTriangleLights = 1024;

// Appends one LIGHT_TRIANGLE per emissive, non-degenerate triangle (static geometry only), except
// on meshes flagged Mesh::lightSurface (the visible face of a light that is already there).
void appendEmissiveTriangleLights(Scene& scene);

}  // namespace curtain
