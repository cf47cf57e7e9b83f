#version 460
#extension GL_GOOGLE_include_directive : require
// Shader unit test (tests/shaderlib): linearToSrgb and packSrgb8 of lib/color.glsl.
// Record in: linear rgb, pad (4 words); out: linearToSrgb of each channel, packSrgb8 (4 words).
#include "lib/common.glsl"
#include "lib/color.glsl"

layout(local_size_x = LINEAR_GROUP_SIZE) in;
layout(push_constant) uniform UnitTestBlock { UnitTestPush params; };
layout(std430, binding = 0) readonly buffer InBuffer { uint inWords[]; };
layout(std430, binding = 1) writeonly buffer OutBuffer { uint outWords[]; };

void main() {
  uint i = gl_GlobalInvocationID.x;
  if (i >= params.count) return;
  uint b = 4u * i;
  vec3 c = vec3(uintBitsToFloat(inWords[b]), uintBitsToFloat(inWords[b + 1u]),
                uintBitsToFloat(inWords[b + 2u]));
  outWords[b] = floatBitsToUint(linearToSrgb(c.r));
  outWords[b + 1u] = floatBitsToUint(linearToSrgb(c.g));
  outWords[b + 2u] = floatBitsToUint(linearToSrgb(c.b));
  outWords[b + 3u] = packSrgb8(c);
}
