// glTF alphaMode MASK in the traversal (docs/textures.md, "Alpha"; glTF 2.0 §3.9.4): a triangle
// hit whose coverage alpha is below the material's alphaCutoff is no hit, for camera, secondary
// and shadow rays alike. Included by lib/primitives.glsl only in kernels that define
// CURTAIN_TRAVERSAL_ALPHA (trace.comp), since it reads the texture bindings.
#ifndef CURTAIN_LIB_ALPHA_MASK_GLSL
#define CURTAIN_LIB_ALPHA_MASK_GLSL
#include "lib/features.glsl"
#include "lib/surface_textures.glsl"

// The coverage at barycentrics (b1, b2) of triangle `index` with material record mt:
// baseColorFactor.a x COLOR_0.a x baseColorTexture.a, the texture read at its finest level with the
// magnification filter (the traversal carries no ray cone).
float triangleCoverage(MaterialTextures mt, uint index, float b1, float b2) {
  TriangleAttributes a = triangleAttributes[index];
  float alpha = mt.baseAlpha * ((1.0 - b1 - b2) * a.color[0].a + b1 * a.color[1].a + b2 * a.color[2].a);
  TextureSlot ts = mt.slots[TEXTURE_SLOT_BASE_COLOR];
  if (ts.texture != INVALID_INDEX) {
    vec2 t0 = textureSlotUv(ts, a.uv0[0], a.uv1[0]);
    vec2 t1 = textureSlotUv(ts, a.uv0[1], a.uv1[1]);
    vec2 t2 = textureSlotUv(ts, a.uv0[2], a.uv1[2]);
    vec2 uv = (1.0 - b1 - b2) * t0 + b1 * t1 + b2 * t2;
    alpha *= sampleTexture(ts.texture, uv, -64.0, false).a;
  }
  return alpha;
}

// Whether a hit at (b1, b2) on triangle `index` of material `material` is cut away. The full
// variant also runs scenes without material records (a placeholder of length 0).
bool alphaMasked(uint material, uint index, float b1, float b2) {
  if (!HAS_ALPHA_MASK || uint(materialTextures.length()) <= material) return false;
  MaterialTextures mt = materialTextures[material];
  return mt.alphaMode == ALPHA_MODE_MASK && triangleCoverage(mt, index, b1, b2) < mt.alphaCutoff;
}
#endif
