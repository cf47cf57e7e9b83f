#include "texture_gpu.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <string>

#include "../import/scene_validation.h"

namespace curtain {
namespace {

// One destination texel's source texels along an axis and their overlap weights (summing to 1).
struct Tap {
  uint32_t source;
  double weight;
};

// Box filter weights from n source texels to m = max(1, n / 2) destination texels.
std::vector<std::vector<Tap>> boxTaps(uint32_t n, uint32_t m) {
  std::vector<std::vector<Tap>> taps(m);
  const double ratio = double(n) / double(m);
  for (uint32_t i = 0; i < m; ++i) {
    const double lo = i * ratio, hi = (i + 1) * ratio;
    for (uint32_t s = uint32_t(std::floor(lo)); s < n && double(s) < hi; ++s) {
      const double overlap = std::min(hi, double(s + 1)) - std::max(lo, double(s));
      if (overlap > 0.0) taps[i].push_back({s, overlap / ratio});
    }
  }
  return taps;
}

uint8_t quantise(double v) {
  return uint8_t(std::floor(std::clamp(v, 0.0, 1.0) * 255.0 + 0.5));
}

// A level as linear doubles, 4 per texel.
struct LinearLevel {
  uint32_t width, height;
  std::vector<double> values;
};

TextureLevel encode(const LinearLevel& level, bool srgb) {
  TextureLevel out{level.width, level.height, std::vector<uint8_t>(level.values.size())};
  for (size_t i = 0; i < level.values.size(); ++i) {
    const bool colour = srgb && (i % 4) != 3;
    out.rgba[i] = quantise(colour ? linearToSrgbExact(level.values[i]) : level.values[i]);
  }
  return out;
}

LinearLevel halve(const LinearLevel& src) {
  LinearLevel dst{std::max(1u, src.width / 2), std::max(1u, src.height / 2), {}};
  dst.values.assign(size_t(dst.width) * dst.height * 4, 0.0);
  const auto tx = boxTaps(src.width, dst.width), ty = boxTaps(src.height, dst.height);
  for (uint32_t y = 0; y < dst.height; ++y) {
    for (uint32_t x = 0; x < dst.width; ++x) {
      double* d = &dst.values[(size_t(y) * dst.width + x) * 4];
      for (const Tap& a : ty[y]) {
        for (const Tap& b : tx[x]) {
          const double* s = &src.values[(size_t(a.source) * src.width + b.source) * 4];
          for (int c = 0; c < 4; ++c) d[c] += a.weight * b.weight * s[c];
        }
      }
    }
  }
  return dst;
}

std::string textureWhere(const Scene& scene, size_t index) {
  return sourceDisplayName(scene.source) + ": texture " + std::to_string(index) + " '" +
         scene.textures[index].name + "'";
}

Status checkTexture(const Scene& scene, size_t index) {
  const Texture& t = scene.textures[index];
  if (t.width == 0 || t.height == 0 || t.width > gpu::TEXTURE_MAX_SIZE ||
      t.height > gpu::TEXTURE_MAX_SIZE) {
    return makeError(textureWhere(scene, index),
                     "size " + std::to_string(t.width) + " x " + std::to_string(t.height) +
                         " is outside 1 .. " + std::to_string(gpu::TEXTURE_MAX_SIZE) + " per side");
  }
  if (t.rgba.size() != size_t(t.width) * t.height * 4) {
    return makeError(textureWhere(scene, index),
                     "has " + std::to_string(t.rgba.size()) + " bytes, expected 4 * " +
                         std::to_string(t.width) + " * " + std::to_string(t.height));
  }
  return {};
}

uint32_t flagsOf(const Texture& t, uint32_t levels) {
  const TextureSampler& s = t.sampler;
  uint32_t flags = (s.wrapS & gpu::TEXTURE_WRAP_MASK) << gpu::TEXTURE_WRAP_S_SHIFT;
  flags |= (s.wrapT & gpu::TEXTURE_WRAP_MASK) << gpu::TEXTURE_WRAP_T_SHIFT;
  if (s.magFilter == gpu::TEXTURE_FILTER_LINEAR) flags |= gpu::TEXTURE_MAG_LINEAR;
  if (s.minFilter == gpu::TEXTURE_FILTER_LINEAR) flags |= gpu::TEXTURE_MIN_LINEAR;
  const uint32_t mip = levels > 1 ? s.mipmap : gpu::TEXTURE_MIPMAP_NONE;
  flags |= (mip & gpu::TEXTURE_MIPMAP_MASK) << gpu::TEXTURE_MIPMAP_SHIFT;
  if (t.srgb) flags |= gpu::TEXTURE_SRGB;
  return flags;
}

uint32_t levelsOf(const Texture& t) {
  return t.sampler.mipmap == gpu::TEXTURE_MIPMAP_NONE ? 1u : fullMipLevelCount(t.width, t.height);
}

// An earlier texture whose texel levels equal this one's (same image, encoding and level count,
// e.g. one glTF image under two samplers), or -1.
int sharedWith(const Scene& scene, size_t index) {
  const Texture& t = scene.textures[index];
  for (size_t j = 0; j < index; ++j) {
    const Texture& o = scene.textures[j];
    if (o.width == t.width && o.height == t.height && o.srgb == t.srgb &&
        levelsOf(o) == levelsOf(t) && o.rgba == t.rgba) {
      return int(j);
    }
  }
  return -1;
}

}  // namespace

double srgbToLinear(double c) {
  return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4);
}

double linearToSrgbExact(double c) {
  return c <= 0.0031308 ? 12.92 * c : 1.055 * std::pow(c, 1.0 / 2.4) - 0.055;
}

