// Procedural height maps for scenes and tests (scenes/FORMAT.md "heightfields", "generator").
// Heights are in [0, 1] before the scene's heightScale, except "single-cell", whose four corner
// heights are given as they are.
#pragma once

#include <array>
#include <cstdint>
#include <string>

#include "heightfield_grid.h"

namespace curtain {

struct HeightfieldGenerator {
  std::string type = "fbm";      // "fbm", "sine", "flat", "single-cell"
  uint32_t width = 129;          // samples along x (single-cell: always 2)
  uint32_t height = 129;         // samples along z
  uint32_t seed = 1;             // fbm: the lattice's random values
  uint32_t octaves = 6;          // fbm: layers of noise, each `lacunarity` times finer
  float frequency = 4.0f;        // fbm: lattice cells across the field at the first octave;
                                 // sine: periods across the field
  float lacunarity = 2.0f;       // fbm: frequency ratio between octaves
  float gain = 0.5f;             // fbm: amplitude ratio between octaves
  float value = 0.0f;            // flat: the one height
  std::array<float, 4> corners{0.0f, 0.0f, 0.0f, 0.0f};  // single-cell: h00, h10, h01, h11
};

// "fbm": fractional Brownian motion (Musgrave, "Texturing & Modeling", ch. 16) over value noise
// (lattice values from an integer hash, interpolated with Perlin's 2002 quintic fade), normalised
// by the sum of the octaves' amplitudes. "sine": 0.5 + 0.5 sin(2 pi f x) cos(2 pi f z) over the
// unit square. "flat": `value` everywhere. "single-cell": 2 x 2 samples, the given corners.
// Errors (unknown type, sizes out of range, octaves 0 or above 16) name the problem only; the
// caller adds the place.
Result<HeightSamples> generateHeightfield(const HeightfieldGenerator& g);

}  // namespace curtain
