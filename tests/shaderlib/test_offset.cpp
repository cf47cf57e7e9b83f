// offsetRayOrigin (lib/offset.glsl, pbrt-v4's OffsetRayOrigin) against its specification,
// checked in double (the oracle offsets nothing, so the reference is written here).
//
// The reference: the point r = p + D n, D = dot(|n|, pError) in double. What must hold, per
// component i: the point moves toward n_i, never against it, and at least by |D n_i| less the
// float rounding of D n_i (gamma(4): three products and two sums for D, one product for D n_i),
// so that the error box of p lies behind the new origin; it moves by no more than 2 ulps of the
// result past r (one for the rounding of p + D n_i, one for the step away that undoes it), beyond
// that same rounding of D n_i. A component with n_i = 0 or pError = 0 does not move at all (an
// exact point on an axis-aligned plane stays on it); where |D n_i| < 2^-100, below float's normal
// range once multiplied out, only the direction is required. Any violation is a disagreement and
// fails.
// Outputs must be finite for |p| <= 1e30. Inputs: magnitudes from 1e-30 to 1e30, zero and -0,
// error bounds from 0 to 1e-3 of the coordinate (plus an absolute part), axis-aligned normals
// and normals with tiny components.
#include <gtest/gtest.h>

#include <limits>

#include "gpu/gpu_fixture.h"
#include "unit_inputs.h"
#include "unit_kernel.h"

namespace curtain::test {
namespace {

float pickCoordinate(InputRng& rng) {
  float sign = rng.chance(0.5) ? 1.0f : -1.0f;
  switch (rng.index(6)) {
    case 0: return rng.chance(0.5) ? 0.0f : -0.0f;
    case 1: return sign * float(rng.logUniform(1e-30, 1e-3));
    case 2: return sign * float(rng.logUniform(1e3, 1e30));
    default: return sign * float(rng.logUniform(1e-3, 1e3));
  }
}

// Spacing of floats at |x| (the one above), never below the smallest normal's: a device may
// flush denormals, so a step from zero goes to the smallest normal float (lib/offset.glsl).
double spacing(double x) {
  float f = float(std::abs(x));
  double s = double(std::nextafter(f, INFINITY)) - f;
  return std::max(s, double(std::numeric_limits<float>::min()));
}

class ShaderLibOffset : public GpuTest {};

TEST_F(ShaderLibOffset, MovesPastTheErrorBoundAlongTheNormal) {
  const size_t n = size_t(1) << 20;
  InputRng rng(55);
  std::vector<glm::vec3> ps, es, ns;
  std::vector<uint32_t> in;
  RecordWriter w{in};
  for (size_t i = 0; i < n; ++i) {
    glm::vec3 p(pickCoordinate(rng), pickCoordinate(rng), pickCoordinate(rng));
    glm::dvec3 nd = rng.unitVector();
    if (i % 5 == 0) {
      nd = glm::dvec3(0.0);
      nd[rng.index(3)] = rng.chance(0.5) ? 1.0 : -1.0;
    } else if (i % 5 == 1) {
      nd[rng.index(3)] *= rng.logUniform(1e-9, 1e-2);  // a tiny component
    }
    glm::vec3 nf = unitFloat(nd);
    glm::vec3 e(0.0f);
    if (i % 7 != 0) {  // every seventh point is exact
      double absolute = rng.chance(0.5) ? 0.0 : rng.logUniform(1e-30, 1e-3);
      for (int a = 0; a < 3; ++a) {
        e[a] = float(rng.logUniform(1e-8, 1e-3) * std::abs(p[a]) + absolute);
      }
    }
    ps.push_back(p);
    es.push_back(e);
    ns.push_back(nf);
    w.v3(p); w.v3(e); w.v3(nf); w.pad(12);
  }
  std::vector<uint32_t> out = runUnitKernel(ctx(), "unit_offset", in, 12, 4);
  ASSERT_EQ(out.size(), n * 4);
  FunctionFigures fig{"offsetRayOrigin"};
  fig.boundUlps = 2;
  const double g4 = 4 * kFloatEps / (1 - 4 * kFloatEps);
  double minCover = INFINITY;  // smallest move along n_i over |D n_i|
  // Below 2^-100 the products D n_i (|n_i| down to 1e-9) leave float's normal range, so their
  // rounding is no longer relative: such components are held to the direction alone.
  const double kUnderflow = std::ldexp(1.0, -100);
  size_t underflows = 0;
  for (size_t i = 0; i < n; ++i) {
    glm::dvec3 p(ps[i]), e(es[i]), nn(ns[i]);
    glm::vec3 q(asFloat(out[4 * i]), asFloat(out[4 * i + 1]), asFloat(out[4 * i + 2]));
    double d = glm::dot(glm::abs(nn), e);
    bool bad = false;
    for (int a = 0; a < 3; ++a) {
      if (!std::isfinite(q[a])) {
        bad = true;
        continue;
      }
      double want = d * nn[a];
      double moved = double(q[a]) - p[a];
      if (want == 0.0) {
        if (moved != 0.0) bad = true;  // must stay exactly where it was
        continue;
      }
      if (moved * want < 0.0) bad = true;  // against the normal
      if (std::abs(want) < kUnderflow) {
        ++underflows;  // D n_i itself underflows in float: only the direction is specified
        continue;
      }
      minCover = std::min(minCover, std::abs(moved) / std::abs(want));
      if (std::abs(moved) < std::abs(want) * (1 - g4)) bad = true;  // error box not passed
      double past = std::max(0.0, std::abs(moved - want) - g4 * std::abs(want));
      fig.ulps(past, std::max(spacing(q[a]), spacing(p[a] + want)) / kFloatEps);
      fig.relative(q[a], p[a] + want);
    }
    if (bad) {
      ++fig.disagreements;
      if (++fig.unexplained <= 5) {
        ADD_FAILURE() << "p (" << p.x << " " << p.y << " " << p.z << ") pError (" << e.x << " "
                      << e.y << " " << e.z << ") n (" << nn.x << " " << nn.y << " " << nn.z
                      << ") -> (" << q.x << " " << q.y << " " << q.z << ")";
      }
    }
  }
  fig.inputs = n;
  char note[320];
  std::snprintf(note, sizeof note,
                "smallest move along n_i %.7f of D n_i (must be >= 1 - gamma(4)); %zu components "
                "with |D n_i| < 2^-100 held to the direction only; disagreement = moved against n, "
                "short of the bound, off a still axis, or non-finite",
                minCover, underflows);
  fig.note = note;
  reportAndCheck(fig);
}

}  // namespace
}  // namespace curtain::test
