// The scene's GPU buffers (bindings from shared/bindings.h). Read-only in every kernel.
//
// What the traversal reads per step (4-wide nodes, primitive references, triangles, spheres,
// cones) is bound as uniform texel buffers (integer views of the same std430/scalar arrays) and read
// through the fetch functions below, never as storage buffers. On lavapipe (Mesa 22.3) a storage
// buffer load at a lane-varying address compiles into a loop over the 8 SIMD lanes with a branch
// per lane and component, while a texel fetch is a branch-free function (for RGBA32UI eight
// 128-bit loads and a transpose, for R32UI one gather); bench/results.md has the measurement. GPU
// kernels commonly read BVH data through the texture
// path too (Aila & Laine 2009 fetch nodes as textures); no GPU was available to measure it here.
#ifndef CURTAIN_LIB_SCENE_BUFFERS_GLSL
#define CURTAIN_LIB_SCENE_BUFFERS_GLSL
#include "lib/common.glsl"
layout(binding = BINDING_NODES) uniform usamplerBuffer nodeTexels;         // RGBA32UI, WideBvhNode
layout(binding = BINDING_PRIM_REFS) uniform usamplerBuffer primRefTexels;  // R32UI
layout(binding = BINDING_TRIANGLES) uniform usamplerBuffer triangleTexels;  // RGBA32UI, Triangle
layout(binding = BINDING_SPHERES) uniform usamplerBuffer sphereTexels;      // RG32UI, Sphere
layout(binding = BINDING_CONES) uniform usamplerBuffer coneTexels;          // RG32UI, Cone
layout(binding = BINDING_INSTANCES) uniform usamplerBuffer instanceTexels;  // RGBA32UI, Instance
// Read once per hit, not per traversal step, but through a texel view too: a storage buffer is
// bounded by maxStorageBufferRange (2^27 bytes on lavapipe: 2.8M triangles' normals), a texel
// view by maxTexelBufferElements (2^27 texels: 44.7M, as many as the triangle view reaches).
layout(binding = BINDING_TRIANGLE_NORMALS) uniform usamplerBuffer triangleNormalTexels;  // RGBA32UI
layout(scalar, binding = BINDING_SPHERE_MOTION) readonly buffer SphereMotionBuffer { SphereMotion sphereMotion[]; };
layout(scalar, binding = BINDING_TRIANGLE_MOTION) readonly buffer TriangleMotionBuffer { TriangleMotion triangleMotion[]; };
layout(scalar, binding = BINDING_HEIGHTFIELDS) readonly buffer HeightfieldBuffer { Heightfield heightfields[]; };
layout(scalar, binding = BINDING_HEIGHTFIELD_HEIGHTS) readonly buffer HeightfieldHeightBuffer { float heightfieldHeights[]; };
layout(scalar, binding = BINDING_HEIGHTFIELD_MINMAX) readonly buffer HeightfieldMinMaxBuffer { vec2 heightfieldMinMax[]; };

// Nodes are read by lib/bvh.glsl's wideChildren (layout: core/bvh_wide.h).

uint primRefAt(uint i) { return texelFetch(primRefTexels, int(i)).x; }

// Fields a caller does not use are dead code: their fetches are removed by the compiler.
Triangle triangleAt(uint i) {
  uvec4 a = texelFetch(triangleTexels, int(TRIANGLE_TEXELS * i));
  uvec4 b = texelFetch(triangleTexels, int(TRIANGLE_TEXELS * i + 1u));
  uvec4 c = texelFetch(triangleTexels, int(TRIANGLE_TEXELS * i + 2u));
  return Triangle(uintBitsToFloat(a.xyz), a.w, uintBitsToFloat(b.xyz), b.w, uintBitsToFloat(c.xyz), c.w);
}

TriangleNormals triangleNormalsAt(uint i) {
  int base = int(TRIANGLE_NORMALS_TEXELS * i);
  vec4 a = uintBitsToFloat(texelFetch(triangleNormalTexels, base));
  vec4 b = uintBitsToFloat(texelFetch(triangleNormalTexels, base + 1));
  vec4 c = uintBitsToFloat(texelFetch(triangleNormalTexels, base + 2));
  return TriangleNormals(a.xyz, 0.0, b.xyz, 0.0, c.xyz, 0.0);
}

Sphere sphereAt(uint i) {
  uvec2 a = texelFetch(sphereTexels, int(SPHERE_TEXELS * i)).xy;
  uvec2 b = texelFetch(sphereTexels, int(SPHERE_TEXELS * i + 1u)).xy;
  uvec2 c = texelFetch(sphereTexels, int(SPHERE_TEXELS * i + 2u)).xy;
  return Sphere(uintBitsToFloat(uvec3(a, b.x)), uintBitsToFloat(b.y), c.x, c.y);
}

Cone coneAt(uint i) {
  uvec2 a = texelFetch(coneTexels, int(CONE_TEXELS * i)).xy;
  uvec2 b = texelFetch(coneTexels, int(CONE_TEXELS * i + 1u)).xy;
  uvec2 c = texelFetch(coneTexels, int(CONE_TEXELS * i + 2u)).xy;
  uvec2 d = texelFetch(coneTexels, int(CONE_TEXELS * i + 3u)).xy;
  uvec2 e = texelFetch(coneTexels, int(CONE_TEXELS * i + 4u)).xy;
  return Cone(uintBitsToFloat(uvec3(a, b.x)), uintBitsToFloat(b.y), uintBitsToFloat(uvec3(c, d.x)),
              uintBitsToFloat(d.y), e.x, e.y);
}

Instance instanceAt(uint i) {
  int base = int(INSTANCE_TEXELS * i);  // the members of Instance in order: six rows, then words
  vec4 rows[6];
  for (int k = 0; k < 6; ++k) rows[k] = uintBitsToFloat(texelFetch(instanceTexels, base + k));
  uvec4 words = texelFetch(instanceTexels, base + 6);
  return Instance(vec4[3](rows[0], rows[1], rows[2]), vec4[3](rows[3], rows[4], rows[5]), words.x,
                  words.y, words.z, words.w);
}
#endif
