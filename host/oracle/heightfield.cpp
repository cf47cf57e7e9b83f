#include "heightfield.h"

#include <algorithm>
#include <cmath>

namespace curtain::oracle {

WorldHeightfield makeWorldHeightfield(const HeightfieldDesc& d) {
  WorldHeightfield f;
  f.width = d.width;
  f.height = d.height;
  f.origin = glm::dvec3(d.origin);
  f.cellSize = glm::dvec2(double(d.extent.x) / (d.width - 1), double(d.extent.y) / (d.height - 1));
  f.material = d.material;
  f.y.resize(d.heights.size());
  for (size_t i = 0; i < d.heights.size(); ++i) {
    f.y[i] = double(d.origin.y) + double(d.heightScale) * double(d.heights[i]);
  }
  auto [mn, mx] = std::minmax_element(f.y.begin(), f.y.end());
  f.yMin = *mn;
  f.yMax = *mx;
  return f;
}

namespace {

struct Patch {
  double a, b, c, e;  // y = a + b u + c v + e u v
};

Patch cellPatch(const WorldHeightfield& f, glm::ivec2 cell) {
  const double h00 = f.at(cell.x, cell.y), h10 = f.at(cell.x + 1, cell.y);
  const double h01 = f.at(cell.x, cell.y + 1), h11 = f.at(cell.x + 1, cell.y + 1);
  return {h00, h10 - h00, h01 - h00, h00 - h10 - h01 + h11};
}

// [lo, hi] of t where a + b t lies in [0, 1]; false when empty.
bool unitInterval(double a, double b, double& lo, double& hi) {
  if (b == 0.0) {
    lo = -INFINITY;
    hi = INFINITY;
    return a >= 0.0 && a <= 1.0;
  }
  double t0 = -a / b, t1 = (1.0 - a) / b;
  lo = std::min(t0, t1);
  hi = std::max(t0, t1);
  return true;
}

}  // namespace

std::optional<HeightfieldHit> intersectHeightfield(const Ray& ray, const WorldHeightfield& f,
                                                   double tMin, double tMax) {
  const glm::dvec3 o = ray.origin, d = ray.direction;
  // Cells are visited brute force; the whole field's box only spares rays that cannot hit it.
  const glm::dvec3 lo(f.origin.x, f.yMin, f.origin.z);
  const glm::dvec3 hi(f.origin.x + f.cellSize.x * (f.width - 1), f.yMax,
                      f.origin.z + f.cellSize.y * (f.height - 1));
  double tNear = tMin, tFar = tMax;
  for (int k = 0; k < 3; ++k) {
    if (d[k] == 0.0) {
      if (o[k] < lo[k] || o[k] > hi[k]) return std::nullopt;
      continue;
    }
    double t0 = (lo[k] - o[k]) / d[k], t1 = (hi[k] - o[k]) / d[k];
    tNear = std::max(tNear, std::min(t0, t1) * (1.0 - 1e-12) - 1e-12);
    tFar = std::min(tFar, std::max(t0, t1) * (1.0 + 1e-12) + 1e-12);
  }
  if (tNear > tFar) return std::nullopt;

  std::optional<HeightfieldHit> best;
  double tBest = tMax;
  for (uint32_t j = 0; j + 1 < f.height; ++j) {
    const double zj = f.origin.z + f.cellSize.y * j;
    const double av = (o.z - zj) / f.cellSize.y, bv = d.z / f.cellSize.y;
    double vLo, vHi;
    // A row the ray's parameter range does not reach holds no hit: exact, and it spares the
    // inner loop for most rows.
    if (!unitInterval(av, bv, vLo, vHi) || std::max(vLo, tMin) > std::min(vHi, tBest)) continue;
    for (uint32_t i = 0; i + 1 < f.width; ++i) {
      const double xi = f.origin.x + f.cellSize.x * i;
      const double au = (o.x - xi) / f.cellSize.x, bu = d.x / f.cellSize.x;
      double uLo, uHi;
      if (!unitInterval(au, bu, uLo, uHi)) continue;
      const double cellLo = std::max({uLo, vLo, tMin}), cellHi = std::min({uHi, vHi, tBest});
      if (cellLo > cellHi) continue;
      const Patch p = cellPatch(f, glm::ivec2(i, j));
      // g(t) = patch(u(t), v(t)) - y(t) with u = au + bu t, v = av + bv t.
      const double qa = p.e * bu * bv;
      const double qb = p.b * bu + p.c * bv + p.e * (au * bv + av * bu) - d.y;
      const double qc = p.a + p.b * au + p.c * av + p.e * au * av - o.y;
      double roots[2];
      int count = 0;
      if (qa == 0.0) {
        if (qb != 0.0) roots[count++] = -qc / qb;
      } else {
        const double disc = qb * qb - 4.0 * qa * qc;
        if (disc >= 0.0) {
          const double q = -0.5 * (qb + std::copysign(std::sqrt(disc), qb));
          roots[count++] = q / qa;
          if (q != 0.0) roots[count++] = qc / q;
        }
      }
      for (int r = 0; r < count; ++r) {
        double t = roots[r];
        // Newton's method on g polishes the root; a step is kept only when it reduces |g| (near a
        // double root, where g' vanishes, it would not).
        for (int it = 0; it < 2; ++it) {
          const double g = (qa * t + qb) * t + qc, dg = 2.0 * qa * t + qb;
          if (dg == 0.0) break;
          const double next = t - g / dg;
          if (std::abs((qa * next + qb) * next + qc) >= std::abs(g)) break;
          t = next;
        }
        if (t > tMin && t < tBest && t >= cellLo && t <= cellHi) {
          tBest = t;
          best = HeightfieldHit{t, glm::ivec2(i, j)};
        }
      }
    }
  }
  return best;
}

glm::dvec3 heightfieldNormal(const WorldHeightfield& f, glm::ivec2 cell, const glm::dvec3& p,
                             glm::dvec2* gridUv) {
  const double u = std::clamp((p.x - f.origin.x) / f.cellSize.x - cell.x, 0.0, 1.0);
  const double v = std::clamp((p.z - f.origin.z) / f.cellSize.y - cell.y, 0.0, 1.0);
  const Patch s = cellPatch(f, cell);
  if (gridUv) *gridUv = glm::dvec2(cell.x + u, cell.y + v);
  return glm::normalize(glm::dvec3(-(s.b + s.e * v) / f.cellSize.x, 1.0, -(s.c + s.e * u) / f.cellSize.y));
}

}  // namespace curtain::oracle
