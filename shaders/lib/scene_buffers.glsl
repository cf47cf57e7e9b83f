// The scene's GPU buffers (bindings from shared/bindings.h). Read-only in every kernel.
#ifndef CURTAIN_LIB_SCENE_BUFFERS_GLSL
#define CURTAIN_LIB_SCENE_BUFFERS_GLSL
#include "lib/common.glsl"
layout(scalar, binding = BINDING_NODES) readonly buffer NodeBuffer { BvhNode nodes[]; };
layout(scalar, binding = BINDING_PRIM_REFS) readonly buffer PrimRefBuffer { uint primRefs[]; };
layout(scalar, binding = BINDING_TRIANGLES) readonly buffer TriangleBuffer { Triangle triangles[]; };
layout(scalar, binding = BINDING_TRIANGLE_NORMALS) readonly buffer TriangleNormalBuffer { TriangleNormals triangleNormals[]; };
layout(scalar, binding = BINDING_SPHERES) readonly buffer SphereBuffer { Sphere spheres[]; };
layout(scalar, binding = BINDING_CONES) readonly buffer ConeBuffer { Cone cones[]; };
layout(scalar, binding = BINDING_SPHERE_MOTION) readonly buffer SphereMotionBuffer { SphereMotion sphereMotion[]; };
layout(scalar, binding = BINDING_TRIANGLE_MOTION) readonly buffer TriangleMotionBuffer { TriangleMotion triangleMotion[]; };
layout(scalar, binding = BINDING_HEIGHTFIELDS) readonly buffer HeightfieldBuffer { Heightfield heightfields[]; };
layout(scalar, binding = BINDING_HEIGHTFIELD_HEIGHTS) readonly buffer HeightfieldHeightBuffer { float heightfieldHeights[]; };
layout(scalar, binding = BINDING_HEIGHTFIELD_MINMAX) readonly buffer HeightfieldMinMaxBuffer { vec2 heightfieldMinMax[]; };
#endif
