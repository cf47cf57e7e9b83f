// lib/environment.glsl (environmentRadiance, environmentPdf, sampleEnvironment) against the
// oracle's double version (host/oracle/environment.h), built from the same map; the GPU reads the
// host's flattening (makeEnvironmentGpuData). Inputs: random unit directions, the six axes,
// directions near the poles (down to |d.xz| = 1e-25) and within 1e-7 of texel edges and of the u
// seam, non-unit lengths; sample values uniform, exactly on the float CDF entries, and 0, 1 and
// 1 - 2^-24.
//
// Bounds, in units of eps = 2^-24 times each function's conditioning at that input:
// - radiance (per channel) scale  s_c (max T + W max|dT_x| + H max|dT_y|) over the 4 x 4 texels
//   around the footprint: the float position has an error of a few eps in u and v, which W and H
//   turn into texel units, times the steepest slope it can reach (at a texel centre line a
//   rounding-sized step crosses into the next cell, whose slope may differ).
// - pdf (relative) scale  1 + 1/pMarginal + 1/pConditional: each float CDF entry is the double
//   one rounded (2^-25 absolute), so a step of size p is off by up to 2^-24 / p relative.
// - sampled direction (absolute, |s_gpu - s_ref|) scale 1 + 2 pi sin(theta) (1 + 1/pC) / W +
//   pi (1 + 1/pM) / H: the position inside the chosen texel is (u - c0) / (c1 - c0).
// - sample pdf (relative): the pdf scale plus pi |cot(theta)| (1 + 1/pM) / H, from 1/sin(theta).
// Discontinuities are counted as disagreements and explained when within rounding of the edge:
// the texel pdf reads, where the reference's u or v lies within 64 eps of a texel edge (or its
// sin(theta) within 1e-5 relative of ENV_MIN_SIN_THETA) and the GPU's value is nearer a
// neighbouring texel's density than its own (elsewhere any error counts against the bound); the
// sampled texel, where the GPU's choice (predicted exactly by the same search over the float CDF)
// differs from the double inversion's and u lies within 2^-24 of the CDF entry between them.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <numbers>

#include "../../shaders/shared/bindings.h"
#include "core/environment/environment_map.h"
#include "gpu/gpu_fixture.h"
#include "oracle/environment.h"
#include "unit_inputs.h"
#include "unit_kernel.h"

