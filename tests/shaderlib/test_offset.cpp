// offsetRayOrigin (lib/offset.glsl, Wachter & Binder, Ray Tracing Gems ch. 6) against its
// specification, checked in double (the oracle offsets nothing, so the reference is written here).
//
// What must hold, per component i: away from the origin (|p_i| >= 1/32) the point moves by exactly
// int(256 n_i) ulps of p_i (a bit-exact integer step, error 0); near the origin by n_i / 65536 in
// float (one rounding: <= 0.5 ulp of the result). The bound is 1 ulp. Every move is toward n (never
// against it) and dot(q - p, n) > 0: the new origin is strictly on the normal's side of the
// tangent plane; any violation is a disagreement and fails. Outputs must be finite for |p| <= 1e30.
// Inputs: magnitudes from 1e-30 to 1e30, zero and -0, both sides of the 1/32 switch, axis-aligned
// normals and normals with tiny components.
#include <gtest/gtest.h>

#include "gpu/gpu_fixture.h"
#include "unit_inputs.h"
#include "unit_kernel.h"

namespace curtain::test {
namespace {

float pickCoordinate(InputRng& rng) {
  float sign = rng.chance(0.5) ? 1.0f : -1.0f;
  switch (rng.index(8)) {
    case 0: return rng.chance(0.5) ? 0.0f : -0.0f;
    case 1: return sign * std::nextafter(1.0f / 32.0f, rng.chance(0.5) ? 0.0f : 1.0f);
    case 2: return sign * (1.0f / 32.0f);
    case 3: return sign * float(rng.logUniform(1e-30, 1e-3));
    case 4: return sign * float(rng.logUniform(1e3, 1e30));
    default: return sign * float(rng.logUniform(1e-3, 1e3));
  }
}

class ShaderLibOffset : public GpuTest {};

TEST_F(ShaderLibOffset, MovesToTheNormalSideByTheStatedUlps) {
  const size_t n = size_t(1) << 20;
  InputRng rng(55);
  std::vector<glm::vec3> ps, ns;
  std::vector<uint32_t> in;
  RecordWriter w{in};
  for (size_t i = 0; i < n; ++i) {
    glm::vec3 p(pickCoordinate(rng), pickCoordinate(rng), pickCoordinate(rng));
    glm::dvec3 nd = rng.unitVector();
    if (i % 5 == 0) {
      nd = glm::dvec3(0.0);
      nd[rng.index(3)] = rng.chance(0.5) ? 1.0 : -1.0;
    } else if (i % 5 == 1) {
      nd[rng.index(3)] *= rng.logUniform(1e-9, 1e-2);  // a tiny component: int(256 n_i) = 0
    }
    glm::vec3 nf = unitFloat(nd);
    ps.push_back(p);
    ns.push_back(nf);
    w.v3(p); w.v3(nf); w.pad(8);
  }
  std::vector<uint32_t> out = runUnitKernel(ctx(), "unit_offset", in, 8, 4);
  ASSERT_EQ(out.size(), n * 4);
  FunctionFigures fig{"offsetRayOrigin"};
  fig.boundUlps = 1;
  // Smallest dot(q - p, n) over its design value along n's dominant axis k alone, n_k^2 times
  // 256 ulps of p_k (or 1/65536 near the origin): >= 0.5 (1 - 1/(256 |n_k|)) > 0.49 by
  // construction (int() truncates; a step toward zero from a power of two meets ulps half as
  // large; the other axes only add).
  double minLift = INFINITY;
  for (size_t i = 0; i < n; ++i) {
    glm::vec3 p = ps[i], nn = ns[i];
    glm::vec3 q(asFloat(out[4 * i]), asFloat(out[4 * i + 1]), asFloat(out[4 * i + 2]));
    bool bad = false;
    for (int a = 0; a < 3; ++a) {
      if (!std::isfinite(q[a])) {
        bad = true;
        continue;
      }
      double moved = double(q[a]) - double(p[a]);
      if (moved != 0.0 && (moved > 0.0) != (nn[a] > 0.0)) bad = true;  // against the normal
      double ulp = std::nextafter(std::abs(q[a]), INFINITY) - std::abs(q[a]);
      if (std::abs(p[a]) < 1.0f / 32.0f) {
        double want = double(p[a]) + double(nn[a]) * (1.0 / 65536.0);
        fig.ulps(std::abs(double(q[a]) - want), ulp / kFloatEps);
      } else {
        int32_t steps = int32_t(256.0f * nn[a]);
        int32_t got = std::bit_cast<int32_t>(q[a]) - std::bit_cast<int32_t>(p[a]);
        if (p[a] < 0.0f) got = -got;
        fig.ulps(std::abs(double(got - steps)), 1.0 / kFloatEps);  // in whole ulps
      }
    }
    double lift = glm::dot(glm::dvec3(q) - glm::dvec3(p), glm::dvec3(nn));
    if (!(lift > 0.0)) bad = true;
    int kd = std::abs(nn.x) >= std::abs(nn.y) ? (std::abs(nn.x) >= std::abs(nn.z) ? 0 : 2)
                                              : (std::abs(nn.y) >= std::abs(nn.z) ? 1 : 2);
    double step = std::abs(p[kd]) < 1.0f / 32.0f
                      ? 1.0 / 65536.0
                      : 256.0 * (double(std::nextafter(std::abs(p[kd]), INFINITY)) - std::abs(p[kd]));
    step *= double(nn[kd]) * nn[kd];
    if (std::isfinite(lift)) minLift = std::min(minLift, lift / step);
    if (bad) {
      ++fig.disagreements;
      if (++fig.unexplained <= 5) {
        ADD_FAILURE() << "p (" << p.x << " " << p.y << " " << p.z << ") n (" << nn.x << " "
                      << nn.y << " " << nn.z << ") -> (" << q.x << " " << q.y << " " << q.z << ")";
      }
    }
  }
  fig.inputs = n;
  char note[200];
  std::snprintf(note, sizeof note, "smallest lift along n %.3f of its design value; "
                "disagreement = moved against n, not off the plane, or non-finite", minLift);
  fig.note = note;
  EXPECT_GE(minLift, 0.49);
  reportAndCheck(fig);
}

}  // namespace
}  // namespace curtain::test