uint32_t fullMipLevelCount(uint32_t width, uint32_t height) {
  uint32_t n = std::max(width, height), levels = 1;
  while (n > 1) {
    n /= 2;
    ++levels;
  }
  return levels;
}

std::vector<TextureLevel> makeMipLevels(const Texture& texture) {
  std::vector<TextureLevel> levels;
  levels.push_back(TextureLevel{texture.width, texture.height, texture.rgba});
  if (texture.sampler.mipmap == gpu::TEXTURE_MIPMAP_NONE) return levels;
  const uint32_t count = fullMipLevelCount(texture.width, texture.height);
  if (count == 1) return levels;
  double decode[256];
  for (int b = 0; b < 256; ++b) decode[b] = texture.srgb ? srgbToLinear(b / 255.0) : b / 255.0;
  LinearLevel current{texture.width, texture.height, std::vector<double>(texture.rgba.size())};
  for (size_t i = 0; i < texture.rgba.size(); ++i) {
    current.values[i] = (i % 4) == 3 ? texture.rgba[i] / 255.0 : decode[texture.rgba[i]];
  }
  for (uint32_t k = 1; k < count; ++k) {
    current = halve(current);
    levels.push_back(encode(current, texture.srgb));
  }
  return levels;
}

gpu::MaterialTextures noMaterialTextures() {
  gpu::MaterialTextures m{};
  for (gpu::TextureSlot& s : m.slots) {
    s.texture = gpu::INVALID_INDEX;
    s.texCoord = 0;
    s.transformRow0 = glm::vec3(1.0f, 0.0f, 0.0f);
    s.transformRow1 = glm::vec3(0.0f, 1.0f, 0.0f);
  }
  m.normalScale = 1.0f;
  m.occlusionStrength = 1.0f;
  m.alphaMode = gpu::ALPHA_MODE_OPAQUE;
  m.alphaCutoff = 0.5f;
  m.baseAlpha = 1.0f;
  m.flags = 0;
  return m;
}

Result<TextureGpuData> makeTextureGpuData(const Scene& scene) {
  TextureGpuData data;
  const std::string file = sourceDisplayName(scene.source);
  uint64_t total = 0;
  for (size_t i = 0; i < scene.textures.size(); ++i) {
    CURTAIN_TRY(checkTexture(scene, i));
    const Texture& t = scene.textures[i];
    const uint32_t levels = levelsOf(t);
    gpu::TextureInfo info{};
    info.width = t.width;
    info.height = t.height;
    info.levels = levels;
    info.flags = flagsOf(t, levels);
    data.infos.push_back(info);
    if (int j = sharedWith(scene, i); j >= 0) {
      data.infos.back().firstTexel = data.infos[size_t(j)].firstTexel;
      continue;
    }
    std::vector<TextureLevel> chain = makeMipLevels(t);
    uint64_t texels = 0;
    for (const TextureLevel& l : chain) texels += uint64_t(l.width) * l.height;
    if (total + texels > std::numeric_limits<uint32_t>::max()) {
      return makeError(textureWhere(scene, i),
                       "the textures need " + std::to_string(total + texels) +
                           " texels with their mip levels, over the 4294967295 one texel array "
                           "can address");
    }
    data.infos.back().firstTexel = uint32_t(total);
    total += texels;
    data.texels.reserve(size_t(total));
    for (const TextureLevel& l : chain) {
      for (size_t p = 0; p < l.rgba.size(); p += 4) {
        data.texels.push_back(uint32_t(l.rgba[p]) | uint32_t(l.rgba[p + 1]) << 8 |
                              uint32_t(l.rgba[p + 2]) << 16 | uint32_t(l.rgba[p + 3]) << 24);
      }
    }
  }

  if (scene.materialTextures.size() > scene.materials.size()) {
    return makeError(file, "material textures: " + std::to_string(scene.materialTextures.size()) +
                               " entries for " + std::to_string(scene.materials.size()) +
                               " materials");
  }
  data.materials.assign(scene.materials.size(), noMaterialTextures());
  for (size_t m = 0; m < scene.materialTextures.size(); ++m) {
    const MaterialTextures& mt = scene.materialTextures[m];
    gpu::MaterialTextures& g = data.materials[m];
    const std::string name = m < scene.materialNames.size() ? scene.materialNames[m] : "";
    const auto slots = mt.slots();
    for (uint32_t s = 0; s < gpu::TEXTURE_SLOT_COUNT; ++s) {
      const TextureRef& ref = *slots[s];
      if (!ref.present()) continue;
      const std::string where =
          file + ": material " + std::to_string(m) + " '" + name + "': " + textureSlotName(s);
      if (size_t(ref.texture) >= scene.textures.size()) {
        return makeError(where, "texture " + std::to_string(ref.texture) + " is out of range (" +
                                    std::to_string(scene.textures.size()) + " textures)");
      }
      if (ref.texCoord > 1) {
        return makeError(where, "TEXCOORD_" + std::to_string(ref.texCoord) +
                                    " is not supported (only TEXCOORD_0 and TEXCOORD_1)");
      }
      const auto rows = textureTransformRows(ref);
      g.slots[s] = gpu::TextureSlot{uint32_t(ref.texture), ref.texCoord, rows[0], rows[1]};
    }
    g.normalScale = mt.normalScale;
    g.occlusionStrength = mt.occlusionStrength;
    g.alphaMode = mt.alphaMode;
    g.alphaCutoff = mt.alphaCutoff;
    g.baseAlpha = mt.baseAlpha;
    g.flags = mt.doubleSided ? gpu::MATERIAL_TEXTURES_DOUBLE_SIDED : 0u;
  }
  return data;
}

}  // namespace curtain
