// Test-only faults for the negative controls (design.md §4, issue 17): each returns a copy of a
// scene with one known defect, meant to be handed to the renderer under test while the reference
// (the oracle) renders the original. A comparison that still passes on such a scene cannot detect
// that defect. Header-only: nothing outside tests/ ever sees these. Faults inside the trace
// kernel (a light kind without shadow rays, an area-light pdf off, a tilted refraction) are
// selected instead by RenderOptions::testFault (shared/config.h TEST_FAULT_*; controls in
// tests/effects/test_shader_fault_controls.cpp).
#pragma once

#include <algorithm>
#include <cstdint>
#include <vector>

#include "core/scene.h"

namespace curtain::test::fault {

// Material `material`'s diffuse albedo times `factor` (1.01: 1% off).
inline Scene albedoOff(Scene s, uint32_t material, float factor) {
  s.materials.at(material).diffuse *= factor;
  return s;
}

// Light `light`'s intensity (or radiance, for area lights) times `factor` (1.02: 2% too bright).
inline Scene lightBrighter(Scene s, uint32_t light, float factor) {
  s.lights.at(light).intensity *= factor;
  return s;
}

// Texture `texture` read one row off: row y holds what row y + 1 held (the last row keeps its
// own), as a texel-address bug of one row would show it.
inline Scene textureRowOffByOne(Scene s, uint32_t texture) {
  Texture& t = s.textures.at(texture);
  const size_t row = size_t(t.width) * 4;
  for (uint32_t y = 0; y + 1 < t.height; ++y) {
    std::copy_n(t.rgba.begin() + (y + 1) * row, row, t.rgba.begin() + y * row);
  }
  return s;
}

}  // namespace curtain::test::fault
