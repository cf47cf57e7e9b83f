// Agreement between two tracers' answers for the same rays, counted as the GPU-vs-oracle test
// does (tests/gpu/test_hit_agreement.cpp): for closest hits, both missing, or the same primitive
// with |dt| <= 1e-4 t, agree; different primitives at the same distance (|dt| <= 1e-3 t: a shared
// edge or vertex, touching spheres) are ties, where either answer is right; the rest are
// mismatches. For any-hit answers, the occlusion bits agree or not.
#pragma once

#include <vector>

#include "../../shaders/shared/gpu_types.h"

namespace curtain::embree {

struct HitAgreement {
  size_t rays = 0, agree = 0, ties = 0, mismatches = 0;
  size_t coneMismatches = 0;  // of the mismatches, those where either answer is a cone
  size_t hits = 0;        // rays the reference (b) hits or finds occluded
  double maxRelT = 0.0;   // largest |dt| / t over agreeing closest hits
  HitAgreement& operator+=(const HitAgreement& o);
};

HitAgreement compareClosestHits(const std::vector<gpu::TestHit>& a, const std::vector<gpu::TestHit>& b);
HitAgreement compareOcclusion(const std::vector<gpu::TestHit>& a, const std::vector<gpu::TestHit>& b);

}  // namespace curtain::embree
