#include "hit_agreement.h"

#include <algorithm>
#include <cmath>

namespace curtain::embree {

HitAgreement& HitAgreement::operator+=(const HitAgreement& o) {
  rays += o.rays;
  agree += o.agree;
  ties += o.ties;
  mismatches += o.mismatches;
  coneMismatches += o.coneMismatches;
  hits += o.hits;
  maxRelT = std::max(maxRelT, o.maxRelT);
  return *this;
}

HitAgreement compareClosestHits(const std::vector<gpu::TestHit>& a, const std::vector<gpu::TestHit>& b) {
  HitAgreement r;
  r.rays = std::min(a.size(), b.size());
  for (size_t i = 0; i < r.rays; ++i) {
    const bool ah = a[i].primRef != gpu::INVALID_INDEX, bh = b[i].primRef != gpu::INVALID_INDEX;
    r.hits += bh;
    if (!ah && !bh) {
      ++r.agree;
      continue;
    }
    if (ah && bh) {
      const double rel = std::abs(double(a[i].t) - double(b[i].t)) / std::max(double(b[i].t), 1e-30);
      if (a[i].primRef == b[i].primRef && rel <= 1e-4) {
        ++r.agree;
        r.maxRelT = std::max(r.maxRelT, rel);
        continue;
      }
      if (rel <= 1e-3) {
        ++r.ties;
        continue;
      }
    }
    ++r.mismatches;
    auto isCone = [](const gpu::TestHit& h) {
      return h.primRef != gpu::INVALID_INDEX && (h.primRef >> gpu::PRIM_KIND_SHIFT) == gpu::PRIM_CONE;
    };
    r.coneMismatches += isCone(a[i]) || isCone(b[i]);
  }
  return r;
}

HitAgreement compareOcclusion(const std::vector<gpu::TestHit>& a, const std::vector<gpu::TestHit>& b) {
  HitAgreement r;
  r.rays = std::min(a.size(), b.size());
  for (size_t i = 0; i < r.rays; ++i) {
    r.hits += b[i].primRef != 0;
    ((a[i].primRef != 0) == (b[i].primRef != 0) ? r.agree : r.mismatches)++;
  }
  return r;
}

}  // namespace curtain::embree
