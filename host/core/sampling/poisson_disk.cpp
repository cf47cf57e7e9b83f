#include "poisson_disk.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <vector>

#include "pcg32.h"

namespace curtain::sampling {

namespace {

template <int D>
using Vec = std::array<double, D>;

constexpr size_t kQuickOffsets = 9;  // the centre cell and its nearest neighbours

// Bridson's sampler in D dimensions: the samples, the background grid (one sample per cell at
// most, since a cell's diagonal is at most r) and the active list.
template <int D>
class Bridson {
 public:
  Bridson(const PoissonDiskOptions& options, uint32_t seed)
      : opt_(options), r2_(options.radius * options.radius),
        rng_(makeRng(seed, 0x504f4953u + D)) {
    CURTAIN_CHECK(options.radius > 0.0 && options.radius < 1.0 && options.candidates > 0);
    // G cells per axis with 1/G <= r/sqrt(D); 1/G (not r/sqrt(D)) so that cells tile the torus.
    grid_ = uint32_t(std::ceil(std::sqrt(double(D)) / options.radius));
    size_t cells = 1;
    for (int i = 0; i < D; ++i) cells *= grid_;
    CURTAIN_CHECK_LE(cells, size_t(1) << 28);
    cellOf_.assign(cells, -1);
    cellSize_ = 1.0 / grid_;
    makeNeighbourOffsets();
  }

  SampleTable run() {
    Vec<D> first;
    for (double& x : first) x = rng_.nextDouble();
    insert(first);
    drainActive();
    if (opt_.fillGaps) fillGaps();
    SampleTable table = makeEmptyTable(D, uint32_t(points_.size() / D));
    table.values = points_;
    return table;
  }

 private:
  // Offsets (in cells) of every cell that can hold a sample closer than r to some point of the
  // centre cell: per axis |o|-1 whole cells lie between them, so skip those whose gap >= r.
  // Sorted by that gap, so a conflicting sample (usually a near one) is found first.
  void makeNeighbourOffsets() {
    int reach = int(std::ceil(opt_.radius * grid_));
    std::vector<std::pair<double, std::array<int, D>>> sorted;
    std::array<int, D> o;
    o.fill(-reach);
    for (;;) {
      double gap2 = 0.0;
      for (int i = 0; i < D; ++i) {
        double g = std::max(0, std::abs(o[i]) - 1) * cellSize_;
        gap2 += g * g;
      }
      if (gap2 < r2_) sorted.push_back({gap2, o});
      int i = 0;
      while (i < D && ++o[i] > reach) o[i++] = -reach;
      if (i == D) break;
    }
    std::stable_sort(sorted.begin(), sorted.end(),
                     [](const auto& a, const auto& b) { return a.first < b.first; });
    for (const auto& entry : sorted) offsets_.push_back(entry.second);
  }

  Vec<D> stored(int index) const {
    Vec<D> p;
    for (int i = 0; i < D; ++i) p[i] = points_[size_t(index) * D + i];
    return p;
  }

  std::array<int, D> cellCoords(const Vec<D>& p) const {
    std::array<int, D> c;
    for (int i = 0; i < D; ++i) c[i] = std::min(int(grid_) - 1, int(p[i] * grid_));
    return c;
  }

  // Linear index of cell c + o, or -1 outside a non-toroidal domain.
  long neighbourCell(const std::array<int, D>& c, const std::array<int, D>& o) const {
    long index = 0;
    for (int i = D - 1; i >= 0; --i) {
      int k = c[i] + o[i];
      if (opt_.toroidal) {
        while (k < 0) k += int(grid_);  // no modulo: this is the inner loop, |o| is small
        while (k >= int(grid_)) k -= int(grid_);
      } else if (k < 0 || k >= int(grid_)) {
        return -1;
      }
      index = index * grid_ + k;
    }
    return index;
  }

  // Per-axis offset from a to b, the shorter way round on the torus.
  double delta(double a, double b) const {
    double d = b - a;
    if (opt_.toroidal) {
      if (d > 0.5) d -= 1.0;
      else if (d < -0.5) d += 1.0;
    }
    return d;
  }

