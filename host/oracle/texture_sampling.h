// The oracle's texture sampler: the contract of shaders/shared/textures.h evaluated in double,
// written independently of shaders/lib/texture.glsl, over the same host data
// (makeTextureGpuData, core/texture/texture_gpu.h).
//
// Contract, for texture t, uv (glTF convention: v down, row 0 on top), lod and srgb:
//  - lod <= 0 (or NaN) magnifies: level 0 with the magnification filter. Otherwise the
//    minification filter, on level 0 when the texture has no mipmaps; with
//    TEXTURE_MIPMAP_NEAREST on level min(floor(l + 0.5), levels - 1); with TEXTURE_MIPMAP_LINEAR
//    the blend (1 - f) L(k) + f L(k + 1), k = floor(l), f = l - k, L(levels) read as
//    L(levels - 1); l = min(lod, levels - 1).
//  - Level k is w_k x h_k = max(1, w >> k) x max(1, h >> k) texels. Nearest: texel
//    (floor(u w_k), floor(v h_k)). Bilinear: the four texels around (u w_k - 1/2, v h_k - 1/2)
//    weighted by the fractional parts. Integer texel coordinates are wrapped per axis: REPEAT
//    i mod n, CLAMP_TO_EDGE clamp(i, 0, n - 1), MIRRORED_REPEAT k = i mod 2n, k < n ? k : 2n-1-k.
//  - Each fetched texel is bytes / 255; when srgb its RGB is decoded to linear with the exact
//    IEC 61966-2-1 curve before any filtering (filtering is in linear space); alpha stays linear.
#pragma once

#include <cstdint>

#include <glm/glm.hpp>

#include "../core/texture/texture_gpu.h"

namespace curtain::oracle {

glm::dvec4 sampleTexture(const TextureGpuData& data, uint32_t texture, glm::dvec2 uv, double lod,
                         bool srgb);

// One level, filtered (the building block of sampleTexture). linear: bilinear, else nearest.
glm::dvec4 sampleTextureLevel(const TextureGpuData& data, uint32_t texture, uint32_t level,
                              glm::dvec2 uv, bool linear, bool srgb);

// Integer texel coordinate i wrapped into [0, n) by a TEXTURE_WRAP_* mode.
int64_t wrapTexel(int64_t i, int64_t n, uint32_t wrap);

// Ray-cone texture level of detail (Akenine-Moller et al., "Improved Shader and Texture Level of
// Detail Using Ray Cones", JCGT 10(1), 2021, §3.4): the triangle's constant
// 0.5 log2(texel area / world area), texel area = width height |(t1 - t0) x (t2 - t0)|, world area
// |(p1 - p0) x (p2 - p0)| (both doubled areas: the factor cancels) ...
double triangleLodConstant(glm::dvec3 p0, glm::dvec3 p1, glm::dvec3 p2, glm::dvec2 t0,
                           glm::dvec2 t1, glm::dvec2 t2, uint32_t width, uint32_t height);
// ... and the lod at a hit: lodConstant + log2(|coneWidth / dot(n, dir)|), coneWidth the cone's
// width at the hit (world units), dir the unit ray direction, n the unit geometric normal.
double rayConeLod(double lodConstant, double coneWidth, glm::dvec3 dir, glm::dvec3 n);

}  // namespace curtain::oracle
