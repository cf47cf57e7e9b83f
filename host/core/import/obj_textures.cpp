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

// The slot of texture t (none when it could not be read) with the map's -o and -s options as
// its transform: MTL maps (u, v) with v up to (s_u u + o_u, s_v v + o_v), and the importer stores
// v' = 1 - v, so in the slot's v-down uvs it is offset (o_u, 1 - s_v - o_v), scale (s_u, s_v).
TextureRef add(Texture t, const tinyobj::texture_option_t& option, Scene& scene) {
  TextureRef ref;
  if (t.rgba.empty()) return ref;
  ref.texture = int32_t(scene.textures.size());
  ref.scale = glm::vec2(option.scale[0], option.scale[1]);
  ref.offset = glm::vec2(option.origin_offset[0],
                         1.0f - option.scale[1] - option.origin_offset[1]);
  scene.textures.push_back(std::move(t));
  return ref;
}

// Warnings for a map's options that are not applied: -type, -t, -mm, -imfchan other than the
// map's default or r (the bakes read the red channel), and w components of -o and -s are not
// meaningful for 2D maps and are ignored without a word.
void warnUnappliedOptions(const tinyobj::texture_option_t& o, const std::string& map,
                          const std::string& name, char defaultChannel, const std::string& where,
                          Scene& scene) {
  auto warn = [&](const std::string& option) {
    scene.warnings.push_back(where + map + " '" + name + "': option " + option +
                             " is not applied");
  };
  if (o.type != tinyobj::TEXTURE_TYPE_NONE) warn("-type");
  if (o.turbulence[0] != 0.0f || o.turbulence[1] != 0.0f || o.turbulence[2] != 0.0f) warn("-t");
  if (o.brightness != 0.0f || o.contrast != 1.0f) warn("-mm");
  if (o.imfchan != defaultChannel && o.imfchan != 'r') {
    warn(std::string("-imfchan ") + o.imfchan);
  }
}

// A map this importer does not read: one warning naming it.
void warnUnreadMap(const std::string& texname, const std::string& map, const std::string& why,
                   const std::string& where, Scene& scene) {
  if (texname.empty()) return;
  scene.warnings.push_back(where + map + " '" + texname + "': not applied (" + why + ")");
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
    const tinyobj::texture_option_t& o = mtl.diffuse_texopt;
    warnUnappliedOptions(o, "map_Kd", mtl.diffuse_texname, 'm', where, scene);
    out.baseColor = add(readImage(folder, mtl.diffuse_texname, o, o.colorspace != "linear",
                                  where + "map_Kd", scene), o, scene);
  }
  if (!mtl.emissive_texname.empty()) {
    const tinyobj::texture_option_t& o = mtl.emissive_texopt;
    warnUnappliedOptions(o, "map_Ke", mtl.emissive_texname, 'm', where, scene);
    out.emissive = add(readImage(folder, mtl.emissive_texname, o, o.colorspace != "linear",
                                 where + "map_Ke", scene), o, scene);
    if (out.emissive.present() && out.emissiveFactor == glm::vec3(0.0f)) {
      scene.warnings.push_back(where + "map_Ke '" + mtl.emissive_texname +
                               "': Ke is 0 (or absent), so the map multiplies nothing");
    }
  }
  if (!mtl.specular_highlight_texname.empty()) {
    const tinyobj::texture_option_t& o = mtl.specular_highlight_texopt;
    warnUnappliedOptions(o, "map_Ns", mtl.specular_highlight_texname, 'm', where, scene);
    Texture t = readImage(folder, mtl.specular_highlight_texname, o, false, where + "map_Ns",
                          scene);
    if (!t.rgba.empty()) {
      bakeRoughness(t, mtl.shininess);
      out.roughnessFactor = 1.0f;
      out.metallicRoughness = add(std::move(t), o, scene);
    }
  }
  if (!mtl.normal_texname.empty()) {
    const tinyobj::texture_option_t& o = mtl.normal_texopt;
    warnUnappliedOptions(o, "norm", mtl.normal_texname, 'm', where, scene);
    out.normal = add(readImage(folder, mtl.normal_texname, o, false, where + "norm", scene), o,
                     scene);
    out.normalScale = o.bump_multiplier;
    warnUnreadMap(mtl.bump_texname, "bump", "norm is used instead", where, scene);
  } else if (!mtl.bump_texname.empty()) {
    const tinyobj::texture_option_t& o = mtl.bump_texopt;
    warnUnappliedOptions(o, "bump", mtl.bump_texname, 'l', where, scene);
    Texture t = readImage(folder, mtl.bump_texname, o, false, where + "bump", scene);
    if (!t.rgba.empty()) {
      bakeNormals(t, o.bump_multiplier);
      out.normal = add(std::move(t), o, scene);
    }
  }
  warnUnreadMap(mtl.ambient_texname, "map_Ka", "there is no ambient light", where, scene);
  warnUnreadMap(mtl.specular_texname, "map_Ks", "Ks is not textured", where, scene);
  warnUnreadMap(mtl.alpha_texname, "map_d", "alpha is not textured", where, scene);
  warnUnreadMap(mtl.displacement_texname, "disp", "no displacement", where, scene);
  warnUnreadMap(mtl.reflection_texname, "refl", "no reflection maps", where, scene);
  warnUnreadMap(mtl.roughness_texname, "map_Pr", "not read", where, scene);
  warnUnreadMap(mtl.metallic_texname, "map_Pm", "not read", where, scene);
  warnUnreadMap(mtl.sheen_texname, "map_Ps", "not read", where, scene);
  return out;
}

}  // namespace curtain