  double distance2(const Vec<D>& p, const Vec<D>& q) const {
    double d2 = 0.0;
    for (int i = 0; i < D; ++i) {
      double d = delta(p[i], q[i]);
      d2 += d * d;
    }
    return d2;
  }

  // Whether some sample lies closer than r to p (stops at the first).
  bool conflicts(const Vec<D>& p) const {
    std::array<int, D> c = cellCoords(p);
    for (const auto& o : offsets_) {
      long cell = neighbourCell(c, o);
      if (cell >= 0 && cellOf_[cell] >= 0 && distance2(p, stored(cellOf_[cell])) < r2_) return true;
    }
    return false;
  }

  // Rounds a candidate to the stored float precision inside [0,1)^D (wrapping on the torus);
  // false if it falls outside a non-toroidal domain. The distance test then uses exactly the
  // coordinates that are stored, so the stored set keeps the minimum distance.
  bool toDomain(Vec<D>& p) const {
    for (double& x : p) {
      if (opt_.toroidal) x -= std::floor(x);
      else if (x < 0.0 || x >= 1.0) return false;
      float f = float(x);
      if (f >= 1.0f) {
        if (!opt_.toroidal) return false;
        f = 0.0f;  // 1 is 0 on the torus
      }
      x = f;
    }
    return true;
  }

  void insert(Vec<D> p) {
    bool inside = toDomain(p);
    CURTAIN_CHECK(inside);
    long cell = neighbourCell(cellCoords(p), std::array<int, D>{});
    CURTAIN_CHECK(cellOf_[cell] < 0);
    int index = int(points_.size() / D);
    cellOf_[cell] = index;
    for (double x : p) points_.push_back(float(x));
    active_.push_back(index);
  }

  // A candidate uniform by volume in the annulus [r, 2r] around c: a Gaussian direction
  // (uniform on the sphere, as the lecture's "method 1") and radius^D uniform in [r^D, (2r)^D].
  Vec<D> annulusCandidate(const Vec<D>& c) {
    if constexpr (D == 2) {
      double rho = opt_.radius * std::sqrt(1.0 + 3.0 * rng_.nextDouble());
      double phi = 2.0 * std::numbers::pi * rng_.nextDouble();
      return {c[0] + rho * std::cos(phi), c[1] + rho * std::sin(phi)};
    }
    Vec<D> dir;
    double len2 = 0.0;
    do {
      len2 = 0.0;
      for (int i = 0; i < D; i += 2) {
        double u1 = 1.0 - rng_.nextDouble(), u2 = rng_.nextDouble();
        double rad = std::sqrt(-2.0 * std::log(u1));
        dir[i] = rad * std::cos(2.0 * std::numbers::pi * u2);
        if (i + 1 < D) dir[i + 1] = rad * std::sin(2.0 * std::numbers::pi * u2);
      }
      for (double x : dir) len2 += x * x;
    } while (len2 < 1e-20);
    double shell = 1.0 + rng_.nextDouble() * (std::pow(2.0, D) - 1.0);
    double rho = opt_.radius * std::pow(shell, 1.0 / D) / std::sqrt(len2);
    Vec<D> q;
    for (int i = 0; i < D; ++i) q[i] = c[i] + rho * dir[i];
    return q;
  }

  // The lecture's loop: pick a random active sample, try k candidates around it, keep the first
  // that is at least r from every sample, or retire the active sample when all k fail.
  void drainActive() {
    while (!active_.empty()) {
      uint32_t slot = rng_.bounded(uint32_t(active_.size()));
      Vec<D> centre = stored(active_[slot]);
      bool found = false;
      for (uint32_t t = 0; t < opt_.candidates && !found; ++t) {
        Vec<D> q = annulusCandidate(centre);
        if (!toDomain(q) || conflicts(q)) continue;
        insert(q);
        found = true;
      }
      if (!found) {
        active_[slot] = active_.back();
        active_.pop_back();
      }
    }
  }

