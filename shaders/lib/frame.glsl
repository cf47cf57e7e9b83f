// The per-render inputs of the trace kernel: frame parameters, materials, lights, sample tables.
#ifndef CURTAIN_LIB_FRAME_GLSL
#define CURTAIN_LIB_FRAME_GLSL
#include "lib/common.glsl"
layout(scalar, binding = BINDING_FRAME) uniform FrameBlock { FrameParams frame; };
layout(scalar, binding = BINDING_MATERIALS) readonly buffer MaterialBuffer { Material materials[]; };
layout(scalar, binding = BINDING_LIGHTS) readonly buffer LightBuffer { Light lights[]; };
layout(scalar, binding = BINDING_SAMPLE_TABLES) readonly buffer SampleTableBuffer { vec2 sampleTables[]; };
layout(scalar, binding = BINDING_BLUE_NOISE_MASK) readonly buffer BlueNoiseBuffer { float blueNoiseMask[]; };
#endif
