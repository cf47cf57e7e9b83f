// intersectTriangle (lib/intersect.glsl, Woop, Benthin & Wald 2013) against the oracle's
// double-precision Moller-Trumbore (host/oracle/intersect.h) on the same float inputs.
//
// Figures and bound. A float evaluation of the plane hit is accurate to a few eps of the problem's
// own conditioning: t to eps * R / cos (R = the largest vertex distance from the origin, cos = the
// incidence cosine: the distance to the plane is known to eps * R, and 1/cos stretches it along the
// ray), barycentrics to eps * R^2 / (|N| cos) (|N| = twice the area; the 2D edge functions are
// products of R-sized sheared coordinates). The test divides each error by eps times that scale
// and bounds the result by 64: the kernel does ~20 dependent operations, each contributing at most
// a few units. A hit/miss disagreement is explained when the double barycentric margin, the plane
// distance t or t - tMax lies within 32 such units of zero (the decision is then within rounding);
// any other disagreement fails. Degenerate triangles never reach intersectTriangle in the renderer
// (the BVH builder drops them, host/core/bvh.cpp), so hits on them are reported, not failed here
// (tests/stability checks the whole path).
#include <gtest/gtest.h>

#include "gpu/gpu_fixture.h"
#include "oracle/intersect.h"
#include "unit_inputs.h"
#include "unit_kernel.h"

