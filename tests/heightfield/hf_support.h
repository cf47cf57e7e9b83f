// Scenes, ray sets and files for the height-field tests.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "core/heightfield/heightfield_grid.h"
#include "core/scene.h"

namespace curtain::test {

// One height field from `samples` over [-size/2, size/2]^2 (origin y = 0) with a diffuse material,
// a point and a directional light, and a camera looking down at it from the +z side.
Scene makeHeightfieldScene(const HeightSamples& samples, float size, float heightScale,
                           bool quadtree = true);

// fbm samples (the generator's defaults otherwise).
HeightSamples fbmSamples(uint32_t side, uint32_t seed, uint32_t octaves = 5);

// A minimal 16-bit greyscale PNG (stored deflate blocks, no compression): for the loader tests,
// which need files stb_image_write cannot make.
void writeGrey16Png(const std::filesystem::path& path, uint32_t width, uint32_t height,
                    const std::vector<uint16_t>& samples);

void writeFile(const std::filesystem::path& path, const std::string& bytes);

}  // namespace curtain::test
