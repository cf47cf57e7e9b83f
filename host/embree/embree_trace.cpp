#include "embree_trace.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <limits>
#include <thread>

namespace curtain::embree {

namespace {

constexpr size_t kChunk = 256;  // rays per work item: small enough to balance two threads

struct Job {
  const Scene& scene;
  const std::vector<gpu::TestRay>& rays;
  Query query;
  bool coherent;
  std::vector<gpu::TestHit>& hits;
  std::vector<glm::vec3>* normals;
};

void initContext(RTCIntersectContext& ctx, bool coherent) {
  rtcInitIntersectContext(&ctx);
  if (coherent) ctx.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
}

void traceSingle(const Job& job, size_t begin, size_t end) {
  RTCIntersectContext ctx;
  initContext(ctx, job.coherent);
  for (size_t i = begin; i < end; ++i) {
    const gpu::TestRay& r = job.rays[i];
    RTCRayHit rh{};
    rh.ray.org_x = r.origin.x;
    rh.ray.org_y = r.origin.y;
    rh.ray.org_z = r.origin.z;
    rh.ray.tnear = r.tMin;
    rh.ray.dir_x = r.direction.x;
    rh.ray.dir_y = r.direction.y;
    rh.ray.dir_z = r.direction.z;
    rh.ray.tfar = r.tMax;
    rh.ray.mask = ~0u;
    if (job.query == Query::AnyHit) {
      rtcOccluded1(job.scene.handle(), &ctx, &rh.ray);
      job.hits[i] = {0.0f, rh.ray.tfar < 0.0f ? 1u : 0u, 0.0f, 0.0f};
      continue;
    }
    rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
    rtcIntersect1(job.scene.handle(), &ctx, &rh);
    if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) {
      job.hits[i] = {r.tMax, gpu::INVALID_INDEX, 0.0f, 0.0f};
    } else {
      job.hits[i] = {rh.ray.tfar, job.scene.primRef(rh.hit.geomID, rh.hit.primID), rh.hit.u, rh.hit.v};
      if (job.normals) (*job.normals)[i] = glm::vec3(rh.hit.Ng_x, rh.hit.Ng_y, rh.hit.Ng_z);
    }
  }
}

template <int N>
void tracePackets(const Job& job, size_t begin, size_t end) {
  RTCIntersectContext ctx;
  initContext(ctx, job.coherent);
  for (size_t base = begin; base < end; base += N) {
    alignas(64) RTCRayHitNt<N> rh{};
    alignas(64) int valid[N];
    for (int k = 0; k < N; ++k) {
      const size_t i = base + k;
      valid[k] = i < end ? -1 : 0;
      const gpu::TestRay& r = job.rays[std::min(i, end - 1)];
      rh.ray.org_x[k] = r.origin.x;
      rh.ray.org_y[k] = r.origin.y;
      rh.ray.org_z[k] = r.origin.z;
      rh.ray.tnear[k] = r.tMin;
      rh.ray.dir_x[k] = r.direction.x;
      rh.ray.dir_y[k] = r.direction.y;
      rh.ray.dir_z[k] = r.direction.z;
      rh.ray.tfar[k] = r.tMax;
      rh.ray.mask[k] = ~0u;
      rh.hit.geomID[k] = RTC_INVALID_GEOMETRY_ID;
    }
    if (job.query == Query::AnyHit) {
      if constexpr (N == 8) {
        rtcOccluded8(valid, job.scene.handle(), &ctx, reinterpret_cast<RTCRay8*>(&rh.ray));
      } else {
        rtcOccluded16(valid, job.scene.handle(), &ctx, reinterpret_cast<RTCRay16*>(&rh.ray));
      }
    } else {
      if constexpr (N == 8) {
        rtcIntersect8(valid, job.scene.handle(), &ctx, reinterpret_cast<RTCRayHit8*>(&rh));
      } else {
        rtcIntersect16(valid, job.scene.handle(), &ctx, reinterpret_cast<RTCRayHit16*>(&rh));
      }
    }
    for (int k = 0; k < N && base + k < end; ++k) {
      const size_t i = base + k;
      if (job.query == Query::AnyHit) {
        job.hits[i] = {0.0f, rh.ray.tfar[k] < 0.0f ? 1u : 0u, 0.0f, 0.0f};
      } else if (rh.hit.geomID[k] == RTC_INVALID_GEOMETRY_ID) {
        job.hits[i] = {job.rays[i].tMax, gpu::INVALID_INDEX, 0.0f, 0.0f};
      } else {
        job.hits[i] = {rh.ray.tfar[k], job.scene.primRef(rh.hit.geomID[k], rh.hit.primID[k]),
                       rh.hit.u[k], rh.hit.v[k]};
        if (job.normals) {
          (*job.normals)[i] = glm::vec3(rh.hit.Ng_x[k], rh.hit.Ng_y[k], rh.hit.Ng_z[k]);
        }
      }
    }
  }
}

}  // namespace

double traceBatch(const Scene& scene, const std::vector<gpu::TestRay>& rays, Query query,
                  const BatchOptions& options, std::vector<gpu::TestHit>& hits,
                  std::vector<glm::vec3>* normals) {
  hits.resize(rays.size());
  if (normals) normals->assign(rays.size(), glm::vec3(0.0f));
  Job job{scene, rays, query, options.coherent, hits, normals};
  std::atomic<size_t> next{0};
  auto worker = [&]() {
    while (true) {
      const size_t begin = next.fetch_add(kChunk);
      if (begin >= rays.size()) return;
      const size_t end = std::min(rays.size(), begin + kChunk);
      if (options.packet == 16) {
        tracePackets<16>(job, begin, end);
      } else if (options.packet == 8) {
        tracePackets<8>(job, begin, end);
      } else {
        traceSingle(job, begin, end);
      }
    }
  };
  const auto start = std::chrono::steady_clock::now();
  std::vector<std::thread> threads;
  for (unsigned t = 1; t < std::max(1u, options.threads); ++t) threads.emplace_back(worker);
  worker();
  for (std::thread& t : threads) t.join();
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace curtain::embree
