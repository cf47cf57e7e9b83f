// Mip levels of the Scene's textures and the GPU layout of shaders/shared/textures.h: the texture
// info array, the one texel array holding every level of every texture, and the per-material
// texture slots. The integrator uploads the three arrays (BINDING_TEXTURE_INFOS, BINDING_TEXELS as
// a VK_FORMAT_R8G8B8A8_UNORM uniform texel buffer, BINDING_MATERIAL_TEXTURES) after checking
// texelCount() against the device's maxTexelBufferElements.
#pragma once

#include <cstdint>
#include <vector>

#include "../error.h"
#include "../scene.h"
#include "texture.h"

namespace curtain {

// The sRGB transfer functions of IEC 61966-2-1, in double, without clamping.
double srgbToLinear(double encoded);
double linearToSrgbExact(double linear);

// floor(log2(max(width, height))) + 1: the levels down to 1 x 1, each max(1, floor(n / 2)) of the
// one above.
uint32_t fullMipLevelCount(uint32_t width, uint32_t height);

struct TextureLevel {
  uint32_t width = 0;
  uint32_t height = 0;
  std::vector<uint8_t> rgba;  // 4 bytes per texel, row 0 on top
};

// Level 0 (the texture's own texels) and, when its sampler mipmaps (sampler.mipmap !=
// TEXTURE_MIPMAP_NONE), every smaller level down to 1 x 1. Level k + 1 is the area-weighted box
// filter of level k: destination texel (x, y) averages the source rectangle
// [x w_k / w_{k+1}, (x + 1) w_k / w_{k+1}) x [same in y] with each source texel weighted by its
// overlap (for even sizes the plain 2 x 2 box; for odd sizes 1.5 source texels per side, so the
// last row and column are not dropped). The average is taken over linear values: sRGB-encoded RGB
// (texture.srgb) is decoded with the exact curve, averaged and re-encoded; alpha and non-sRGB
// channels are averaged as bytes / 255. Each level is filtered from the previous level's
// unquantised values and rounded to 8 bits (round half up) only on output. Alpha does not weight
// the colour (no premultiplication).
std::vector<TextureLevel> makeMipLevels(const Texture& texture);

// Everything textures need on the GPU.
struct TextureGpuData {
  std::vector<gpu::TextureInfo> infos;  // parallel to Scene::textures
  // RGBA8 texels as words R | G << 8 | B << 16 | A << 24 (the byte order of R8G8B8A8_UNORM on a
  // little-endian host). Textures with equal texels, size, encoding and level count share them.
  std::vector<uint32_t> texels;
  // Parallel to Scene::materials: slots with INVALID_INDEX where a material has no texture (and
  // for every material past the end of Scene::materialTextures).
  std::vector<gpu::MaterialTextures> materials;
  size_t texelCount() const { return texels.size(); }
};

// The default (textureless, opaque, single-sided) GPU material textures.
gpu::MaterialTextures noMaterialTextures();

// Errors, each naming the texture "<scene file>: texture 3 'wood.png': ...": a side over
// TEXTURE_MAX_SIZE or zero, rgba not 4 * width * height bytes, a total over 2^32 - 1 texels (the
// range of TextureInfo::firstTexel); a material slot naming a texture out of range or a texCoord
// other than 0 and 1; more materialTextures than materials (fewer is fine: the materials past
// its end have no textures, e.g. those a JSON scene adds after including a glTF file).
Result<TextureGpuData> makeTextureGpuData(const Scene& scene);

}  // namespace curtain
