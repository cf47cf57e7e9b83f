// lib/color.glsl (linearToSrgb, packSrgb8) against the sRGB transfer function in double
// (IEC 61966-2-1) and against the host encoder host/core/image_io.h (linearToSrgb8), which writes
// the PNGs the GPU's display image is compared with.
//
// Bounds. linearToSrgb's value lies in [0, 1]; GLSL's pow is only specified to ~3 ulp of
// exp2(y log2 x), so the error is judged in absolute units of eps, bound 16. packSrgb8 must give the
// host's byte, except where the exact value * 255 is within 1e-4 of a rounding boundary k + 0.5 (a
// few ulps of pow, and GLSL's round() may break ties either way): such a byte may differ by one;
// any other difference fails. NaN, negative and -0 map to 0, above 1 and +Inf to 1 (255).
#include <gtest/gtest.h>

#include "core/image_io.h"
#include "gpu/gpu_fixture.h"
#include "unit_inputs.h"
#include "unit_kernel.h"

namespace curtain::test {
namespace {

double srgbExact(double c) {
  if (!(c > 0.0)) return 0.0;
  if (c >= 1.0) return 1.0;
  return c <= 0.0031308 ? 12.92 * c : 1.055 * std::pow(c, 1.0 / 2.4) - 0.055;
}

float pickLinear(InputRng& rng, size_t i) {
  switch (i % 10) {
    case 0: return float(rng.logUniform(1e-38, 1.0));
    case 1: return float(0.0031308 * (1.0 + rng.uniform(-1e-5, 1e-5)));  // the linear segment's end
    case 2: {  // the linear value whose encoding is exactly k + 0.5: a byte rounding boundary
      double s = (double(rng.index(255)) + 0.5) / 255.0;
      double lin = s <= 0.04045 ? s / 12.92 : std::pow((s + 0.055) / 1.055, 2.4);
      return float(lin * (1.0 + rng.uniform(-1e-6, 1e-6)));
    }
    case 3: {
      const float special[] = {0.0f, -0.0f, -1.0f, 1.0f, 2.0f, INFINITY, -INFINITY, NAN,
                               std::nextafter(1.0f, 0.0f), 1e-45f, -1e-30f, 1e30f};
      return special[rng.index(12)];
    }
    default: return float(rng.uniform());
  }
}

class ShaderLibColor : public GpuTest {};

TEST_F(ShaderLibColor, SrgbEncoding) {
  const size_t n = size_t(1) << 20;
  InputRng rng(12);
  std::vector<glm::vec3> cases;
  std::vector<uint32_t> in;
  RecordWriter w{in};
  for (size_t i = 0; i < n; ++i) {
    glm::vec3 c(pickLinear(rng, i), pickLinear(rng, i + 3), pickLinear(rng, i + 7));
    cases.push_back(c);
    w.v3(c); w.pad(4);
  }
  std::vector<uint32_t> out = runUnitKernel(ctx(), "unit_color", in, 4, 4);
  ASSERT_EQ(out.size(), n * 4);
  FunctionFigures curve{"linearToSrgb"}, pack{"packSrgb8"};
  curve.boundUlps = 16;
  pack.boundUlps = 1;
  size_t hostDiffers = 0;
  for (size_t i = 0; i < n; ++i) {
    uint32_t packed = out[4 * i + 3];
    if ((packed >> 24) != 255u) ++pack.unexplained;
    for (int k = 0; k < 3; ++k) {
      float c = cases[i][k];
      double ref = srgbExact(c);
      float g = asFloat(out[4 * i + k]);
      if (!(g >= 0.0f && g <= 1.0f)) ++curve.unexplained;
      if (ref >= 1e-6) curve.relative(g, ref);
      curve.ulps(std::abs(g - ref), 1.0);
      if (std::bit_cast<uint32_t>(g) != std::bit_cast<uint32_t>(linearToSrgb(c))) ++hostDiffers;
      int gb = int((packed >> (8 * k)) & 0xFFu), hb = int(linearToSrgb8(c));
      if (gb != hb) {
        ++pack.disagreements;
        double frac = ref * 255.0 - std::floor(ref * 255.0);
        bool atBoundary = std::abs(frac - 0.5) <= 1e-4;
        if (std::abs(gb - hb) > 1 || !atBoundary) {
          if (++pack.unexplained <= 5) {
            ADD_FAILURE() << "c " << c << ": gpu byte " << gb << " host " << hb;
          }
        }
      }
      pack.ulps(std::abs(gb - hb), 1.0 / kFloatEps);  // in bytes
    }
  }
  curve.inputs = pack.inputs = n;
  curve.note = "per channel, absolute ulps; " + std::to_string(hostDiffers) +
               " channels not bit-equal to the host's float linearToSrgb";
  pack.note = "error in bytes against host linearToSrgb8; ties at k + 0.5 allowed";
  reportAndCheck(curve);
  reportAndCheck(pack);
}

}  // namespace
}  // namespace curtain::test
