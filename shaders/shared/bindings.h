// Descriptor binding slots of the trace and resolve kernels (set 0). BINDING_NODES, _PRIM_REFS,
// _TRIANGLES, _TRIANGLE_NORMALS, _SPHERES, _CONES and _INSTANCES are uniform texel buffers
// (lib/scene_buffers.glsl), the rest storage or uniform buffers.
#ifndef CURTAIN_SHARED_BINDINGS_H
#define CURTAIN_SHARED_BINDINGS_H
#include "bridge.h"
CURTAIN_BEGIN_SHARED
CURTAIN_CONST(uint, BINDING_FRAME, 0u);          // uniform FrameParams
CURTAIN_CONST(uint, BINDING_NODES, 1u);          // BvhNode[]
CURTAIN_CONST(uint, BINDING_PRIM_REFS, 2u);      // uint[]
CURTAIN_CONST(uint, BINDING_TRIANGLES, 3u);      // Triangle[]
CURTAIN_CONST(uint, BINDING_TRIANGLE_NORMALS, 4u);  // TriangleNormals[] (RGBA32UI texels)
CURTAIN_CONST(uint, BINDING_SPHERES, 5u);        // Sphere[]
CURTAIN_CONST(uint, BINDING_MATERIALS, 6u);      // Material[]
CURTAIN_CONST(uint, BINDING_LIGHTS, 7u);         // Light[]
CURTAIN_CONST(uint, BINDING_SAMPLE_TABLES, 8u);  // vec2[]: every table, see FrameParams
CURTAIN_CONST(uint, BINDING_ACCUM, 9u);          // vec4[pixels]: radiance sum, sample count
CURTAIN_CONST(uint, BINDING_ACCUM_ODD, 10u);     // vec4[pixels]: sum over odd samples only
CURTAIN_CONST(uint, BINDING_COUNTERS, 11u);      // uint[COUNTER_COUNT]
CURTAIN_CONST(uint, BINDING_OUTPUT, 12u);        // resolve: uint[pixels] packed sRGB RGBA8
CURTAIN_CONST(uint, BINDING_CONES, 13u);         // Cone[]
CURTAIN_CONST(uint, BINDING_TEST_RAYS, 14u);     // TestRay[]
CURTAIN_CONST(uint, BINDING_TEST_HITS, 15u);     // TestHit[]
CURTAIN_CONST(uint, BINDING_SPHERE_MOTION, 16u);    // SphereMotion[]
CURTAIN_CONST(uint, BINDING_TRIANGLE_MOTION, 17u);  // TriangleMotion[]
CURTAIN_CONST(uint, BINDING_BLUE_NOISE_MASK, 18u);  // float[BLUE_NOISE_MASK_SIZE^2]
CURTAIN_CONST(uint, BINDING_HEIGHTFIELDS, 19u);       // Heightfield[]
CURTAIN_CONST(uint, BINDING_HEIGHTFIELD_HEIGHTS, 20u);  // float[]: world heights of every field
CURTAIN_CONST(uint, BINDING_HEIGHTFIELD_MINMAX, 21u);   // vec2[]: min-max quadtrees
CURTAIN_CONST(uint, BINDING_ENVIRONMENT_TEXELS, 22u);   // environment map radiance (shared/environment.h)
CURTAIN_CONST(uint, BINDING_ENVIRONMENT_CDF, 23u);      // its sampling distribution (shared/environment.h)
CURTAIN_CONST(uint, BINDING_TEXTURE_INFOS, 24u);        // TextureInfo[] (shared/textures.h)
CURTAIN_CONST(uint, BINDING_TEXELS, 25u);               // every texture level's texels (shared/textures.h)
CURTAIN_CONST(uint, BINDING_MATERIAL_TEXTURES, 26u);    // MaterialTextures[], parallel to materials
CURTAIN_CONST(uint, BINDING_VERTEX_ATTRIBUTES, 27u);    // per-triangle uvs, colours, tangents
CURTAIN_CONST(uint, BINDING_INSTANCES, 28u);            // Instance[] (texel buffer)
CURTAIN_CONST(uint, BINDING_DISPERSION, 29u);           // MaterialDispersion[], parallel to materials
CURTAIN_CONST(uint, BINDING_MEDIA, 30u);                // Medium[] (shared/media.h)
// vec3[pixels]: the compensation of BINDING_ACCUM's rgb sum (Kahan; docs/scale_out.md)
CURTAIN_CONST(uint, BINDING_ACCUM_COMPENSATION, 31u);
CURTAIN_END_SHARED
#endif
