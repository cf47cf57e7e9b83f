#version 460
#extension GL_GOOGLE_include_directive : require
// Resolve: divides the accumulated radiance by the sample count, applies the exposure and the
// display transform, and encodes 8-bit sRGB.
#include "lib/common.glsl"
#include "lib/color.glsl"
#include "lib/tonemap.glsl"

layout(local_size_x = LINEAR_GROUP_SIZE) in;
layout(push_constant) uniform ResolveBlock { ResolvePush params; };
layout(scalar, binding = BINDING_ACCUM) readonly buffer AccumBuffer { vec4 accum[]; };
layout(scalar, binding = BINDING_OUTPUT) writeonly buffer OutputBuffer { uint outputPixels[]; };

void main() {
  uint i = gl_GlobalInvocationID.x;
  if (i >= params.pixelCount) return;
  vec4 a = accum[i];
  vec3 c = displayTransform(a.w > 0.0 ? a.rgb / a.w : vec3(0.0), params.exposureScale,
                            params.tonemap);
  outputPixels[i] = packSrgb8(params.swapRedBlue != 0u ? c.bgr : c);
}
