// Texture sampling over the texel array of shared/textures.h: wrap modes, nearest or bilinear
// within a level, mipmap nearest or trilinear between levels, sRGB decoding before filtering; and
// the ray-cone level of detail. The contract is written out in host/oracle/texture_sampling.h,
// whose double-precision sampler the shader unit test compares this one with.
#ifndef CURTAIN_LIB_TEXTURE_GLSL
#define CURTAIN_LIB_TEXTURE_GLSL
#include "lib/common.glsl"
#include "shared/textures.h"

// Every level of every texture, R8G8B8A8_UNORM: texelFetch returns bytes / 255.
layout(binding = BINDING_TEXELS) uniform samplerBuffer texelTexels;
layout(scalar, binding = BINDING_TEXTURE_INFOS) readonly buffer TextureInfoBuffer {
  TextureInfo textureInfos[];
};

// The sRGB decoding curve of IEC 61966-2-1.
vec3 srgbToLinear(vec3 c) {
  vec3 lo = c / 12.92;
  vec3 hi = pow((c + 0.055) / 1.055, vec3(2.4));
  return mix(hi, lo, lessThanEqual(c, vec3(0.04045)));
}

// Integer texel coordinate i wrapped into [0, n).
int wrapTexel(int i, int n, uint wrap) {
  if (wrap == TEXTURE_WRAP_CLAMP_TO_EDGE) return clamp(i, 0, n - 1);
  if (wrap == TEXTURE_WRAP_MIRRORED_REPEAT) {
    int k = i % (2 * n);  // GLSL's % of a negative operand is undefined: make it non-negative
    if (k < 0) k += 2 * n;
    return k < n ? k : 2 * n - 1 - k;
  }
  int k = i % n;
  return k < 0 ? k + n : k;
}

vec4 fetchTexel(uint first, ivec2 xy, ivec2 size, uint flags, bool srgb) {
  int x = wrapTexel(xy.x, size.x, (flags >> TEXTURE_WRAP_S_SHIFT) & TEXTURE_WRAP_MASK);
  int y = wrapTexel(xy.y, size.y, (flags >> TEXTURE_WRAP_T_SHIFT) & TEXTURE_WRAP_MASK);
  vec4 c = texelFetch(texelTexels, int(first) + y * size.x + x);
  if (srgb) c.rgb = srgbToLinear(c.rgb);
  return c;
}

// One level of a texture, nearest or bilinear.
vec4 sampleTextureLevel(uint texture, uint level, vec2 uv, bool linear, bool srgb) {
  TextureInfo info = textureInfos[texture];
  uint first = info.firstTexel;
  for (uint k = 0u; k < level; ++k) first += max(1u, info.width >> k) * max(1u, info.height >> k);
  ivec2 size = ivec2(max(1u, info.width >> level), max(1u, info.height >> level));
  // Coordinates far outside [0, 1] would overflow int: any texel of a wrapped period will do.
  vec2 st = clamp(uv, vec2(-1e6), vec2(1e6)) * vec2(size);
  if (!linear) return fetchTexel(first, ivec2(floor(st)), size, info.flags, srgb);
  vec2 p = st - 0.5;
  vec2 p0 = floor(p);
  vec2 f = p - p0;
  ivec2 i = ivec2(p0);
  vec4 a = fetchTexel(first, i, size, info.flags, srgb);
  vec4 b = fetchTexel(first, i + ivec2(1, 0), size, info.flags, srgb);
  vec4 c = fetchTexel(first, i + ivec2(0, 1), size, info.flags, srgb);
  vec4 d = fetchTexel(first, i + ivec2(1, 1), size, info.flags, srgb);
  return mix(mix(a, b, f.x), mix(c, d, f.x), f.y);
}

// The texture at uv (glTF convention, v down) and level of detail lod (log2 of texels per
// footprint): magnification filter for lod <= 0, else the minification filter with the
// texture's mipmap mode; lod is clamped to the last level. srgb: decode RGB to linear per texel
// before filtering (alpha stays linear).
vec4 sampleTexture(uint texture, vec2 uv, float lod, bool srgb) {
  TextureInfo info = textureInfos[texture];
  if (!(lod > 0.0)) {
    return sampleTextureLevel(texture, 0u, uv, (info.flags & TEXTURE_MAG_LINEAR) != 0u, srgb);
  }
  bool linear = (info.flags & TEXTURE_MIN_LINEAR) != 0u;
  uint mip = (info.flags >> TEXTURE_MIPMAP_SHIFT) & TEXTURE_MIPMAP_MASK;
  uint last = info.levels - 1u;
  if (mip == TEXTURE_MIPMAP_NONE || last == 0u) {
    return sampleTextureLevel(texture, 0u, uv, linear, srgb);
  }
  float l = min(lod, float(last));
  if (mip == TEXTURE_MIPMAP_NEAREST) {
    return sampleTextureLevel(texture, min(uint(floor(l + 0.5)), last), uv, linear, srgb);
  }
  uint k = uint(floor(l));
  float f = l - float(k);
  vec4 a = sampleTextureLevel(texture, k, uv, linear, srgb);
  if (f == 0.0) return a;
  return mix(a, sampleTextureLevel(texture, min(k + 1u, last), uv, linear, srgb), f);
}

// The uv a texture slot samples at: its uv set, through its KHR_texture_transform rows.
vec2 textureSlotUv(TextureSlot slot, vec2 uv0, vec2 uv1) {
  vec3 h = vec3(slot.texCoord == 1u ? uv1 : uv0, 1.0);
  return vec2(dot(slot.transformRow0, h), dot(slot.transformRow1, h));
}

// Ray-cone texture level of detail (Akenine-Moller et al., "Improved Shader and Texture Level of
// Detail Using Ray Cones", JCGT 10(1), 2021): a triangle's constant 0.5 log2(texel area / world
// area), both from the doubled areas of its uv and world triangles ...
float triangleLodConstant(vec3 p0, vec3 p1, vec3 p2, vec2 t0, vec2 t1, vec2 t2, uint width,
                          uint height) {
  vec2 a = t1 - t0, b = t2 - t0;
  float texelArea = float(width) * float(height) * abs(a.x * b.y - a.y * b.x);
  float worldArea = length(cross(p1 - p0, p2 - p0));
  return 0.5 * log2(texelArea / worldArea);
}

// ... and the lod at a hit of a cone coneWidth wide (world units) along unit dir on a surface of
// unit geometric normal n.
float rayConeLod(float lodConstant, float coneWidth, vec3 dir, vec3 n) {
  return lodConstant + log2(abs(coneWidth / dot(n, dir)));
}
#endif
