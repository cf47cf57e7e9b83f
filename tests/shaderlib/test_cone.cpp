// intersectCone and coneNormal (lib/intersect.glsl) against the oracle's double-precision versions
// (host/oracle/intersect.h) on the same float inputs: cylinders, truncated and pointed cones, rays
// parallel to the axis and to the surface, through the rims, grazing, and from far away.
//
// Conditioning. Both sides solve a t^2 + 2 b t + c = 0 whose coefficients a float evaluation knows
// to eps, eps L and eps L^2 (L = |org - base| + height + the larger radius): the polynomial at the
// root is then known to eps (1 + k^2) (t + L)^2 (k = the radius slope dr/dh, which scales every
// coefficient) and the root moves by that over its slope 2 sqrt(b^2 - a c). So t is judged in units
// of eps ((t + L) + (1 + k^2) (t + L)^2 / sqrt(disc)), bound 64 (~30 operations). A
// disagreement is explained when the double discriminant is within rounding of 0 (tangent rays),
// or a root's axial coordinate is within that many units of a rim, or a root of 0 or tMax. The
// normal's radial part is known to eps |p - base| and divided by the radius r(h): units of
// eps (1 + |p - base| / r(h)), bound 64.
#include <gtest/gtest.h>

#include "gpu/gpu_fixture.h"
#include "oracle/intersect.h"
#include "unit_inputs.h"
#include "unit_kernel.h"

