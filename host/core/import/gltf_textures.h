// glTF 2.0 images, samplers and textures (spec §3.8 "Texture Data") and the texture uses of
// materials, with KHR_texture_transform, into Scene::textures and Scene::materialTextures.
//
// Images: tinygltf hands each image's file bytes to decodeGltfImage, which decodes PNG and JPEG
// (and whatever else stb_image reads) to RGBA8: 1 channel (grey) becomes (g, g, g, 255), 2 (grey,
// alpha) (g, g, g, a), 3 (r, g, b, 255); 16 bits per channel are rounded to 8 as
// round(v * 255 / 65535). An image it cannot decode is kept without data, never a load error:
// the materials that use it are told in a warning and lose that texture.
//
// A Scene texture is made per glTF texture and colour encoding actually used by a material (sRGB
// for base colour, emissive and specular colour, linear data otherwise; texture.h), so a glTF
// texture used both ways becomes two; unused glTF textures are not imported.
#pragma once

#include <map>
#include <string>
#include <vector>

#include <tiny_gltf.h>

#include "../scene.h"

namespace curtain {

// The texture-related extensions this importer reads.
bool isSupportedGltfTextureExtension(const std::string& name);

// Why images could not be decoded, by image index (filled by decodeGltfImage).
struct GltfImageFailures {
  std::map<int, std::string> reasons;
};

// A tinygltf LoadImageDataFunction (user data: GltfImageFailures*). Always returns true so that
// one bad image does not fail the whole file; on failure the image keeps no data and the reason
// is recorded.
bool decodeGltfImage(tinygltf::Image* image, int imageIndex, std::string* err, std::string* warn,
                     int requiredWidth, int requiredHeight, const unsigned char* bytes, int size,
                     void* userData);

// The sampler of a glTF texture (defaults when it names none): wrap modes as given, magFilter
// NEAREST or LINEAR (absent: LINEAR), minFilter split into the within-level filter and the mipmap
// mode (absent: LINEAR_MIPMAP_LINEAR).
TextureSampler convertGltfSampler(const tinygltf::Sampler& sampler);

// Reads the texture uses of a file's materials, adding the textures they need to the scene.
class GltfTextureReader {
 public:
  GltfTextureReader(const tinygltf::Model& model, const GltfImageFailures& failures, Scene& scene,
                    std::string file);

  // The material's textures and raw factors. A bad reference (texture or image index out of
  // range, an image without data, a texCoord above 1) drops that texture with one warning,
  // "<file>: material 'Name': baseColorTexture: texture 5 is out of range (2 textures)".
  MaterialTextures read(const tinygltf::Material& material, const std::string& materialName);

 private:
  int32_t sceneTexture(int gltfTexture, bool srgb, const std::string& where);
  TextureRef readRef(int index, int texCoord, const tinygltf::ExtensionMap& extensions,
                     bool srgb, const std::string& where);
  TextureRef readExtensionRef(const tinygltf::Value& ext, const char* key, bool srgb,
                              const std::string& where);

  const tinygltf::Model& model_;
  const GltfImageFailures& failures_;
  Scene& scene_;
  std::string file_;
  std::map<std::pair<int, bool>, int32_t> made_;  // (glTF texture, sRGB) -> Scene texture
};

// Warnings for textures whose uv set the mesh lacks: "<where>: material 'Name':
// emissiveTexture uses TEXCOORD_1, which this primitive does not have".
void checkTexCoords(const MaterialTextures& textures, const Mesh& mesh,
                    const std::string& materialName, const std::string& where,
                    std::vector<std::string>& warnings);

}  // namespace curtain
