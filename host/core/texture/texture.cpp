#include "texture.h"

#include <cmath>

namespace curtain {

std::array<glm::vec3, 2> textureTransformRows(const TextureRef& ref) {
  const float c = std::cos(ref.rotation), s = std::sin(ref.rotation);
  // T * R * S with R = [c s; -s c] (texture.h).
  return {glm::vec3(c * ref.scale.x, s * ref.scale.y, ref.offset.x),
          glm::vec3(-s * ref.scale.x, c * ref.scale.y, ref.offset.y)};
}

const char* textureSlotName(uint32_t slot) {
  static const char* names[gpu::TEXTURE_SLOT_COUNT] = {
      "baseColorTexture", "metallicRoughnessTexture", "normalTexture",
      "emissiveTexture",  "occlusionTexture",         "transmissionTexture",
      "specularTexture",  "specularColorTexture"};
  return slot < gpu::TEXTURE_SLOT_COUNT ? names[slot] : "unknown texture slot";
}

bool textureSlotIsSrgb(uint32_t slot) {
  return slot == gpu::TEXTURE_SLOT_BASE_COLOR || slot == gpu::TEXTURE_SLOT_EMISSIVE ||
         slot == gpu::TEXTURE_SLOT_SPECULAR_COLOR;
}

}  // namespace curtain