namespace curtain::test {
namespace {

struct ConeCase {
  glm::vec3 o, d, base;
  float r0;
  glm::vec3 apex;
  float r1, tMax;
};

ConeCase makeCone(InputRng& rng) {
  ConeCase k{};
  k.tMax = INFINITY;
  double s = rng.logUniform(1e-3, 1e3);
  glm::dvec3 base = rng.chance(0.3) ? rng.unitVector() * rng.logUniform(1.0, 1e4) : rng.inBox(s);
  glm::dvec3 axis = rng.chance(0.2) ? glm::dvec3(0, 1, 0) : rng.unitVector();
  double h = s * rng.logUniform(0.1, 10.0);
  double r0 = s * rng.logUniform(0.05, 2.0), r1 = r0;
  int shape = int(rng.index(3));  // cylinder, truncated, pointed
  if (shape == 1) r1 = s * rng.logUniform(0.05, 2.0);
  if (shape == 2) r1 = 0.0;
  if (rng.chance(0.5)) std::swap(r0, r1);
  k.base = toFloat(base);
  k.apex = toFloat(base + h * axis);
  k.r0 = float(r0);
  k.r1 = float(r1);
  return k;
}

// A point on the (float) cone's surface at axial fraction u and angle phi, in double.
glm::dvec3 surfacePoint(const ConeCase& k, double u, double phi, glm::dvec3* outward = nullptr) {
  glm::dvec3 b = toDouble(k.base), ax = toDouble(k.apex) - b;
  double h = glm::length(ax);
  glm::dvec3 a = ax / h;
  glm::dvec3 e1 = glm::normalize(glm::cross(a, std::abs(a.x) < 0.9 ? glm::dvec3(1, 0, 0)
                                                                   : glm::dvec3(0, 1, 0)));
  glm::dvec3 e2 = glm::cross(a, e1);
  glm::dvec3 radial = std::cos(phi) * e1 + std::sin(phi) * e2;
  double r = k.r0 + u * (k.r1 - k.r0);
  if (outward) *outward = radial;
  return b + u * h * a + r * radial;
}

ConeCase makeCase(InputRng& rng, int kind) {
  ConeCase k = makeCone(rng);
  glm::dvec3 b = toDouble(k.base), ax = toDouble(k.apex) - b;
  double L = glm::length(ax) + std::max(k.r0, k.r1);
  glm::dvec3 out;
  double u = rng.uniform(-0.2, 1.2);
  if (kind == 2) u = rng.chance(0.5) ? 0.0 : 1.0;  // at a rim
  glm::dvec3 target = surfacePoint(k, u, rng.uniform(0, 2 * M_PI), &out);
  glm::dvec3 dir;
  switch (kind) {
    case 1:  // parallel to the axis (a cylinder's linear case)
      dir = glm::normalize(ax) * (rng.chance(0.5) ? 1.0 : -1.0);
      break;
    case 3: {  // grazing: along the tangent plane, tilted by 1e-8 .. 1e-2
      glm::dvec3 tangent = glm::normalize(glm::cross(out, ax));
      dir = glm::normalize(tangent + rng.logUniform(1e-8, 1e-2) * (rng.chance(0.5) ? 1.0 : -1.0) * out);
      break;
    }
    case 4: {  // parallel to a surface line of a cone (qa = 0)
      glm::dvec3 other = surfacePoint(k, u + 0.5, std::atan2(0, 1)) ;
      dir = glm::normalize(surfacePoint(k, 1.0, 0.0) - surfacePoint(k, 0.0, 0.0));
      (void)other;
      target = surfacePoint(k, rng.uniform(), 0.0) + L * 0.01 * rng.unitVector();
      break;
    }
    case 5: {  // origin on the surface
      k.o = toFloat(target);
      k.d = unitFloat(rng.unitVector());
      return k;
    }
    default:
      dir = -rng.unitVector();
      break;
  }
  double dist = L * rng.logUniform(0.05, kind == 6 ? 1e4 : 100.0);
  k.o = toFloat(target - dist * dir);
  k.d = unitFloat(target - toDouble(k.o));
  return k;
}

class ShaderLibCone : public GpuTest {};

TEST_F(ShaderLibCone, IntersectAgreesWithDoubleReference) {
  const size_t n = size_t(1) << 20;
  InputRng rng(4242);
  const int kinds[] = {0, 0, 0, 1, 2, 3, 3, 4, 5, 6};
  std::vector<ConeCase> cases;
  std::vector<uint32_t> in;
  in.reserve(n * 16);
  RecordWriter w{in};
  for (size_t i = 0; i < n; ++i) {
    cases.push_back(makeCase(rng, kinds[i % 10]));
    const ConeCase& k = cases.back();
    w.v3(k.o); w.v3(k.d); w.v3(k.base); w.f(k.r0); w.v3(k.apex); w.f(k.r1); w.f(k.tMax); w.pad(16);
  }
  std::vector<uint32_t> out = runUnitKernel(ctx(), "unit_cone", in, 16, 4, 0);
  ASSERT_EQ(out.size(), n * 4);
  FunctionFigures fig{"intersectCone t"};
  fig.boundUlps = 64;
  size_t hits = 0;
  for (size_t i = 0; i < n; ++i) {
    const ConeCase& k = cases[i];
    glm::dvec3 o = toDouble(k.o), d = toDouble(k.d), base = toDouble(k.base), apex = toDouble(k.apex);
    auto ref = oracle::intersectCone({o, d}, base, k.r0, apex, k.r1, 0.0, double(k.tMax));
    bool gpuHit = out[4 * i] != 0;
    double gt = asFloat(out[4 * i + 1]);
    // The reference quadratic, as the oracle sets it up.
    double height = glm::length(apex - base);
    glm::dvec3 axis = (apex - base) / height;
    double slope = (double(k.r1) - k.r0) / height;
    glm::dvec3 wv = o - base;
    double h0 = glm::dot(wv, axis), hd = glm::dot(d, axis);
    glm::dvec3 q0 = wv - h0 * axis, qd = d - hd * axis;
    double rr0 = k.r0 + slope * h0, rd = slope * hd;
    double a = glm::dot(qd, qd) - rd * rd, b = glm::dot(q0, qd) - rr0 * rd,
           c = glm::dot(q0, q0) - rr0 * rr0;
    double disc = b * b - a * c;
    double L = glm::length(wv) + height + std::max(k.r0, k.r1);
    auto scale = [&](double t) {
      double tl = std::abs(t) + L;
      return tl + (1.0 + slope * slope) * tl * tl / std::max(std::sqrt(std::max(disc, 0.0)), 1e-300);
    };
    if (ref) ++hits;
    if (gpuHit && ref) {
      // Which reference root did the GPU find? The nearer of the two (in double).
      double other = *ref;
      if (disc >= 0.0) {
        double q = -(b + std::copysign(std::sqrt(disc), b));
        for (double t : {q / a, c / q}) {
          if (std::isfinite(t) && std::abs(t - *ref) > std::abs(other - *ref)) other = t;
        }
      }
      if (std::abs(gt - *ref) <= std::abs(gt - other)) {
        double kT = scale(*ref);
        if (*ref > 1e-3 * kT) fig.relative(gt, *ref);
        fig.ulps(std::abs(gt - *ref), kT);
        continue;
      }
      // The other root: a different decision, explained below only if it is within rounding
      // (a root at t ~ 0, at tMax or at a rim); if not, it fails as unexplained.
    } else if (gpuHit == bool(ref)) {
      continue;
    }
    ++fig.disagreements;
    // Roots in double (both, unfiltered) and their axial coordinates.
    // The float coefficients carry eps |org - base|^2 in c (|f|^2 - (f.a)^2 cancels) and eps L in b.
    bool explained = std::abs(disc) <= 64 * kFloatEps * (b * b + (std::abs(a) + 1.0) * (1.0 + slope * slope) * L * L) ||
                     std::abs(a) < 1e-6;  // near-linear: the GPU switches formula at 1e-12
    if (disc >= 0.0) {
      double q = -(b + std::copysign(std::sqrt(disc), b));
      for (double t : {q / a, c / q}) {
        if (!std::isfinite(t)) continue;
        double tol = 32 * kFloatEps * scale(t);
        double hh = h0 + t * hd;
        if (std::abs(t) <= tol || std::abs(t - double(k.tMax)) <= tol || std::abs(hh) <= tol ||
            std::abs(hh - height) <= tol) {
          explained = true;
        }
      }
    }
    if (!explained && ++fig.unexplained <= 5) {
      ADD_FAILURE() << "case " << i << " kind " << kinds[i % 10] << ": gpu " << gpuHit << " t "
                    << gt << " ref " << (ref ? *ref : -1.0) << " disc " << disc << " a " << a;
    }
  }
  fig.inputs = n;
  fig.note = std::to_string(hits) + " reference hits";
  reportAndCheck(fig);
}

TEST_F(ShaderLibCone, NormalAgreesWithDoubleReference) {
  const size_t n = size_t(1) << 20;
  InputRng rng(99);
  std::vector<ConeCase> cases;
  std::vector<glm::vec3> points;
  std::vector<uint32_t> in;
  in.reserve(n * 16);
  RecordWriter w{in};
  for (size_t i = 0; i < n; ++i) {
    ConeCase k = makeCone(rng);
    // Near the tip of a pointed cone and at the rims too.
    double u = i % 4 == 0 ? (rng.chance(0.5) ? 0.0 : 1.0) : rng.uniform();
    if (i % 8 == 1) u = (k.r1 == 0.0f ? 1.0 - rng.logUniform(1e-4, 1e-1) : u);
    glm::vec3 p = toFloat(surfacePoint(k, u, rng.uniform(0, 2 * M_PI)));
    cases.push_back(k);
    points.push_back(p);
    w.v3(p); w.v3(glm::vec3(0.0f)); w.v3(k.base); w.f(k.r0); w.v3(k.apex); w.f(k.r1); w.f(0.0f);
    w.pad(16);
  }
  std::vector<uint32_t> out = runUnitKernel(ctx(), "unit_cone", in, 16, 4, 1);
  ASSERT_EQ(out.size(), n * 4);
  FunctionFigures fig{"coneNormal"};
  fig.boundUlps = 64;
  for (size_t i = 0; i < n; ++i) {
    const ConeCase& k = cases[i];
    glm::dvec3 p = toDouble(points[i]), base = toDouble(k.base), apex = toDouble(k.apex);
    glm::dvec3 ref = oracle::coneNormal(p, base, k.r0, apex, k.r1);
    glm::dvec3 g(asFloat(out[4 * i]), asFloat(out[4 * i + 1]), asFloat(out[4 * i + 2]));
    glm::dvec3 axis = glm::normalize(apex - base);
    glm::dvec3 wv = p - base;
    double radius = glm::length(wv - glm::dot(wv, axis) * axis);
    double err = glm::length(g - ref);
    if (!std::isfinite(err)) err = INFINITY;
    // Unit vectors: relative = absolute; the tip of a pointed cone (radius ~ 0) has no defined
    // radial direction, so the relative figure leaves out points within 1e-3 of the axis.
    if (radius > 1e-3 * glm::length(wv)) fig.relative(err + 1.0, 1.0);
    fig.ulps(err, 1.0 + glm::length(wv) / std::max(radius, 1e-300));
  }
  fig.inputs = n;
  fig.note = "error = |n_gpu - n_ref| (unit vectors)";
  reportAndCheck(fig);
}

}  // namespace
}  // namespace curtain::test
