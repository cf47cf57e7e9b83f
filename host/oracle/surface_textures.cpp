#include "surface_textures.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "texture_sampling.h"

namespace curtain::oracle {
namespace {

// A slot's texel at the hit: its uv set at each vertex through the slot's transform, the
// barycentric mix, and the cone's level; (1, 1, 1, 1) for an empty slot.
glm::dvec4 slotValue(const gpu::TextureSlot& slot, const TextureGpuData& textures,
                     const WorldTriangle& tri, double time, double b1, double b2,
                     double coneWidth, const glm::dvec3& dir, bool srgb) {
  if (slot.texture == gpu::INVALID_INDEX) return glm::dvec4(1.0);
  glm::dvec2 t[3];
  for (int k = 0; k < 3; ++k) {
    const glm::dvec2 raw = slot.texCoord == 1 ? tri.uv1[k] : tri.uv0[k];
    const glm::dvec3 h(raw, 1.0);
    t[k] = glm::dvec2(glm::dot(glm::dvec3(slot.transformRow0), h),
                      glm::dot(glm::dvec3(slot.transformRow1), h));
  }
  const glm::dvec2 uv = (1.0 - b1 - b2) * t[0] + b1 * t[1] + b2 * t[2];
  const gpu::TextureInfo& info = textures.infos[slot.texture];
  const glm::dvec3 p0 = tri.at(0, time), p1 = tri.at(1, time), p2 = tri.at(2, time);
  const double k = triangleLodConstant(p0, p1, p2, t[0], t[1], t[2], info.width, info.height);
  const glm::dvec3 ng = glm::normalize(glm::cross(p1 - p0, p2 - p0));
  double lod = rayConeLod(k, coneWidth, dir, ng);
  // Kept finite, as docs/textures.md says (inf - inf on a grazing cone over equal uvs).
  lod = lod > -64.0 ? std::min(lod, 64.0) : -64.0;
  return sampleTexture(textures, slot.texture, uv, lod, srgb);
}

// Roughness r's Phong exponent, as docs/textures.md defines it for classic materials:
// 2 / alpha^2 - 2 with alpha = max(r^2, 1e-3), kept in [1, 10000].
double phongExponentOfRoughness(double r) {
  const double alpha = std::max(r * r, 1e-3);
  return std::clamp(2.0 / (alpha * alpha) - 2.0, 1.0, 10000.0);
}

// A classic material's maps (docs/textures.md): only the slots it has; no vertex colours.
Material texturedClassicMaterial(const Material& m, const gpu::MaterialTextures& slots,
                                 const TextureGpuData& textures, const WorldTriangle& tri,
                                 double time, double b1, double b2, double coneWidth,
                                 const glm::dvec3& dir) {
  Material out = m;
  auto has = [&](uint32_t slot) { return slots.slots[slot].texture != gpu::INVALID_INDEX; };
  auto value = [&](uint32_t slot, bool srgb) {
    return slotValue(slots.slots[slot], textures, tri, time, b1, b2, coneWidth, dir, srgb);
  };
  if (has(gpu::TEXTURE_SLOT_BASE_COLOR)) {
    out.diffuse = glm::vec3(glm::dvec3(m.diffuse) *
                            glm::dvec3(value(gpu::TEXTURE_SLOT_BASE_COLOR, true)));
  }
  if (has(gpu::TEXTURE_SLOT_EMISSIVE)) {
    out.emission = glm::vec3(glm::dvec3(m.emission) *
                             glm::dvec3(value(gpu::TEXTURE_SLOT_EMISSIVE, true)));
  }
  if (has(gpu::TEXTURE_SLOT_METALLIC_ROUGHNESS)) {
    out.phongExponent =
        float(phongExponentOfRoughness(value(gpu::TEXTURE_SLOT_METALLIC_ROUGHNESS, false).g));
  }
  return out;
}

}  // namespace

double pixelSpreadAngle(const Camera& c, uint32_t height) {
  const double h = double(std::max(height, 1u));
  switch (c.projection) {
    case gpu::CAMERA_FISHEYE: return double(c.fisheyeFovRadians) / h;
    case gpu::CAMERA_EQUIRECTANGULAR:
    case gpu::CAMERA_DOME: return std::numbers::pi / h;
    default: return 2.0 * std::tan(0.5 * double(c.verticalFovRadians)) / h;
  }
}

Material texturedMaterial(const Material& m, const gpu::MaterialTextures& slots,
                          const TextureGpuData& textures, const WorldTriangle& tri, double time,
                          double b1, double b2, double coneWidth, const glm::dvec3& dir) {
  if ((m.flags & gpu::MATERIAL_GLTF) == 0u) {
    return texturedClassicMaterial(m, slots, textures, tri, time, b1, b2, coneWidth, dir);
  }
  auto value = [&](uint32_t slot, bool srgb) {
    return slotValue(slots.slots[slot], textures, tri, time, b1, b2, coneWidth, dir, srgb);
  };
  const glm::dvec4 colour = (1.0 - b1 - b2) * tri.color[0] + b1 * tri.color[1] + b2 * tri.color[2];
  Material out = m;
  const glm::dvec4 base = value(gpu::TEXTURE_SLOT_BASE_COLOR, true);
  out.diffuse = glm::vec3(glm::dvec3(m.diffuse) * glm::dvec3(colour) * glm::dvec3(base));
  const glm::dvec4 mr = value(gpu::TEXTURE_SLOT_METALLIC_ROUGHNESS, false);
  out.roughness = float(double(m.roughness) * mr.g);
  out.metallic = float(double(m.metallic) * mr.b);
  out.emission = glm::vec3(glm::dvec3(m.emission) *
                           glm::dvec3(value(gpu::TEXTURE_SLOT_EMISSIVE, true)));
  out.transmission =
      glm::vec3(glm::dvec3(m.transmission) * value(gpu::TEXTURE_SLOT_TRANSMISSION, false).r);
  out.specularWeight =
      float(double(m.specularWeight) * value(gpu::TEXTURE_SLOT_SPECULAR, false).a);
  out.specular = glm::vec3(glm::dvec3(m.specular) *
                           glm::dvec3(value(gpu::TEXTURE_SLOT_SPECULAR_COLOR, true)));
  return out;
}

glm::dvec3 normalMapped(const gpu::MaterialTextures& slots, const TextureGpuData& textures,
                        const WorldTriangle& tri, double time, double b1, double b2,
                        double coneWidth, const glm::dvec3& dir, const glm::dvec3& ns) {
  const gpu::TextureSlot& slot = slots.slots[gpu::TEXTURE_SLOT_NORMAL];
  if (slot.texture == gpu::INVALID_INDEX) return ns;
  const glm::dvec3 p0 = tri.at(0, time), p1 = tri.at(1, time), p2 = tri.at(2, time);
  glm::dvec3 tangent;
  double handedness;
  if (tri.hasTangents) {
    const glm::dvec4 t = (1.0 - b1 - b2) * tri.tangent[0] + b1 * tri.tangent[1] + b2 * tri.tangent[2];
    tangent = glm::dvec3(t);
    handedness = tri.tangent[0].w < 0.0 ? -1.0 : 1.0;
  } else {
    // dp/du and dp/dv of the triangle in the normal texture's (transformed) uvs: solve
    // [e1 e2] = [dp/du dp/dv] [d1 d2] for the two edges.
    glm::dvec2 t[3];
    for (int k = 0; k < 3; ++k) {
      const glm::dvec3 h(slot.texCoord == 1 ? tri.uv1[k] : tri.uv0[k], 1.0);
      t[k] = glm::dvec2(glm::dot(glm::dvec3(slot.transformRow0), h),
                        glm::dot(glm::dvec3(slot.transformRow1), h));
    }
    const glm::dvec2 d1 = t[1] - t[0], d2 = t[2] - t[0];
    const double det = d1.x * d2.y - d1.y * d2.x;
    if (det == 0.0) return ns;
    const glm::dvec3 e1 = p1 - p0, e2 = p2 - p0;
    tangent = (e1 * d2.y - e2 * d1.y) / det;
    const glm::dvec3 dpdv = (e2 * d1.x - e1 * d2.x) / det;
    // The texture's +y is up, glTF's v runs down: an unmirrored mapping has
    // cross(ns, dp/du) = -dp/dv direction.
    handedness = glm::dot(glm::cross(ns, tangent), dpdv) > 0.0 ? -1.0 : 1.0;
  }
  tangent -= ns * glm::dot(ns, tangent);
  if (!(glm::dot(tangent, tangent) > 0.0)) return ns;
  tangent = glm::normalize(tangent);
  const glm::dvec3 bitangent = glm::cross(ns, tangent) * handedness;
  const glm::dvec4 texel =
      slotValue(slot, textures, tri, time, b1, b2, coneWidth, dir, false);
  const double scale = slots.normalScale;
  const glm::dvec3 n = tangent * ((2.0 * texel.x - 1.0) * scale) +
                       bitangent * ((2.0 * texel.y - 1.0) * scale) + ns * (2.0 * texel.z - 1.0);
  return glm::dot(n, n) > 0.0 ? glm::normalize(n) : ns;
}

}  // namespace curtain::oracle
