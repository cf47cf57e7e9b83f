// lib/texture.glsl (sampleTexture, triangleLodConstant, rayConeLod) against the oracle's
// double-precision sampler (host/oracle/texture_sampling.h) over the same host texel data
// (makeTextureGpuData), for every wrap, filter and mipmap mode, odd and non-square sizes, sRGB
// and linear reads, and random uv and lod with the edge values u = -0.25, 0, 1, 1.25 mixed in.
//
// Bounds. Samples lie in [0, 1]; their error is judged in absolute units of eps (2^-24). A
// bilinear or trilinear sample is continuous in uv and lod, so float rounding of the weights and
// of GLSL's pow (sRGB decoding) only moves it a little. Nearest texel choice and the nearest
// mipmap level are discontinuous: where the reference's u w_k, v h_k or l + 1/2 lies within 1e-4
// of an integer, float rounding may pick the neighbour, which is counted as a disagreement and
// explained; any other large error fails. The ray-cone lod is in absolute lod units (log2), on
// triangles with no small angles, so its float error is a few eps.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>

#include "gpu/gpu_fixture.h"
#include "oracle/texture_sampling.h"
#include "../../shaders/shared/bindings.h"
#include "unit_inputs.h"
#include "unit_kernel.h"

namespace curtain::test {
namespace {

// Textures over every sampler combination: 3 x 3 wrap modes, nearest/linear magnification and
// minification, three mipmap modes, sRGB or linear data; sizes from 1 to 37 per side.
Scene samplerZoo(InputRng& rng) {
  Scene scene;
  scene.source = "zoo";
  for (uint32_t wrapS = 0; wrapS < 3; ++wrapS) {
    for (uint32_t wrapT = 0; wrapT < 3; ++wrapT) {
      for (uint32_t filters = 0; filters < 4; ++filters) {
        for (uint32_t mip = 0; mip < 3; ++mip) {
          Texture t;
          t.name = "zoo " + std::to_string(scene.textures.size());
          t.width = 1 + rng.index(37);
          t.height = 1 + rng.index(37);
          if (scene.textures.size() % 7 == 0) t.width = 1;  // a column
          t.rgba.resize(size_t(t.width) * t.height * 4);
          for (uint8_t& b : t.rgba) b = uint8_t(rng.index(256));
          t.sampler = {wrapS, wrapT, filters & 1u, (filters >> 1) & 1u, mip};
          t.srgb = rng.chance(0.5);
          scene.textures.push_back(std::move(t));
        }
      }
    }
  }
  return scene;
}

float pickCoordinate(InputRng& rng) {
  switch (rng.index(8)) {
    case 0: {
      const float edges[] = {-0.25f, 0.0f, 1.0f, 1.25f, 0.5f, -1.0f, 2.0f};
      return edges[rng.index(7)];
    }
    case 1: return float(rng.uniform(-0.05, 0.05));
    case 2: return float(1.0 + rng.uniform(-0.05, 0.05));
    default: return float(rng.uniform(-2.0, 3.0));
  }
}

float pickLod(InputRng& rng, uint32_t levels) {
  switch (rng.index(5)) {
    case 0: return float(rng.index(levels + 2));  // integer lods, past the last level too
    case 1: return float(rng.uniform(-1.0, 0.0));
    default: return float(rng.uniform(0.0, double(levels) + 1.0));
  }
}

double distanceToInteger(double x) { return std::abs(x - std::round(x)); }

// True when float rounding may change a discrete choice of the sampler at this input: a nearest
// texel (on a level the sample reads) or the nearest mipmap level.
bool nearDiscontinuity(const gpu::TextureInfo& info, glm::dvec2 uv, double lod) {
  const bool magnify = !(lod > 0.0);
  const uint32_t filterBit = magnify ? gpu::TEXTURE_MAG_LINEAR : gpu::TEXTURE_MIN_LINEAR;
  const bool linear = (info.flags & filterBit) != 0;
  const uint32_t mip = (info.flags >> gpu::TEXTURE_MIPMAP_SHIFT) & gpu::TEXTURE_MIPMAP_MASK;
  const double l = std::min(std::max(lod, 0.0), double(info.levels - 1));
  if (!magnify && mip == gpu::TEXTURE_MIPMAP_NEAREST && distanceToInteger(l + 0.5) < 1e-4) {
    return true;
  }
  if (linear) return false;
  for (uint32_t k = 0; k < info.levels; ++k) {
    const double w = std::max(1u, info.width >> k), h = std::max(1u, info.height >> k);
    if (distanceToInteger(uv.x * w) < 1e-4 || distanceToInteger(uv.y * h) < 1e-4) return true;
  }
  return false;
}

class ShaderLibTexture : public GpuTest {};

TEST_F(ShaderLibTexture, SampleTextureMatchesTheOracle) {
  InputRng rng(16);
  const Scene scene = samplerZoo(rng);
  Result<TextureGpuData> made = makeTextureGpuData(scene);
  ASSERT_TRUE(made.ok()) << made.error().message;
  const TextureGpuData& data = made.value();
  std::vector<uint32_t> infoWords(data.infos.size() * sizeof(gpu::TextureInfo) / 4);
  std::memcpy(infoWords.data(), data.infos.data(), infoWords.size() * 4);

  const size_t n = size_t(1) << 20;
  struct Case {
    uint32_t texture;
    glm::vec2 uv;
    float lod;
    bool srgb;
  };
  std::vector<Case> cases;
  std::vector<uint32_t> in;
  RecordWriter w{in};
  for (size_t i = 0; i < n; ++i) {
    Case c;
    c.texture = rng.index(uint32_t(data.infos.size()));
    c.uv = glm::vec2(pickCoordinate(rng), pickCoordinate(rng));
    c.lod = pickLod(rng, data.infos[c.texture].levels);
    c.srgb = rng.chance(0.5);
    cases.push_back(c);
    w.u(c.texture);
    w.f(c.uv.x);
    w.f(c.uv.y);
    w.f(c.lod);
    w.u(c.srgb ? 1u : 0u);
    w.pad(8);
  }
  std::vector<UnitBuffer> extra = {
      {gpu::BINDING_TEXTURE_INFOS, infoWords},
      {gpu::BINDING_TEXELS, data.texels, VK_FORMAT_R8G8B8A8_UNORM}};
  std::vector<uint32_t> out = runUnitKernel(ctx(), "unit_texture", in, 8, 4, 0, extra);
  ASSERT_EQ(out.size(), n * 4);

  FunctionFigures f{"sampleTexture"};
  f.inputs = n;
  // Measured 65.4 eps (3.9e-6 absolute) on lavapipe, bound 256 eps (1.5e-5).
  f.boundUlps = 256;
  size_t nearCount = 0;
  for (size_t i = 0; i < n; ++i) {
    const Case& c = cases[i];
    const glm::dvec4 ref = oracle::sampleTexture(data, c.texture, glm::dvec2(c.uv), c.lod, c.srgb);
    double worst = 0.0;
    for (int k = 0; k < 4; ++k) {
      const double g = asFloat(out[4 * i + size_t(k)]);
      const double e = std::abs(g - ref[k]);
      worst = std::isnan(g) ? INFINITY : std::max(worst, e);
      if (ref[k] > 1e-3) f.relative(g, ref[k]);
    }
    if (worst > f.boundUlps * kFloatEps) {
      ++f.disagreements;
      if (nearDiscontinuity(data.infos[c.texture], glm::dvec2(c.uv), c.lod)) {
        ++nearCount;
        continue;
      }
      if (++f.unexplained <= 5) {
        ADD_FAILURE() << "texture " << c.texture << " uv (" << c.uv.x << ", " << c.uv.y
                      << ") lod " << c.lod << " srgb " << c.srgb << ": error " << worst;
      }
    }
    f.ulps(worst, 1.0);
  }
  f.note = "absolute ulps per channel over " + std::to_string(data.infos.size()) +
           " textures (all wrap, filter and mipmap modes); " + std::to_string(nearCount) +
           " disagreements within 1e-4 of a nearest-texel or nearest-level boundary";
  reportAndCheck(f);
}

TEST_F(ShaderLibTexture, RayConeLodMatchesTheOracle) {
  InputRng rng(17);
  const size_t n = size_t(1) << 20;
  struct Case {
    glm::vec3 p[3];
    glm::vec2 t[3];
    uint32_t width, height;
    float cone;
    glm::vec3 dir, normal;
  };
  std::vector<Case> cases;
  std::vector<uint32_t> in;
  RecordWriter w{in};
  while (cases.size() < n) {
    Case c;
    for (int k = 0; k < 3; ++k) c.p[k] = toFloat(rng.inBox(4.0));
    for (int k = 0; k < 3; ++k) c.t[k] = glm::vec2(rng.uniform(-1, 2), rng.uniform(-1, 2));
    // Well-shaped triangles only: no angle below ~6 degrees in world or uv space.
    auto shaped = [](glm::dvec3 a, glm::dvec3 b, glm::dvec3 c) {
      const double area = glm::length(glm::cross(b - a, c - a));
      const double longest = std::max({glm::length(b - a), glm::length(c - b), glm::length(a - c)});
      return area > 0.1 * longest * longest;
    };
    if (!shaped(c.p[0], c.p[1], c.p[2]) ||
        !shaped(glm::dvec3(c.t[0], 0), glm::dvec3(c.t[1], 0), glm::dvec3(c.t[2], 0))) {
      continue;
    }
    c.width = 1 + rng.index(16384);
    c.height = 1 + rng.index(16384);
    c.cone = float(rng.logUniform(1e-6, 1.0));
    c.normal = unitFloat(glm::cross(glm::dvec3(c.p[1] - c.p[0]), glm::dvec3(c.p[2] - c.p[0])));
    glm::dvec3 d = rng.unitVector();
    if (std::abs(glm::dot(d, glm::dvec3(c.normal))) < 0.05) continue;  // not grazing
    c.dir = unitFloat(d);
    cases.push_back(c);
    for (int k = 0; k < 3; ++k) w.v3(c.p[k]);
    for (int k = 0; k < 3; ++k) { w.f(c.t[k].x); w.f(c.t[k].y); }
    w.u(c.width);
    w.u(c.height);
    w.f(c.cone);
    w.v3(c.dir);
    w.v3(c.normal);
    w.pad(24);
  }
  // The kernel declares the texture tables; this mode reads none of them.
  std::vector<UnitBuffer> extra = {{gpu::BINDING_TEXTURE_INFOS, std::vector<uint32_t>(8, 1u)},
                                   {gpu::BINDING_TEXELS, {0u}, VK_FORMAT_R8G8B8A8_UNORM}};
  std::vector<uint32_t> out = runUnitKernel(ctx(), "unit_texture", in, 24, 4, 1, extra);
  ASSERT_EQ(out.size(), n * 4);
  FunctionFigures constant{"triangleLodConstant"}, lod{"rayConeLod"};
  constant.inputs = lod.inputs = n;
  // Measured 17.0 and 34.0 eps (absolute, in lod units) on lavapipe, bounds 64 and 128 eps.
  constant.boundUlps = 64;
  lod.boundUlps = 128;
  for (size_t i = 0; i < n; ++i) {
    const Case& c = cases[i];
    const double rc = oracle::triangleLodConstant(
        glm::dvec3(c.p[0]), glm::dvec3(c.p[1]), glm::dvec3(c.p[2]), glm::dvec2(c.t[0]),
        glm::dvec2(c.t[1]), glm::dvec2(c.t[2]), c.width, c.height);
    const double rl = oracle::rayConeLod(rc, c.cone, glm::dvec3(c.dir), glm::dvec3(c.normal));
    const double gc = asFloat(out[4 * i]), gl = asFloat(out[4 * i + 1]);
    constant.relative(gc, rc);
    lod.relative(gl, rl);
    constant.ulps(std::isnan(gc) ? INFINITY : std::abs(gc - rc), 1.0);
    lod.ulps(std::isnan(gl) ? INFINITY : std::abs(gl - rl), 1.0);
  }
  constant.note = "absolute, lod units; well-shaped triangles, sizes up to 16384";
  lod.note = "absolute, lod units; |cos| >= 0.05, cone widths 1e-6 .. 1";
  reportAndCheck(constant);
  reportAndCheck(lod);
}

}  // namespace
}  // namespace curtain::test
