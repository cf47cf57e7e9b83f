// GPU layout of textures (shared by C++ and GLSL, scalar block layout; sizes and offsets pinned in
// host/core/texture/texture_layout_checks.cpp). Made by makeTextureGpuData (core/texture/
// texture_gpu.h), sampled by shaders/lib/texture.glsl and, independently, host/oracle/
// texture_sampling.h.
//
// Texels: every level of every texture, one RGBA8 texel each, in one array bound as a uniform
// texel buffer of VK_FORMAT_R8G8B8A8_UNORM at BINDING_TEXELS. Texture t's level 0 is the
// width x height texels from textureInfos[t].firstTexel, row-major, row 0 = the image's top row
// (v = 0 in glTF's uv convention); level k + 1 (k + 1 < levels) follows level k directly and is
// max(1, floor(w_k / 2)) x max(1, floor(h_k / 2)) texels.
#ifndef CURTAIN_SHARED_TEXTURES_H
#define CURTAIN_SHARED_TEXTURES_H
#include "bridge.h"
CURTAIN_BEGIN_SHARED

CURTAIN_CONST(uint, TEXTURE_MAX_SIZE, 16384u);  // texels per side, at most
CURTAIN_CONST(uint, TEXTURE_MAX_LEVELS, 15u);   // log2(TEXTURE_MAX_SIZE) + 1

// Wrap modes (glTF sampler wrapS / wrapT), applied to integer texel coordinates.
CURTAIN_CONST(uint, TEXTURE_WRAP_REPEAT, 0u);
CURTAIN_CONST(uint, TEXTURE_WRAP_CLAMP_TO_EDGE, 1u);
CURTAIN_CONST(uint, TEXTURE_WRAP_MIRRORED_REPEAT, 2u);
// Filters within one level.
CURTAIN_CONST(uint, TEXTURE_FILTER_NEAREST, 0u);
CURTAIN_CONST(uint, TEXTURE_FILTER_LINEAR, 1u);
// Filters between levels (the mipmap part of a glTF minFilter).
CURTAIN_CONST(uint, TEXTURE_MIPMAP_NONE, 0u);     // level 0 only (levels == 1)
CURTAIN_CONST(uint, TEXTURE_MIPMAP_NEAREST, 1u);  // the level nearest to the lod
CURTAIN_CONST(uint, TEXTURE_MIPMAP_LINEAR, 2u);   // blend of floor(lod) and floor(lod) + 1

// TextureInfo::flags: wrapS in bits 0-1, wrapT in bits 2-3, then single bits.
CURTAIN_CONST(uint, TEXTURE_WRAP_S_SHIFT, 0u);
CURTAIN_CONST(uint, TEXTURE_WRAP_T_SHIFT, 2u);
CURTAIN_CONST(uint, TEXTURE_WRAP_MASK, 3u);
CURTAIN_CONST(uint, TEXTURE_MAG_LINEAR, 16u);   // magnification (lod <= 0): bilinear, else nearest
CURTAIN_CONST(uint, TEXTURE_MIN_LINEAR, 32u);   // minification (lod > 0) within a level: bilinear
CURTAIN_CONST(uint, TEXTURE_MIPMAP_SHIFT, 6u);  // bits 6-7: TEXTURE_MIPMAP_*
CURTAIN_CONST(uint, TEXTURE_MIPMAP_MASK, 3u);
CURTAIN_CONST(uint, TEXTURE_SRGB, 256u);  // RGB is sRGB-encoded (its levels averaged in linear)

// One texture (an image with its sampler), 32 bytes.
struct TextureInfo {
  uint firstTexel;  // level 0's first texel in the texel array
  uint width;       // level 0, texels
  uint height;
  uint levels;      // 1 .. TEXTURE_MAX_LEVELS
  uint flags;       // TEXTURE_* above
  uint pad0;
  uint pad1;
  uint pad2;
};

// The texture slots of a material, in MaterialTextures::slots order.
CURTAIN_CONST(uint, TEXTURE_SLOT_BASE_COLOR, 0u);          // sRGB; RGBA multiplies baseColorFactor
CURTAIN_CONST(uint, TEXTURE_SLOT_METALLIC_ROUGHNESS, 1u);  // linear; G roughness, B metallic
CURTAIN_CONST(uint, TEXTURE_SLOT_NORMAL, 2u);              // linear; tangent-space normal
CURTAIN_CONST(uint, TEXTURE_SLOT_EMISSIVE, 3u);            // sRGB
CURTAIN_CONST(uint, TEXTURE_SLOT_OCCLUSION, 4u);           // linear; R
CURTAIN_CONST(uint, TEXTURE_SLOT_TRANSMISSION, 5u);        // linear; R (KHR_materials_transmission)
CURTAIN_CONST(uint, TEXTURE_SLOT_SPECULAR, 6u);            // linear; A (KHR_materials_specular)
CURTAIN_CONST(uint, TEXTURE_SLOT_SPECULAR_COLOR, 7u);      // sRGB; RGB (KHR_materials_specular)
CURTAIN_CONST(uint, TEXTURE_SLOT_COUNT, 8u);

// One texture use, 32 bytes. The uv it samples at is (dot(transformRow0, vec3(uv, 1)),
// dot(transformRow1, vec3(uv, 1))) of the vertex uv set texCoord: KHR_texture_transform's
// T * R * S as a 2x3 affine (identity without the extension; rotation as in textureTransformRows,
// core/texture/texture.h).
struct TextureSlot {
  uint texture;        // TextureInfo index; INVALID_INDEX (0xFFFFFFFF): no texture
  uint texCoord;       // 0: TEXCOORD_0 (Mesh::uvs), 1: TEXCOORD_1 (Mesh::uvs1)
  vec3 transformRow0;
  vec3 transformRow1;
};

CURTAIN_CONST(uint, ALPHA_MODE_OPAQUE, 0u);  // alpha ignored
CURTAIN_CONST(uint, ALPHA_MODE_MASK, 1u);    // alpha < alphaCutoff: no surface
CURTAIN_CONST(uint, ALPHA_MODE_BLEND, 2u);   // alpha is coverage
CURTAIN_CONST(uint, MATERIAL_TEXTURES_DOUBLE_SIDED, 1u);

// The textures of one material, parallel to the Material array, 280 bytes.
struct MaterialTextures {
  TextureSlot slots[TEXTURE_SLOT_COUNT];  // indexed by TEXTURE_SLOT_*
  float normalScale;        // scales the normal map's x and y (glTF normalTexture.scale)
  float occlusionStrength;  // glTF occlusionTexture.strength
  uint alphaMode;           // ALPHA_MODE_*
  float alphaCutoff;        // ALPHA_MODE_MASK only
  float baseAlpha;          // baseColorFactor.a
  uint flags;               // MATERIAL_TEXTURES_*
};

CURTAIN_END_SHARED
#endif
