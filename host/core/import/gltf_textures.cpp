#include "gltf_textures.h"

#include <stb_image.h>

#include <algorithm>
#include <memory>

#include "../texture/image_limits.h"

namespace curtain {
namespace {

// glTF sampler enums (spec §5.26, the OpenGL values).
constexpr int kNearest = 9728, kLinear = 9729;
constexpr int kNearestMipmapNearest = 9984, kLinearMipmapNearest = 9985;
constexpr int kNearestMipmapLinear = 9986, kLinearMipmapLinear = 9987;
constexpr int kClampToEdge = 33071, kMirroredRepeat = 33648;

uint32_t wrapOf(int gl) {
  if (gl == kClampToEdge) return gpu::TEXTURE_WRAP_CLAMP_TO_EDGE;
  if (gl == kMirroredRepeat) return gpu::TEXTURE_WRAP_MIRRORED_REPEAT;
  return gpu::TEXTURE_WRAP_REPEAT;
}

float numberOr(const tinygltf::Value& v, const char* key, float fallback) {
  if (!v.IsObject() || !v.Has(key)) return fallback;
  const tinygltf::Value& n = v.Get(key);
  return n.IsNumber() ? float(n.GetNumberAsDouble()) : fallback;
}

glm::vec2 vec2Or(const tinygltf::Value& v, const char* key, glm::vec2 fallback) {
  if (!v.IsObject() || !v.Has(key)) return fallback;
  const tinygltf::Value& a = v.Get(key);
  if (!a.IsArray() || a.ArrayLen() < 2 || !a.Get(0).IsNumber() || !a.Get(1).IsNumber()) {
    return fallback;
  }
  return glm::vec2(float(a.Get(0).GetNumberAsDouble()), float(a.Get(1).GetNumberAsDouble()));
}

const tinygltf::Value& materialExtension(const tinygltf::Material& m, const char* name) {
  static const tinygltf::Value none;
  auto it = m.extensions.find(name);
  return it == m.extensions.end() ? none : it->second;
}

glm::vec3 vec3Of(const std::vector<double>& v, glm::vec3 fallback) {
  if (v.size() < 3) return fallback;
  return glm::vec3(float(v[0]), float(v[1]), float(v[2]));
}

glm::vec3 extVec3(const tinygltf::Value& ext, const char* key, glm::vec3 fallback) {
  if (!ext.IsObject() || !ext.Has(key)) return fallback;
  const tinygltf::Value& a = ext.Get(key);
  if (!a.IsArray() || a.ArrayLen() < 3) return fallback;
  glm::vec3 out;
  for (int i = 0; i < 3; ++i) {
    if (!a.Get(i).IsNumber()) return fallback;
    out[i] = float(a.Get(i).GetNumberAsDouble());
  }
  return out;
}

std::string imageName(const tinygltf::Image& image, int index) {
  if (!image.name.empty()) return image.name;
  if (!image.uri.empty() && image.uri.rfind("data:", 0) != 0) return image.uri;
  return "image " + std::to_string(index);
}

}  // namespace

bool isSupportedGltfTextureExtension(const std::string& name) {
  return name == "KHR_texture_transform";
}

bool decodeGltfImage(tinygltf::Image* image, int imageIndex, std::string*, std::string*, int, int,
                     const unsigned char* bytes, int size, void* userData) {
  auto* failures = static_cast<GltfImageFailures*>(userData);
  image->image.clear();
  // The header's size is checked before stb_image allocates for it (image_limits.h).
  Status header = bytes && size > 0 ? checkStbImageHeader(bytes, size_t(size), gpu::TEXTURE_MAX_SIZE,
                                                          gpu::TEXTURE_MAX_SIZE, "")
                                    : Status(Error{"no image data"});
  if (!header) {
    if (failures) failures->reasons[imageIndex] = header.error().message;
    return true;
  }
  int w = 0, h = 0, channels = 0;
  std::vector<unsigned char> rgba;
  if (stbi_is_16_bit_from_memory(bytes, size)) {
    std::unique_ptr<stbi_us, void (*)(void*)> data(
        stbi_load_16_from_memory(bytes, size, &w, &h, &channels, 4), stbi_image_free);
    if (data) {
      rgba.resize(size_t(w) * size_t(h) * 4);
      for (size_t i = 0; i < rgba.size(); ++i) {
        rgba[i] = uint8_t((uint32_t(data.get()[i]) * 255u + 32767u) / 65535u);
      }
    }
  }
  if (rgba.empty()) {
    std::unique_ptr<stbi_uc, void (*)(void*)> data(
        stbi_load_from_memory(bytes, size, &w, &h, &channels, 4), stbi_image_free);
    if (data) rgba.assign(data.get(), data.get() + size_t(w) * size_t(h) * 4);
  }
  if (rgba.empty() || w < 1 || h < 1) {
    if (failures) {
      const char* why = stbi_failure_reason();
      failures->reasons[imageIndex] = why ? why : "cannot decode";
    }
    return true;
  }
  image->width = w;
  image->height = h;
  image->component = 4;
  image->bits = 8;
  image->pixel_type = TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE;
  image->image = std::move(rgba);
  return true;
}

TextureSampler convertGltfSampler(const tinygltf::Sampler& s) {
  TextureSampler out;
  out.wrapS = wrapOf(s.wrapS);
  out.wrapT = wrapOf(s.wrapT);
  out.magFilter =
      s.magFilter == kNearest ? gpu::TEXTURE_FILTER_NEAREST : gpu::TEXTURE_FILTER_LINEAR;
  switch (s.minFilter) {
    case kNearest:
      out.minFilter = gpu::TEXTURE_FILTER_NEAREST;
      out.mipmap = gpu::TEXTURE_MIPMAP_NONE;
      break;
    case kLinear:
      out.minFilter = gpu::TEXTURE_FILTER_LINEAR;
      out.mipmap = gpu::TEXTURE_MIPMAP_NONE;
      break;
    case kNearestMipmapNearest:
      out.minFilter = gpu::TEXTURE_FILTER_NEAREST;
      out.mipmap = gpu::TEXTURE_MIPMAP_NEAREST;
      break;
    case kLinearMipmapNearest:
      out.minFilter = gpu::TEXTURE_FILTER_LINEAR;
      out.mipmap = gpu::TEXTURE_MIPMAP_NEAREST;
      break;
    case kNearestMipmapLinear:
      out.minFilter = gpu::TEXTURE_FILTER_NEAREST;
      out.mipmap = gpu::TEXTURE_MIPMAP_LINEAR;
      break;
    default:  // LINEAR_MIPMAP_LINEAR, or none given
      out.minFilter = gpu::TEXTURE_FILTER_LINEAR;
      out.mipmap = gpu::TEXTURE_MIPMAP_LINEAR;
      break;
  }
  return out;
}

GltfTextureReader::GltfTextureReader(const tinygltf::Model& model,
                                     const GltfImageFailures& failures, Scene& scene,
                                     std::string file)
    : model_(model), failures_(failures), scene_(scene), file_(std::move(file)) {}

int32_t GltfTextureReader::sceneTexture(int index, bool srgb, const std::string& where) {
  if (auto it = made_.find({index, srgb}); it != made_.end()) return it->second;
  if (index < 0 || size_t(index) >= model_.textures.size()) {
    scene_.warnings.push_back(where + ": texture " + std::to_string(index) +
                              " is out of range (" + std::to_string(model_.textures.size()) +
                              " textures)");
    return -1;
  }
  const tinygltf::Texture& t = model_.textures[size_t(index)];
  if (t.source < 0 || size_t(t.source) >= model_.images.size()) {
    scene_.warnings.push_back(where + ": texture " + std::to_string(index) + " names image " +
                              std::to_string(t.source) + ", which does not exist (" +
                              std::to_string(model_.images.size()) + " images)");
    return -1;
  }
  const tinygltf::Image& image = model_.images[size_t(t.source)];
  const std::string name = imageName(image, t.source);
  if (image.image.empty() || image.component != 4 || image.bits != 8 ||
      image.image.size() != size_t(image.width) * size_t(image.height) * 4) {
    auto reason = failures_.reasons.find(t.source);
    scene_.warnings.push_back(where + ": image " + std::to_string(t.source) + " '" + name +
                              "' has no data (" +
                              (reason != failures_.reasons.end() ? reason->second
                                                                 : std::string("not loaded")) +
                              "); the texture is not applied");
    return -1;
  }
  if (uint32_t(image.width) > gpu::TEXTURE_MAX_SIZE ||
      uint32_t(image.height) > gpu::TEXTURE_MAX_SIZE) {
    scene_.warnings.push_back(where + ": image " + std::to_string(t.source) + " '" + name +
                              "' is " + std::to_string(image.width) + " x " +
                              std::to_string(image.height) + ", over the " +
                              std::to_string(gpu::TEXTURE_MAX_SIZE) +
                              " texels per side supported; the texture is not applied");
    return -1;
  }
  Texture out;
  out.name = name;
  out.width = uint32_t(image.width);
  out.height = uint32_t(image.height);
  out.rgba = image.image;
  out.srgb = srgb;
  if (t.sampler >= 0) {
    if (size_t(t.sampler) < model_.samplers.size()) {
      out.sampler = convertGltfSampler(model_.samplers[size_t(t.sampler)]);
    } else {
      scene_.warnings.push_back(where + ": texture " + std::to_string(index) + " names sampler " +
                                std::to_string(t.sampler) + ", which does not exist; using the "
                                "default sampler");
    }
  }
  const int32_t made = int32_t(scene_.textures.size());
  scene_.textures.push_back(std::move(out));
  made_[{index, srgb}] = made;
  return made;
}

TextureRef GltfTextureReader::readRef(int index, int texCoord,
                                      const tinygltf::ExtensionMap& extensions, bool srgb,
                                      const std::string& where) {
  TextureRef ref;
  if (index < 0) return ref;
  ref.texCoord = uint32_t(std::max(texCoord, 0));
  if (auto it = extensions.find("KHR_texture_transform"); it != extensions.end()) {
    const tinygltf::Value& x = it->second;
    ref.offset = vec2Or(x, "offset", glm::vec2(0.0f));
    ref.scale = vec2Or(x, "scale", glm::vec2(1.0f));
    ref.rotation = numberOr(x, "rotation", 0.0f);
    if (x.IsObject() && x.Has("texCoord") && x.Get("texCoord").IsNumber()) {
      ref.texCoord = uint32_t(std::max(x.Get("texCoord").GetNumberAsInt(), 0));
    }
  }
  if (texCoord < 0 || ref.texCoord > 1) {
    const int set = texCoord < 0 ? texCoord : int(ref.texCoord);
    scene_.warnings.push_back(where + ": TEXCOORD_" + std::to_string(set) +
                              " is not supported (only TEXCOORD_0 and TEXCOORD_1); the texture "
                              "is not applied");
    return TextureRef{};
  }
  ref.texture = sceneTexture(index, srgb, where);
  return ref.present() ? ref : TextureRef{};
}

TextureRef GltfTextureReader::readExtensionRef(const tinygltf::Value& ext, const char* key,
                                               bool srgb, const std::string& where) {
  if (!ext.IsObject() || !ext.Has(key)) return TextureRef{};
  const tinygltf::Value& info = ext.Get(key);
  if (!info.IsObject() || !info.Has("index") || !info.Get("index").IsNumber()) {
    scene_.warnings.push_back(where + ": has no texture index; ignored");
    return TextureRef{};
  }
  const int index = info.Get("index").GetNumberAsInt();
  const int texCoord = info.Has("texCoord") && info.Get("texCoord").IsNumber()
                           ? info.Get("texCoord").GetNumberAsInt()
                           : 0;
  tinygltf::ExtensionMap extensions;
  if (info.Has("extensions") && info.Get("extensions").IsObject()) {
    const tinygltf::Value& e = info.Get("extensions");
    for (const std::string& name : e.Keys()) extensions[name] = e.Get(name);
  }
  return readRef(index, texCoord, extensions, srgb, where);
}

MaterialTextures GltfTextureReader::read(const tinygltf::Material& m, const std::string& name) {
  MaterialTextures out;
  const std::string place = file_ + ": material '" + name + "': ";
  const tinygltf::PbrMetallicRoughness& pbr = m.pbrMetallicRoughness;
  out.baseColor = readRef(pbr.baseColorTexture.index, pbr.baseColorTexture.texCoord,
                          pbr.baseColorTexture.extensions, true, place + "baseColorTexture");
  out.metallicRoughness =
      readRef(pbr.metallicRoughnessTexture.index, pbr.metallicRoughnessTexture.texCoord,
              pbr.metallicRoughnessTexture.extensions, false, place + "metallicRoughnessTexture");
  out.normal = readRef(m.normalTexture.index, m.normalTexture.texCoord,
                       m.normalTexture.extensions, false, place + "normalTexture");
  out.emissive = readRef(m.emissiveTexture.index, m.emissiveTexture.texCoord,
                         m.emissiveTexture.extensions, true, place + "emissiveTexture");
  out.occlusion = readRef(m.occlusionTexture.index, m.occlusionTexture.texCoord,
                          m.occlusionTexture.extensions, false, place + "occlusionTexture");
  const tinygltf::Value& transmission = materialExtension(m, "KHR_materials_transmission");
  out.transmission = readExtensionRef(transmission, "transmissionTexture", false,
                                      place + "transmissionTexture");
  const tinygltf::Value& specular = materialExtension(m, "KHR_materials_specular");
  out.specular = readExtensionRef(specular, "specularTexture", false, place + "specularTexture");
  out.specularColor = readExtensionRef(specular, "specularColorTexture", true,
                                       place + "specularColorTexture");

  out.normalScale = float(m.normalTexture.scale);
  out.occlusionStrength = float(m.occlusionTexture.strength);
  if (m.alphaMode == "MASK") {
    out.alphaMode = gpu::ALPHA_MODE_MASK;
  } else if (m.alphaMode == "BLEND") {
    out.alphaMode = gpu::ALPHA_MODE_BLEND;
  } else if (m.alphaMode != "OPAQUE" && !m.alphaMode.empty()) {
    scene_.warnings.push_back(place + "alphaMode '" + m.alphaMode + "' is unknown, read as OPAQUE");
  }
  out.alphaCutoff = float(m.alphaCutoff);
  out.baseAlpha = pbr.baseColorFactor.size() >= 4 ? float(pbr.baseColorFactor[3]) : 1.0f;
  out.doubleSided = m.doubleSided;

  out.baseColorFactor = vec3Of(pbr.baseColorFactor, glm::vec3(1.0f));
  out.metallicFactor = float(pbr.metallicFactor);
  out.roughnessFactor = float(pbr.roughnessFactor);
  out.emissiveFactor =
      vec3Of(m.emissiveFactor, glm::vec3(0.0f)) *
      numberOr(materialExtension(m, "KHR_materials_emissive_strength"), "emissiveStrength", 1.0f);
  out.transmissionFactor = numberOr(transmission, "transmissionFactor", 0.0f);
  out.specularFactor = numberOr(specular, "specularFactor", 1.0f);
  out.specularColorFactor = extVec3(specular, "specularColorFactor", glm::vec3(1.0f));
  return out;
}

void checkTexCoords(const MaterialTextures& textures, const Mesh& mesh,
                    const std::string& materialName, const std::string& where,
                    std::vector<std::string>& warnings) {
  const auto slots = textures.slots();
  for (uint32_t s = 0; s < gpu::TEXTURE_SLOT_COUNT; ++s) {
    const TextureRef& ref = *slots[s];
    if (!ref.present()) continue;
    const bool has = ref.texCoord == 0 ? !mesh.uvs.empty() : !mesh.uvs1.empty();
    if (!has) {
      warnings.push_back(where + ": material '" + materialName + "': " + textureSlotName(s) +
                         " uses TEXCOORD_" + std::to_string(ref.texCoord) +
                         ", which this primitive does not have");
    }
  }
}

}  // namespace curtain
