#include "obj_textures.h"

#include <stb_image.h>

#include <algorithm>
#include <cmath>
#include <memory>

#include "gltf_material.h"

namespace curtain {
namespace {

// The image, or an empty texture and a warning.
Texture readImage(const std::filesystem::path& folder, const std::string& name,
                  const tinyobj::texture_option_t& option, bool srgb, const std::string& where,
                  Scene& scene) {
  Texture t;
  const std::filesystem::path path = folder / name;
  int w = 0, h = 0, n = 0;
  std::unique_ptr<stbi_uc, void (*)(void*)> data(stbi_load(path.string().c_str(), &w, &h, &n, 4),
                                                 stbi_image_free);
  if (!data) {
    const char* why = stbi_failure_reason();
    scene.warnings.push_back(where + " '" + name + "': cannot read " + path.string() + " (" +
                             (why ? why : "unknown error") + "); the map is not applied");
    return t;
  }
  if (uint32_t(w) > gpu::TEXTURE_MAX_SIZE || uint32_t(h) > gpu::TEXTURE_MAX_SIZE) {
    scene.warnings.push_back(where + " '" + name + "': " + std::to_string(w) + " x " +
                             std::to_string(h) + " is over " +
                             std::to_string(gpu::TEXTURE_MAX_SIZE) +
                             " texels per side; the map is not applied");
    return t;
  }
  t.name = name;
  t.width = uint32_t(w);
  t.height = uint32_t(h);
  t.rgba.assign(data.get(), data.get() + size_t(w) * size_t(h) * 4);
  t.srgb = srgb;
  if (option.clamp) {
    t.sampler.wrapS = t.sampler.wrapT = gpu::TEXTURE_WRAP_CLAMP_TO_EDGE;
  }
  return t;
}

TextureRef add(Texture t, Scene& scene) {
  TextureRef ref;
  if (t.rgba.empty()) return ref;
  ref.texture = int32_t(scene.textures.size());
  scene.textures.push_back(std::move(t));
  return ref;
}

uint8_t unitByte(double v) { return uint8_t(std::floor(std::clamp(v, 0.0, 1.0) * 255.0 + 0.5)); }

// map_Ns: roughness in G from Ns times the red channel.
void bakeRoughness(Texture& t, float ns) {
  for (size_t i = 0; i < t.rgba.size(); i += 4) {
    const double p = std::max(double(ns) * t.rgba[i] / 255.0, 0.0);
    const double alpha = std::sqrt(2.0 / (p + 2.0));
    const uint8_t r = unitByte(std::sqrt(alpha));
    t.rgba[i] = 0;
    t.rgba[i + 1] = r;
    t.rgba[i + 2] = 0;
    t.rgba[i + 3] = 255;
  }
}

// bump: a normal map from the red channel's heights.
void bakeNormals(Texture& t, float bm) {
  const std::vector<uint8_t> h = t.rgba;
  const int64_t w = t.width, ht = t.height;
  auto at = [&](int64_t x, int64_t y) {
    x = ((x % w) + w) % w;
    y = ((y % ht) + ht) % ht;
    return h[size_t((y * w + x) * 4)] / 255.0;
  };
  for (int64_t y = 0; y < ht; ++y) {
    for (int64_t x = 0; x < w; ++x) {
      const double dx = 0.5 * (at(x + 1, y) - at(x - 1, y));
      const double dy = 0.5 * (at(x, y + 1) - at(x, y - 1));
      glm::dvec3 n = glm::normalize(glm::dvec3(-bm * dx, -bm * dy, 1.0));
      uint8_t* p = &t.rgba[size_t((y * w + x) * 4)];
      p[0] = unitByte(0.5 * n.x + 0.5);
      p[1] = unitByte(0.5 * n.y + 0.5);
      p[2] = unitByte(0.5 * n.z + 0.5);
      p[3] = 255;
    }
  }
}

}  // namespace

MaterialTextures readObjMaterialTextures(const tinyobj::material_t& mtl,
                                         const std::filesystem::path& folder,
                                         const std::string& mtlName, Scene& scene) {
  MaterialTextures out;
  const std::string where = mtlName + ": material '" + mtl.name + "': ";
  out.baseColorFactor = glm::vec3(mtl.diffuse[0], mtl.diffuse[1], mtl.diffuse[2]);
  out.metallicFactor = 0.0f;
  out.emissiveFactor = glm::vec3(mtl.emission[0], mtl.emission[1], mtl.emission[2]);
  if (!mtl.diffuse_texname.empty()) {
    out.baseColor = add(readImage(folder, mtl.diffuse_texname, mtl.diffuse_texopt, true,
                                  where + "map_Kd", scene), scene);
  }
  if (!mtl.emissive_texname.empty()) {
    out.emissive = add(readImage(folder, mtl.emissive_texname, mtl.emissive_texopt, true,
                                 where + "map_Ke", scene), scene);
  }
  if (!mtl.specular_highlight_texname.empty()) {
    Texture t = readImage(folder, mtl.specular_highlight_texname, mtl.specular_highlight_texopt,
                          false, where + "map_Ns", scene);
    if (!t.rgba.empty()) {
      bakeRoughness(t, mtl.shininess);
      out.roughnessFactor = 1.0f;
      out.metallicRoughness = add(std::move(t), scene);
    }
  }
  if (!mtl.normal_texname.empty()) {
    out.normal = add(readImage(folder, mtl.normal_texname, mtl.normal_texopt, false,
                               where + "norm", scene), scene);
  } else if (!mtl.bump_texname.empty()) {
    Texture t = readImage(folder, mtl.bump_texname, mtl.bump_texopt, false, where + "bump", scene);
    if (!t.rgba.empty()) {
      bakeNormals(t, mtl.bump_texopt.bump_multiplier);
      out.normal = add(std::move(t), scene);
    }
  }
  return out;
}

}  // namespace curtain
