// Device limits on the buffers that hold a scene's images, checked before anything is uploaded so
// that a map or texture too large for this device is a message naming it, not a failed
// allocation or a descriptor range the driver clips.
#pragma once

#include <cstdint>
#include <string>

#include "core/error.h"
#include "core/scene.h"

namespace curtain {

// "<where>: <image> (W x H, B bytes) is larger than this device's <limitName> of L bytes" when
// bytes > limit.
Status checkImageBufferSize(const std::string& where, const std::string& image, uint32_t width,
                            uint32_t height, uint64_t bytes, uint64_t limit,
                            const char* limitName);

// The environment map of `scene` (ENV_MAP) against maxStorageBufferRange: its float RGB texels
// (BINDING_ENVIRONMENT_TEXELS, 12 bytes a texel) and its sampling CDFs ((H + 1) + H (W + 1)
// floats). The image is named by EnvironmentDesc::source.
Status checkEnvironmentFits(const Scene& scene, uint64_t maxStorageBufferRange);

// Each texture of `scene` on its own against the texel buffer's maxTexelBufferElements (one
// element a texel, every mip level counted: at most 4/3 of level 0), so that the error names the
// image that cannot fit rather than only the scene's total.
Status checkTexturesFit(const Scene& scene, uint64_t maxTexelBufferElements);

}  // namespace curtain
