#include "storage_limits.h"

#include <glm/glm.hpp>

#include "core/texture/texture.h"

namespace curtain {

Status checkImageBufferSize(const std::string& where, const std::string& image, uint32_t width,
                            uint32_t height, uint64_t bytes, uint64_t limit,
                            const char* limitName) {
  if (bytes <= limit) return {};
  return makeError(where, image + " (" + std::to_string(width) + " x " + std::to_string(height) +
                              ", " + std::to_string(bytes) +
                              " bytes) is larger than this device's " + limitName + " of " +
                              std::to_string(limit) + " bytes");
}

Status checkEnvironmentFits(const Scene& scene, uint64_t maxStorageBufferRange) {
  const EnvironmentDesc& env = scene.environment;
  if (env.kind != gpu::ENV_MAP || !env.map) return {};
  const uint64_t w = env.map->width, h = env.map->height;
  const std::string image = "the environment map '" + env.source + "'";
  CURTAIN_TRY(checkImageBufferSize(scene.source, image, env.map->width, env.map->height,
                                   w * h * sizeof(glm::vec3), maxStorageBufferRange,
                                   "maxStorageBufferRange"));
  return checkImageBufferSize(scene.source, image + "'s sampling distribution", env.map->width,
                              env.map->height, ((h + 1) + h * (w + 1)) * sizeof(float),
                              maxStorageBufferRange, "maxStorageBufferRange");
}

Status checkTexturesFit(const Scene& scene, uint64_t maxTexelBufferElements) {
  for (size_t i = 0; i < scene.textures.size(); ++i) {
    const Texture& t = scene.textures[i];
    // Level sizes as shared/textures.h lays them out: max(1, floor(w / 2)) x max(1, floor(h / 2)).
    uint64_t texels = uint64_t(t.width) * t.height;
    for (uint64_t w = t.width, h = t.height;
         t.sampler.mipmap != gpu::TEXTURE_MIPMAP_NONE && (w > 1 || h > 1);) {
      w = w > 1 ? w / 2 : 1;
      h = h > 1 ? h / 2 : 1;
      texels += w * h;
    }
    const std::string image = "texture " + std::to_string(i) + " '" + t.name + "'";
    // Texel counts, stated as bytes of RGBA8 (4 bytes a texel) against the limit in bytes.
    CURTAIN_TRY(checkImageBufferSize(scene.source, image + " with its mip levels", t.width,
                                     t.height, 4 * texels, 4 * maxTexelBufferElements,
                                     "maxTexelBufferElements (x 4 bytes)"));
  }
  return {};
}

}  // namespace curtain
