// Push-constant blocks of the kernels that take them. The GLSL side declares
// `layout(push_constant) uniform ... { XxxPush params; };` and the host dispatches with the same
// struct; vk::Kernel checks its size against the block the SPIR-V declares.
#ifndef CURTAIN_SHARED_PUSH_CONSTANTS_H
#define CURTAIN_SHARED_PUSH_CONSTANTS_H
#include "bridge.h"
CURTAIN_BEGIN_SHARED

// Display transforms of lib/tonemap.glsl (PNG and the window only; EXR and PFM stay linear).
CURTAIN_CONST(uint, TONEMAP_CLAMP, 0u);
CURTAIN_CONST(uint, TONEMAP_PBR_NEUTRAL, 1u);
CURTAIN_CONST(uint, TONEMAP_ACES, 2u);
CURTAIN_CONST(uint, TONEMAP_AGX, 3u);

// resolve.comp: accumulation to the display image.
struct ResolvePush {
  uint pixelCount;
  uint swapRedBlue;     // 1 for a B8G8R8A8 window swapchain, which takes the buffer by a plain copy
  float exposureScale;  // 2^EV (--exposure EV)
  uint tonemap;         // TONEMAP_*
};

// trace_rays.comp: one closest- or any-hit query per test ray.
struct TraceRaysPush {
  uint rayCount;
};

// tests/shaders/unit_*.comp: `count` records, and a kernel-specific `mode`.
struct UnitTestPush {
  uint count;
  uint mode;
};

CURTAIN_END_SHARED
#endif
