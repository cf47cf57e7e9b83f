// intersectSphere (lib/intersect.glsl, Haines et al., Ray Tracing Gems ch. 7) against the
// oracle's double-precision version (host/oracle/intersect.h) on the same float inputs.
//
// Conditioning of t in float, with f = org - center, b = dot(f, d), disc = r^2 - |f - b d|^2 and
// q = b + sign(b) sqrt(disc) (all from the double reference): |f| + r (rounding of the inputs'
// difference and of the root itself), r (|f| + r) / sqrt(disc) (the perpendicular distance is
// known to eps |f|, and a root moves by d(disc) / (2 sqrt(disc)): grazing rays), and
// (|f|^2 + r^2) / |q| (c = |f|^2 - r^2 cancels when the origin is near the surface; the near root
// c / q inherits it). The error divided by eps times that sum is bounded by 64, as for triangles
// (~15 operations). A hit/miss disagreement is explained when disc, c or a root minus 0 or tMax is
// within 32 such units of zero; otherwise it fails.
#include <gtest/gtest.h>

#include "gpu/gpu_fixture.h"
#include "oracle/intersect.h"
#include "unit_inputs.h"
#include "unit_kernel.h"

namespace curtain::test {
namespace {

struct SphereCase {
  glm::vec3 o, d, c;
  float r, tMax;
};

SphereCase makeCase(InputRng& rng, int kind) {
  SphereCase k{};
  k.tMax = INFINITY;
  double r = rng.logUniform(1e-4, 1e4);
  glm::dvec3 c = rng.chance(0.3) ? rng.unitVector() * rng.logUniform(1.0, 1e5) : rng.inBox(r);
  double dist = r * rng.logUniform(1.01, 1e3);  // origin distance from the centre
  double offset = r * rng.uniform(0.0, 1.3);   // closest approach of the ray to the centre
  switch (kind) {
    case 1:  // grazing: closest approach r (1 +- 1e-8 .. 1e-2)
      offset = r * (1.0 + (rng.chance(0.5) ? 1 : -1) * rng.logUniform(1e-8, 1e-2));
      break;
    case 2:  // far, tiny sphere: cancellation in the textbook discriminant
      r = rng.logUniform(1e-4, 1e-2);
      dist = rng.logUniform(1e2, 1e5);
      offset = r * rng.uniform(0.0, 1.1);
      break;
    case 3: {  // huge sphere as a ground plane, origin 1e-3 .. 10 above it
      r = rng.logUniform(1e4, 1e6);
      c = glm::dvec3(rng.uniform(-10, 10), -r, rng.uniform(-10, 10));
      glm::dvec3 o(rng.uniform(-100, 100), rng.logUniform(1e-3, 10.0), rng.uniform(-100, 100));
      glm::dvec3 d = rng.unitVector();
      if (d.y > 0 && rng.chance(0.8)) d.y = -d.y;
      k.o = toFloat(o);
      k.d = unitFloat(d);
      k.c = toFloat(c);
      k.r = float(r);
      return k;
    }
    case 4: {  // origin on the sphere (rounded to float), any direction
      glm::dvec3 n = rng.unitVector();
      k.o = toFloat(c + r * n);
      k.d = unitFloat(rng.unitVector());
      k.c = toFloat(c);
      k.r = float(r);
      return k;
    }
    case 5:  // origin inside
      dist = r * rng.uniform(0.0, 0.999);
      offset = dist * rng.uniform();
      break;
    default:
      break;
  }
  glm::dvec3 towards = rng.unitVector();
  glm::dvec3 side = rng.perpendicular(towards);
  glm::dvec3 o = c - dist * towards;
  glm::dvec3 aim = c + std::min(offset, 1e30) * side;
  k.o = toFloat(o);
  k.d = unitFloat(aim - o);
  if (kind == 5) k.d = unitFloat(rng.unitVector());
  k.c = toFloat(c);
  k.r = float(r);
  if (kind == 6) {
    auto t = oracle::intersectSphere({toDouble(k.o), toDouble(k.d)}, toDouble(k.c), k.r, 0, 1e300);
    if (t) k.tMax = float(*t * (1.0 + rng.uniform(-4e-7, 4e-7)));
  }
  return k;
}

class ShaderLibSphere : public GpuTest {};

TEST_F(ShaderLibSphere, AgreesWithDoubleReference) {
  const size_t n = size_t(1) << 20;
  InputRng rng(777);
  const int kinds[] = {0, 0, 0, 1, 1, 2, 2, 3, 3, 4, 5, 6};
  std::vector<SphereCase> cases;
  std::vector<uint32_t> in;
  in.reserve(n * 12);
  RecordWriter w{in};
  for (size_t i = 0; i < n; ++i) {
    cases.push_back(makeCase(rng, kinds[i % 12]));
    const SphereCase& k = cases.back();
    w.v3(k.o); w.v3(k.d); w.v3(k.c); w.f(k.r); w.f(k.tMax); w.pad(12);
  }
  std::vector<uint32_t> out = runUnitKernel(ctx(), "unit_sphere", in, 12, 2);
  ASSERT_EQ(out.size(), n * 2);
  FunctionFigures fig{"intersectSphere t"};
  fig.boundUlps = 64;
  size_t hits = 0;
  for (size_t i = 0; i < n; ++i) {
    const SphereCase& k = cases[i];
    glm::dvec3 o = toDouble(k.o), d = toDouble(k.d), c = toDouble(k.c);
    double r = k.r;
    auto ref = oracle::intersectSphere({o, d}, c, r, 0.0, double(k.tMax));
    bool gpuHit = out[2 * i] != 0;
    double gt = asFloat(out[2 * i + 1]);
    glm::dvec3 f = o - c;
    double a = glm::dot(d, d), b = glm::dot(f, d) / a;
    glm::dvec3 perp = f - b * d;
    double disc = r * r - glm::dot(perp, perp);
    double cc = glm::dot(f, f) - r * r;
    double sq = std::sqrt(std::max(disc, 0.0));
    double fl = glm::length(f);
    double kT = fl + r + r * (fl + r) / std::max(sq, 1e-300) +
                (fl * fl + r * r) / std::max(std::abs(b) + sq, 1e-300);
    if (ref) ++hits;
    double t0 = -b - sq, t1 = -b + sq;
    double tol = 32 * kFloatEps * kT;
    auto nearEnd = [&](double t) {
      return std::abs(t) <= tol || std::abs(t - double(k.tMax)) <= tol + 32 * kFloatEps * k.tMax;
    };
    if (gpuHit && ref && std::abs(gt - *ref) > tol && nearEnd(t0)) {
      // The other root: the near one is within rounding of t = 0 (origin on the surface), so
      // either side of that decision is right. A root choice, counted as a disagreement.
      ++fig.disagreements;
      double other = std::abs(*ref - t0) < std::abs(*ref - t1) ? t1 : t0;
      if (std::abs(gt - other) > tol && ++fig.unexplained <= 5) {
        ADD_FAILURE() << "case " << i << ": gpu t " << gt << " matches neither root";
      }
      continue;
    }
    if (gpuHit && ref) {
      if (std::abs(gt - *ref) / (kFloatEps * kT) > 64 && ++fig.unexplained <= 5) {
        ADD_FAILURE() << "case " << i << " kind " << kinds[i % 12] << " gpu t " << gt << " ref "
                      << *ref << " roots " << t0 << " " << t1 << " |f| " << fl << " r " << r
                      << " kT " << kT;
      }
      if (*ref > 1e-3 * kT) fig.relative(gt, *ref);
      fig.ulps(std::abs(gt - *ref), kT);
      continue;
    }
    if (gpuHit == bool(ref)) continue;
    ++fig.disagreements;
    bool explained = std::abs(disc) <= 32 * kFloatEps * r * (fl + r) * 4 ||
                     std::abs(cc) <= 32 * kFloatEps * (fl * fl + r * r) || nearEnd(t0) ||
                     nearEnd(t1);
    if (!explained && ++fig.unexplained <= 5) {
      ADD_FAILURE() << "case " << i << " kind " << kinds[i % 12] << ": gpu " << gpuHit << " t "
                    << gt << " ref " << bool(ref) << " disc " << disc << " c " << cc;
    }
  }
  fig.inputs = n;
  fig.note = std::to_string(hits) + " reference hits";
  reportAndCheck(fig);
}

}  // namespace
}  // namespace curtain::test
