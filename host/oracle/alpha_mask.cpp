#include "alpha_mask.h"

#include "texture_sampling.h"

namespace curtain::oracle {

double triangleCoverage(const TextureGpuData& textures, const WorldTriangle& tri, glm::dvec2 bary) {
  const gpu::MaterialTextures& mt = textures.materials[tri.material];
  const double w[3] = {1.0 - bary.x - bary.y, bary.x, bary.y};
  double vertexAlpha = 0.0;
  for (int k = 0; k < 3; ++k) vertexAlpha += w[k] * tri.color[k].a;
  double alpha = double(mt.baseAlpha) * vertexAlpha;
  const gpu::TextureSlot& slot = mt.slots[gpu::TEXTURE_SLOT_BASE_COLOR];
  if (slot.texture != gpu::INVALID_INDEX) {
    glm::dvec2 uv(0.0);
    for (int k = 0; k < 3; ++k) {
      const glm::dvec3 h(slot.texCoord == 1 ? tri.uv1[k] : tri.uv0[k], 1.0);
      uv += w[k] * glm::dvec2(glm::dot(glm::dvec3(slot.transformRow0), h),
                              glm::dot(glm::dvec3(slot.transformRow1), h));
    }
    alpha *= sampleTexture(textures, slot.texture, uv, 0.0, false).a;  // lod 0: magnification
  }
  return alpha;
}

bool alphaMasked(const TextureGpuData& textures, const WorldTriangle& tri, glm::dvec2 bary) {
  if (tri.material >= textures.materials.size()) return false;
  const gpu::MaterialTextures& mt = textures.materials[tri.material];
  return mt.alphaMode == gpu::ALPHA_MODE_MASK &&
         triangleCoverage(textures, tri, bary) < double(mt.alphaCutoff);
}

}  // namespace curtain::oracle