namespace curtain::test {
namespace {

struct TriCase {
  glm::vec3 o, d, v0, v1, v2;
  float tMax;
  bool degenerate;
};

TriCase makeCase(InputRng& rng, int kind) {
  double s = rng.logUniform(1e-4, 1e4);
  glm::dvec3 c = rng.chance(0.3) ? rng.unitVector() * rng.logUniform(1.0, 1e5) : glm::dvec3(0.0);
  TriCase k{};
  k.tMax = INFINITY;
  k.degenerate = false;
  glm::vec3 v[3];
  for (auto& vi : v) vi = toFloat(c + s * rng.inBox(1.0));
  glm::dvec3 dv0 = toDouble(v[0]), dv1 = toDouble(v[1]), dv2 = toDouble(v[2]);
  glm::dvec3 target;
  glm::dvec3 normal = glm::cross(dv1 - dv0, dv2 - dv0);
  if (glm::length(normal) == 0.0) normal = glm::dvec3(0, 0, 1);
  normal = glm::normalize(normal);
  glm::dvec3 dir;
  switch (kind) {
    case 1:  // exactly at a vertex
      target = toDouble(v[rng.index(3)]);
      dir = -rng.unitVector();
      break;
    case 2: {  // a point of an edge (rounded to float: within an ulp of it)
      int a = int(rng.index(3)), b = (a + 1) % 3;
      target = toDouble(toFloat(toDouble(v[a]) + rng.uniform() * (toDouble(v[b]) - toDouble(v[a]))));
      dir = -rng.unitVector();
      break;
    }
    case 3: {  // grazing: cos from 1e-8 to 1e-2 (1e-7 and below is the stated adversarial range)
      double b1 = rng.uniform(-0.2, 1.2), b2 = rng.uniform(-0.2, 1.2 - b1);
      target = dv0 + b1 * (dv1 - dv0) + b2 * (dv2 - dv0);
      double cosI = rng.logUniform(1e-8, 1e-2);
      dir = glm::normalize(rng.perpendicular(normal) + cosI * normal * (rng.chance(0.5) ? 1.0 : -1.0));
      break;
    }
    case 4: {  // axis-aligned triangle and ray: zero direction components, rays through edges
      int axis = int(rng.index(3));
      glm::dvec3 base(std::round(rng.uniform(-8, 8)), std::round(rng.uniform(-8, 8)),
                      std::round(rng.uniform(-8, 8)));
      glm::dvec3 e1(0.0), e2(0.0);
      e1[(axis + 1) % 3] = std::round(rng.uniform(1, 4));
      e2[(axis + 2) % 3] = std::round(rng.uniform(1, 4));
      v[0] = toFloat(base);
      v[1] = toFloat(base + e1);
      v[2] = toFloat(base + e2);
      // Targets on the lattice of quarter units: vertices, edge points and interior points.
      double u = std::round(rng.uniform(-1, 5)) * 0.25, w = std::round(rng.uniform(-1, 5)) * 0.25;
      target = base + u * e1 + w * e2;
      dir = glm::dvec3(0.0);
      dir[axis] = rng.chance(0.5) ? 1.0 : -1.0;
      if (rng.chance(0.3)) dir[(axis + 1) % 3] = 1.0;  // one zero component only
      dir = glm::normalize(dir);
      break;
    }
    case 5: {  // origin in the plane, or within an ulp of it: t ~ 0
      double b1 = rng.uniform(-0.2, 1.2), b2 = rng.uniform(-0.2, 1.2 - b1);
      glm::dvec3 p = dv0 + b1 * (dv1 - dv0) + b2 * (dv2 - dv0);
      k.o = toFloat(p);
      k.d = unitFloat(rng.unitVector());
      k.v0 = v[0];
      k.v1 = v[1];
      k.v2 = v[2];
      return k;
    }
    case 6: {  // degenerate: zero area, collinear, repeated vertex (exact in float)
      glm::dvec3 base(std::round(rng.uniform(-100, 100)), std::round(rng.uniform(-100, 100)),
                      std::round(rng.uniform(-100, 100)));
      glm::dvec3 step(std::round(rng.uniform(-9, 9)), std::round(rng.uniform(-9, 9)), 1.0);
      int which = int(rng.index(3));
      v[0] = toFloat(base);
      v[1] = toFloat(which == 0 ? base : base + step);
      v[2] = toFloat(which == 2 ? base + step : base + 2.0 * step);
      if (which == 1) v[2] = v[1];
      target = base + rng.uniform(0.0, 2.0) * step;
      dir = -rng.unitVector();
      k.degenerate = true;
      break;
    }
    default: {  // random, about half hitting
      double b1 = rng.uniform(-0.25, 1.25), b2 = rng.uniform(-0.25, 1.25 - b1);
      target = dv0 + b1 * (dv1 - dv0) + b2 * (dv2 - dv0);
      dir = -rng.unitVector();
      break;
    }
  }
  double dist = s * rng.logUniform(0.01, 100.0);
  k.o = toFloat(target - dist * dir);
  k.d = unitFloat(target - toDouble(k.o));
  k.v0 = v[0];
  k.v1 = v[1];
  k.v2 = v[2];
  if (kind == 7) {
    // tMax at the hit, within a few ulps: the open-interval end.
    k.tMax = float(dist) * float(1.0 + rng.uniform(-4e-7, 4e-7));
  }
  return k;
}

class ShaderLibTriangle : public GpuTest {};

TEST_F(ShaderLibTriangle, AgreesWithDoubleReference) {
  const size_t n = size_t(1) << 20;
  InputRng rng(20240801);
  std::vector<TriCase> cases;
  cases.reserve(n);
  const int kinds[] = {0, 0, 0, 0, 1, 2, 2, 3, 3, 4, 4, 5, 6, 7, 0, 2};  // weights by repetition
  for (size_t i = 0; i < n; ++i) cases.push_back(makeCase(rng, kinds[i % 16]));
  std::vector<uint32_t> in;
  in.reserve(n * 16);
  RecordWriter w{in};
  for (const TriCase& k : cases) {
    w.v3(k.o); w.v3(k.d); w.v3(k.v0); w.v3(k.v1); w.v3(k.v2); w.f(k.tMax);
  }
  std::vector<uint32_t> out = runUnitKernel(ctx(), "unit_triangle", in, 16, 4);
  ASSERT_EQ(out.size(), n * 4);

  FunctionFigures tFig{"intersectTriangle t"}, bFig{"intersectTriangle barycentrics"};
  tFig.boundUlps = bFig.boundUlps = 64;
  size_t degenerateHits = 0, hits = 0;
  for (size_t i = 0; i < n; ++i) {
    const TriCase& k = cases[i];
    glm::dvec3 o = toDouble(k.o), d = toDouble(k.d), v0 = toDouble(k.v0), v1 = toDouble(k.v1),
               v2 = toDouble(k.v2);
    glm::dvec2 bary;
    auto ref = oracle::intersectTriangle({o, d}, v0, v1, v2, 0.0, double(k.tMax), &bary);
    bool gpuHit = out[4 * i] != 0;
    float gt = asFloat(out[4 * i + 1]), gb1 = asFloat(out[4 * i + 2]), gb2 = asFloat(out[4 * i + 3]);
    glm::dvec3 nrm = glm::cross(v1 - v0, v2 - v0);
    double area2 = glm::length(nrm);
    double r = std::max({glm::length(v0 - o), glm::length(v1 - o), glm::length(v2 - o)});
    double denom = area2 > 0.0 ? glm::dot(d, nrm) : 0.0;
    double cosI = area2 > 0.0 ? std::abs(denom) / (glm::length(d) * area2) : 0.0;
    double tPlane = denom != 0.0 ? glm::dot(v0 - o, nrm) / denom : INFINITY;
    double kT = (r / std::max(cosI, 1e-300) + std::abs(tPlane)) / glm::length(d);
    double kB = r * r / (std::max(area2, 1e-300) * std::max(cosI, 1e-300));
    if (ref) ++hits;
    if (k.degenerate) {
      if (gpuHit) ++degenerateHits;
      continue;
    }
    if (gpuHit && ref) {
      // Relative error means something only away from t ~ 0 (origins in the plane).
      if (*ref > 1e-3 * kT) tFig.relative(gt, *ref);
      tFig.ulps(std::abs(gt - *ref), kT);
      bFig.ulps(std::max(std::abs(gb1 - bary.x), std::abs(gb2 - bary.y)), kB);
      continue;
    }
    if (gpuHit == bool(ref)) continue;
    ++tFig.disagreements;
    // Within rounding of the decision? (barycentric margin, t = 0, t = tMax)
    glm::dvec3 p = o + tPlane * d;
    double nn = glm::dot(nrm, nrm);
    double b1 = glm::dot(glm::cross(p - v0, v2 - v0), nrm) / nn;
    double b2 = glm::dot(glm::cross(v1 - v0, p - v0), nrm) / nn;
    double margin = std::min({1.0 - b1 - b2, b1, b2});
    bool explained = !(area2 > 0.0) || denom == 0.0 || std::abs(margin) <= 32 * kFloatEps * kB ||
                     std::abs(tPlane) <= 32 * kFloatEps * kT ||
                     std::abs(tPlane - double(k.tMax)) <= 32 * kFloatEps * (kT + double(k.tMax));
    if (!explained) {
      ++tFig.unexplained;
      if (tFig.unexplained <= 5) {
        ADD_FAILURE() << "case " << i << " kind " << kinds[i % 16] << ": gpu " << gpuHit
                      << " ref " << bool(ref) << " margin " << margin << " tol "
                      << 32 * kFloatEps * kB << " t " << tPlane;
      }
    }
  }
  tFig.inputs = bFig.inputs = n;
  char note[160];
  std::snprintf(note, sizeof note, "%zu reference hits; %zu hits on degenerate triangles "
                "(the BVH drops those)", hits, degenerateHits);
  tFig.note = note;
  bFig.worstRelative = NAN;
  bFig.note = "absolute error (barycentrics are scale-free)";
  reportAndCheck(tFig);
  reportAndCheck(bFig);
}

}  // namespace
}  // namespace curtain::test
