// Image files: sRGB PNG (stb_image_write), linear EXR (tinyexr) and PFM. Errors name the file.
#pragma once

#include <cstdint>
#include <filesystem>
#include <vector>

#include <glm/glm.hpp>

#include "error.h"

namespace curtain {

// Linear RGB radiance, row-major, y = 0 at the top.
struct LinearImage {
  uint32_t width = 0;
  uint32_t height = 0;
  std::vector<glm::vec3> pixels;
};

// The sRGB transfer function (IEC 61966-2-1) of one linear channel, clamped to [0, 1].
float linearToSrgb(float linear);
uint8_t linearToSrgb8(float linear);

// 8-bit sRGB RGBA with alpha 255.
std::vector<uint8_t> encodeSrgb8(const LinearImage& image);

Status writePng(const std::filesystem::path& path, uint32_t width, uint32_t height,
                const std::vector<uint8_t>& rgba8);
Status writeExr(const std::filesystem::path& path, const LinearImage& image);
Status writePfm(const std::filesystem::path& path, const LinearImage& image);
// By extension: .png (sRGB), .exr or .pfm (linear).
Status writeImage(const std::filesystem::path& path, const LinearImage& image);

Result<LinearImage> readExr(const std::filesystem::path& path);
Result<LinearImage> readPng(const std::filesystem::path& path);  // decoded to linear

}  // namespace curtain
