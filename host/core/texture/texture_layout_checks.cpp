// Pins the size and field offsets of the texture structs of shaders/shared/textures.h: the GLSL
// side reads them with the scalar block layout, so they must equal the tightly packed C layout.
#include <cstddef>

#include "../../../shaders/shared/textures.h"

namespace curtain::gpu {

static_assert(sizeof(TextureInfo) == 32);
static_assert(offsetof(TextureInfo, firstTexel) == 0);
static_assert(offsetof(TextureInfo, width) == 4);
static_assert(offsetof(TextureInfo, height) == 8);
static_assert(offsetof(TextureInfo, levels) == 12);
static_assert(offsetof(TextureInfo, flags) == 16);

static_assert(sizeof(TextureSlot) == 32);
static_assert(offsetof(TextureSlot, texCoord) == 4);
static_assert(offsetof(TextureSlot, transformRow0) == 8);
static_assert(offsetof(TextureSlot, transformRow1) == 20);

static_assert(TEXTURE_SLOT_COUNT == 8);
static_assert(sizeof(MaterialTextures) == 8 * 32 + 24);
static_assert(offsetof(MaterialTextures, normalScale) == 256);
static_assert(offsetof(MaterialTextures, occlusionStrength) == 260);
static_assert(offsetof(MaterialTextures, alphaMode) == 264);
static_assert(offsetof(MaterialTextures, alphaCutoff) == 268);
static_assert(offsetof(MaterialTextures, baseAlpha) == 272);
static_assert(offsetof(MaterialTextures, flags) == 276);

// 2^14 texels per side: 15 levels down to 1 x 1.
static_assert(TEXTURE_MAX_SIZE == (1u << (TEXTURE_MAX_LEVELS - 1u)));
// The flag fields do not overlap.
static_assert(((TEXTURE_WRAP_MASK << TEXTURE_WRAP_S_SHIFT) &
               (TEXTURE_WRAP_MASK << TEXTURE_WRAP_T_SHIFT)) == 0);
static_assert(((TEXTURE_MIPMAP_MASK << TEXTURE_MIPMAP_SHIFT) &
               (TEXTURE_MAG_LINEAR | TEXTURE_MIN_LINEAR | TEXTURE_SRGB)) == 0);

}  // namespace curtain::gpu
