// Environment maps (light from outside the scene): loading a latitude-longitude map from
// a Radiance .hdr or OpenEXR file, and flattening it (or a constant sky) into the GPU's
// gpu::Environment and its two buffers. The direction convention, rotation and sampling
// distribution are defined once, in shaders/shared/environment.h.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "../../../shaders/shared/environment.h"
#include "../error.h"

namespace curtain {

// Largest map accepted: 16384 x 8192 texels (1.5 GiB of float RGB), the size of the largest
// published HDRIs (16k); a larger file is refused with its size in the message.
inline constexpr uint32_t kEnvironmentMaxWidth = 16384;
inline constexpr uint32_t kEnvironmentMaxHeight = 8192;
// Largest texel component accepted: keeps radiance * scale and the weight sums finite in float.
inline constexpr float kEnvironmentMaxTexel = 1e30f;

// A latitude-longitude map: linear RGB radiance, row-major, row 0 the image's top (v = 0, +Y).
struct EnvironmentMap {
  uint32_t width = 0;
  uint32_t height = 0;
  std::vector<glm::vec3> texels;  // width * height, texel (x, y) at [y * width + x]
  // Texel components that were negative (or -0) in the file and were set to 0. Files can hold
  // small negative values left by resampling filters; radiance cannot be negative.
  uint64_t clampedNegativeComponents = 0;
};

// Loads `path` by its extension (case-insensitive): .hdr (Radiance RGBE, via stb_image's
// stbi_loadf; the file must really be Radiance, an LDR image under that name is refused) or
// .exr (OpenEXR via tinyexr's LoadEXR: R, G, B; a one-channel file is grey). Errors name the file
// and the reason: missing or unreadable file, unsupported extension, decode failure, zero size,
// larger than kEnvironmentMaxWidth x kEnvironmentMaxHeight, or a texel that is NaN, infinite or
// above kEnvironmentMaxTexel (refused with the texel's (x, y): such a map cannot be sampled).
// Negative components are set to 0 and counted in clampedNegativeComponents.
Result<EnvironmentMap> loadEnvironmentMap(const std::string& path);

// The same decode from a file's bytes: OpenEXR when `exr`, else Radiance HDR; `name` prefixes the
// messages. The header's size is checked before the decoder allocates (texture/image_limits.h).
Result<EnvironmentMap> decodeEnvironmentMap(const std::vector<unsigned char>& bytes, bool exr,
                                            const std::string& name);

// What the GPU reads: the struct (embedded in the frame's uniform block) and the two buffers,
// exactly as shaders/shared/environment.h lays them out.
struct EnvironmentGpuData {
  gpu::Environment params{};
  std::vector<glm::vec3> texels;  // BINDING_ENVIRONMENT_TEXELS: W * H (placeholder: 1 zero texel)
  std::vector<float> cdf;         // BINDING_ENVIRONMENT_CDF: (H+1) + H (W+1) (placeholder: {0, 1})
};

// ENV_MAP: the map's texels (unscaled; the shader multiplies by `scale`) and its sampling CDFs
// (shared/environment.h: floored, sin(theta)-weighted cell averages of the bilinear luminance of
// scale * texel), built in double and stored as float, each CDF from exactly
// 0 to exactly 1 and strictly increasing (CURTAIN_CHECK); the rotation is stored reduced to
// [-pi, pi] (the same turn). Contract (CURTAIN_CHECK): a map of
// 1..kEnvironmentMax* texels whose components are finite and >= 0, and `scale` finite, >= 0.
EnvironmentGpuData makeEnvironmentGpuData(const EnvironmentMap& map, glm::vec3 scale,
                                          float rotationRadians);
// ENV_CONSTANT: `radiance` in every direction (the default white sky is radiance 1), with
// placeholder buffers. Contract: radiance finite, >= 0.
EnvironmentGpuData makeConstantEnvironmentGpuData(glm::vec3 radiance);
// ENV_NONE: no light from outside, placeholder buffers.
EnvironmentGpuData makeNoEnvironmentGpuData();

// Rec. 709 / sRGB-primaries luminance Y of linear RGB (ITU-R BT.709-6 item 3.2).
inline double environmentLuminance(glm::dvec3 rgb) {
  return 0.2126 * rgb.r + 0.7152 * rgb.g + 0.0722 * rgb.b;
}

}  // namespace curtain
