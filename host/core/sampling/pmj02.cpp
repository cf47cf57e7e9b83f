#include "pmj02.h"

#include <vector>

#include "pcg32.h"

namespace curtain::sampling {

namespace {

constexpr uint32_t kBits = 24;  // fixed-point precision: a float's significand

// The sequence under construction. Coordinates are kBits-bit integers; a point's elementary
// interval of shape a (2^a columns, 2^(K-a) rows) at level K is (x >> (kBits-a), y >> (kBits-K+a)).
class Pmj02Builder {
 public:
  Pmj02Builder(uint32_t count, uint32_t seed) : count_(count), rng_(makeRng(seed, 0x504d4a30u)) {
    xs_.reserve(count);
    ys_.reserve(count);
  }

  void run() {
    xs_.push_back(rng_.nextU32() >> (32 - kBits));
    ys_.push_back(rng_.nextU32() >> (32 - kBits));
    for (uint32_t j = 0; xs_.size() < count_; ++j) {
      uint32_t n = 1u << (2 * j);  // 4^j points so far
      // Even step: 4^j -> 2*4^j, one point in the sub-quadrant diagonal to each old one.
      setLevel(2 * j + 1);
      for (uint32_t s = 0; s < n && xs_.size() < count_; ++s) {
        uint32_t qx = xs_[s] >> (kBits - j - 1), qy = ys_[s] >> (kBits - j - 1);
        addPoint(qx ^ 1u, qy ^ 1u, j + 1);
      }
      // Odd step: 2*4^j -> 4^(j+1), the two sub-quadrants still empty in each cell; one coin
      // for the whole step chooses which comes first (the balanced variant).
      setLevel(2 * j + 2);
      bool swapX = (rng_.nextU32() & 1u) != 0;
      for (uint32_t half = 0; half < 2; ++half) {
        for (uint32_t s = 0; s < n && xs_.size() < count_; ++s) {
          uint32_t qx = xs_[s] >> (kBits - j - 1), qy = ys_[s] >> (kBits - j - 1);
          bool flipX = swapX != (half == 1);
          addPoint(flipX ? qx ^ 1u : qx, flipX ? qy : qy ^ 1u, j + 1);
        }
      }
    }
  }

  SampleTable table() const {
    SampleTable t = makeEmptyTable(2, count_);
    for (uint32_t i = 0; i < count_; ++i) {
      t.at(i, 0) = float(xs_[i]) * (1.0f / float(1u << kBits));
      t.at(i, 1) = float(ys_[i]) * (1.0f / float(1u << kBits));
    }
    return t;
  }

 private:
  // Level K: 2^K strata per shape; clears and re-marks the occupied intervals of every shape.
  void setLevel(uint32_t level) {
    CURTAIN_CHECK_LE(level, kBits);
    level_ = level;
    occupied_.assign(level + 1, std::vector<uint8_t>(size_t(1) << level, 0));
    for (size_t i = 0; i < xs_.size(); ++i) mark(xs_[i], ys_[i]);
  }

  size_t intervalIndex(uint32_t a, uint32_t x, uint32_t y) const {
    uint32_t col = x >> (kBits - a), row = y >> (kBits - (level_ - a));
    return (size_t(row) << a) | col;
  }

  void mark(uint32_t x, uint32_t y) {
    for (uint32_t a = 0; a <= level_; ++a) {
      uint8_t& cell = occupied_[a][intervalIndex(a, x, y)];
      CURTAIN_CHECK(cell == 0);  // the (0,2) property of the prefix so far
      cell = 1;
    }
  }

  // Valid finest x strata (level_ bits) with top m bits `cx`, given the cell's y prefix `cy`:
  // shape a > m constrains x's top a bits and y's top level_-a (< m, hence fixed) bits, so the
  // search descends x's free bits and prunes at the first occupied interval.
  void validStrata(bool alongX, uint32_t c, uint32_t other, uint32_t m,
                   std::vector<uint32_t>& out) const {
    out.clear();
    std::vector<std::pair<uint32_t, uint32_t>> stack{{c, m}};  // (prefix, its bit count)
    while (!stack.empty()) {
      auto [prefix, bits] = stack.back();
      stack.pop_back();
      if (bits == level_) {
        out.push_back(prefix);
        continue;
      }
      for (uint32_t bit = 0; bit < 2; ++bit) {
        uint32_t child = (prefix << 1) | bit;
        uint32_t b = bits + 1;  // the shape's resolution along the searched axis
        uint32_t otherBits = level_ - b;
        uint32_t o = other >> (m - otherBits);
        size_t index = alongX ? ((size_t(o) << b) | child) : ((size_t(child) << otherBits) | o);
        uint32_t a = alongX ? b : otherBits;
        if (!occupied_[a][index]) stack.push_back({child, b});
      }
    }
  }

  // Adds a point in sub-quadrant (qx, qy) of the 2^m x 2^m grid.
  void addPoint(uint32_t qx, uint32_t qy, uint32_t m) {
    validStrata(true, qx, qy, m, validX_);
    validStrata(false, qy, qx, m, validY_);
    CURTAIN_CHECK(!validX_.empty() && !validY_.empty());
    uint32_t sx = validX_[rng_.bounded(uint32_t(validX_.size()))];
    uint32_t sy = validY_[rng_.bounded(uint32_t(validY_.size()))];
    uint32_t jitterBits = kBits - level_;
    uint32_t jitterMask = (1u << jitterBits) - 1u;
    uint32_t x = (sx << jitterBits) | (rng_.nextU32() & jitterMask);
    uint32_t y = (sy << jitterBits) | (rng_.nextU32() & jitterMask);
    xs_.push_back(x);
    ys_.push_back(y);
    mark(x, y);
  }

  uint32_t count_;
  Pcg32 rng_;
  std::vector<uint32_t> xs_, ys_;
  uint32_t level_ = 0;
  std::vector<std::vector<uint8_t>> occupied_;  // [shape a][interval]
  std::vector<uint32_t> validX_, validY_;
};

}  // namespace

SampleTable pmj02(uint32_t count, uint32_t seed) {
  CURTAIN_CHECK(count > 0 && count <= (1u << 22));
  Pmj02Builder builder(count, seed);
  builder.run();
  return builder.table();
}

SampleTable pmj02Padded(uint32_t dims, uint32_t count, uint32_t seed) {
  CURTAIN_CHECK(dims > 0);
  SampleTable table = makeEmptyTable(dims, count);
  for (uint32_t pair = 0; pair * 2 < dims; ++pair) {
    // A distinct seed per pair; pmj02's own stream keeps it apart from the other generators.
    SampleTable set = pmj02(count, pcgSeedMix(seed, pair));
    for (uint32_t i = 0; i < count; ++i) {
      for (uint32_t d = 0; d < 2 && pair * 2 + d < dims; ++d) table.at(i, pair * 2 + d) = set.at(i, d);
    }
  }
  return table;
}

}  // namespace curtain::sampling
