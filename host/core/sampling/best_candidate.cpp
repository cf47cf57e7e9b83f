#include "best_candidate.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

#include "pcg32.h"

namespace curtain::sampling {

namespace {

template <int D>
using Vec = std::array<double, D>;

// Where the points live: a box [lo, hi)^D (a torus of period 1 when `torus`), and how finely to
// grid it: G = scale * n^(1/manifoldDim) cells per axis gives about one point per cell that the
// manifold (square, disk, sphere) passes through.
struct DomainShape {
  bool torus = false;
  double lo = 0.0, hi = 1.0;
  double manifoldDim = 2.0;
  double scale = 1.0;
};

// A uniform grid over the domain's box with a linked list of points per cell.
template <int D>
class PointGrid {
 public:
  explicit PointGrid(const DomainShape& shape) : shape_(shape) {}

  const std::vector<Vec<D>>& points() const { return points_; }

  void add(const Vec<D>& p) {
    points_.push_back(p);
    next_.push_back(-1);
    link(int(points_.size()) - 1);
  }

  // Regrids for the current count (called when it doubles, so O(N) in all).
  void rebuild() {
    double n = double(points_.size());
    int maxGrid = D == 1 ? (1 << 24) : D == 2 ? 4096 : 128;  // memory: G^D cells
    grid_ = std::clamp(int(std::ceil(shape_.scale * std::pow(n, 1.0 / shape_.manifoldDim))), 1,
                       maxGrid);
    cell_ = (shape_.hi - shape_.lo) / grid_;
    size_t cells = 1;
    for (int i = 0; i < D; ++i) cells *= size_t(grid_);
    head_.assign(cells, -1);
    for (int i = 0; i < int(points_.size()); ++i) link(i);
    boundGrid_ = grid_ * kBoundSplit;
    boundCell_ = cell_ / kBoundSplit;
    boundHalfDiagonal_ = 0.5 * boundCell_ * std::sqrt(double(D));
    bound_.assign(cells * size_t(std::pow(kBoundSplit, D)), -1.0);  // -1: not known yet
  }

  // False when no candidate at c can be farther than sqrt(best2) from every point: the bound
  // grid caches, per sub-cell, NN(centre) + half diagonal >= NN(anywhere in it), computed on
  // first use and only tightened later (inserting points only shortens nearest distances, so a
  // stale bound stays valid). Skipping such a candidate cannot change the winner.
  bool mayBeat(const Vec<D>& c, double best2) {
    if (best2 < 0.0) return true;
    long b = boundIndex(c);
    if (bound_[b] < 0.0) {
      Vec<D> centre = boundCentre(b);
      bound_[b] = std::sqrt(nearest2(centre, -1.0)) + boundHalfDiagonal_;
    }
    return bound_[b] * bound_[b] > best2;
  }

  // Tightens the known bounds near a new point p (about two grid cells round it).
  void tighten(const Vec<D>& p) {
    int reach = 2 * kBoundSplit;
    std::array<int, D> c;
    for (int i = 0; i < D; ++i) {
      c[i] = std::clamp(int((p[i] - shape_.lo) / boundCell_), 0, boundGrid_ - 1);
    }
    std::array<int, D> o;
    o.fill(-reach);
    for (;;) {
      long b = linearIndex(c, o, boundGrid_);
      if (b >= 0 && bound_[b] >= 0.0) {
        double d = std::sqrt(distance2(boundCentre(b), p)) + boundHalfDiagonal_;
        bound_[b] = std::min(bound_[b], d);
      }
      int a = 0;
      while (a < D && ++o[a] > reach) o[a++] = -reach;
      if (a == D) break;
    }
  }

  // Squared distance from q to the nearest point; stops early, returning some value <= abort2,
  // once a point that close turns up (the candidate then cannot beat the best so far).
  double nearest2(const Vec<D>& q, double abort2) const {
    std::array<int, D> c = cellOf(q);
    double best = std::numeric_limits<double>::infinity();
    int maxShell = shape_.torus ? grid_ / 2 : grid_ - 1;
    for (int k = 0; k <= maxShell; ++k) {
      // Cells of shell k (Chebyshev distance k) are at least (k-1) cells away.
      double gap = std::max(0, k - 1) * cell_;
      if (gap * gap >= best) break;
      for (const auto& o : shell(k)) {
        long cell = linearCell(c, o);
        if (cell < 0) continue;
        for (int i = head_[cell]; i >= 0; i = next_[i]) best = std::min(best, distance2(q, points_[i]));
        if (best <= abort2) return best;
      }
    }
    return best;
  }

 private:
  std::array<int, D> cellOf(const Vec<D>& p) const {
    std::array<int, D> c;
    for (int i = 0; i < D; ++i) c[i] = std::clamp(int((p[i] - shape_.lo) / cell_), 0, grid_ - 1);
    return c;
  }

