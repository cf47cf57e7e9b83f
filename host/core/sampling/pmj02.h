// Progressive multi-jittered (0,2) sequences: Christensen, Kensler & Kilpatrick 2018,
// "Progressive Multi-Jittered Sample Sequences" (EGSR), section 5.
#pragma once

#include <cstdint>

#include "sample_table.h"

namespace curtain::sampling {

// A 2D PMJ02 sequence of `count` points in [0,1)^2 (count <= 2^22), deterministic given seed.
// Every prefix of length 2^k has exactly one point in each elementary interval of area 2^-k
// (all shapes 2^a x 2^b, a + b = k), hence every prefix of length 4^k one per cell of the
// 2^k x 2^k grid. Construction (Christensen et al. §5): from 4^j points, each point's grid cell
// gets a new point in the diagonally opposite sub-quadrant; from 2*4^j points, the two remaining
// sub-quadrants of each cell get one each. Within its sub-quadrant a point goes uniformly into a
// position whose elementary intervals are all still empty; the valid positions are a product of
// valid x strata and valid y strata (Pharr 2019, "Efficient Generation of Points that Satisfy
// Two-Dimensional Elementary Intervals", JCGT 8(1)), which we enumerate by a depth-first search
// over the free bits instead of the paper's rejection sampling. The odd step swaps x for all
// cells or y for all cells (one coin per step), which Christensen et al. call "balanced": the
// points [2*4^j, 3*4^j) are then a (0,2) set of their own, which lowers the error of prefixes
// that are not powers of two. Coordinates are 24-bit fixed point, so floats hold them exactly
// and the stratification survives the conversion.
SampleTable pmj02(uint32_t count, uint32_t seed);

// `dims`-dimensional PMJ02 "padding" (Kollig & Keller 2002, "Efficient Multidimensional
// Sampling"; Christensen et al. §8 use the same for higher dimensions): dimensions (2j, 2j+1) are
// the j-th of ceil(dims/2) independent 2D PMJ02 sequences, each made from a PCG32 stream of its
// own, and an odd last dimension is the x of one more sequence. Every 2D pair of dimensions
// (2j, 2j+1) keeps the (0,2) prefixes; the sequences are independent, so pairs across sets are
// uncorrelated without the random permutation padding usually needs (a permutation would also
// break the prefix property).
SampleTable pmj02Padded(uint32_t dims, uint32_t count, uint32_t seed);

}  // namespace curtain::sampling
