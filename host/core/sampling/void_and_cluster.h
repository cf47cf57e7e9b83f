// Blue-noise rank masks by the void-and-cluster method (Ulichney 1993, "The void-and-cluster
// method for dither array generation", SPIE 1913), for per-pixel decorrelation of the sample
// tables: a pixel's mask value, used as its toroidal shift, differs from its neighbours' in a
// blue-noise way, so the error that one shared table leaves looks like fine grain, not blotches.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace curtain::sampling {

// A toroidal width x height mask: every rank 0 .. width*height-1 exactly once, and every
// threshold (the pixels of rank < n) is a blue-noise pattern on the torus.
struct BlueNoiseMask {
  uint32_t width = 0;
  uint32_t height = 0;
  std::vector<uint32_t> ranks;  // row-major

  uint32_t rank(uint32_t x, uint32_t y) const { return ranks[size_t(y) * width + x]; }
  // (rank + 1/2) / (width*height): in [0,1), mean exactly 1/2, the rank recoverable by floor.
  float value(uint32_t x, uint32_t y) const {
    return (float(rank(x, y)) + 0.5f) / float(size_t(width) * height);
  }
};

// Ulichney's algorithm with a Gaussian energy filter exp(-r^2 / (2 sigma^2)) on the torus
// (sigma = 1.5 as he recommends), deterministic given seed:
//  0. a random initial pattern with a tenth of the pixels set, relaxed by moving the tightest
//     cluster (the set pixel of highest energy) to the largest void (the empty pixel of lowest
//     energy) until the two coincide;
//  1. ranks below the initial count: remove tightest clusters from a copy, highest rank first;
//  2. ranks from the initial count up: fill largest voids. Ulichney's phase 3 (above half,
//     the tightest cluster of the empty pixels) picks the same pixel, since the filter's sum over
//     all pixels is a constant F, so energy(empty pixels) = F - energy(set pixels) everywhere.
// Energies are kept per pixel and updated over the filter's support (radius ceil(6 sigma),
// beyond which it is below 1e-7) at each change; finding the extremes scans all pixels, so the
// total is O((width*height)^2): ~0.1 s for 64x64 and under a second or two for 128x128.
BlueNoiseMask voidAndCluster(uint32_t width, uint32_t height, uint32_t seed, double sigma = 1.5);

}  // namespace curtain::sampling
