// Included first by every kernel: extensions and the shared host/GLSL headers.
#ifndef CURTAIN_LIB_COMMON_GLSL
#define CURTAIN_LIB_COMMON_GLSL
#extension GL_EXT_scalar_block_layout : require
#extension GL_GOOGLE_include_directive : require
#include "shared/config.h"
#include "shared/gpu_types.h"
#include "shared/bindings.h"
#include "shared/push_constants.h"

const float INFINITY = 1.0 / 0.0;
const float PI = 3.14159265358979323846;
float maxComponent(vec3 v) { return max(v.x, max(v.y, v.z)); }
#endif
