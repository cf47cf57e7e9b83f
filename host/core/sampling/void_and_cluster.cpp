#include "void_and_cluster.h"

#include <algorithm>
#include <cmath>

#include "../error.h"
#include "pcg32.h"

namespace curtain::sampling {

namespace {

// A binary pattern on the torus with each pixel's filtered energy from the set pixels.
class EnergyField {
 public:
  EnergyField(uint32_t width, uint32_t height, double sigma) : w_(int(width)), h_(int(height)) {
    radius_ = std::min({int(std::ceil(6.0 * sigma)), (w_ - 1) / 2, (h_ - 1) / 2});
    int side = 2 * radius_ + 1;
    kernel_.resize(size_t(side) * side);
    for (int dy = -radius_; dy <= radius_; ++dy) {
      for (int dx = -radius_; dx <= radius_; ++dx) {
        kernel_[size_t(dy + radius_) * side + (dx + radius_)] =
            std::exp(-(dx * dx + dy * dy) / (2.0 * sigma * sigma));
      }
    }
    energy_.assign(size_t(w_) * h_, 0.0);
    set_.assign(size_t(w_) * h_, 0);
  }

  bool isSet(size_t i) const { return set_[i] != 0; }

  void toggle(size_t i) {
    double sign = set_[i] ? -1.0 : 1.0;
    set_[i] ^= 1;
    int x = int(i % w_), y = int(i / w_), side = 2 * radius_ + 1;
    for (int dy = -radius_; dy <= radius_; ++dy) {
      int yy = (y + dy + h_) % h_;
      const double* k = &kernel_[size_t(dy + radius_) * side];
      double* row = &energy_[size_t(yy) * w_];
      for (int dx = -radius_; dx <= radius_; ++dx) row[(x + dx + w_) % w_] += sign * k[dx + radius_];
    }
  }

  // The set pixel of highest energy (first on ties).
  size_t tightestCluster() const { return extreme(true); }
  // The empty pixel of lowest energy (first on ties).
  size_t largestVoid() const { return extreme(false); }

 private:
  size_t extreme(bool ofSet) const {
    size_t best = energy_.size();
    for (size_t i = 0; i < energy_.size(); ++i) {
      if ((set_[i] != 0) != ofSet) continue;
      if (best == energy_.size() || (ofSet ? energy_[i] > energy_[best] : energy_[i] < energy_[best])) {
        best = i;
      }
    }
    CURTAIN_CHECK(best < energy_.size());
    return best;
  }

  int w_, h_, radius_;
  std::vector<double> kernel_;
  std::vector<double> energy_;
  std::vector<uint8_t> set_;
};

}  // namespace

BlueNoiseMask voidAndCluster(uint32_t width, uint32_t height, uint32_t seed, double sigma) {
  CURTAIN_CHECK(width >= 4 && height >= 4 && sigma > 0.0);
  size_t n = size_t(width) * height;
  CURTAIN_CHECK_LE(n, size_t(1) << 24);
  EnergyField field(width, height, sigma);

  // 0. Initial pattern: n/10 distinct random pixels, then relax clusters into voids.
  Pcg32 rng = makeRng(seed, 0x56414e43u);
  size_t initial = std::max<size_t>(1, n / 10);
  for (size_t placed = 0; placed < initial;) {
    size_t i = rng.bounded(uint32_t(n));
    if (field.isSet(i)) continue;
    field.toggle(i);
    ++placed;
  }
  for (size_t iteration = 0; iteration < 4 * n; ++iteration) {
    size_t cluster = field.tightestCluster();
    field.toggle(cluster);
    size_t hole = field.largestVoid();
    field.toggle(hole);
    if (hole == cluster) break;
  }

  BlueNoiseMask mask{width, height, std::vector<uint32_t>(n, 0)};
  // 1. Ranks initial-1 .. 0 from a copy, removing clusters.
  EnergyField removing = field;
  for (size_t r = initial; r-- > 0;) {
    size_t cluster = removing.tightestCluster();
    removing.toggle(cluster);
    mask.ranks[cluster] = uint32_t(r);
  }
  // 2 (and Ulichney's 3). Ranks initial .. n-1, filling voids.
  for (size_t r = initial; r < n; ++r) {
    size_t hole = field.largestVoid();
    field.toggle(hole);
    mask.ranks[hole] = uint32_t(r);
  }
  return mask;
}

}  // namespace curtain::sampling
