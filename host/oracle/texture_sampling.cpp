#include "texture_sampling.h"

#include <algorithm>
#include <cmath>

namespace curtain::oracle {
namespace {

double decodeSrgb(double c) {
  return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4);
}

glm::dvec4 fetch(const TextureGpuData& data, uint64_t index, bool srgb) {
  const uint32_t word = data.texels[size_t(index)];
  glm::dvec4 c;
  for (int k = 0; k < 4; ++k) c[k] = double((word >> (8 * k)) & 0xFFu) / 255.0;
  if (srgb) {
    for (int k = 0; k < 3; ++k) c[k] = decodeSrgb(c[k]);
  }
  return c;
}

}  // namespace

int64_t wrapTexel(int64_t i, int64_t n, uint32_t wrap) {
  if (wrap == gpu::TEXTURE_WRAP_CLAMP_TO_EDGE) return std::clamp<int64_t>(i, 0, n - 1);
  if (wrap == gpu::TEXTURE_WRAP_MIRRORED_REPEAT) {
    const int64_t k = ((i % (2 * n)) + 2 * n) % (2 * n);
    return k < n ? k : 2 * n - 1 - k;
  }
  return ((i % n) + n) % n;
}

glm::dvec4 sampleTextureLevel(const TextureGpuData& data, uint32_t texture, uint32_t level,
                              glm::dvec2 uv, bool linear, bool srgb) {
  const gpu::TextureInfo& info = data.infos[texture];
  uint64_t first = info.firstTexel;
  for (uint32_t k = 0; k < level; ++k) {
    first += uint64_t(std::max(1u, info.width >> k)) * std::max(1u, info.height >> k);
  }
  const int64_t w = std::max(1u, info.width >> level), h = std::max(1u, info.height >> level);
  const uint32_t wrapS = (info.flags >> gpu::TEXTURE_WRAP_S_SHIFT) & gpu::TEXTURE_WRAP_MASK;
  const uint32_t wrapT = (info.flags >> gpu::TEXTURE_WRAP_T_SHIFT) & gpu::TEXTURE_WRAP_MASK;
  auto texel = [&](int64_t x, int64_t y) {
    return fetch(data, first + uint64_t(wrapTexel(y, h, wrapT) * w + wrapTexel(x, w, wrapS)),
                 srgb);
  };
  if (!linear) {
    return texel(int64_t(std::floor(uv.x * double(w))), int64_t(std::floor(uv.y * double(h))));
  }
  const double x = uv.x * double(w) - 0.5, y = uv.y * double(h) - 0.5;
  const double x0 = std::floor(x), y0 = std::floor(y);
  const double fx = x - x0, fy = y - y0;
  const int64_t ix = int64_t(x0), iy = int64_t(y0);
  return (1.0 - fy) * ((1.0 - fx) * texel(ix, iy) + fx * texel(ix + 1, iy)) +
         fy * ((1.0 - fx) * texel(ix, iy + 1) + fx * texel(ix + 1, iy + 1));
}

glm::dvec4 sampleTexture(const TextureGpuData& data, uint32_t texture, glm::dvec2 uv, double lod,
                         bool srgb) {
  const gpu::TextureInfo& info = data.infos[texture];
  const uint32_t mip = (info.flags >> gpu::TEXTURE_MIPMAP_SHIFT) & gpu::TEXTURE_MIPMAP_MASK;
  if (!(lod > 0.0)) {
    return sampleTextureLevel(data, texture, 0, uv, (info.flags & gpu::TEXTURE_MAG_LINEAR) != 0,
                              srgb);
  }
  const bool linear = (info.flags & gpu::TEXTURE_MIN_LINEAR) != 0;
  const uint32_t last = info.levels - 1;
  if (mip == gpu::TEXTURE_MIPMAP_NONE || last == 0) {
    return sampleTextureLevel(data, texture, 0, uv, linear, srgb);
  }
  const double l = std::min(lod, double(last));
  if (mip == gpu::TEXTURE_MIPMAP_NEAREST) {
    const uint32_t k = std::min(uint32_t(std::floor(l + 0.5)), last);
    return sampleTextureLevel(data, texture, k, uv, linear, srgb);
  }
  const uint32_t k = uint32_t(std::floor(l));
  const double f = l - double(k);
  const glm::dvec4 a = sampleTextureLevel(data, texture, k, uv, linear, srgb);
  if (f == 0.0) return a;
  const glm::dvec4 b = sampleTextureLevel(data, texture, std::min(k + 1, last), uv, linear, srgb);
  return (1.0 - f) * a + f * b;
}

double triangleLodConstant(glm::dvec3 p0, glm::dvec3 p1, glm::dvec3 p2, glm::dvec2 t0,
                           glm::dvec2 t1, glm::dvec2 t2, uint32_t width, uint32_t height) {
  const glm::dvec2 a = t1 - t0, b = t2 - t0;
  const double texelArea = double(width) * double(height) * std::abs(a.x * b.y - a.y * b.x);
  const double worldArea = glm::length(glm::cross(p1 - p0, p2 - p0));
  return 0.5 * std::log2(texelArea / worldArea);
}

double rayConeLod(double lodConstant, double coneWidth, glm::dvec3 dir, glm::dvec3 n) {
  return lodConstant + std::log2(std::abs(coneWidth / glm::dot(n, dir)));
}

}  // namespace curtain::oracle
