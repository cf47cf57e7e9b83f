#include "sampling_stats.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <complex>
#include <numbers>

#include <gtest/gtest.h>

namespace curtain::test {

double chiSquareUniform(const sampling::SampleTable& t, uint32_t bins,
                        const std::function<double(const float*)>& f) {
  std::vector<double> counts(bins, 0.0);
  for (uint32_t i = 0; i < t.count; ++i) {
    double v = f(t.point(i));
    EXPECT_TRUE(v >= 0.0 && v < 1.0) << "value " << v << " of point " << i;
    counts[std::min<uint32_t>(bins - 1, uint32_t(std::max(0.0, v) * bins))] += 1.0;
  }
  double expected = double(t.count) / bins, chi2 = 0.0;
  for (double c : counts) chi2 += (c - expected) * (c - expected) / expected;
  return chi2;
}

namespace {

// Cells of a uniform grid over [0,1)^d with point lists, for the neighbour searches below.
struct TestGrid {
  uint32_t dims, res;
  std::vector<std::vector<uint32_t>> cells;

  TestGrid(const sampling::SampleTable& t, double cell) : dims(t.dims) {
    res = std::max(1u, uint32_t(std::floor(1.0 / cell)));
    size_t n = 1;
    for (uint32_t i = 0; i < dims; ++i) n *= res;
    cells.resize(n);
    for (uint32_t i = 0; i < t.count; ++i) cells[index(t.point(i))].push_back(i);
  }
  int coord(double x) const { return std::min(int(res) - 1, int(x * res)); }
  size_t index(const float* p) const {
    size_t k = 0;
    for (int i = int(dims) - 1; i >= 0; --i) k = k * res + coord(p[i]);
    return k;
  }
  // Calls f(point index) for the points of every cell within `reach` cells of p.
  template <class F>
  void forNear(const double* p, int reach, bool torus, F f) const {
    std::array<int, 4> c{}, o{};
    for (uint32_t i = 0; i < dims; ++i) c[i] = coord(p[i]), o[i] = -reach;
    for (;;) {
      size_t k = 0;
      bool inside = true;
      for (int i = int(dims) - 1; i >= 0; --i) {
        int v = c[i] + o[i];
        if (torus) v = ((v % int(res)) + int(res)) % int(res);
        else if (v < 0 || v >= int(res)) inside = false;
        k = k * res + size_t(std::max(0, v));
      }
      if (inside) for (uint32_t j : cells[k]) f(j);
      uint32_t a = 0;
      while (a < dims && ++o[a] > reach) o[a++] = -reach;
      if (a == dims) break;
    }
  }
};

double distance2(const double* p, const float* q, uint32_t dims, bool torus) {
  double d2 = 0.0;
  for (uint32_t i = 0; i < dims; ++i) {
    double d = axisDelta(p[i], q[i], torus);
    d2 += d * d;
  }
  return d2;
}

}  // namespace

double minDistance2(const sampling::SampleTable& t, bool torus, double cell) {
  TestGrid grid(t, cell);
  int reach = grid.res >= 3 ? 1 : int(grid.res);  // tiny grids: look at everything
  double best = cell * cell;
  for (uint32_t i = 0; i < t.count; ++i) {
    double p[4];
    for (uint32_t d = 0; d < t.dims; ++d) p[d] = t.at(i, d);
    grid.forNear(p, reach, torus, [&](uint32_t j) {
      if (j != i) best = std::min(best, distance2(p, t.point(j), t.dims, torus));
    });
  }
  return best;
}

double coverageRadius(const sampling::SampleTable& t, bool torus, uint32_t res, double reach) {
  TestGrid grid(t, reach);
  int cellsReach = grid.res >= 3 ? 1 : int(grid.res);
  double worst = 0.0;
  size_t total = 1;
  for (uint32_t i = 0; i < t.dims; ++i) total *= res;
  for (size_t g = 0; g < total; ++g) {
    double p[4];
    size_t rest = g;
    for (uint32_t d = 0; d < t.dims; ++d) {
      p[d] = (double(rest % res) + 0.5) / res;
      rest /= res;
    }
    double best = reach * reach;
    grid.forNear(p, cellsReach, torus, [&](uint32_t j) {
      best = std::min(best, distance2(p, t.point(j), t.dims, torus));
    });
    worst = std::max(worst, best);
  }
  return std::sqrt(worst);
}

double meanPeriodogram(const std::vector<sampling::SampleTable>& sets, double lo, double hi) {
  double sum = 0.0;
  size_t terms = 0;
  int kmax = int(std::ceil(hi));
  for (const auto& t : sets) {
    EXPECT_EQ(t.dims, 2u);
    for (int ky = 0; ky <= kmax; ++ky) {
      for (int kx = -kmax; kx <= kmax; ++kx) {
        if (ky == 0 && kx <= 0) continue;  // half plane, k != 0
        double k = std::hypot(kx, ky);
        if (k < lo || k >= hi) continue;
        std::complex<double> s = 0.0;
        for (uint32_t i = 0; i < t.count; ++i) {
          double phase = -2.0 * std::numbers::pi * (kx * double(t.at(i, 0)) + ky * double(t.at(i, 1)));
          s += std::complex<double>(std::cos(phase), std::sin(phase));
        }
        sum += std::norm(s) / t.count;
        ++terms;
      }
    }
  }
  EXPECT_GT(terms, 0u);
  return sum / double(std::max<size_t>(terms, 1));
}

}  // namespace curtain::test