  long linearCell(const std::array<int, D>& c, const std::array<int, D>& o) const {
    return linearIndex(c, o, grid_);
  }

  // Index of cell c + o of a g^D grid (wrapped on the torus), or -1 outside it.
  long linearIndex(const std::array<int, D>& c, const std::array<int, D>& o, int g) const {
    long index = 0;
    for (int i = D - 1; i >= 0; --i) {
      int k = c[i] + o[i];
      if (shape_.torus) {
        while (k < 0) k += g;  // no modulo: this is the inner loop, and |o| is small
        while (k >= g) k -= g;
      } else if (k < 0 || k >= g) {
        return -1;
      }
      index = index * g + k;
    }
    return index;
  }

  long boundIndex(const Vec<D>& p) const {
    long index = 0;
    for (int i = D - 1; i >= 0; --i) {
      index = index * boundGrid_ + std::clamp(int((p[i] - shape_.lo) / boundCell_), 0, boundGrid_ - 1);
    }
    return index;
  }

  Vec<D> boundCentre(long b) const {
    Vec<D> c;
    for (int i = 0; i < D; ++i) {
      c[i] = shape_.lo + (double(b % boundGrid_) + 0.5) * boundCell_;
      b /= boundGrid_;
    }
    return c;
  }

  double distance2(const Vec<D>& a, const Vec<D>& b) const {
    double d2 = 0.0;
    for (int i = 0; i < D; ++i) {
      double d = a[i] - b[i];
      if (shape_.torus) {
        if (d > 0.5) d -= 1.0;
        else if (d < -0.5) d += 1.0;
      }
      d2 += d * d;
    }
    return d2;
  }

  // The cell offsets at Chebyshev distance k, made once per k.
  const std::vector<std::array<int, D>>& shell(int k) const {
    while (int(shells_.size()) <= k) {
      int r = int(shells_.size());
      std::vector<std::array<int, D>> offsets;
      std::array<int, D> o;
      o.fill(-r);
      for (;;) {
        int chebyshev = 0;
        for (int v : o) chebyshev = std::max(chebyshev, std::abs(v));
        if (chebyshev == r) offsets.push_back(o);
        int a = 0;
        while (a < D && ++o[a] > r) o[a++] = -r;
        if (a == D) break;
      }
      shells_.push_back(std::move(offsets));
    }
    return shells_[k];
  }

  void link(int i) {
    if (head_.empty()) return;
    long cell = linearCell(cellOf(points_[i]), std::array<int, D>{});
    next_[i] = head_[cell];
    head_[cell] = i;
  }

