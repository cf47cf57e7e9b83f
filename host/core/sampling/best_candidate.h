// Mitchell's best-candidate sampling (Mitchell 1991, "Spectrally Optimal Sampling for
// Distribution Ray Tracing", SIGGRAPH): each new point is, of m random candidates, the one
// farthest from all points so far. It is naturally progressive (every prefix is itself a
// best-candidate set, hence well spaced) and only approximately Poisson disk (not maximal),
// which is why the lecture uses it on the sphere and the tables use it for blue noise.
//
// m = i * quality for the (i+1)-th point (the lecture's m = i*q): the candidates then sample each
// existing point's neighbourhood about `quality` times whatever i is. Nearest distances come
// from a uniform grid of about one point per cell, rebuilt whenever the count doubles, searched
// in shells of cells around the candidate; a candidate is dropped as soon as a point closer
// than the best candidate so far turns up, so most cost a few cells. Total cost O(quality N^2).
#pragma once

#include <cstdint>

#include "sample_table.h"

namespace curtain::sampling {

inline constexpr uint32_t kDefaultBestCandidateQuality = 10;

// The unit square as a torus ([0,1)^2, distances wrap round), as Mitchell did so that the
// pattern tiles; matches the tables' toroidal per-pixel shift. dims = 2.
SampleTable bestCandidateSquare(uint32_t count, uint32_t seed,
                                uint32_t quality = kDefaultBestCandidateQuality);

// The unit circle [0,1) (1D torus), for the odd last dimension of padded tables. dims = 1.
SampleTable bestCandidateLine(uint32_t count, uint32_t seed,
                              uint32_t quality = kDefaultBestCandidateQuality);

// The unit disk (centre 0, radius 1), uniform by area: the toroidal square set mapped by
// Shirley & Chiu's concentric map (1997), which is area-preserving, so each point is exactly
// uniform on the disk, and of bounded distortion, so prefixes stay well spaced (tested).
// Best-candidate run on the disk itself, with Euclidean distances and candidates uniform by
// area, is biased: a candidate at the rim has no neighbours beyond it and wins too often, which
// over-fills the outermost ring (measured chi-square 115 on 31 dof for r^2 with 1024 points).
// dims = 2.
SampleTable bestCandidateDisk(uint32_t count, uint32_t seed,
                              uint32_t quality = kDefaultBestCandidateQuality);

// The unit sphere, candidates uniform (z uniform in [-1,1] by Archimedes' hat-box theorem, phi
// uniform), distance the Euclidean chord: as the lecture notes, the chord is a monotone function
// of the geodesic distance on a sphere, so comparisons (all the algorithm makes) agree. dims = 3.
SampleTable bestCandidateSphere(uint32_t count, uint32_t seed,
                                uint32_t quality = kDefaultBestCandidateQuality);

enum class HemisphereWeighting {
  // Uniform by solid angle (z uniform in [0,1]); chord distance on the hemisphere.
  Uniform,
  // Density cos(theta)/pi, for diffuse bounces: best-candidate on the unit disk, lifted by
  // Malley's method (z = sqrt(1 - x^2 - y^2)). The disk's area is the cosine-weighted solid
  // angle, so spacing is even with respect to the density the points follow, which chord
  // distances on the hemisphere would not give (they would spread the points uniformly).
  Cosine,
};

// Directions on the upper (z >= 0) unit hemisphere. dims = 3.
SampleTable bestCandidateHemisphere(uint32_t count, uint32_t seed, HemisphereWeighting weighting,
                                    uint32_t quality = kDefaultBestCandidateQuality);

// `dims`-dimensional padding of best-candidate sets like pmj02Padded: dimensions (2j, 2j+1)
// from the j-th independent toroidal square set, an odd last dimension from a 1D set.
SampleTable bestCandidatePadded(uint32_t dims, uint32_t count, uint32_t seed,
                                uint32_t quality = kDefaultBestCandidateQuality);

}  // namespace curtain::sampling