  // Void search of one empty background cell. The samples that can reach the cell are
  // gathered once, as offsets from the cell's centre (so the torus no longer matters), and each
  // box keeps only those closer than r to some point of it. A box one sample's disk contains
  // (its farthest corner closer than r) is covered; a box no sample reaches is all void; others
  // are split in 2^D, down to leaves of half diagonal r * kGapTolerance. A void gets a dart (a
  // random valid point of the box, else the leaf's centre) and the active loop restarts from
  // it. A leaf whose centre is covered is within r of a sample at its centre, so all of it is
  // within r + half diagonal: the stated tolerance. Returns whether it inserted a dart (the
  // caller then searches the cell again, in case the dart rounded into a neighbouring cell).
  bool searchCell(const std::array<int, D>& cell) {
    Vec<D> cellCentre;
    for (int i = 0; i < D; ++i) cellCentre[i] = (cell[i] + 0.5) * cellSize_;
    // Most empty cells lie inside one disk; the nearest cells (offsets are sorted) show it.
    for (size_t k = 0; k < offsets_.size() && k < kQuickOffsets; ++k) {
      long c = neighbourCell(cell, offsets_[k]);
      if (c < 0 || cellOf_[c] < 0) continue;
      Vec<D> q = stored(cellOf_[c]);
      double far2 = 0.0;
      for (int i = 0; i < D; ++i) {
        double f = std::abs(delta(cellCentre[i], q[i])) + 0.5 * cellSize_;
        far2 += f * f;
      }
      if (far2 < r2_) return false;
    }
    std::vector<Vec<D>> near;
    for (const auto& o : offsets_) {
      long c = neighbourCell(cell, o);
      if (c < 0 || cellOf_[c] < 0) continue;
      Vec<D> q = stored(cellOf_[c]), rel;
      for (int i = 0; i < D; ++i) rel[i] = delta(cellCentre[i], q[i]);
      near.push_back(rel);
    }
    double leafHalf = opt_.radius * kGapTolerance / std::sqrt(double(D));
    struct Box {
      Vec<D> centre;  // relative to the cell centre
      double half;
      std::vector<int> reach;  // indices into `near`
    };
    std::vector<Box> stack;
    Box root{Vec<D>{}, 0.5 * cellSize_, {}};
    for (int i = 0; i < int(near.size()); ++i) root.reach.push_back(i);
    stack.push_back(std::move(root));
    while (!stack.empty()) {
      Box box = std::move(stack.back());
      stack.pop_back();
      std::vector<int> reach;
      bool covered = false;
      double centre2 = r2_;  // squared distance from the box centre to its nearest sample
      for (int s : box.reach) {
        double gap2 = 0.0, far2 = 0.0, c2 = 0.0;
        for (int i = 0; i < D; ++i) {
          double d = std::abs(near[s][i] - box.centre[i]);
          double g = std::max(0.0, d - box.half), f = d + box.half;
          gap2 += g * g;
          far2 += f * f;
          c2 += d * d;
        }
        if (far2 < r2_) {
          covered = true;
          break;
        }
        if (gap2 < r2_) reach.push_back(s);
        centre2 = std::min(centre2, c2);
      }
      if (covered) continue;
      if (!reach.empty() && box.half > leafHalf) {
        for (int child = 0; child < (1 << D); ++child) {
          Box sub{box.centre, 0.5 * box.half, reach};
          for (int i = 0; i < D; ++i) sub.centre[i] += ((child >> i) & 1 ? 0.5 : -0.5) * box.half;
          stack.push_back(std::move(sub));
        }
        continue;
      }
      if (!reach.empty() && centre2 < r2_) continue;  // a covered leaf
      Vec<D> centre;
      for (int i = 0; i < D; ++i) centre[i] = cellCentre[i] + box.centre[i];
      Vec<D> dart = centre;
      for (int t = 0; t < 8; ++t) {
        Vec<D> q;
        for (int i = 0; i < D; ++i) q[i] = centre[i] + (2.0 * rng_.nextDouble() - 1.0) * box.half;
        if (toDomain(q) && !conflicts(q)) {
          dart = q;
          break;
        }
      }
      // The centre rounds to float like any sample; re-test it after rounding.
      if (!toDomain(dart) || conflicts(dart)) continue;
      insert(dart);
      drainActive();
      return true;
    }
    return false;
  }

