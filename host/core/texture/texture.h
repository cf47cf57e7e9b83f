// Textures in the Scene model: decoded images with their samplers, and the texture uses of each
// material. Plain data, like the rest of core/scene.h; the GPU layout is made from it by
// makeTextureGpuData (texture_gpu.h), and both samplers (shaders/lib/texture.glsl, host/oracle/
// texture_sampling.h) follow the contract written in shaders/shared/textures.h.
//
// Uv convention: glTF's. (0, 0) is the top-left corner of the image, u grows to the right and v
// downwards, so texel row floor(v * height) of Texture::rgba (row 0 = the image's top row).
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "../../../shaders/shared/textures.h"

namespace curtain {

// How a texture is read between texels and levels (glTF 2.0 §5.26 "Sampler"). The glTF
// minFilter splits into minFilter (within a level) and mipmap (between levels); a sampler that
// names no filters gets bilinear magnification and trilinear minification.
struct TextureSampler {
  uint32_t wrapS = gpu::TEXTURE_WRAP_REPEAT;  // gpu::TEXTURE_WRAP_*
  uint32_t wrapT = gpu::TEXTURE_WRAP_REPEAT;
  uint32_t magFilter = gpu::TEXTURE_FILTER_LINEAR;  // gpu::TEXTURE_FILTER_*
  uint32_t minFilter = gpu::TEXTURE_FILTER_LINEAR;
  uint32_t mipmap = gpu::TEXTURE_MIPMAP_LINEAR;     // gpu::TEXTURE_MIPMAP_*
  bool operator==(const TextureSampler&) const = default;
};

// A decoded image and its sampler.
struct Texture {
  std::string name;     // for messages: the glTF image name or uri, or the map's file name
  uint32_t width = 0;   // texels, 1 .. gpu::TEXTURE_MAX_SIZE
  uint32_t height = 0;
  std::vector<uint8_t> rgba;  // 8-bit, 4 per texel, width * height texels, row 0 = top row
  TextureSampler sampler;
  // RGB holds sRGB-encoded colour (base colour, emissive, specular colour maps): the samplers
  // decode it to linear, and mip levels are averaged in linear. False: the bytes are data
  // (metallic-roughness, normals, occlusion, ...). Alpha is always linear.
  bool srgb = false;
};

// One use of a texture by a material (glTF textureInfo, with KHR_texture_transform).
struct TextureRef {
  int32_t texture = -1;   // index into Scene::textures; -1: none
  uint32_t texCoord = 0;  // 0: Mesh::uvs (TEXCOORD_0), 1: Mesh::uvs1 (TEXCOORD_1)
  glm::vec2 offset{0.0f};  // KHR_texture_transform, in uv units
  glm::vec2 scale{1.0f};
  float rotation = 0.0f;   // radians
  bool present() const { return texture >= 0; }
};

// The two rows (r0, r1) of KHR_texture_transform's T * R * S: uv' = (dot(r0, (u, v, 1)),
// dot(r1, (u, v, 1))) with R = [cos r, sin r; -sin r, cos r], the rotation that sample viewers and
// the TextureTransformTest model agree on (KhronosGroup/glTF issue #1563: the README's listing
// rotates the other way in glTF's v-down space).
std::array<glm::vec3, 2> textureTransformRows(const TextureRef& ref);

// The textures of one material and the glTF factors they multiply (Scene::materials holds the
// factors already mapped onto the Whitted model; these are the raw glTF values, for per-hit
// evaluation). Alpha: glTF 2.0 §3.9.4 "Alpha Coverage".
struct MaterialTextures {
  TextureRef baseColor, metallicRoughness, normal, emissive, occlusion, transmission, specular,
      specularColor;
  float normalScale = 1.0f;
  float occlusionStrength = 1.0f;
  uint32_t alphaMode = gpu::ALPHA_MODE_OPAQUE;  // gpu::ALPHA_MODE_*
  float alphaCutoff = 0.5f;
  float baseAlpha = 1.0f;  // baseColorFactor.a
  bool doubleSided = false;
  // Raw glTF factors (their defaults are glTF's).
  glm::vec3 baseColorFactor{1.0f};
  float metallicFactor = 1.0f;
  float roughnessFactor = 1.0f;
  glm::vec3 emissiveFactor{0.0f};  // times KHR_materials_emissive_strength
  float transmissionFactor = 0.0f;
  float specularFactor = 1.0f;
  glm::vec3 specularColorFactor{1.0f};

  // The slots in gpu::TEXTURE_SLOT_* order.
  std::array<const TextureRef*, gpu::TEXTURE_SLOT_COUNT> slots() const {
    return {&baseColor, &metallicRoughness, &normal, &emissive,
            &occlusion, &transmission,      &specular, &specularColor};
  }
  bool anyTexture() const {
    for (const TextureRef* r : slots()) {
      if (r->present()) return true;
    }
    return false;
  }
};

// Names of the slots in gpu::TEXTURE_SLOT_* order, as glTF spells them ("baseColorTexture", ...).
const char* textureSlotName(uint32_t slot);

// True for the slots whose texture holds sRGB colour (base colour, emissive, specular colour).
bool textureSlotIsSrgb(uint32_t slot);

}  // namespace curtain
