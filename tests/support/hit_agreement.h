// The one classifier of two tracers' answers for the same rays (issue 17), used by the GPU-vs-
// oracle, GPU-vs-Embree and Embree-vs-Embree tests and by tools/bench_trace (through
// host/embree/hit_agreement.h). Header-only so that the Embree library and every test group use
// this very code without linking each other.
//
// Closest hits, per ray: both miss, or both hit the same primitive with |dt| <= 1e-3 t, agree
// (those with |dt| > 1e-4 t are counted apart as grazing: near a tangent the float root loses
// half its digits); different primitives with |dt| <= 1e-3 t are ties (a shared edge or vertex,
// touching spheres: either answer is right), and a tie is "on an edge" when both answers are
// triangles whose hit lies within kEdgeBarycentric of an edge of its triangle (a barycentric
// coordinate, 1-u-v, u or v, at most that); everything else is a mismatch. Figures that can
// fail: maxRelT is taken over every ray both answers hit on the same primitive (agreeing or
// not), maxBarycentric over every agreeing triangle hit (|du|, |dv|). Any-hit answers (primRef
// != 0: occluded) agree or not.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "../../shaders/shared/gpu_types.h"

namespace curtain::test {

constexpr double kCloseRelT = 1e-4;  // same primitive: |dt| / t above this is a grazing agreement
constexpr double kTieRelT = 1e-3;    // |dt| / t at most this agrees (same primitive) or ties
constexpr double kEdgeBarycentric = 1e-3;  // a tie's barycentric distance to an edge

// One answer: t and barycentrics in double (the oracle's), primRef INVALID_INDEX on a miss.
struct HitRecord {
  double t = 0.0;
  uint32_t primRef = gpu::INVALID_INDEX;
  double u = 0.0, v = 0.0;  // triangles: barycentrics of v1 and v2
};

struct HitAgreement {
  size_t rays = 0, agree = 0, ties = 0, mismatches = 0;
  size_t grazing = 0;           // of the agreeing rays, those with kCloseRelT < |dt| / t
  size_t tiesOffEdge = 0;       // of the ties, those not on a shared triangle edge
  size_t coneMismatches = 0;    // of the mismatches, those where either answer is a cone
  size_t hits = 0;              // rays the reference (b) hits or finds occluded
  double maxRelT = 0.0;         // largest |dt| / t where both hit the same primitive
  double maxBarycentric = 0.0;  // largest |du|, |dv| over agreeing triangle hits
  HitAgreement& operator+=(const HitAgreement& o) {
    rays += o.rays;
    agree += o.agree;
    ties += o.ties;
    mismatches += o.mismatches;
    grazing += o.grazing;
    tiesOffEdge += o.tiesOffEdge;
    coneMismatches += o.coneMismatches;
    hits += o.hits;
    maxRelT = std::max(maxRelT, o.maxRelT);
    maxBarycentric = std::max(maxBarycentric, o.maxBarycentric);
    return *this;
  }
};

inline uint32_t hitKind(const HitRecord& h) { return h.primRef >> gpu::PRIM_KIND_SHIFT; }

inline bool onTriangleEdge(const HitRecord& h) {
  return hitKind(h) == gpu::PRIM_TRIANGLE &&
         std::min({1.0 - h.u - h.v, h.u, h.v}) <= kEdgeBarycentric;
}

inline HitAgreement compareClosestHits(const std::vector<HitRecord>& a,
                                       const std::vector<HitRecord>& b) {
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
      const double rel = std::abs(a[i].t - b[i].t) / std::max(b[i].t, 1e-30);
      if (a[i].primRef == b[i].primRef) {
        r.maxRelT = std::max(r.maxRelT, rel);
        if (rel <= kTieRelT) {
          ++r.agree;
          r.grazing += rel > kCloseRelT;
          if (hitKind(a[i]) == gpu::PRIM_TRIANGLE) {
            r.maxBarycentric =
                std::max({r.maxBarycentric, std::abs(a[i].u - b[i].u), std::abs(a[i].v - b[i].v)});
          }
          continue;
        }
      } else if (rel <= kTieRelT) {
        ++r.ties;
        r.tiesOffEdge += !(onTriangleEdge(a[i]) && onTriangleEdge(b[i]));
        continue;
      }
    }
    ++r.mismatches;
    auto isCone = [](const HitRecord& h) {
      return h.primRef != gpu::INVALID_INDEX && hitKind(h) == gpu::PRIM_CONE;
    };
    r.coneMismatches += isCone(a[i]) || isCone(b[i]);
  }
  return r;
}

inline std::vector<HitRecord> toRecords(const std::vector<gpu::TestHit>& hits) {
  std::vector<HitRecord> out;
  out.reserve(hits.size());
  for (const gpu::TestHit& h : hits)
    out.push_back({double(h.t), h.primRef, double(h.u), double(h.v)});
  return out;
}

inline HitAgreement compareClosestHits(const std::vector<gpu::TestHit>& a,
                                       const std::vector<gpu::TestHit>& b) {
  return compareClosestHits(toRecords(a), toRecords(b));
}

inline HitAgreement compareOcclusion(const std::vector<gpu::TestHit>& a,
                                     const std::vector<gpu::TestHit>& b) {
  HitAgreement r;
  r.rays = std::min(a.size(), b.size());
  for (size_t i = 0; i < r.rays; ++i) {
    r.hits += b[i].primRef != 0;
    ((a[i].primRef != 0) == (b[i].primRef != 0) ? r.agree : r.mismatches)++;
  }
  return r;
}

}  // namespace curtain::test
