// A material at a triangle hit with its textures (and, for glTF materials, vertex colours) applied
// (docs/textures.md): the per-triangle attributes, the material's texture slots, and the texture
// level of detail from the ray cone. Needs lib/scene_buffers.glsl's triangle fetch.
#ifndef CURTAIN_LIB_SURFACE_TEXTURES_GLSL
#define CURTAIN_LIB_SURFACE_TEXTURES_GLSL
#include "lib/common.glsl"
#include "lib/scene_buffers.glsl"
#include "lib/texture.glsl"

layout(scalar, binding = BINDING_VERTEX_ATTRIBUTES) readonly buffer TriangleAttributeBuffer {
  TriangleAttributes triangleAttributes[];
};
layout(scalar, binding = BINDING_MATERIAL_TEXTURES) readonly buffer MaterialTextureBuffer {
  MaterialTextures materialTextures[];
};

// The lod is kept finite: a grazing cone on a triangle whose uvs are all equal would give
// inf - inf (docs/textures.md).
float finiteLod(float lod) { return lod > -64.0 ? min(lod, 64.0) : -64.0; }

// Slot `slot` of material `material` at barycentrics (b1, b2) of triangle `tri`, for a cone of
// width coneWidth along dir (ng: unit geometric normal); vec4(1) when the slot is empty.
vec4 sampleSlot(MaterialTextures mt, uint slot, Triangle tri, TriangleAttributes a, float b1,
                float b2, float coneWidth, vec3 dir, vec3 ng, bool srgb) {
  TextureSlot ts = mt.slots[slot];
  if (ts.texture == INVALID_INDEX) return vec4(1.0);
  vec2 t0 = textureSlotUv(ts, a.uv0[0], a.uv1[0]);
  vec2 t1 = textureSlotUv(ts, a.uv0[1], a.uv1[1]);
  vec2 t2 = textureSlotUv(ts, a.uv0[2], a.uv1[2]);
  vec2 uv = (1.0 - b1 - b2) * t0 + b1 * t1 + b2 * t2;
  TextureInfo info = textureInfos[ts.texture];
  float k = triangleLodConstant(tri.v0, tri.v1, tri.v2, t0, t1, t2, info.width, info.height);
  return sampleTexture(ts.texture, uv, finiteLod(rayConeLod(k, coneWidth, dir, ng)), srgb);
}

// The Phong exponent of roughness r: 2 / alpha^2 - 2 with alpha = max(r^2, 1e-3), kept in
// [1, 10000] (the inverse of the MTL map_Ns bake, core/import/obj_textures.h).
float phongExponentOfRoughness(float r) {
  float alpha = max(r * r, 1e-3);
  return clamp(2.0 / (alpha * alpha) - 2.0, 1.0, 10000.0);
}

// A classic (Whitted/Phong, not MATERIAL_GLTF) material with the slots it has (docs/textures.md):
// kd x base colour (sRGB), emission x emissive (sRGB), the Phong exponent of the G roughness of
// metallicRoughness (the baked MTL map_Ns). Empty slots leave m as it is, to the bit; vertex
// colours are not applied (no classic format carries them).
Material texturedClassicMaterial(Material m, MaterialTextures mt, Triangle tri,
                                 TriangleAttributes a, float b1, float b2, float cone, vec3 dir,
                                 vec3 ng) {
  if (mt.slots[TEXTURE_SLOT_BASE_COLOR].texture != INVALID_INDEX) {
    m.diffuse *= sampleSlot(mt, TEXTURE_SLOT_BASE_COLOR, tri, a, b1, b2, cone, dir, ng, true).rgb;
  }
  if (mt.slots[TEXTURE_SLOT_EMISSIVE].texture != INVALID_INDEX) {
    m.emission *= sampleSlot(mt, TEXTURE_SLOT_EMISSIVE, tri, a, b1, b2, cone, dir, ng, true).rgb;
  }
  if (mt.slots[TEXTURE_SLOT_METALLIC_ROUGHNESS].texture != INVALID_INDEX) {
    uint slot = TEXTURE_SLOT_METALLIC_ROUGHNESS;
    float r = sampleSlot(mt, slot, tri, a, b1, b2, cone, dir, ng, false).g;
    m.phongExponent = phongExponentOfRoughness(r);
  }
  return m;
}

