// The oracle's textured material at a triangle hit (docs/textures.md), in double precision,
// written from that page, not from shaders/lib/surface_textures.glsl: the hit's uv sets and vertex
// colour from the triangle's vertices, each slot's uv through its KHR_texture_transform rows, the
// ray-cone level of detail, and oracle/texture_sampling.h's filtering of the host's texels.
#pragma once

#include <glm/glm.hpp>

#include "../core/scene.h"
#include "../core/texture/texture_gpu.h"
#include "world.h"

namespace curtain::oracle {

// The oracle's copy of a camera ray's spread (radians per pixel of a `height`-pixel image):
// 2 tan(fov / 2) / height (pinhole, thin lens), fov / height (fisheye), pi / height (panorama,
// dome).
double pixelSpreadAngle(const Camera& camera, uint32_t height);

// Material m at barycentrics (b1, b2) of triangle tri, placed at scene time `time`, for a cone
// coneWidth wide (world units) arriving along unit dir: a MATERIAL_GLTF material with every slot
// and COLOR_0, any other (classic) material with its base colour, emissive and metallicRoughness
// slots only where it has them (docs/textures.md).
Material texturedMaterial(const Material& m, const gpu::MaterialTextures& slots,
                          const TextureGpuData& textures, const WorldTriangle& tri, double time,
                          double b1, double b2, double coneWidth, const glm::dvec3& dir);

// The unit shading normal ns (not faced) with the material's normal texture applied
// (docs/textures.md); ns itself without one or when the tangent frame is degenerate.
glm::dvec3 normalMapped(const gpu::MaterialTextures& slots, const TextureGpuData& textures,
                        const WorldTriangle& tri, double time, double b1, double b2,
                        double coneWidth, const glm::dvec3& dir, const glm::dvec3& ns);

}  // namespace curtain::oracle