namespace curtain::test {
namespace {

using glm::dvec2;
using glm::dvec3;
constexpr double kPi = std::numbers::pi;
constexpr uint32_t kInWords = 5, kOutWords = 9;

template <typename T>
std::vector<uint32_t> wordsOf(const T* data, size_t count) {
  std::vector<uint32_t> w(count * sizeof(T) / 4);
  std::memcpy(w.data(), data, w.size() * 4);
  return w;
}

std::vector<UnitBuffer> buffersOf(const EnvironmentGpuData& d) {
  return {{2u, wordsOf(&d.params, 1)},
          {gpu::BINDING_ENVIRONMENT_TEXELS, wordsOf(d.texels.data(), d.texels.size())},
          {gpu::BINDING_ENVIRONMENT_CDF, wordsOf(d.cdf.data(), d.cdf.size())}};
}

// 256 x 128, strongly non-uniform: log-normal texels over 6 decades, a sun 1e5 times the median,
// a black row, a black block, a row lit by one texel only.
EnvironmentMap testMap(InputRng& rng) {
  const uint32_t W = 256, H = 128;
  EnvironmentMap m{W, H, std::vector<glm::vec3>(W * H)};
  for (glm::vec3& t : m.texels) {
    double base = std::exp(rng.uniform(-7.0, 7.0));
    t = glm::vec3(base * rng.uniform(0.5, 1.5), base * rng.uniform(0.5, 1.5), base);
  }
  for (uint32_t x = 0; x < W; ++x) m.texels[40 * W + x] = glm::vec3(0.0f);
  for (uint32_t y = 90; y < 100; ++y) {
    for (uint32_t x = 10; x < 30; ++x) m.texels[y * W + x] = glm::vec3(0.0f);
  }
  for (uint32_t x = 0; x < W; ++x) m.texels[70 * W + x] = glm::vec3(0.0f);
  m.texels[70 * W + 200] = glm::vec3(50.0f);
  m.texels[30 * W + 77] = glm::vec3(1e5f, 9e4f, 8e4f);
  return m;
}

// Largest k in [0, n - 1] with cdf[k] <= u, exactly as the shader's binary search decides it.
uint32_t floatSearch(const float* cdf, uint32_t n, float u) {
  uint32_t k = uint32_t(std::upper_bound(cdf, cdf + n + 1, u) - cdf);
  return std::clamp<uint32_t>(k, 1u, n) - 1u;
}

double edgeDistance(double x) { return std::abs(x - std::round(x)); }

struct Inputs {
  std::vector<glm::vec3> dirs;
  std::vector<glm::vec2> us;
  std::vector<uint32_t> words;
};

Inputs makeInputs(InputRng& rng, const EnvironmentGpuData& d, size_t n) {
  const uint32_t W = std::max(d.params.width, 1u), H = std::max(d.params.height, 1u);
  const double rot = d.params.rotationRadians;
  Inputs in;
  RecordWriter w{in.words};
  for (size_t i = 0; i < n; ++i) {
    dvec3 dir;
    switch (i % 8) {
      case 0: {
        const dvec3 axes[] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
        dir = axes[rng.index(6)];
        break;
      }
      case 1: {  // near a pole
        double t = rng.logUniform(1e-25, 1e-2), a = rng.uniform(0, 2 * kPi);
        dir = dvec3(t * std::cos(a), rng.chance(0.5) ? 1.0 : -1.0, t * std::sin(a));
        break;
      }
      case 2: {  // near a texel edge in u (the seam included) or in v
        double u = (rng.index(W + 1) + rng.uniform(-1e-7, 1e-7)) / W;
        double v = rng.uniform(0.01, 0.99);
        if (rng.chance(0.5)) v = (1 + rng.index(H - 1) + rng.uniform(-1e-7, 1e-7)) / H;
        dir = oracle::environmentDirection({u - std::floor(u), v}, rot);
        break;
      }
      case 3:  // not unit
        dir = rng.unitVector() * rng.logUniform(1e-3, 1e3);
        break;
      default:
        dir = rng.unitVector();
    }
    glm::vec3 df(dir);
    if (i % 8 != 3) df = unitFloat(dir);
    glm::vec2 u(rng.uniform(), rng.uniform());
    switch (i % 5) {
      case 0: {  // exactly on a float CDF entry, marginal or conditional
        u.y = d.cdf[rng.index(H + 1)];
        uint32_t y = floatSearch(d.cdf.data(), H, u.y);
        u.x = d.cdf[H + 1 + y * (W + 1) + rng.index(W + 1)];
        break;
      }
      case 1: {
        const float edge[] = {0.0f, 1.0f, std::nextafter(1.0f, 0.0f), 1e-30f};
        u = glm::vec2(edge[rng.index(4)], edge[rng.index(4)]);
        break;
      }
      default: break;
    }
    in.dirs.push_back(df);
    in.us.push_back(u);
    w.v3(df);
    w.f(u.x);
    w.f(u.y);
  }
  return in;
}

class ShaderLibEnvironment : public GpuTest {};

TEST_F(ShaderLibEnvironment, MapAgainstTheOracle) {
  const size_t n = size_t(1) << 20;
  InputRng rng(29);
  const EnvironmentMap map = testMap(rng);
  const EnvironmentGpuData d = makeEnvironmentGpuData(map, glm::vec3(1.5f, 1.0f, 0.5f), 4.0f);
  const oracle::Environment ref =
      oracle::Environment::fromMap(map, dvec3(d.params.radiance), d.params.rotationRadians);
  const uint32_t W = d.params.width, H = d.params.height;
  Inputs in = makeInputs(rng, d, n);
  std::vector<uint32_t> out = runUnitKernel(ctx(), "unit_environment", in.words, kInWords,
                                            kOutWords, 0, buffersOf(d));
  ASSERT_EQ(out.size(), n * kOutWords);

  FunctionFigures radiance{"environmentRadiance"}, pdf{"environmentPdf"},
      sampleDir{"sampleEnvironment direction"}, samplePdf{"sampleEnvironment pdf"};
  // Bounds from the figures measured on lavapipe (Mesa llvmpipe), 2x to 4x margin:
  // measured 7.9; shifts below ~1e-4 texel hide in the rounding (one of 1e-4 in v gave 12.6)
  radiance.boundUlps = 16;
  pdf.boundUlps = 4;         // measured 1.0
  sampleDir.boundUlps = 16;  // measured 4.0
  samplePdf.boundUlps = 4;   // measured 0.9
  size_t selfDisagree = 0, selfUnexplained = 0, nonFinite = 0;
  auto pM = [&](uint32_t y) { return double(d.cdf[y + 1]) - double(d.cdf[y]); };
  auto pC = [&](uint32_t x, uint32_t y) {
    const float* row = &d.cdf[H + 1 + y * (W + 1)];
    return double(row[x + 1]) - double(row[x]);
  };
  for (size_t i = 0; i < n; ++i) {
    const uint32_t* o = &out[i * kOutWords];
    const dvec3 dir(in.dirs[i]);
    const glm::vec3 gl(asFloat(o[0]), asFloat(o[1]), asFloat(o[2]));
    const float gpdf = asFloat(o[3]);
    const glm::vec3 gs(asFloat(o[4]), asFloat(o[5]), asFloat(o[6]));
    const float gspdf = asFloat(o[7]), gpdfOfS = asFloat(o[8]);
    for (float f : {gl.x, gl.y, gl.z, gpdf, gs.x, gs.y, gs.z, gspdf, gpdfOfS}) {
      if (!std::isfinite(f)) ++nonFinite;
    }

    // Radiance: continuous, conditioned by the footprint's spread.
    const dvec2 uv = oracle::environmentUv(dir, d.params.rotationRadians);
    {
      const dvec3 l = ref.radiance(dir);
      // The largest texel and the steepest slope in x and y over the 4 x 4 texels around the
      // footprint: at a texel centre line the slope changes, and a rounding-sized step across it
      // reaches the neighbouring cell.
      double fx = uv.x * W - 0.5, fy = uv.y * H - 0.5;
      int64_t x0 = int64_t(std::floor(fx)), y0 = int64_t(std::floor(fy));
      auto at = [&](int64_t x, int64_t y) {
        x = (x % W + W) % W;
        y = std::clamp<int64_t>(y, 0, H - 1);
        return dvec3(map.texels[y * W + x]);
      };
      dvec3 hi(0.0), dx(0.0), dy(0.0);
      for (int64_t y = y0 - 1; y <= y0 + 2; ++y) {
        for (int64_t x = x0 - 1; x <= x0 + 2; ++x) {
          hi = glm::max(hi, at(x, y));
          if (x < x0 + 2) dx = glm::max(dx, glm::abs(at(x + 1, y) - at(x, y)));
          if (y < y0 + 2) dy = glm::max(dy, glm::abs(at(x, y + 1) - at(x, y)));
        }
      }
      for (int c = 0; c < 3; ++c) {
        double s = double(d.params.radiance[c]);
        double scale = s * (hi[c] + W * dx[c] + H * dy[c]);
        if (l[c] > 0.0) radiance.relative(gl[c], l[c]);
        if (scale > 0.0) radiance.ulps(std::abs(gl[c] - l[c]), scale);
        else if (gl[c] != 0.0f) ++radiance.unexplained;
      }
    }

    // pdf(d): piecewise constant, texel choice may flip within rounding of an edge.
    {
      const double p = ref.pdf(dir);
      const uint32_t x = std::min(uint32_t(uv.x * W), W - 1);
      const uint32_t y = std::min(uint32_t(uv.y * H), H - 1);
      const double sinTheta = std::sqrt(dir.x * dir.x + dir.z * dir.z) / glm::length(dir);
      const double rel = std::abs(gpdf - p) / std::max(p, 1e-300);
      const double scale = 1.0 + 1.0 / pM(y) + 1.0 / pC(x, y);
      const bool nearEdge = std::min(edgeDistance(uv.x * W), edgeDistance(uv.y * H)) <=
                                64 * kFloatEps * std::max(W, H) ||
                            std::abs(sinTheta / gpu::ENV_MIN_SIN_THETA - 1.0) < 1e-5;
      // Near an edge the GPU may read a neighbouring texel: take the candidate (x, y or a
      // neighbour) whose density is nearest the GPU's; a neighbour is an explained disagreement.
      bool neighbour = false;
      if (nearEdge && sinTheta >= gpu::ENV_MIN_SIN_THETA) {
        double best = rel;
        for (int64_t yy = int64_t(y) - 1; yy <= int64_t(y) + 1; ++yy) {
          for (int64_t xx = int64_t(x) - 1; xx <= int64_t(x) + 1; ++xx) {
            uint32_t cx = uint32_t((xx + W) % W), cy = uint32_t(std::clamp<int64_t>(yy, 0, H - 1));
            double q = pM(cy) * pC(cx, cy) * W * H / (2 * kPi * kPi * sinTheta);
            double r = std::abs(gpdf - q) / q;
            if (r < best && (cx != x || cy != y)) {
              best = r;
              neighbour = true;
            }
          }
        }
      }
      if (nearEdge && (neighbour || (p == 0.0) != (gpdf == 0.0))) {
        ++pdf.disagreements;  // read the neighbouring texel (or the other side of the pole cut-off)
      } else {
        if (p > 0.0) pdf.relative(gpdf, p);
        pdf.ulps(rel, scale);
        if ((p == 0.0) != (gpdf == 0.0)) ++pdf.unexplained;
      }
    }

    // sample(u): the GPU's texel is predicted by the float search; the double inversion's may
    // differ only when u is within rounding of the CDF entry between them.
    {
      const glm::vec2 u = in.us[i];
      const oracle::EnvironmentSample s = ref.sample(dvec2(u));
      const uint32_t yf = floatSearch(d.cdf.data(), H, u.y);
      const uint32_t xf = floatSearch(&d.cdf[H + 1 + yf * (W + 1)], W, u.x);
      bool sameTexel = yf == s.texel.y && xf == s.texel.x;
      if (!sameTexel) {
        ++sampleDir.disagreements;
        bool explained;
        if (yf != s.texel.y) {
          explained = std::max(yf, s.texel.y) - std::min(yf, s.texel.y) == 1 &&
                      std::abs(u.y - d.cdf[std::max(yf, s.texel.y)]) <= kFloatEps;
        } else {
          const float* row = &d.cdf[H + 1 + yf * (W + 1)];
          explained = std::max(xf, s.texel.x) - std::min(xf, s.texel.x) == 1 &&
                      std::abs(u.x - row[std::max(xf, s.texel.x)]) <= kFloatEps;
        }
        if (!explained && ++sampleDir.unexplained <= 5) {
          ADD_FAILURE() << "sample u (" << u.x << ", " << u.y << "): gpu texel " << xf << ","
                        << yf << " oracle " << s.texel.x << "," << s.texel.y;
        }
      } else {
        const double sinTheta = std::sin(kPi * std::min(s.uv.y, 1.0 - s.uv.y));
        const double cosTheta = std::cos(kPi * s.uv.y);
        const double a = 1.0 + 1.0 / pM(yf), b = 1.0 + 1.0 / pC(xf, yf);
        double err = glm::length(dvec3(gs) - s.direction);
        sampleDir.relative(err + 1.0, 1.0);  // |error| of a unit vector
        sampleDir.ulps(err, 1.0 + 2 * kPi * sinTheta * b / W + kPi * a / H);
        if (s.pdf > 0.0 && gspdf > 0.0) {
          double rel = std::abs(gspdf - s.pdf) / s.pdf;
          samplePdf.relative(gspdf, s.pdf);
          samplePdf.ulps(rel, a + b - 1.0 + kPi * std::abs(cosTheta / sinTheta) * a / H);
        } else if ((s.pdf > 0.0) != (gspdf > 0.0)) {
          // Only at a pole: sin(theta) below ENV_MIN_SIN_THETA on one side.
          ++samplePdf.disagreements;
          if (!(sinTheta < 1e-14) && ++samplePdf.unexplained <= 5) {
            ADD_FAILURE() << "sample pdf at u (" << u.x << ", " << u.y << "): gpu " << gspdf
                          << " oracle " << s.pdf;
          }
        }
      }
      // On the GPU itself: the sample's pdf equals environmentPdf of its direction, except where
      // the direction lies on a texel edge and reads the neighbour.
      if (gspdf != gpdfOfS && std::abs(gspdf - gpdfOfS) > 1e-4 * gspdf) {
        ++selfDisagree;
        dvec2 back = oracle::environmentUv(dvec3(gs), d.params.rotationRadians);
        double edge = std::min(edgeDistance(back.x * W), edgeDistance(back.y * H));
        if (edge > 64 * kFloatEps * std::max(W, H) && ++selfUnexplained <= 5) {
          ADD_FAILURE() << "gpu sample pdf " << gspdf << " vs its environmentPdf " << gpdfOfS;
        }
      }
    }
  }
  radiance.inputs = pdf.inputs = sampleDir.inputs = samplePdf.inputs = n;
  radiance.note = "256x128 map over 6 decades + sun 1e5, rotation 4 rad; per channel";
  pdf.note = "relative; disagreements: texel edge within 64 eps";
  sampleDir.note = "absolute |s_gpu - s_ref|; disagreements: u within 2^-24 of a CDF entry";
  samplePdf.note = "relative; on the GPU " + std::to_string(selfDisagree) +
                   " samples whose environmentPdf(s) reads the neighbouring texel (" +
                   std::to_string(selfUnexplained) + " not on an edge)";
  reportAndCheck(radiance);
  reportAndCheck(pdf);
  reportAndCheck(sampleDir);
  reportAndCheck(samplePdf);
  EXPECT_EQ(nonFinite, 0u);
  EXPECT_EQ(selfUnexplained, 0u);
}

TEST_F(ShaderLibEnvironment, ConstantAndNone) {
  const size_t n = size_t(1) << 20;
  InputRng rng(31);
  const glm::vec3 c(1.0f, 0.5f, 0.25f);
  const EnvironmentGpuData d = makeConstantEnvironmentGpuData(c);
  const oracle::Environment ref = oracle::Environment::constant(dvec3(c));
  Inputs in = makeInputs(rng, makeEnvironmentGpuData(testMap(rng), glm::vec3(1.0f), 0.0f), n);
  std::vector<uint32_t> out = runUnitKernel(ctx(), "unit_environment", in.words, kInWords,
                                            kOutWords, 0, buffersOf(d));
  ASSERT_EQ(out.size(), n * kOutWords);
  FunctionFigures dirs{"sampleEnvironment constant"};
  dirs.boundUlps = 4;  // measured 1.0 (scale 1 + 2 pi: phi = 2 pi u)
  size_t wrong = 0;
  const float quarterPi = float(1.0 / (4.0 * kPi));
  for (size_t i = 0; i < n; ++i) {
    const uint32_t* o = &out[i * kOutWords];
    if (glm::vec3(asFloat(o[0]), asFloat(o[1]), asFloat(o[2])) != c) ++wrong;
    if (asFloat(o[3]) != quarterPi || asFloat(o[7]) != quarterPi || asFloat(o[8]) != quarterPi) {
      ++wrong;
    }
    const dvec3 s = ref.sample(dvec2(in.us[i])).direction;
    double err = glm::length(dvec3(asFloat(o[4]), asFloat(o[5]), asFloat(o[6])) - s);
    dirs.relative(err + 1.0, 1.0);
    dirs.ulps(err, 1.0 + 2 * kPi);
  }
  dirs.inputs = n;
  dirs.note =
      "absolute |s_gpu - s_ref|; radiance and pdf exact: " + std::to_string(wrong) + " wrong";
  reportAndCheck(dirs);
  EXPECT_EQ(wrong, 0u);

  // ENV_NONE: radiance 0, pdf 0, samples of pdf 0 with a unit direction.
  const EnvironmentGpuData none = makeNoEnvironmentGpuData();
  in.words.resize(4096 * kInWords);
  out = runUnitKernel(ctx(), "unit_environment", in.words, kInWords, kOutWords, 0, buffersOf(none));
  ASSERT_EQ(out.size(), 4096 * kOutWords);
  for (size_t i = 0; i < 4096; ++i) {
    const uint32_t* o = &out[i * kOutWords];
    for (int k : {0, 1, 2, 3, 7, 8}) ASSERT_EQ(asFloat(o[k]), 0.0f) << i << " " << k;
    ASSERT_EQ(glm::vec3(asFloat(o[4]), asFloat(o[5]), asFloat(o[6])), glm::vec3(0, 1, 0));
  }
}

}  // namespace
}  // namespace curtain::test