// A MATERIAL_GLTF material at the hit: base colour x COLOR_0 x baseColorTexture (sRGB), roughness
// x G and metallic x B of metallicRoughnessTexture, emission x emissiveTexture (sRGB),
// transmission x R of transmissionTexture, specularWeight x A of specularTexture, specular colour
// x specularColorTexture (sRGB).
Material texturedGltfMaterial(Material m, uint material, uint triangle, float b1, float b2,
                              float coneWidth, vec3 dir, vec3 ng) {
  Triangle tri = triangleAt(triangle);
  TriangleAttributes a = triangleAttributes[triangle];
  vec4 colour = (1.0 - b1 - b2) * a.color[0] + b1 * a.color[1] + b2 * a.color[2];
  m.diffuse *= colour.rgb;
  MaterialTextures mt = materialTextures[material];
  m.diffuse *= sampleSlot(mt, TEXTURE_SLOT_BASE_COLOR, tri, a, b1, b2, coneWidth, dir, ng, true).rgb;
  vec4 mr = sampleSlot(mt, TEXTURE_SLOT_METALLIC_ROUGHNESS, tri, a, b1, b2, coneWidth, dir, ng, false);
  m.roughness *= mr.g;
  m.metallic *= mr.b;
  m.emission *= sampleSlot(mt, TEXTURE_SLOT_EMISSIVE, tri, a, b1, b2, coneWidth, dir, ng, true).rgb;
  m.transmission *= sampleSlot(mt, TEXTURE_SLOT_TRANSMISSION, tri, a, b1, b2, coneWidth, dir, ng, false).r;
  m.specularWeight *= sampleSlot(mt, TEXTURE_SLOT_SPECULAR, tri, a, b1, b2, coneWidth, dir, ng, false).a;
  m.specular *= sampleSlot(mt, TEXTURE_SLOT_SPECULAR_COLOR, tri, a, b1, b2, coneWidth, dir, ng, true).rgb;
  return m;
}

// m at the hit: texturedGltfMaterial for MATERIAL_GLTF, else texturedClassicMaterial.
Material texturedMaterial(Material m, uint material, uint triangle, float b1, float b2,
                          float coneWidth, vec3 dir, vec3 ng) {
  if ((m.flags & MATERIAL_GLTF) != 0u) {
    return texturedGltfMaterial(m, material, triangle, b1, b2, coneWidth, dir, ng);
  }
  return texturedClassicMaterial(m, materialTextures[material], triangleAt(triangle),
                                 triangleAttributes[triangle], b1, b2, coneWidth, dir, ng);
}

// The unit shading normal ns (as interpolated, not faced) with the material's normal texture
// applied (docs/textures.md): the texel's xy scaled by normalScale in the frame of the tangent
// (TANGENT when the mesh has it, else the triangle's dp/du of the normal texture's uvs), the
// bitangent cross(ns, t) w, and ns. Unchanged without a normal texture or when the frame is
// degenerate.
vec3 normalMapped(uint material, uint triangle, float b1, float b2, float coneWidth, vec3 dir,
                  vec3 ng, vec3 ns) {
  MaterialTextures mt = materialTextures[material];
  TextureSlot ts = mt.slots[TEXTURE_SLOT_NORMAL];
  if (ts.texture == INVALID_INDEX) return ns;
  Triangle tri = triangleAt(triangle);
  TriangleAttributes a = triangleAttributes[triangle];
  vec3 t;
  float w;
  if (a.tangent[0].w != 0.0) {
    t = ((1.0 - b1 - b2) * a.tangent[0] + b1 * a.tangent[1] + b2 * a.tangent[2]).xyz;
    w = a.tangent[0].w < 0.0 ? -1.0 : 1.0;
  } else {
    vec2 t0 = textureSlotUv(ts, a.uv0[0], a.uv1[0]);
    vec2 d1 = textureSlotUv(ts, a.uv0[1], a.uv1[1]) - t0;
    vec2 d2 = textureSlotUv(ts, a.uv0[2], a.uv1[2]) - t0;
    float det = d1.x * d2.y - d1.y * d2.x;
    if (det == 0.0) return ns;
    vec3 e1 = tri.v1 - tri.v0, e2 = tri.v2 - tri.v0;
    t = (e1 * d2.y - e2 * d1.y) / det;       // dp/du
    vec3 dpdv = (e2 * d1.x - e1 * d2.x) / det;
    // glTF's v runs down the image and the texture's +y up: an unmirrored mapping has
    // cross(ns, dp/du) along -dp/dv.
    w = dot(cross(ns, t), dpdv) > 0.0 ? -1.0 : 1.0;
  }
  t -= ns * dot(ns, t);
  float tt = dot(t, t);
  if (!(tt > 0.0)) return ns;
  t *= inversesqrt(tt);
  vec3 b = cross(ns, t) * w;
  vec4 tex = sampleSlot(mt, TEXTURE_SLOT_NORMAL, tri, a, b1, b2, coneWidth, dir, ng, false);
  vec2 xy = (2.0 * tex.xy - 1.0) * mt.normalScale;
  vec3 n = t * xy.x + b * xy.y + ns * (2.0 * tex.z - 1.0);
  float nn = dot(n, n);
  return nn > 0.0 ? n * inversesqrt(nn) : ns;
}
#endif