  // Empty cells are visited in random order: a raster sweep packs the darts and their fronts
  // unevenly along the slow axes (measured: chi-square 134 on 31 dof in 4D).
  void fillGaps() {
    std::vector<long> empty;
    for (long index = 0; index < long(cellOf_.size()); ++index) {
      if (cellOf_[index] < 0) empty.push_back(index);
    }
    for (size_t i = empty.size(); i > 1; --i) std::swap(empty[i - 1], empty[rng_.bounded(uint32_t(i))]);
    std::array<int, D> cell{};
    for (long index : empty) {
      long rest = index;
      for (int i = 0; i < D; ++i) {
        cell[i] = int(rest % grid_);
        rest /= grid_;
      }
      while (cellOf_[index] < 0 && searchCell(cell)) {
      }
    }
  }

  PoissonDiskOptions opt_;
  double r2_;
  Pcg32 rng_;
  uint32_t grid_ = 1;
  double cellSize_ = 1.0;
  std::vector<int> cellOf_;  // sample index per background cell, -1 when empty
  std::vector<std::array<int, D>> offsets_;
  std::vector<float> points_;
  std::vector<int> active_;
};

// Fraction of the cube covered by the r/2 balls of a set from this generator with fillGaps,
// measured on the torus (tools/bench_samplers prints it): about random sequential adsorption's
// jamming limit (0.547 in 2D), which the gap filling makes this close to. Without fillGaps
// Bridson's sets are about 12% (2D) to 35% (4D) sparser; poissonDiskCount then retries.
double packingDensity(uint32_t dims) {
  switch (dims) {
    case 2: return 0.545;
    case 3: return 0.386;
    default: return 0.273;
  }
}

double unitBallVolume(uint32_t dims) {
  switch (dims) {
    case 2: return std::numbers::pi;
    case 3: return 4.0 / 3.0 * std::numbers::pi;
    default: return std::numbers::pi * std::numbers::pi / 2.0;
  }
}

}  // namespace

SampleTable poissonDisk(const PoissonDiskOptions& options, uint32_t seed) {
  switch (options.dims) {
    case 2: return Bridson<2>(options, seed).run();
    case 3: return Bridson<3>(options, seed).run();
    case 4: return Bridson<4>(options, seed).run();
  }
  CURTAIN_CHECK(options.dims >= 2 && options.dims <= 4);
  return {};
}

double poissonRadiusForCount(uint32_t dims, uint32_t count) {
  CURTAIN_CHECK(dims >= 2 && dims <= 4 && count > 0);
  // count * V_d * (r/2)^d = density
  return 2.0 * std::pow(packingDensity(dims) / (double(count) * unitBallVolume(dims)), 1.0 / dims);
}

SampleTable poissonDiskCount(PoissonDiskOptions options, uint32_t count, uint32_t seed) {
  // Aim 2% above the estimate so the first try usually has enough samples.
  options.radius = poissonRadiusForCount(options.dims, count) * std::pow(1.0 / 1.02, 1.0 / options.dims);
  SampleTable set;
  for (uint32_t attempt = 0;; ++attempt) {
    set = poissonDisk(options, seed + attempt);
    if (set.count >= count) break;
    CURTAIN_CHECK_LT(attempt, 16u);
    options.radius *= std::pow(double(set.count) / (1.03 * count), 1.0 / options.dims);
  }
  // Keep `count` samples chosen uniformly (selection sampling, Knuth's algorithm S), in order.
  Pcg32 rng = makeRng(seed, 0x5452494du);
  SampleTable kept = makeEmptyTable(set.dims, count);
  uint32_t taken = 0;
  for (uint32_t i = 0; i < set.count && taken < count; ++i) {
    if (rng.bounded(set.count - i) < count - taken) {
      std::copy_n(set.point(i), set.dims, kept.values.begin() + size_t(taken) * set.dims);
      ++taken;
    }
  }
  CURTAIN_CHECK_EQ(taken, count);
  return kept;
}

}  // namespace curtain::sampling
