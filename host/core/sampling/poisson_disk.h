// Poisson disk sampling by Bridson's algorithm (Bridson 2007, "Fast Poisson Disk Sampling in
// Arbitrary Dimensions", SIGGRAPH sketch), the "fast sequential algorithm" of the lecture.
#pragma once

#include <cstdint>

#include "sample_table.h"

namespace curtain::sampling {

struct PoissonDiskOptions {
  uint32_t dims = 2;         // 2, 3 or 4
  double radius = 0.05;      // minimum distance between samples
  uint32_t candidates = 30;  // Bridson's k: tries around an active sample before retiring it
  // Distances wrap around the unit cube (a torus): the set tiles, matching the toroidal
  // per-pixel shift the tables are used with, and the spectrum has no boundary seam. Off, the
  // domain is [0,1)^d with candidates outside it rejected.
  bool toroidal = true;
  // Bridson's k tries leave a few voids (about one per several hundred samples in 2D), so the
  // result is not quite maximal. This pass finds them (subdividing each empty background cell
  // until a single disk covers the piece) and restarts the active-list loop from a dart thrown
  // into each; after it no point of the domain is farther than radius*(1 + kGapTolerance) from
  // a sample. Off, the output is Bridson's algorithm alone.
  bool fillGaps = true;
};

// Relative size of the voids fillGaps may leave undetected (their "depth" beyond the radius).
inline constexpr double kGapTolerance = 1e-3;

// A Poisson disk set in [0,1)^dims: no two samples closer than radius (exactly, in the stored
// float coordinates), deterministic given seed. Background grid of cell radius/sqrt(dims), so a
// cell holds at most one sample; k candidates uniform (by volume) in the annulus [r, 2r] around a
// random active sample. Output order is insertion order: a front growing from the first sample,
// so prefixes are not spread over the domain (use best-candidate for progressive sets).
SampleTable poissonDisk(const PoissonDiskOptions& options, uint32_t seed);

// Radius at which a maximal Bridson set has about `count` samples, from the packing density
// (fraction of the cube covered by the disks of radius r/2) measured for this generator.
double poissonRadiusForCount(uint32_t dims, uint32_t count);

// Exactly `count` samples: generate at the radius estimated above, shrink the radius and retry
// while too few came out, then drop random samples (not the tail, which would leave the end of
// the growing front uncovered) down to `count`. The dropped ones leave small holes, so the
// result is spaced but not maximal. options.radius is ignored.
SampleTable poissonDiskCount(PoissonDiskOptions options, uint32_t count, uint32_t seed);

}  // namespace curtain::sampling