  DomainShape shape_;
  int grid_ = 1;
  double cell_ = 1.0;
  std::vector<Vec<D>> points_;
  std::vector<int> head_, next_;
  mutable std::vector<std::vector<std::array<int, D>>> shells_;
  // The bound grid: kBoundSplit^D sub-cells per cell, each with an upper bound on the nearest
  // distance from any of its points (-1 until first needed).
  static constexpr int kBoundSplit = D == 1 ? 8 : D == 2 ? 4 : 3;
  int boundGrid_ = 1;
  double boundCell_ = 1.0, boundHalfDiagonal_ = 1.0;
  std::vector<double> bound_;
};

template <int D>
Vec<D> roundToFloat(Vec<D> p) {
  for (double& x : p) x = float(x);
  return p;
}

// Mitchell's loop: the (n+1)-th point is the farthest of quality*n candidates.
template <int D, class Sample>
SampleTable bestCandidate(uint32_t count, uint32_t quality, const DomainShape& shape, Pcg32 rng,
                          Sample sample) {
  CURTAIN_CHECK(count > 0 && quality > 0);
  PointGrid<D> grid(shape);
  grid.add(roundToFloat<D>(sample(rng)));
  grid.rebuild();
  for (uint32_t n = 1; n < count; ++n) {
    if ((n & (n - 1)) == 0) grid.rebuild();
    uint64_t m = uint64_t(quality) * n;
    double best2 = -1.0;
    Vec<D> best{};
    for (uint64_t j = 0; j < m; ++j) {
      Vec<D> c = roundToFloat<D>(sample(rng));
      if (!grid.mayBeat(c, best2)) continue;
      double d2 = grid.nearest2(c, best2);
      if (d2 > best2) {
        best2 = d2;
        best = c;
      }
    }
    grid.add(best);
    grid.tighten(best);
  }
  SampleTable table = makeEmptyTable(D, count);
  for (uint32_t i = 0; i < count; ++i) {
    for (int d = 0; d < D; ++d) table.at(i, d) = float(grid.points()[i][d]);
  }
  return table;
}

constexpr double kTwoPi = 2.0 * std::numbers::pi;

// z uniform in [zMin, 1]: the uniform density on that zone of the sphere (Archimedes).
Vec<3> uniformZone(Pcg32& rng, double zMin) {
  double z = 1.0 - (1.0 - zMin) * rng.nextDouble(), phi = kTwoPi * rng.nextDouble();
  double s = std::sqrt(std::max(0.0, 1.0 - z * z));
  return {s * std::cos(phi), s * std::sin(phi), z};
}

}  // namespace

SampleTable bestCandidateSquare(uint32_t count, uint32_t seed, uint32_t quality) {
  DomainShape shape{.torus = true, .lo = 0.0, .hi = 1.0, .manifoldDim = 2.0, .scale = 1.0};
  return bestCandidate<2>(count, quality, shape, makeRng(seed, 0x42435351u), [](Pcg32& rng) {
    return Vec<2>{rng.nextFloat(), rng.nextFloat()};  // exact floats, < 1
  });
}

SampleTable bestCandidateLine(uint32_t count, uint32_t seed, uint32_t quality) {
  DomainShape shape{.torus = true, .lo = 0.0, .hi = 1.0, .manifoldDim = 1.0, .scale = 1.0};
  return bestCandidate<1>(count, quality, shape, makeRng(seed, 0x42434c4eu),
                          [](Pcg32& rng) { return Vec<1>{rng.nextFloat()}; });
}

// Shirley & Chiu 1997, "A Low Distortion Map Between Disk and Square": area-preserving, so a
// uniform point of the square lands uniformly on the disk.
Vec<2> concentricDisk(double u, double v) {
  double a = 2.0 * u - 1.0, b = 2.0 * v - 1.0;
  if (a == 0.0 && b == 0.0) return {0.0, 0.0};
  double r, phi;
  if (std::abs(a) > std::abs(b)) {
    r = a;
    phi = std::numbers::pi / 4.0 * (b / a);
  } else {
    r = b;
    phi = std::numbers::pi / 2.0 - std::numbers::pi / 4.0 * (a / b);
  }
  return {r * std::cos(phi), r * std::sin(phi)};
}

SampleTable bestCandidateDisk(uint32_t count, uint32_t seed, uint32_t quality) {
  SampleTable square = bestCandidateSquare(count, seed ^ 0x44495343u, quality);
  SampleTable disk = makeEmptyTable(2, count);
  for (uint32_t i = 0; i < count; ++i) {
    Vec<2> p = concentricDisk(square.at(i, 0), square.at(i, 1));
    disk.at(i, 0) = float(p[0]);
    disk.at(i, 1) = float(p[1]);
  }
  return disk;
}

SampleTable bestCandidateSphere(uint32_t count, uint32_t seed, uint32_t quality) {
  // About pi G^2 cells of side 2/G meet the sphere (area 4 pi).
  DomainShape shape{.torus = false, .lo = -1.0, .hi = 1.0, .manifoldDim = 2.0,
                    .scale = std::sqrt(1.0 / std::numbers::pi)};
  return bestCandidate<3>(count, quality, shape, makeRng(seed, 0x42435350u),
                          [](Pcg32& rng) { return uniformZone(rng, -1.0); });
}

SampleTable bestCandidateHemisphere(uint32_t count, uint32_t seed, HemisphereWeighting weighting,
                                    uint32_t quality) {
  if (weighting == HemisphereWeighting::Cosine) {
    SampleTable disk = bestCandidateDisk(count, seed, quality);
    SampleTable dirs = makeEmptyTable(3, count);
    for (uint32_t i = 0; i < count; ++i) {
      double x = disk.at(i, 0), y = disk.at(i, 1);
      dirs.at(i, 0) = float(x);
      dirs.at(i, 1) = float(y);
      dirs.at(i, 2) = float(std::sqrt(std::max(0.0, 1.0 - x * x - y * y)));
    }
    return dirs;
  }
  DomainShape shape{.torus = false, .lo = -1.0, .hi = 1.0, .manifoldDim = 2.0,
                    .scale = std::sqrt(2.0 / std::numbers::pi)};
  return bestCandidate<3>(count, quality, shape, makeRng(seed, 0x42434853u),
                          [](Pcg32& rng) { return uniformZone(rng, 0.0); });
}

SampleTable bestCandidatePadded(uint32_t dims, uint32_t count, uint32_t seed, uint32_t quality) {
  CURTAIN_CHECK(dims > 0);
  SampleTable table = makeEmptyTable(dims, count);
  for (uint32_t first = 0; first < dims; first += 2) {
    uint32_t width = std::min(2u, dims - first);
    uint32_t setSeed = pcgSeedMix(seed, first / 2);
    SampleTable set = width == 2 ? bestCandidateSquare(count, setSeed, quality)
                                 : bestCandidateLine(count, setSeed, quality);
    for (uint32_t i = 0; i < count; ++i) {
      for (uint32_t d = 0; d < width; ++d) table.at(i, first + d) = set.at(i, d);
    }
  }
  return table;
}

}  // namespace curtain::sampling
